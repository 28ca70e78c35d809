// SPDX-License-Identifier: BSD-3-Clause
#include "MultiResolution.h"

#include "Pyramid.h"
#include "Saliency.h" // GaussianPyramid

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace accentpencil
{
namespace core
{

std::vector<cv::Mat> MultiContrastPyramid(const cv::Mat& grey, const MultiResolutionParameters& p)
{
  return MultiContrastPyramid(GaussianPyramid(grey, std::max(0, p.Depth) + 1), p);
}

std::vector<cv::Mat> MultiContrastPyramid(
  const std::vector<cv::Mat>& levels, const MultiResolutionParameters& p)
{
  CV_Assert(!levels.empty());
  const int N = std::max(0, p.Depth);
  const double mean = cv::mean(levels[0])[0];
  std::vector<cv::Mat> layers(N + 1);
  for (int n = 0; n <= N; ++n)
  {
    const double contrast =
      p.ContrastBottom + (p.ContrastTop - p.ContrastBottom) * (N > 0 ? double(n) / N : 1.0);
    const cv::Mat& level = levels[std::min<size_t>(N - n, levels.size() - 1)];
    if (contrast == 1.0)
    {
      layers[n] = level; // as it is (the colour layers' pressures, the paper's own)
      continue;
    }
    cv::Mat layer;
    level.convertTo(layer, CV_32F, contrast, mean * (1.0 - contrast));
    cv::min(cv::max(layer, 0.0), 1.0, layers[n]);
  }
  return layers;
}

cv::Mat MultiResolutionImage(const std::vector<cv::Mat>& pyramid, const cv::Mat& drawMap)
{
  return BlendLayersByDrawMap(pyramid, drawMap);
}

} // namespace core
} // namespace accentpencil
