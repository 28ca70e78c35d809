// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Pencil.h
 * @brief The stages of the accentuated pencil drawing (Hata, Toyoura & Mao 2012, §4.3),
 * on cv::Mat, without VTK. One function (or two) per stage; the VTK filters
 * vtkGaborOrientationField, vtkMultiResolutionImage, vtkPencilEdges, vtkPencilStrokes
 * and vtkPencilComposite are thin adapters over them.
 *
 * Conventions: grey images CV_32FC1 in [0, 1] (1 = white paper); orientation fields
 * CV_32FC2 (vx, vy) in index units of their own image, sign-free (an orientation);
 * Draw Maps CV_32FC1 in [0, 1]; layers numbered as in Pyramid.h (N = full resolution).
 */
#ifndef accentpencil_core_Pencil_h
#define accentpencil_core_Pencil_h

#include "LineIntegralConvolution.h"
#include "Saliency.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace accentpencil
{
namespace core
{

/// Luminance (Rec. 601 weights) of a CV_32FC3 RGB image; a CV_32FC1 image is returned as is.
cv::Mat Grey(const cv::Mat& image);

// --- Step 5: vector field -------------------------------------------------------------

/**
 * The Gabor orientation field of a grey image at its own resolution (§4.3.5):
 * G_theta = Gabor energy at 0/45/90/135 degrees (ComputeGaborEnergy, the saliency
 * model's filters), m = min G_theta, V = sum (G_theta - m) e_theta with 180 degrees in
 * place of 0 where G_135 > max(G_45, G_90). The Gabor filter at theta responds to a wave
 * *along* theta, i.e. to stripes running at theta + 90 degrees, so the field returned is
 * V turned by 90 degrees: it runs along the stripes, as strokes must.
 * With only four filters this linear estimate is biased towards the filter axes between
 * them (about 15 degrees at 30 and 60 degrees; exact at multiples of 45).
 * Beyond the paper, `smoothing` > 0 averages the orientations over a Gaussian of that
 * sigma (pixels of the layer, doubled-angle representation): fine texture otherwise
 * turns the field from pixel to pixel, and the strokes swirl instead of hatching.
 */
cv::Mat GaborOrientationField(
  const cv::Mat& grey, const GaborParameters& gabor, double smoothing = 0.0);

/**
 * The field of each layer 0..depth (GaborOrientationField of that layer of the grey
 * image's Gaussian pyramid), blended by the Draw Map into one full-size field. Layers
 * are blended in the doubled-angle representation, where opposite vectors agree.
 */
cv::Mat AccentedOrientationField(const cv::Mat& grey, const cv::Mat& drawMap, int depth,
  const GaborParameters& gabor, double smoothing = 0.0);

/// Resample a sign-free field to `size` (area averaging in the doubled-angle
/// representation, so that v and -v do not cancel); the length is kept as the mean.
cv::Mat ResampleOrientationField(const cv::Mat& field, const cv::Size& size);

// --- Steps 2-3: multi-contrast pyramid and multi-resolution image ----------------------

struct MultiResolutionParameters
{
  int Depth = 3;               ///< N: layers 0..N
  double ContrastTop = 1.5;    ///< contrast gain at layer N (full resolution): enhanced
  double ContrastBottom = 0.5; ///< contrast gain at layer 0: flattened
};

/**
 * The multi-contrast Gaussian pyramid PI(0..N): layer n is the grey image's Gaussian
 * pyramid level N - n with its contrast scaled about the image mean by
 * c(n) = ContrastBottom + (ContrastTop - ContrastBottom) n / N, clamped to [0, 1].
 * (The paper asks for contrast falling with resolution; this linear schedule is ours.)
 */
std::vector<cv::Mat> MultiContrastPyramid(const cv::Mat& grey, const MultiResolutionParameters& p);

/// MI: the multi-contrast pyramid blended by the Draw Map (MI = PI(N) where DM = 1,
/// PI(0) up-sampled where DM = 0).
cv::Mat MultiResolutionImage(const std::vector<cv::Mat>& pyramid, const cv::Mat& drawMap);

// --- Step 4: edges --------------------------------------------------------------------

struct EdgeParameters
{
  double Offset = 0.03;        ///< E: ATH = 1 where MI > mean_5x5(MI) - E
  double NoiseThreshold = 0.3; ///< edge pixels with a 5x5 mean edge strength below go
  int KernelHalfLength = 6;    ///< LIC of the edge image along the field
  LICAlgorithm Algorithm = LICAlgorithm::StreamlineReuse; ///< the drawing's default
};

/// ATH (1 = no edge, 0 = edge) by cv::adaptiveThreshold, with the edge noise removed.
cv::Mat AdaptiveThresholdEdges(const cv::Mat& multiResolution, const EdgeParameters& p);

/// The pencil edges: ATH convolved along the (orientation) field: grey lines on white.
/// `progress` as for the LIC; an aborted run returns an empty Mat.
cv::Mat PencilEdges(const cv::Mat& multiResolution, const cv::Mat& field, const EdgeParameters& p,
  const LICProgress& progress = LICProgress());

// --- Steps 6-7: strokes ---------------------------------------------------------------

struct StrokeParameters
{
  int Depth = 3;
  int KernelHalfLength = 10; ///< at every layer, in that layer's pixels
  std::uint64_t Seed = 1;
  LICAlgorithm Algorithm = LICAlgorithm::StreamlineReuse; ///< the drawing's default
};

/**
 * The noise pyramid NP(0..N) by the paper's dithering rule: NP(n) = 0 (black) where
 * 1 + (n / N)(PI(n) - 1) < T, else 1, T uniform in [0, 1) from (Seed, n, pixel). A black
 * pixel has probability (n / N)(1 - PI(n)): none at layer 0, the full tone at layer N.
 */
std::vector<cv::Mat> NoisePyramid(const std::vector<cv::Mat>& pyramid, std::uint64_t seed);

/**
 * The strokes: each noise layer convolved along the field resampled to that layer, the
 * layers up-sampled and blended by the Draw Map (the multi-resolution LIC). Also
 * returns the noise pyramid when asked. `progress` is told the fraction of the layers'
 * pixels done; when it returns false the run stops and an empty Mat is returned.
 */
cv::Mat PencilStrokes(const std::vector<cv::Mat>& pyramid, const cv::Mat& field,
  const cv::Mat& drawMap, const StrokeParameters& p, std::vector<cv::Mat>* noise = nullptr,
  const LICProgress& progress = LICProgress());

// --- Steps 8-9: composite -------------------------------------------------------------

/// Seeded paper grain in [0, 1] (blurred white noise, so it reads as fibre, not pixels).
cv::Mat ProceduralPaper(const cv::Size& size, std::uint64_t seed);

/**
 * The drawing: Pencil = Edges x Strokes x (1 - PaperStrength (1 - paper)); the product
 * of white-based images is the sum of their graphite. `paper` may be empty (no grain).
 */
cv::Mat PencilComposite(
  const cv::Mat& edges, const cv::Mat& strokes, const cv::Mat& paper, double paperStrength);

/// LIC of a grey image along an orientation field of the same size (the one LIC kernel),
/// in orientation mode; only `region` is computed (default: all), the rest is 1 (paper).
/// An empty Mat if `progress` asked to stop.
cv::Mat ConvolveAlongField(const cv::Mat& texture, const cv::Mat& field, LICParameters p,
  cv::Rect region = cv::Rect(0, 0, -1, -1), const LICProgress& progress = LICProgress());

} // namespace core
} // namespace accentpencil

#endif
