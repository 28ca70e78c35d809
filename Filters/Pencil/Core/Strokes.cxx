// SPDX-License-Identifier: BSD-3-Clause
#include "Strokes.h"

#include "Noise.h"
#include "OrientationField.h"
#include "Pyramid.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace accentpencil
{
namespace core
{

std::vector<cv::Mat> NoisePyramid(const std::vector<cv::Mat>& pyramid, std::uint64_t seed)
{
  const int N = static_cast<int>(pyramid.size()) - 1;
  std::vector<cv::Mat> noise(pyramid.size());
  for (int n = 0; n <= N; ++n)
  {
    const cv::Mat& PI = pyramid[n];
    const float ratio = N > 0 ? static_cast<float>(n) / N : 1.f;
    noise[n] = cv::Mat(PI.size(), CV_32F);
    cv::parallel_for_(cv::Range(0, PI.rows),
      [&](const cv::Range& rows)
      {
        for (int j = rows.start; j < rows.end; ++j)
        {
          const float* pi = PI.ptr<float>(j);
          float* np = noise[n].ptr<float>(j);
          for (int i = 0; i < PI.cols; ++i)
          {
            const float T = WhiteNoise(seed, i, j, n);
            np[i] = 1.f + ratio * (pi[i] - 1.f) < T ? 0.f : 1.f;
          }
        }
      });
  }
  return noise;
}

cv::Mat PencilStrokes(const std::vector<cv::Mat>& pyramid, const cv::Mat& field,
  const cv::Mat& drawMap, const StrokeParameters& p, std::vector<cv::Mat>* noiseOut,
  const LICProgress& progress)
{
  std::vector<cv::Mat> noise = NoisePyramid(pyramid, p.Seed);
  LICParameters lic;
  lic.KernelHalfLength = p.KernelHalfLength;
  lic.Algorithm = p.Algorithm;
  std::vector<cv::Mat> layers(noise.size());
  const int depth = static_cast<int>(noise.size()) - 1;
  // Every smaller layer's field first, from one doubled-angle copy that then goes (at
  // 16 Mpixel 128 MB, not held through the convolutions).
  std::vector<cv::Mat> layerFields(noise.size(), field);
  {
    cv::Mat doubled;
    for (int n = 0; n <= depth; ++n)
    {
      if (noise[n].size() != field.size())
      {
        if (doubled.empty())
        {
          doubled = ToDoubledAngle(field);
        }
        layerFields[n] = ResampleDoubledField(doubled, noise[n].size());
      }
    }
  }
  double total = 0.0, done = 0.0; // pixels, for the progress: layer n is 4^-n of layer 0
  for (const cv::Mat& layer : noise)
  {
    total += static_cast<double>(layer.total());
  }
  const std::vector<cv::Rect> used = LayerUse(drawMap, depth);
  for (int n = 0; n <= depth; ++n)
  {
    // Only where the blend uses layer n (the LIC of a region equals that region of the
    // whole); the rest stays white and carries weight 0.
    const cv::Rect support = LayerSupport(used[n], drawMap.size(), noise[n].size(), 2);
    const double share = static_cast<double>(noise[n].total()) / total;
    LICProgress layerProgress;
    if (progress)
    {
      layerProgress = [&](double f) { return progress((done + share * f)); };
    }
    layers[n] = ConvolveAlongField(noise[n], layerFields[n], lic, support, layerProgress);
    layerFields[n].release();
    if (!noiseOut)
    {
      noise[n].release();
    }
    if (layers[n].empty())
    {
      return cv::Mat(); // aborted
    }
    done += share;
  }
  if (noiseOut)
  {
    *noiseOut = noise;
  }
  return BlendLayersByDrawMap(layers, drawMap);
}

} // namespace core
} // namespace accentpencil
