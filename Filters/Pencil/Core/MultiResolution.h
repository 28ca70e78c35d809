// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MultiResolution.h
 * @brief Steps 2-3 of Hata et al. (2012): the multi-contrast pyramid and the multi-resolution image
 * (vtkMultiResolutionImage).
 *
 * Conventions (all of the pencil steps): grey images CV_32FC1 in [0, 1] (1 = white
 * paper); orientation fields CV_32FC2 (vx, vy) in index units of their own image,
 * sign-free; Draw Maps CV_32FC1 in [0, 1]; layers numbered as in Pyramid.h (N = full
 * resolution).
 */
#ifndef accentpencil_core_MultiResolution_h
#define accentpencil_core_MultiResolution_h

#include <opencv2/core.hpp>

#include <vector>

namespace accentpencil
{
namespace core
{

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
 * c(n) = ContrastBottom + (ContrastTop - ContrastBottom) n / N, clamped to [0, 1]; a
 * layer of gain 1 is the level itself (shared, not copied: the caller's image in [0, 1]).
 * (The paper asks for contrast falling with resolution; this linear schedule is ours.)
 */
std::vector<cv::Mat> MultiContrastPyramid(const cv::Mat& grey, const MultiResolutionParameters& p);

/// The same from the grey image's Gaussian pyramid (GaussianPyramid(grey, Depth + 1),
/// level 0 the image itself), for a caller that needs those levels too.
std::vector<cv::Mat> MultiContrastPyramid(
  const std::vector<cv::Mat>& levels, const MultiResolutionParameters& p);

/// MI: the multi-contrast pyramid blended by the Draw Map (MI = PI(N) where DM = 1,
/// PI(0) up-sampled where DM = 0).
cv::Mat MultiResolutionImage(const std::vector<cv::Mat>& pyramid, const cv::Mat& drawMap);

} // namespace core
} // namespace accentpencil

#endif
