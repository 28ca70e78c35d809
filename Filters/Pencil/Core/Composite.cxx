// SPDX-License-Identifier: BSD-3-Clause
#include "Composite.h"

#include "Noise.h"
#include "Pyramid.h"
#include "RowBands.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace accentpencil
{
namespace core
{

cv::Mat ProceduralPaper(const cv::Size& size, std::uint64_t seed)
{
  cv::Mat grain(size, CV_32F);
  FillWhiteNoise(grain.ptr<float>(), size.width, size.height, 0, 0, 0, HashMix64(seed ^ 0x9a9e5));
  cv::Mat fibre;
  GaussianBlurInRowBands(grain, fibre, 1.2, 0.6);
  cv::normalize(fibre, fibre, 0.0, 1.0, cv::NORM_MINMAX);
  cv::min(cv::max(fibre, 0.0), 1.0, fibre); // normalize can overshoot by a rounding
  return fibre;
}

cv::Mat PencilComposite(
  const cv::Mat& edges, const cv::Mat& strokes, const cv::Mat& paper, double paperStrength)
{
  cv::Mat out = edges.mul(strokes);
  if (!paper.empty() && paperStrength > 0.0)
  {
    cv::Mat tone;
    paper.convertTo(tone, CV_32F, paperStrength, 1.0 - paperStrength);
    out = out.mul(tone);
  }
  cv::min(cv::max(out, 0.0), 1.0, out);
  return out;
}

cv::Mat TiledPaper(const cv::Mat& tile, const cv::Size& size)
{
  cv::Mat grey = Grey(tile);
  cv::normalize(grey, grey, 0.0, 1.0, cv::NORM_MINMAX);
  cv::Mat paper;
  cv::repeat(grey, (size.height + grey.rows - 1) / grey.rows,
    (size.width + grey.cols - 1) / grey.cols, paper);
  return paper(cv::Rect(0, 0, size.width, size.height)).clone();
}

} // namespace core
} // namespace accentpencil
