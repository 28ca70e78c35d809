// SPDX-License-Identifier: BSD-3-Clause
#include "RowBands.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace accentpencil
{
namespace core
{
namespace
{
/// Rows per band: enough bands for any thread count to share, few enough that the
/// reach each band filters again stays a small part of it.
constexpr int BandRows = 64;

int Bands(const cv::Mat& image)
{
  return (image.rows + BandRows - 1) / BandRows;
}
} // namespace

void GaussianBlurInRowBands(const cv::Mat& src, cv::Mat& dst, double sigmaX, double sigmaY)
{
  CV_Assert(src.data != dst.data || src.empty());
  dst.create(src.size(), src.type());
  cv::parallel_for_(cv::Range(0, Bands(src)),
    [&](const cv::Range& range)
    {
      for (int k = range.start; k < range.end; ++k)
      {
        const int y0 = k * BandRows, y1 = std::min(src.rows, y0 + BandRows);
        cv::Mat band = dst.rowRange(y0, y1);
        cv::GaussianBlur(
          src.rowRange(y0, y1), band, cv::Size(), sigmaX, sigmaY, cv::BORDER_REFLECT101);
      }
    });
}

cv::Mat InRowBands(
  const cv::Mat& src, int halo, const std::function<cv::Mat(const cv::Mat& band)>& step)
{
  const int bands = Bands(src);
  cv::Mat whole;
  // Band k, widened; its own rows go straight into `whole` (made once the first band
  // tells the step's output type), so no band outlives its step.
  const auto run = [&](int k)
  {
    const int y0 = k * BandRows, y1 = std::min(src.rows, y0 + BandRows);
    const int top = std::max(0, y0 - halo), bottom = std::min(src.rows, y1 + halo);
    // A view: a filter that reads past it sees the image's own rows, one that does
    // not (BORDER_ISOLATED) is wrong only in the halo, which is dropped.
    const cv::Mat out = step(src.rowRange(top, bottom));
    CV_Assert(out.rows == bottom - top && out.cols == src.cols);
    if (whole.empty())
    {
      whole.create(src.size(), out.type());
    }
    CV_Assert(out.type() == whole.type());
    out.rowRange(y0 - top, y1 - top).copyTo(whole.rowRange(y0, y1));
  };
  if (bands > 0)
  {
    run(0);
  }
  cv::parallel_for_(cv::Range(1, std::max(1, bands)),
    [&](const cv::Range& range)
    {
      for (int k = range.start; k < range.end; ++k)
      {
        run(k);
      }
    });
  return whole;
}

} // namespace core
} // namespace accentpencil
