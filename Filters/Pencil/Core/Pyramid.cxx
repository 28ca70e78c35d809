// SPDX-License-Identifier: BSD-3-Clause
#include "Pyramid.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <mutex>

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

std::vector<cv::Rect> LayerUse(const cv::Mat& drawMap, int depth)
{
  CV_Assert(drawMap.type() == CV_32FC1);
  const int N = std::max(depth, 0);
  struct Box
  {
    int X0 = INT_MAX, Y0 = INT_MAX, X1 = -1, Y1 = -1;
    void Add(int x, int y)
    {
      X0 = std::min(X0, x);
      X1 = std::max(X1, x);
      Y0 = std::min(Y0, y);
      Y1 = std::max(Y1, y);
    }
    void Add(const Box& b)
    {
      X0 = std::min(X0, b.X0);
      X1 = std::max(X1, b.X1);
      Y0 = std::min(Y0, b.Y0);
      Y1 = std::max(Y1, b.Y1);
    }
  };
  std::vector<Box> boxes(N + 1);
  std::mutex merging;
  cv::parallel_for_(cv::Range(0, drawMap.rows),
    [&](const cv::Range& rows)
    {
      std::vector<Box> local(N + 1);
      for (int j = rows.start; j < rows.end; ++j)
      {
        const float* dm = drawMap.ptr<float>(j);
        for (int i = 0; i < drawMap.cols; ++i)
        {
          if (N == 0)
          {
            local[0].Add(i, j);
            continue;
          }
          // The weights of BlendLayersByDrawMap: layer lo 1 - a, layer lo + 1 a.
          const float r = std::min(std::max(dm[i], 0.f), 1.f) * N;
          const int lo = std::min(static_cast<int>(r), N - 1);
          const float a = r - lo;
          if (a < 1.f)
          {
            local[lo].Add(i, j);
          }
          if (a > 0.f)
          {
            local[lo + 1].Add(i, j);
          }
        }
      }
      std::lock_guard<std::mutex> guard(merging);
      for (int n = 0; n <= N; ++n)
      {
        boxes[n].Add(local[n]);
      }
    });
  std::vector<cv::Rect> used(N + 1);
  for (int n = 0; n <= N; ++n)
  {
    if (boxes[n].X1 >= 0)
    {
      used[n] =
        cv::Rect(cv::Point(boxes[n].X0, boxes[n].Y0), cv::Point(boxes[n].X1 + 1, boxes[n].Y1 + 1));
    }
  }
  return used;
}

cv::Rect LayerSupport(
  const cv::Rect& used, const cv::Size& drawMapSize, const cv::Size& layerSize, int margin)
{
  if (used.empty())
  {
    return cv::Rect();
  }
  const double sx = static_cast<double>(layerSize.width) / drawMapSize.width;
  const double sy = static_cast<double>(layerSize.height) / drawMapSize.height;
  const int x0 = static_cast<int>(std::floor(used.x * sx)) - margin;
  const int y0 = static_cast<int>(std::floor(used.y * sy)) - margin;
  const int x1 = static_cast<int>(std::ceil((used.x + used.width) * sx)) + margin;
  const int y1 = static_cast<int>(std::ceil((used.y + used.height) * sy)) + margin;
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
