// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Composite.h
 * @brief Steps 8-9 of Hata et al. (2012): the paper and the composite drawing (vtkPencilComposite).
 *
 * Conventions (all of the pencil steps): grey images CV_32FC1 in [0, 1] (1 = white
 * paper); orientation fields CV_32FC2 (vx, vy) in index units of their own image,
 * sign-free; Draw Maps CV_32FC1 in [0, 1]; layers numbered as in Pyramid.h (N = full
 * resolution).
 */
#ifndef accentpencil_core_Composite_h
#define accentpencil_core_Composite_h

#include <opencv2/core.hpp>

#include <cstdint>

namespace accentpencil
{
namespace core
{

// --- Steps 8-9: composite -------------------------------------------------------------

/// Seeded paper grain in [0, 1] (blurred white noise, so it reads as fibre, not pixels).
cv::Mat ProceduralPaper(const cv::Size& size, std::uint64_t seed);

/**
 * The drawing: Pencil = Edges x Strokes x (1 - PaperStrength (1 - paper)); the product
 * of white-based images is the sum of their graphite. `paper` may be empty (no grain).
 */
cv::Mat PencilComposite(
  const cv::Mat& edges, const cv::Mat& strokes, const cv::Mat& paper, double paperStrength);

/// A paper texture (any channel count) tiled over `size`: grey, rescaled to [0, 1].
cv::Mat TiledPaper(const cv::Mat& tile, const cv::Size& size);

} // namespace core
} // namespace accentpencil

#endif
