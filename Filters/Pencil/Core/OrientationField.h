// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OrientationField.h
 * @brief Step 5 of Hata et al. (2012): the stroke orientation field from Gabor energy
 * (vtkGaborOrientationField), and the LIC along it that edges and strokes share.
 *
 * Conventions (all of the pencil steps): grey images CV_32FC1 in [0, 1] (1 = white
 * paper); orientation fields CV_32FC2 (vx, vy) in index units of their own image,
 * sign-free; Draw Maps CV_32FC1 in [0, 1]; layers numbered as in Pyramid.h (N = full
 * resolution).
 */
#ifndef accentpencil_core_OrientationField_h
#define accentpencil_core_OrientationField_h

#include "LineIntegralConvolution.h"
#include "Saliency.h"

#include <opencv2/core.hpp>

#include <functional>

namespace accentpencil
{
namespace core
{

// --- Step 5: vector field -------------------------------------------------------------

/**
 * The Gabor orientation field of a grey image at its own resolution (§4.3.5):
 * G_theta = Gabor energy at 0/45/90/135 degrees (ComputeGaborEnergy, the saliency
 * model's filters), m = min G_theta, V = sum (G_theta - m) e_theta with 180 degrees in
 * place of 0 where G_135 > max(G_45, G_90). The Gabor filter at theta responds to a wave
 * *along* theta, i.e. to stripes running at theta + 90 degrees, so the field returned is
 * V turned by 90 degrees: it runs along the stripes, as strokes must.
 * With only four filters this linear estimate is biased towards the filter axes between
 * them (11 degrees at 15, 30, 60 and 75 degrees on clean stripes; exact at multiples of
 * 45).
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

/// The same from the grey image's Gaussian pyramid (GaussianPyramid(grey, depth + 1)).
cv::Mat AccentedOrientationField(const std::vector<cv::Mat>& levels, const cv::Mat& drawMap,
  int depth, const GaborParameters& gabor, double smoothing = 0.0);

/// (vx, vy) -> (vx^2 - vy^2, 2 vx vy) / |v|: twice the angle, the length |v|; v and -v map
/// to the same point, so sign-free fields can be averaged and resampled.
cv::Mat ToDoubledAngle(const cv::Mat& field);

/// The inverse of ToDoubledAngle (the half angle, the length).
cv::Mat FromDoubledAngle(const cv::Mat& doubled);

/// Resample a sign-free field to `size` (area averaging in the doubled-angle
/// representation, so that v and -v do not cancel); the length is kept as the mean.
cv::Mat ResampleOrientationField(const cv::Mat& field, const cv::Size& size);

/// The same from a field already in the doubled-angle representation (for a caller that
/// resamples one field to several sizes); returns the vector field at `size`.
cv::Mat ResampleDoubledField(const cv::Mat& doubled, const cv::Size& size);

/// LIC of a grey image along an orientation field of the same size (the one LIC kernel),
/// in orientation mode; only `region` is computed (default: all), the rest is 1 (paper).
/// An empty Mat if `progress` asked to stop.
cv::Mat ConvolveAlongField(const cv::Mat& texture, const cv::Mat& field, LICParameters p,
  cv::Rect region = cv::Rect(0, 0, -1, -1), const LICProgress& progress = LICProgress());

/// The same for several textures (at most LICMaxTextures) along the same streamlines,
/// traced once: element k is, bit for bit, ConvolveAlongField(textures[k], ...). Taken
/// by value: moved in, each texture goes once the LIC has its copy, and so does the
/// field (the LIC keeps its own). `needed`, if given, is told each streamline-reuse tile
/// of the region (a rectangle of the field's pixels) and may refuse it: that tile is
/// then left at 1 (LICRegion::Needed).
std::vector<cv::Mat> ConvolveAlongField(std::vector<cv::Mat> textures, cv::Mat field,
  LICParameters p, cv::Rect region = cv::Rect(0, 0, -1, -1),
  const LICProgress& progress = LICProgress(),
  const std::function<bool(const cv::Rect& tile)>& needed = {});

} // namespace core
} // namespace accentpencil

#endif
