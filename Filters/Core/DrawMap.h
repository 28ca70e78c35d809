// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DrawMap.h
 * @brief The Draw Map of Hata, Toyoura & Mao (2012): where to draw with how much detail.
 *
 * DM = G_sigma * S^gamma, rescaled to [0, 1], with gamma = 0.5 (the square root undoes
 * the winner-take-all sharpening of the saliency map so the periphery keeps context) and
 * sigma = SigmaFraction x the image's larger side (1/12: +-3 sigma spans half the image).
 *
 * Beyond the paper, a user focus F in [0, 1] (a Gaussian spot, a mask, or both: their
 * maximum) can replace the saliency (S' = F) or be blended into it
 * (S' = (1 - w) S + w F) before the Draw Map is formed.
 */
#ifndef accentpencil_core_DrawMap_h
#define accentpencil_core_DrawMap_h

#include <opencv2/core.hpp>

namespace accentpencil
{
namespace core
{

struct DrawMapParameters
{
  double Exponent = 0.5;             ///< gamma
  double SigmaFraction = 1.0 / 12.0; ///< sigma / the image's larger side
};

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

} // namespace core
} // namespace accentpencil

#endif
