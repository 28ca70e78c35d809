// SPDX-License-Identifier: BSD-3-Clause
#include "Pencil.h"

#include "Noise.h"
#include "Pyramid.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace accentpencil
{
namespace core
{
namespace
{

/// (vx, vy) -> (vx^2 - vy^2, 2 vx vy) / |v|, whose angle is twice the vector's and whose
/// length is |v|: v and -v map to the same point.
cv::Mat ToDoubledAngle(const cv::Mat& field)
{
  cv::Mat out(field.size(), CV_32FC2);
  cv::parallel_for_(cv::Range(0, field.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const cv::Vec2f* in = field.ptr<cv::Vec2f>(j);
        cv::Vec2f* o = out.ptr<cv::Vec2f>(j);
        for (int i = 0; i < field.cols; ++i)
        {
          const float x = in[i][0], y = in[i][1], len = std::sqrt(x * x + y * y);
          o[i] = len > 0.f ? cv::Vec2f((x * x - y * y) / len, 2.f * x * y / len) : cv::Vec2f(0, 0);
        }
      }
    });
  return out;
}

/// The inverse: the half angle from cos(2a) = c / r by the half-angle formulas (no
/// trigonometric calls; the sign of sin(2a) picks the quadrant), the length r.
cv::Mat FromDoubledAngle(const cv::Mat& doubled)
{
  cv::Mat out(doubled.size(), CV_32FC2);
  cv::parallel_for_(cv::Range(0, doubled.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const cv::Vec2f* in = doubled.ptr<cv::Vec2f>(j);
        cv::Vec2f* o = out.ptr<cv::Vec2f>(j);
        for (int i = 0; i < doubled.cols; ++i)
        {
          const float c = in[i][0], s = in[i][1], r = std::sqrt(c * c + s * s);
          if (!(r > 0.f))
          {
            o[i] = cv::Vec2f(0, 0);
            continue;
          }
          const float cosA = std::sqrt(std::max(0.f, 0.5f * (1.f + c / r)));
          const float sinA = std::copysign(std::sqrt(std::max(0.f, 0.5f * (1.f - c / r))), s);
          o[i] = cv::Vec2f(r * cosA, r * sinA);
        }
      }
    });
  return out;
}

} // namespace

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

cv::Mat GaborOrientationField(const cv::Mat& grey, const GaborParameters& gabor, double smoothing)
{
  const GaborEnergy G = ComputeGaborEnergy(grey, gabor);
  const float c = static_cast<float>(std::sqrt(0.5));
  cv::Mat field(grey.size(), CV_32FC2);
  cv::parallel_for_(cv::Range(0, grey.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const float* g0 = G[0].ptr<float>(j);
        const float* g45 = G[1].ptr<float>(j);
        const float* g90 = G[2].ptr<float>(j);
        const float* g135 = G[3].ptr<float>(j);
        cv::Vec2f* f = field.ptr<cv::Vec2f>(j);
        for (int i = 0; i < grey.cols; ++i)
        {
          const float m = std::min(std::min(g0[i], g45[i]), std::min(g90[i], g135[i]));
          // The 180-degree rule: next to a strong 135, 0 degrees counts as 180.
          const float e0 = g135[i] > std::max(g45[i], g90[i]) ? -1.f : 1.f;
          const float vx = (g0[i] - m) * e0 + (g45[i] - m) * c - (g135[i] - m) * c;
          const float vy = (g45[i] - m) * c + (g90[i] - m) + (g135[i] - m) * c;
          f[i] = cv::Vec2f(-vy, vx); // along the stripes, not across
        }
      }
    });
  if (smoothing > 0.0)
  {
    // Coherence: average neighbouring orientations (doubled angles, so v and -v agree).
    cv::Mat doubled = ToDoubledAngle(field), blurred;
    cv::GaussianBlur(doubled, blurred, cv::Size(), smoothing, smoothing, cv::BORDER_REFLECT101);
    field = FromDoubledAngle(blurred);
  }
  return field;
}

cv::Mat ResampleOrientationField(const cv::Mat& field, const cv::Size& size)
{
  if (field.size() == size)
  {
    return field;
  }
  cv::Mat resized;
  cv::resize(ToDoubledAngle(field), resized, size, 0, 0,
    size.area() < field.size().area() ? cv::INTER_AREA : cv::INTER_LINEAR);
  return FromDoubledAngle(resized);
}

cv::Mat AccentedOrientationField(const cv::Mat& grey, const cv::Mat& drawMap, int depth,
  const GaborParameters& gabor, double smoothing)
{
  const std::vector<cv::Mat> levels = GaussianPyramid(grey, depth + 1);
  std::vector<cv::Mat> layers(depth + 1);
  for (int n = 0; n <= depth; ++n)
  {
    // Layer n is pyramid level depth - n (or the smallest level of a small image),
    // computed only where the blend uses it (plus what the filters reach).
    const cv::Mat& level = levels[std::min<size_t>(depth - n, levels.size() - 1)];
    const int reach = static_cast<int>(std::ceil(3.0 * gabor.Sigma + 3.0 * smoothing)) + 2;
    const cv::Rect support = LayerSupport(drawMap, depth, n, level.size(), reach);
    layers[n] = cv::Mat(level.size(), CV_32FC2, cv::Scalar(0, 0));
    if (!support.empty())
    {
      ToDoubledAngle(GaborOrientationField(level(support).clone(), gabor, smoothing))
        .copyTo(layers[n](support));
    }
  }
  return FromDoubledAngle(BlendLayersByDrawMap(layers, drawMap));
}

std::vector<cv::Mat> MultiContrastPyramid(const cv::Mat& grey, const MultiResolutionParameters& p)
{
  const int N = std::max(0, p.Depth);
  const std::vector<cv::Mat> levels = GaussianPyramid(grey, N + 1);
  const double mean = cv::mean(grey)[0];
  std::vector<cv::Mat> layers(N + 1);
  for (int n = 0; n <= N; ++n)
  {
    const double contrast =
      p.ContrastBottom + (p.ContrastTop - p.ContrastBottom) * (N > 0 ? double(n) / N : 1.0);
    const cv::Mat& level = levels[std::min<size_t>(N - n, levels.size() - 1)];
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

cv::Mat AdaptiveThresholdEdges(const cv::Mat& multiResolution, const EdgeParameters& p)
{
  cv::Mat bytes, ath;
  multiResolution.convertTo(bytes, CV_8U, 255.0);
  // THRESH_BINARY with ADAPTIVE_THRESH_MEAN_C: 255 where MI > mean_5x5 - C.
  cv::adaptiveThreshold(
    bytes, ath, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY, 5, p.Offset * 255.0);
  cv::Mat edge, strength;
  ath.convertTo(edge, CV_32F, -1.0 / 255.0, 1.0); // 1 on an edge pixel
  cv::blur(edge, strength, cv::Size(5, 5), cv::Point(-1, -1), cv::BORDER_REFLECT101);
  edge.setTo(0.f, strength < p.NoiseThreshold); // isolated specks are noise, not edges
  cv::Mat out;
  edge.convertTo(out, CV_32F, -1.0, 1.0);
  return out;
}

cv::Mat PencilEdges(const cv::Mat& multiResolution, const cv::Mat& field, const EdgeParameters& p,
  const LICProgress& progress)
{
  LICParameters lic;
  lic.KernelHalfLength = p.KernelHalfLength;
  lic.Algorithm = p.Algorithm;
  return ConvolveAlongField(
    AdaptiveThresholdEdges(multiResolution, p), field, lic, cv::Rect(0, 0, -1, -1), progress);
}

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
  const cv::Mat doubled = ToDoubledAngle(field); // once, for every layer's resampling
  double total = 0.0, done = 0.0; // pixels, for the progress: layer n is 4^-n of layer 0
  for (const cv::Mat& layer : noise)
  {
    total += static_cast<double>(layer.total());
  }
  for (int n = 0; n <= depth; ++n)
  {
    // Only where the blend uses layer n (the LIC of a region equals that region of the
    // whole); the rest stays white and carries weight 0.
    const cv::Rect support = LayerSupport(drawMap, depth, n, noise[n].size(), 2);
    cv::Mat layerField = field;
    if (noise[n].size() != field.size())
    {
      cv::Mat resized;
      cv::resize(doubled, resized, noise[n].size(), 0, 0, cv::INTER_AREA);
      layerField = FromDoubledAngle(resized);
    }
    const double share = static_cast<double>(noise[n].total()) / total;
    LICProgress layerProgress;
    if (progress)
    {
      layerProgress = [&](double f) { return progress((done + share * f)); };
    }
    layers[n] = ConvolveAlongField(noise[n], layerField, lic, support, layerProgress);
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

cv::Mat ProceduralPaper(const cv::Size& size, std::uint64_t seed)
{
  cv::Mat grain(size, CV_32F);
  FillWhiteNoise(grain.ptr<float>(), size.width, size.height, 0, 0, 0, HashMix64(seed ^ 0x9a9e5));
  cv::Mat fibre;
  cv::GaussianBlur(grain, fibre, cv::Size(), 1.2, 0.6, cv::BORDER_REFLECT101);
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

cv::Mat ConvolveAlongField(const cv::Mat& texture, const cv::Mat& field, LICParameters p,
  cv::Rect region, const LICProgress& progress)
{
  CV_Assert(
    texture.type() == CV_32FC1 && field.type() == CV_32FC2 && texture.size() == field.size());
  cv::Mat vectors = field.isContinuous() ? field : field.clone(),
          tex = texture.isContinuous() ? texture : texture.clone();
  p.VectorMode = LICVectorMode::Orientation; // a Gabor field has no sign
  const cv::Rect all(0, 0, texture.cols, texture.rows);
  region = region.width < 0 ? all : (region & all);
  cv::Mat out(texture.size(), CV_32F, cv::Scalar(1.0));
  const bool done = ComputeLineIntegralConvolution(LICWindow{ texture.cols, texture.rows, 0, 0 },
    vectors.ptr<float>(), tex.ptr<float>(), p,
    LICRegion{ region.x, region.x + region.width, region.y, region.y + region.height },
    out.ptr<float>(), progress);
  return done ? out : cv::Mat();
}

} // namespace core
} // namespace accentpencil
