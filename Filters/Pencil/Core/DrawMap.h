// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DrawMap.h
 * @brief The Draw Map of Hata, Toyoura & Mao (2012): where to draw with how much detail.
 *
 * DM = G_sigma * S^gamma, rescaled to [0, 1], with gamma = 0.5 (the square root undoes
 * the winner-take-all sharpening of the saliency map so the periphery keeps context) and
 * sigma = SigmaFraction x the image's larger side (1/12: +-3 sigma spans half the image).
 *
 * The level of detail: the paper blends pyramid layers by r = DM N (DetailMapping
 * Linear). With a min-max rescaled DM only its single peak reaches layer N, and a blur
 * of 1/12 of the image leaves almost no pixel near 0: the focus is drawn lighter than
 * the uniform drawing draws it, and little is left out. DetailMapping Plateau (default)
 * maps DM to a level L in [0, 1] (r = L N) the way an artist's drawing is made (the
 * paper's Fig. 5): the most-attended `FullDetailShare` of the picture gets layer N in
 * full (a focus plateau), the least-attended `OmittedShare` gets layer 0, whose noise
 * has no black, so only paper remains there; between them a smoothstep of DM rescaled
 * between those two quantiles gives the rough, flat strokes of the periphery and smooth
 * transitions.
 *
 * Beyond the paper, a user focus F in [0, 1] (a Gaussian spot, a mask, or both: their
 * maximum) can replace the saliency (S' = F) or be blended into it
 * (S' = (1 - w) S + w F) before the Draw Map is formed.
 */
#ifndef accentpencil_core_DrawMap_h
#define accentpencil_core_DrawMap_h

#include <opencv2/core.hpp>
#include <vector>

namespace accentpencil
{
namespace core
{

struct DrawMapParameters
{
  double Exponent = 0.5;             ///< gamma
  double SigmaFraction = 1.0 / 12.0; ///< sigma / the image's larger side
};

/// How a Draw Map becomes the level of detail that blends the layers.
enum class DetailMapping
{
  Linear = 0, ///< r = DM N, the paper's
  Plateau = 1 ///< a full-detail focus, an omitted surround, a smooth band between
};

struct DetailParameters
{
  DetailMapping Mapping = DetailMapping::Plateau;
  double FullDetailShare = 0.4; ///< the most-attended share of the picture, at layer N
  double OmittedShare = 0.3;    ///< the least-attended share, left as paper (layer 0)
};

/**
 * The level of detail L in [0, 1] (r = L N) of a Draw Map in [0, 1] (see the file
 * comment). Linear returns the Draw Map. A Draw Map whose two quantiles coincide (a
 * constant one: draw everything) keeps its values where it is at or above them and 0 below.
 */
cv::Mat DetailLevel(const cv::Mat& drawMap, const DetailParameters& parameters);

/// The value below which `share` of the map's values lie (a 4096-bin histogram of [0, 1]).
double MapQuantile(const cv::Mat& map, double share);

/// MapQuantile of each of `shares`, from one histogram.
std::vector<double> MapQuantiles(const cv::Mat& map, const std::vector<double>& shares);

/**
 * Gaussian blur for large sigma: blurred at a reduced size where sigma is 4 pixels
 * (area down-sampling), then bilinearly up-sampled; the error is far below what a
 * Draw Map can show, and the cost no longer grows with sigma. Reflecting borders.
 */
cv::Mat LargeGaussianBlur(const cv::Mat& image, double sigma);

/**
 * The Draw Map of a CV_32F saliency map in [0, 1]. A constant result (e.g. an
 * all-zero saliency: nothing stands out) becomes 1 everywhere: draw everything at full
 * detail, as the uniform drawing does.
 */
cv::Mat ComputeDrawMap(const cv::Mat& saliency, const DrawMapParameters& parameters);

/// exp(-d^2 / (2 r^2)) around (cx, cy), in pixels of a map of `size`.
cv::Mat FocusSpot(const cv::Size& size, double cx, double cy, double radius);

/// How a user focus joins the attention before the Draw Map is formed.
enum class FocusMode
{
  None = 0,   ///< the attention alone
  Blend = 1,  ///< S' = (1 - Weight) S + Weight F
  Replace = 2 ///< S' = F
};

struct FocusParameters
{
  FocusMode Mode = FocusMode::None;
  double X = 0.0, Y = 0.0; ///< the spot's centre, pixels of the map (column, row)
  double Radius = 0.0;     ///< the spot's radius, pixels; 0 = no spot
  cv::Mat Mask;            ///< optional CV_32F focus mask of the map's size, clamped to [0, 1]
  double Weight = 0.5;     ///< Blend's weight
};

/**
 * The level of detail in [0, 1] of an attention map: the focus joined (a spot and a
 * mask give their maximum), the Draw Map formed and mapped to detail; all 1 when
 * `uniform`. A focus mode with no spot and no mask leaves the attention as it is.
 */
cv::Mat FocusedDrawMap(const cv::Mat& attention, const FocusParameters& focus,
  const DrawMapParameters& drawMap, const DetailParameters& detail, bool uniform);

} // namespace core
} // namespace accentpencil

#endif
