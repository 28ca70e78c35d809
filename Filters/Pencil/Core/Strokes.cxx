// SPDX-License-Identifier: BSD-3-Clause
#include "Strokes.h"

#include "Noise.h"
#include "OrientationField.h"
#include "Pyramid.h"
#include "TargetClones.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace accentpencil
{
namespace core
{

namespace
{
/// One row of NoisePyramid's level n: four 64-bit hashes a pixel, which compilers
/// vectorise only with AVX-512DQ's 64-bit multiply (hence the clone).
ACCENTPENCIL_X86_64_V4_CLONE
void NoiseRow(const float* pi, float* np, int width, float ratio, std::uint64_t seed, int j, int n)
{
  for (int i = 0; i < width; ++i)
  {
    const float T = WhiteNoise(seed, i, j, n);
    np[i] = 1.f + ratio * (pi[i] - 1.f) < T ? 0.f : 1.f;
  }
}
} // namespace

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
          NoiseRow(PI.ptr<float>(j), noise[n].ptr<float>(j), PI.cols, ratio, seed, j, n);
        }
      });
  }
  return noise;
}

namespace
{
/// PencilStrokes of every tone in `pyramids`; noiseOut (if any) gets their noise pyramids.
std::vector<cv::Mat> StrokesOfTones(std::vector<std::vector<cv::Mat>>& pyramids,
  const std::vector<std::uint64_t>& seeds, cv::Mat field, const cv::Mat& drawMap,
  const StrokeParameters& p, std::vector<std::vector<cv::Mat>>* noiseOut,
  const LICProgress& progress)
{
  CV_Assert(!pyramids.empty() && pyramids.size() == seeds.size() &&
    static_cast<int>(pyramids.size()) <= LICMaxTextures);
  const int tones = static_cast<int>(pyramids.size());
  const int depth = static_cast<int>(pyramids[0].size()) - 1;
  std::vector<std::vector<cv::Mat>> noise;
  for (int t = 0; t < tones; ++t)
  {
    CV_Assert(static_cast<int>(pyramids[t].size()) == depth + 1);
    noise.push_back(NoisePyramid(pyramids[t], seeds[t]));
    pyramids[t].clear(); // the last reference if the caller moved it in
  }
  LICParameters lic;
  lic.KernelHalfLength = p.KernelHalfLength;
  lic.Algorithm = p.Algorithm;
  // Every smaller layer's field first, side by side (OpenCV runs each resize on one
  // thread at these sizes), from one doubled-angle copy that then goes (at 16 Mpixel
  // 128 MB, not held through the convolutions).
  std::vector<cv::Mat> layerFields(depth + 1, field);
  std::vector<int> smaller;
  for (int n = 0; n <= depth; ++n)
  {
    if (noise[0][n].size() != field.size())
    {
      smaller.push_back(n);
    }
  }
  if (!smaller.empty())
  {
    const cv::Mat doubled = ToDoubledAngle(field);
    cv::parallel_for_(
      cv::Range(0, static_cast<int>(smaller.size())),
      [&](const cv::Range& range)
      {
        for (int k = range.start; k < range.end; ++k)
        {
          const int n = smaller[k];
          layerFields[n] = ResampleDoubledField(doubled, noise[0][n].size());
        }
      },
      static_cast<double>(smaller.size()));
  }
  field.release();                // layerFields holds all that is needed of it
  double total = 0.0, done = 0.0; // pixels, for the progress
  for (const cv::Mat& layer : noise[0])
  {
    total += static_cast<double>(layer.total());
  }
  std::vector<std::vector<cv::Mat>> layers(tones, std::vector<cv::Mat>(depth + 1));
  const LayerBlocks use(drawMap, depth);
  for (int n = 0; n <= depth; ++n)
  {
    // Only where the blend uses layer n: within its box, and there only the LIC tiles
    // some pixel reads (the LIC of a tile equals that tile of the whole); the rest stays
    // white and carries weight 0.
    const cv::Size layerSize = noise[0][n].size();
    const cv::Rect support = LayerSupport(use.Boxes()[n], drawMap.size(), layerSize, 2);
    const auto needed = [&use, n, layerSize](const cv::Rect& tile)
    { return use.Uses(n, tile, layerSize, 2); };
    const double share = static_cast<double>(noise[0][n].total()) / total;
    LICProgress layerProgress;
    if (progress)
    {
      layerProgress = [&](double f) { return progress((done + share * f)); };
    }
    std::vector<cv::Mat> textures;
    for (int t = 0; t < tones; ++t)
    {
      textures.push_back(noise[t][n]);
      if (!noiseOut)
      {
        noise[t][n].release(); // `textures` holds it through the LIC
      }
    }
    std::vector<cv::Mat> convolved = ConvolveAlongField(
      std::move(textures), std::move(layerFields[n]), lic, support, layerProgress, needed);
    if (convolved.empty())
    {
      return std::vector<cv::Mat>(); // aborted
    }
    for (int t = 0; t < tones; ++t)
    {
      layers[t][n] = convolved[t];
    }
    done += share;
  }
  if (noiseOut)
  {
    *noiseOut = std::move(noise);
  }
  std::vector<cv::Mat> strokes;
  for (const std::vector<cv::Mat>& tone : layers)
  {
    strokes.push_back(BlendLayersByDrawMap(tone, drawMap));
  }
  return strokes;
}
} // namespace

cv::Mat PencilStrokes(const std::vector<cv::Mat>& pyramid, cv::Mat field, const cv::Mat& drawMap,
  const StrokeParameters& p, std::vector<cv::Mat>* noiseOut, const LICProgress& progress)
{
  std::vector<std::vector<cv::Mat>> tone{ pyramid }, noise;
  std::vector<cv::Mat> strokes = StrokesOfTones(
    tone, { p.Seed }, std::move(field), drawMap, p, noiseOut ? &noise : nullptr, progress);
  if (strokes.empty())
  {
    return cv::Mat();
  }
  if (noiseOut)
  {
    *noiseOut = noise[0];
  }
  return strokes[0];
}

std::vector<cv::Mat> PencilStrokes(std::vector<std::vector<cv::Mat>> pyramids,
  const std::vector<std::uint64_t>& seeds, cv::Mat field, const cv::Mat& drawMap,
  const StrokeParameters& p, const LICProgress& progress)
{
  return StrokesOfTones(pyramids, seeds, std::move(field), drawMap, p, nullptr, progress);
}

} // namespace core
} // namespace accentpencil
