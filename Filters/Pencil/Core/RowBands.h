// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RowBands.h
 * @brief Whole-image OpenCV steps run in bands of rows side by side, with the same bits.
 *
 * Below about a megapixel OpenCV runs many of its filters on one thread. These run them
 * on bands of rows in parallel; each output row depends only on the input rows within
 * the step's reach, so the result is, bit for bit, that of the whole image whatever the
 * thread count.
 */
#ifndef accentpencil_core_RowBands_h
#define accentpencil_core_RowBands_h

#include <opencv2/core.hpp>

#include <functional>

namespace accentpencil
{
namespace core
{

/// cv::GaussianBlur(src, dst, Size(), sigmaX, sigmaY, BORDER_REFLECT101), band by band
/// (each band a view of `src`, so the filter reads the image's own rows past it). `dst`
/// must not be `src`.
void GaussianBlurInRowBands(const cv::Mat& src, cv::Mat& dst, double sigmaX, double sigmaY);

/**
 * step(src) for a `step` whose output row y depends only on input rows y - halo ..
 * y + halo (the image's own borders extrapolated as the step does): each band is widened
 * by `halo` rows, stepped on its own, and its own rows kept. The step returns an image
 * of its input's size.
 */
cv::Mat InRowBands(
  const cv::Mat& src, int halo, const std::function<cv::Mat(const cv::Mat& band)>& step);

} // namespace core
} // namespace accentpencil

#endif
