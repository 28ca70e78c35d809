// SPDX-License-Identifier: BSD-3-Clause
#include "Pyramid.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace accentpencil
{
namespace core
{

cv::Size LayerSize(const cv::Size& full, int depth, int n)
{
  cv::Size size = full;
  for (int k = n; k < depth; ++k)
  {
    size = cv::Size(std::max(1, (size.width + 1) / 2), std::max(1, (size.height + 1) / 2));
  }
  return size;
}

cv::Mat Upsample(const cv::Mat& image, const cv::Size& size)
{
  if (image.size() == size)
  {
    return image;
  }
  cv::Mat out;
  cv::resize(image, out, size, 0, 0, cv::INTER_LINEAR);
  return out;
}

cv::Mat BlendLayersByDrawMap(const std::vector<cv::Mat>& layers, const cv::Mat& drawMap)
{
  CV_Assert(!layers.empty() && drawMap.type() == CV_32FC1);
  const int N = static_cast<int>(layers.size()) - 1;
  const int channels = layers[0].channels();
  std::vector<cv::Mat> full(layers.size());
  for (size_t n = 0; n < layers.size(); ++n)
  {
    full[n] = Upsample(layers[n], drawMap.size());
  }
  cv::Mat out(drawMap.size(), CV_32FC(channels));
  cv::parallel_for_(cv::Range(0, drawMap.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const float* dm = drawMap.ptr<float>(j);
        float* o = out.ptr<float>(j);
        for (int i = 0; i < drawMap.cols; ++i)
        {
          const float r = std::min(std::max(dm[i], 0.f), 1.f) * N;
          const int lo = std::min(static_cast<int>(r), std::max(N - 1, 0));
          const int hi = std::min(lo + 1, N);
          const float a = r - lo;
          const float* l0 = full[lo].ptr<float>(j) + i * channels;
          const float* l1 = full[hi].ptr<float>(j) + i * channels;
          for (int c = 0; c < channels; ++c)
          {
            o[i * channels + c] = (1.f - a) * l0[c] + a * l1[c];
          }
        }
      }
    });
  return out;
}

cv::Rect LayerSupport(
  const cv::Mat& drawMap, int depth, int n, const cv::Size& layerSize, int margin)
{
  if (depth <= 0)
  {
    return cv::Rect(cv::Point(0, 0), layerSize);
  }
  // The same clamping as BlendLayersByDrawMap: layer lo = min(floor(r), N - 1) with
  // weight 1 - a, layer lo + 1 with weight a.
  cv::Mat r;
  drawMap.convertTo(r, CV_32F, depth);
  cv::Mat used = (r > static_cast<float>(n - 1)) & (r < static_cast<float>(n + 1));
  if (n == 0)
  {
    used |= r <= 0.f;
  }
  if (n == depth)
  {
    used |= r >= static_cast<float>(depth);
  }
  // The bounding box from the row and column projections of the mask (a list of the
  // nonzero points of a 16-megapixel map would cost more than the box is worth).
  cv::Mat anyInRow, anyInColumn;
  cv::reduce(used, anyInRow, 1, cv::REDUCE_MAX);
  cv::reduce(used, anyInColumn, 0, cv::REDUCE_MAX);
  auto span = [](const cv::Mat& v, int& first, int& last)
  {
    const int n = static_cast<int>(v.total());
    first = 0;
    last = n - 1;
    while (first < n && !v.ptr<unsigned char>()[first])
      ++first;
    while (last >= first && !v.ptr<unsigned char>()[last])
      --last;
    return first <= last;
  };
  int r0, r1, c0, c1;
  if (!span(anyInRow, r0, r1) || !span(anyInColumn, c0, c1))
  {
    return cv::Rect();
  }
  const cv::Rect box(c0, r0, c1 - c0 + 1, r1 - r0 + 1);
  const double sx = static_cast<double>(layerSize.width) / drawMap.cols;
  const double sy = static_cast<double>(layerSize.height) / drawMap.rows;
  const int x0 = static_cast<int>(std::floor(box.x * sx)) - margin;
  const int y0 = static_cast<int>(std::floor(box.y * sy)) - margin;
  const int x1 = static_cast<int>(std::ceil((box.x + box.width) * sx)) + margin;
  const int y1 = static_cast<int>(std::ceil((box.y + box.height) * sy)) + margin;
  return cv::Rect(cv::Point(x0, y0), cv::Point(x1, y1)) & cv::Rect(cv::Point(0, 0), layerSize);
}

cv::Mat Grey(const cv::Mat& image)
{
  if (image.channels() == 1)
  {
    return image;
  }
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

} // namespace core
} // namespace accentpencil
