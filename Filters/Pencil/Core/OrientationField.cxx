// SPDX-License-Identifier: BSD-3-Clause
#include "OrientationField.h"

#include "Pyramid.h"
#include "RowBands.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace accentpencil
{
namespace core
{

namespace
{
/// (x, y) -> (x^2 - y^2, 2 x y) / |(x, y)|, (0, 0) for the zero vector.
inline void DoubleAngle(float x, float y, float* doubled)
{
  const float len = std::sqrt(x * x + y * y);
  doubled[0] = len > 0.f ? (x * x - y * y) / len : 0.f;
  doubled[1] = len > 0.f ? 2.f * x * y / len : 0.f;
}
} // namespace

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
        const float* in = field.ptr<float>(j);
        float* o = out.ptr<float>(j);
        for (int i = 0; i < field.cols; ++i)
        {
          DoubleAngle(in[2 * i], in[2 * i + 1], o + 2 * i);
        }
      }
    });
  return out;
}

namespace
{
/// The inverse of DoubleAngle: the half angle from cos(2a) = c / r by the half-angle
/// formulas (no trigonometric calls; the sign of sin(2a) picks the quadrant), the
/// length r. Without branches, so that the loops calling it vectorise.
inline void HalfAngle(float c, float s, float& x, float& y)
{
  const float r = std::sqrt(c * c + s * s);
  const float cr = r > 0.f ? c / r : 1.f; // a zero vector stays zero (r = 0)
  x = r * std::sqrt(std::max(0.f, 0.5f * (1.f + cr)));
  y = r * std::copysign(std::sqrt(std::max(0.f, 0.5f * (1.f - cr))), s);
}

/// HalfAngle of every point of `doubled`, into `out`, or in place if `out` is null (a
/// field the caller owns is converted where it is: no second full-size field is made).
void HalveAngles(cv::Mat& doubled, cv::Mat* out)
{
  cv::parallel_for_(cv::Range(0, doubled.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        float* d = doubled.ptr<float>(j);
        if (out)
        {
          float* o = out->ptr<float>(j);
          for (int i = 0; i < doubled.cols; ++i)
          {
            HalfAngle(d[2 * i], d[2 * i + 1], o[2 * i], o[2 * i + 1]);
          }
          continue;
        }
        for (int i = 0; i < doubled.cols; ++i)
        {
          float x = 0.f, y = 0.f;
          HalfAngle(d[2 * i], d[2 * i + 1], x, y);
          d[2 * i] = x;
          d[2 * i + 1] = y;
        }
      }
    });
}

/// FromDoubledAngle of a field nobody else holds, in place.
cv::Mat FromOwnDoubledAngle(cv::Mat doubled)
{
  HalveAngles(doubled, nullptr);
  return doubled;
}
} // namespace

cv::Mat FromDoubledAngle(const cv::Mat& doubled)
{
  cv::Mat out(doubled.size(), CV_32FC2), in = doubled;
  HalveAngles(in, &out);
  return out;
}

namespace
{

/// The Gabor orientation field in the doubled-angle representation, smoothed if asked:
/// the form in which layers are blended, so that no layer is converted back and forth.
/// Written into `out`, which may be a view of the grey image's size (a layer's box).
void DoubledGaborOrientationField(
  const cv::Mat& grey, const GaborParameters& gabor, double smoothing, cv::Mat& out)
{
  const float c = static_cast<float>(std::sqrt(0.5));
  out.create(grey.size(), CV_32FC2);
  cv::Mat doubled = smoothing > 0.0 ? cv::Mat(grey.size(), CV_32FC2) : out;
  ForEachGaborEnergyTile(grey, gabor,
    [&](const cv::Rect& tile, const GaborEnergy& G)
    {
      for (int j = 0; j < tile.height; ++j)
      {
        const float* g0 = G[0].ptr<float>(j);
        const float* g45 = G[1].ptr<float>(j);
        const float* g90 = G[2].ptr<float>(j);
        const float* g135 = G[3].ptr<float>(j);
        float* d = doubled.ptr<float>(tile.y + j) + 2 * tile.x;
        for (int i = 0; i < tile.width; ++i)
        {
          const float m = std::min(std::min(g0[i], g45[i]), std::min(g90[i], g135[i]));
          // The 180-degree rule: next to a strong 135, 0 degrees counts as 180.
          const float e0 = g135[i] > std::max(g45[i], g90[i]) ? -1.f : 1.f;
          const float vx = (g0[i] - m) * e0 + (g45[i] - m) * c - (g135[i] - m) * c;
          const float vy = (g45[i] - m) * c + (g90[i] - m) + (g135[i] - m) * c;
          DoubleAngle(-vy, vx, d + 2 * i); // along the stripes, not across
        }
      }
    });
  if (smoothing > 0.0)
  {
    // Coherence: average neighbouring orientations (doubled angles, so v and -v agree).
    GaussianBlurInRowBands(doubled, out, smoothing, smoothing);
  }
}

} // namespace

cv::Mat GaborOrientationField(const cv::Mat& grey, const GaborParameters& gabor, double smoothing)
{
  cv::Mat doubled;
  DoubledGaborOrientationField(grey, gabor, smoothing, doubled);
  return FromOwnDoubledAngle(doubled);
}

cv::Mat ResampleDoubledField(const cv::Mat& doubled, const cv::Size& size)
{
  cv::Mat resized;
  cv::resize(doubled, resized, size, 0, 0,
    size.area() < doubled.size().area() ? cv::INTER_AREA : cv::INTER_LINEAR);
  return FromOwnDoubledAngle(resized);
}

cv::Mat ResampleOrientationField(const cv::Mat& field, const cv::Size& size)
{
  return field.size() == size ? field : ResampleDoubledField(ToDoubledAngle(field), size);
}

cv::Mat AccentedOrientationField(const cv::Mat& grey, const cv::Mat& drawMap, int depth,
  const GaborParameters& gabor, double smoothing)
{
  return AccentedOrientationField(
    GaussianPyramid(grey, depth + 1), drawMap, depth, gabor, smoothing);
}

cv::Mat AccentedOrientationField(const std::vector<cv::Mat>& levels, const cv::Mat& drawMap,
  int depth, const GaborParameters& gabor, double smoothing)
{
  CV_Assert(!levels.empty());
  std::vector<cv::Mat> layers(depth + 1);
  const std::vector<cv::Rect> used = LayerUse(drawMap, depth);
  for (int n = 0; n <= depth; ++n)
  {
    // Layer n is pyramid level depth - n (or the smallest level of a small image),
    // computed only where the blend uses it, plus the smoothing's reach. The Gabor
    // filters read the level's own pixels beyond the box (a view, not a copy: its
    // border is the level's), so within the box the energy is that of the whole level.
    const cv::Mat& level = levels[std::min<size_t>(depth - n, levels.size() - 1)];
    const int reach = static_cast<int>(std::ceil(3.0 * gabor.Sigma + 3.0 * smoothing)) + 2;
    const cv::Rect support = LayerSupport(used[n], drawMap.size(), level.size(), reach);
    layers[n] = cv::Mat(level.size(), CV_32FC2, cv::Scalar(0, 0));
    if (!support.empty())
    {
      cv::Mat box = layers[n](support); // written in place
      DoubledGaborOrientationField(level(support), gabor, smoothing, box);
    }
  }
  return FromOwnDoubledAngle(BlendLayersByDrawMap(layers, drawMap));
}

cv::Mat ConvolveAlongField(const cv::Mat& texture, const cv::Mat& field, LICParameters p,
  cv::Rect region, const LICProgress& progress)
{
  std::vector<cv::Mat> out =
    ConvolveAlongField(std::vector<cv::Mat>{ texture }, field, p, region, progress);
  return out.empty() ? cv::Mat() : out[0];
}

std::vector<cv::Mat> ConvolveAlongField(std::vector<cv::Mat> textures, cv::Mat field,
  LICParameters p, cv::Rect region, const LICProgress& progress,
  const std::function<bool(const cv::Rect& tile)>& needed)
{
  const int count = static_cast<int>(textures.size());
  CV_Assert(count >= 1 && count <= LICMaxTextures && field.type() == CV_32FC2);
  for (const cv::Mat& texture : textures)
  {
    CV_Assert(texture.type() == CV_32FC1 && texture.size() == field.size());
  }
  // Written straight into the LIC's own layout, so that no texture is held twice.
  LICInput input(field.cols, field.rows, count);
  cv::parallel_for_(cv::Range(0, field.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const float* v = field.ptr<float>(j);
        std::copy(v, v + 2 * field.cols, input.VectorRow(j));
        for (int k = 0; k < count; ++k)
        {
          const float* t = textures[k].ptr<float>(j);
          std::copy(t, t + field.cols, input.TextureRow(j, k));
        }
      }
    });
  textures.clear();
  const cv::Size size = field.size();
  field.release(); // the last reference if the caller moved it in
  std::vector<cv::Mat> out;
  std::vector<float*> result;
  for (int k = 0; k < count; ++k)
  {
    out.emplace_back(size, CV_32F, cv::Scalar(1.0));
    result.push_back(out.back().ptr<float>());
  }
  p.VectorMode = LICVectorMode::Orientation; // a Gabor field has no sign
  const cv::Rect all(0, 0, size.width, size.height);
  region = region.width < 0 ? all : (region & all);
  LICRegion licRegion{ region.x, region.x + region.width, region.y, region.y + region.height };
  if (needed)
  {
    licRegion.Needed = [&needed](int x0, int x1, int y0, int y1)
    { return needed(cv::Rect(x0, y0, x1 - x0, y1 - y0)); };
  }
  const bool done = ComputeLineIntegralConvolution(
    LICWindow{ size.width, size.height, 0, 0 }, input, p, licRegion, result, progress);
  return done ? out : std::vector<cv::Mat>();
}

} // namespace core
} // namespace accentpencil
