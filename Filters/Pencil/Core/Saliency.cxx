// SPDX-License-Identifier: BSD-3-Clause
#include "Saliency.h"

#include "DrawMap.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace accentpencil
{
namespace core
{
namespace
{

/// |center ⊖ surround|: the surround up-sampled to the centre's size.
cv::Mat AcrossScaleDifference(const cv::Mat& center, const cv::Mat& surround)
{
  cv::Mat up, diff;
  cv::resize(surround, up, center.size(), 0, 0, cv::INTER_LINEAR);
  cv::absdiff(center, up, diff);
  return diff;
}

/// Accumulate `map` into `sum` at the output size (⊕).
void AcrossScaleAdd(cv::Mat& sum, const cv::Mat& map, const cv::Size& size)
{
  cv::Mat resized;
  if (map.size() == size)
  {
    resized = map;
  }
  else
  {
    cv::resize(map, resized, size, 0, 0, cv::INTER_AREA);
  }
  if (sum.empty())
  {
    sum = resized.clone();
  }
  else
  {
    sum += resized;
  }
}

/// I = (r + g + b) / 3 of an RGB image, in one pass (rows in parallel).
cv::Mat Intensity(const cv::Mat& rgb)
{
  cv::Mat intensity(rgb.size(), CV_32F);
  cv::parallel_for_(cv::Range(0, rgb.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const float* c = rgb.ptr<float>(j);
        float* I = intensity.ptr<float>(j);
        for (int i = 0; i < rgb.cols; ++i)
        {
          I[i] = (c[3 * i] + c[3 * i + 1] + c[3 * i + 2]) / 3.f;
        }
      }
    });
  return intensity;
}

/// The four broadly tuned colour channels R, G, B, Y of an RGB image (see the file
/// comment), in one pass with no temporary images (at the working size, a chain of
/// whole-image operations spent most of its time faulting in fresh pages).
std::array<cv::Mat, 4> ColorChannels(const cv::Mat& rgb, const cv::Mat& intensity)
{
  double maxI = 0.0;
  cv::minMaxLoc(intensity, nullptr, &maxI);
  const float dark = static_cast<float>(maxI / 10.0); // hue is meaningless in the dark
  std::array<cv::Mat, 4> channels;
  for (cv::Mat& channel : channels)
  {
    channel.create(rgb.size(), CV_32F);
  }
  cv::parallel_for_(cv::Range(0, rgb.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const float* c = rgb.ptr<float>(j);
        const float* I = intensity.ptr<float>(j);
        float* R = channels[0].ptr<float>(j);
        float* G = channels[1].ptr<float>(j);
        float* B = channels[2].ptr<float>(j);
        float* Y = channels[3].ptr<float>(j);
        for (int i = 0; i < rgb.cols; ++i)
        {
          const float inv = I[i] > dark ? 1.f / std::max(I[i], 1e-12f) : 0.f;
          const float r = c[3 * i] * inv, g = c[3 * i + 1] * inv, b = c[3 * i + 2] * inv;
          R[i] = std::max(r - (g * 0.5f + b * 0.5f), 0.f);
          G[i] = std::max(g - (r * 0.5f + b * 0.5f), 0.f);
          B[i] = std::max(b - (r * 0.5f + g * 0.5f), 0.f);
          Y[i] = std::max((r * 0.5f + g * 0.5f) - std::abs(r - g) * 0.5f - b, 0.f);
        }
      }
    });
  return channels;
}

cv::Mat ToFullResolution(const cv::Mat& map, const cv::Size& size)
{
  cv::Mat full;
  cv::resize(map, full, size, 0, 0, cv::INTER_CUBIC);
  cv::max(full, 0.0, full);
  double maxValue = 0.0;
  cv::minMaxLoc(full, nullptr, &maxValue);
  if (maxValue > 0.0)
  {
    full /= maxValue;
  }
  return full;
}

} // namespace

std::vector<cv::Mat> GaussianPyramid(const cv::Mat& image, int levels)
{
  std::vector<cv::Mat> pyramid{ image };
  while (static_cast<int>(pyramid.size()) < levels)
  {
    const cv::Mat& last = pyramid.back();
    const cv::Size next((last.cols + 1) / 2, (last.rows + 1) / 2);
    if (last.cols < 2 || last.rows < 2 || next.width < 2 || next.height < 2)
    {
      break;
    }
    cv::Mat down;
    cv::pyrDown(last, down, next, cv::BORDER_REFLECT101);
    pyramid.push_back(down);
  }
  return pyramid;
}

cv::Mat NormalizeMap(const cv::Mat& map)
{
  double lo = 0.0, hi = 0.0;
  cv::Point hiAt;
  cv::minMaxLoc(map, &lo, &hi, nullptr, &hiAt);
  cv::Mat scaled(map.size(), CV_32F, cv::Scalar(0));
  // No contrast, nothing stands out. The tolerance keeps N(.) from blowing float
  // rounding (a pyramid of a uniform image is uniform only to ~1e-7) up to a full map.
  if (!(hi - lo > 1e-5 * std::max(1.0, std::abs(hi))))
  {
    return scaled;
  }
  const double M = 1.0;
  map.convertTo(scaled, CV_32F, M / (hi - lo), -lo * M / (hi - lo));
  // Local maxima: not below any 8-neighbour, and at least M/10.
  cv::Mat dilated;
  cv::dilate(scaled, dilated, cv::Mat(), cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  double sum = 0.0;
  int count = 0;
  bool globalSkipped = false;
  for (int j = 0; j < scaled.rows; ++j)
  {
    const float* s = scaled.ptr<float>(j);
    const float* d = dilated.ptr<float>(j);
    for (int i = 0; i < scaled.cols; ++i)
    {
      if (s[i] >= d[i] && s[i] >= 0.1f * static_cast<float>(M))
      {
        if (!globalSkipped && i == hiAt.x && j == hiAt.y)
        {
          globalSkipped = true; // the global maximum itself is left out of the mean
          continue;
        }
        sum += s[i];
        ++count;
      }
    }
  }
  const double meanOthers = count > 0 ? sum / count : 0.0;
  scaled *= (M - meanOthers) * (M - meanOthers);
  return scaled;
}

cv::Mat NormalizeMapIteratively(const cv::Mat& map, int iterations)
{
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(map, &lo, &hi);
  cv::Mat m(map.size(), CV_32F, cv::Scalar(0));
  if (!(hi - lo > 1e-5 * std::max(1.0, std::abs(hi))))
  {
    return m; // as N(.): no contrast, nothing stands out
  }
  map.convertTo(m, CV_32F, 1.0 / (hi - lo), -lo / (hi - lo));
  const double sigmaEx = 0.02 * map.cols, sigmaInh = 0.25 * map.cols;
  const double cEx2 = 0.5 * 0.5, cInh2 = 1.5 * 1.5, cInhGlobal = 0.02;
  cv::Mat excitation, inhibition;
  for (int k = 0; k < iterations; ++k)
  {
    // A sigma under a third of a pixel is the identity at this scale.
    if (sigmaEx > 0.3)
    {
      cv::GaussianBlur(m, excitation, cv::Size(), sigmaEx, sigmaEx, cv::BORDER_REFLECT101);
    }
    else
    {
      excitation = m;
    }
    // The broad inhibition at a reduced size: its kernel spans half the map.
    inhibition = LargeGaussianBlur(m, sigmaInh);
    m += cEx2 * excitation - cInh2 * inhibition - cInhGlobal;
    cv::max(m, 0.0, m);
  }
  return m;
}

SaliencyResult ComputeSaliency(const cv::Mat& photo, const SaliencyParameters& p, bool conspicuity)
{
  SaliencyResult result;
  CV_Assert(photo.depth() == CV_32F && (photo.channels() == 1 || photo.channels() == 3));
  const cv::Size fullSize = photo.size();
  result.Saliency = cv::Mat(fullSize, CV_32F, cv::Scalar(0));
  if (photo.empty())
  {
    return result;
  }
  // At most the working size (see SaliencyParameters::WorkingSize); the maps are
  // returned at the photo's size.
  cv::Mat image = photo;
  const int larger = std::max(photo.cols, photo.rows);
  const int smaller = std::min(photo.cols, photo.rows);
  // The smaller side is kept at 64 pixels or more (a long strip is reduced less, or not
  // at all), so the reduction never costs the model a level a long strip has.
  const double reduction = p.WorkingSize > 0 && larger > p.WorkingSize
    ? std::min(1.0, std::max(static_cast<double>(p.WorkingSize) / larger, 64.0 / smaller))
    : 1.0;
  if (reduction < 1.0)
  {
    const cv::Size reduced(std::max(1, static_cast<int>(std::lround(photo.cols * reduction))),
      std::max(1, static_cast<int>(std::lround(photo.rows * reduction))));
    cv::resize(photo, image, reduced, 0, 0, cv::INTER_AREA);
  }

  // Intensity I = (r + g + b) / 3, and the broadly tuned colour channels.
  const cv::Mat intensity = image.channels() == 3 ? Intensity(image) : image;
  result.UsedColor = image.channels() == 3 && p.ColorWeight > 0.0;
  const std::array<cv::Mat, 4> colors =
    result.UsedColor ? ColorChannels(image, intensity) : std::array<cv::Mat, 4>();
  // The five pyramids side by side, one task each (OpenCV runs nested parallel loops on
  // one thread).
  std::array<std::vector<cv::Mat>, 5> pyramids;
  const int pyramidCount = result.UsedColor ? 5 : 1;
  cv::parallel_for_(cv::Range(0, pyramidCount),
    [&](const cv::Range& range)
    {
      for (int k = range.start; k < range.end; ++k)
      {
        // Same size, same levels: GaussianPyramid stops by size alone.
        pyramids[k] =
          GaussianPyramid(k == 0 ? intensity : colors[k - 1], std::max(1, p.PyramidLevels));
      }
    });
  const std::vector<cv::Mat>& I = pyramids[0];
  const std::vector<cv::Mat>&R = pyramids[1], &G = pyramids[2], &B = pyramids[3], &Y = pyramids[4];
  const int levels = static_cast<int>(I.size());
  result.LevelsUsed = levels;
  if (levels < p.PyramidLevels)
  {
    result.Warnings.push_back("the image is too small for " + std::to_string(p.PyramidLevels) +
      " pyramid levels; using " + std::to_string(levels));
  }

  // The centre-surround pairs that fit.
  std::vector<std::pair<int, int>> pairs;
  for (int c = p.CenterMin; c <= p.CenterMax; ++c)
  {
    for (int d = p.DeltaMin; d <= p.DeltaMax; ++d)
    {
      if (c >= 0 && c + d < levels)
      {
        pairs.emplace_back(c, c + d);
      }
    }
  }
  if (pairs.empty())
  {
    result.Warnings.push_back(
      "the image is too small for any centre-surround pair; the saliency map is zero");
    if (conspicuity)
    {
      result.Intensity = result.Color = result.Orientation = result.Saliency.clone();
    }
    return result;
  }
  const int scale = std::min(std::max(0, p.OutputScale), levels - 1);
  const cv::Size outSize = I[scale].size();

  // Orientation: Gabor energy at the levels the pairs use.
  std::vector<int> orientationLevels;
  for (const auto& cs : pairs)
  {
    for (int level : { cs.first, cs.second })
    {
      if (std::find(orientationLevels.begin(), orientationLevels.end(), level) ==
        orientationLevels.end())
      {
        orientationLevels.push_back(level);
      }
    }
  }
  std::vector<GaborEnergy> O(levels);
  cv::parallel_for_(cv::Range(0, static_cast<int>(orientationLevels.size())),
    [&](const cv::Range& range)
    {
      for (int k = range.start; k < range.end; ++k)
      {
        O[orientationLevels[k]] = ComputeGaborEnergy(I[orientationLevels[k]], p.Gabor);
      }
    });

  const bool iterative = p.Normalization == SaliencyNormalization::Iterative2001;
  const int iterations = std::max(1, p.NormalizationIterations);
  // N(.) of a feature map: the 1998 operator at the map's own scale; the iterative one
  // at the output scale, after the map is reduced to it (see the file comment).
  const auto N = [&](const cv::Mat& map)
  {
    if (!iterative)
    {
      return NormalizeMap(map);
    }
    cv::Mat reduced = map;
    if (map.size() != outSize)
    {
      cv::resize(map, reduced, outSize, 0, 0, cv::INTER_AREA);
    }
    return NormalizeMapIteratively(reduced, iterations);
  };
  // The sums of normalized feature maps take the 1998 N(.) in both modes: it weighs the
  // channels against each other (see the file comment).
  // Each pair's normalized feature maps, the pairs side by side; then summed in the
  // pairs' order, so the sums do not depend on the thread count.
  struct PairMaps
  {
    cv::Mat Intensity, Color;
    std::array<cv::Mat, GaborOrientations> Orientation;
  };
  std::vector<PairMaps> featureMaps(pairs.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(pairs.size())),
    [&](const cv::Range& range)
    {
      for (int k = range.start; k < range.end; ++k)
      {
        const int c = pairs[k].first, s = pairs[k].second;
        PairMaps& maps = featureMaps[k];
        maps.Intensity = N(AcrossScaleDifference(I[c], I[s]));
        if (result.UsedColor)
        {
          // The opponency maps' centre-surround differences (see the file comment).
          const cv::Mat rg = AcrossScaleDifference(R[c] - G[c], R[s] - G[s]);
          const cv::Mat by = AcrossScaleDifference(B[c] - Y[c], B[s] - Y[s]);
          maps.Color = N(rg) + N(by);
        }
        for (int o = 0; o < GaborOrientations; ++o)
        {
          maps.Orientation[o] = N(AcrossScaleDifference(O[c][o], O[s][o]));
        }
      }
    });
  cv::Mat Ibar, Cbar, Obar;
  std::array<cv::Mat, GaborOrientations> Otheta;
  for (const PairMaps& maps : featureMaps)
  {
    AcrossScaleAdd(Ibar, maps.Intensity, outSize);
    ++result.FeatureMaps;
    if (result.UsedColor)
    {
      AcrossScaleAdd(Cbar, maps.Color, outSize);
      result.FeatureMaps += 2;
    }
    for (int o = 0; o < GaborOrientations; ++o)
    {
      AcrossScaleAdd(Otheta[o], maps.Orientation[o], outSize);
      ++result.FeatureMaps;
    }
  }
  for (int o = 0; o < GaborOrientations; ++o)
  {
    AcrossScaleAdd(Obar, NormalizeMap(Otheta[o]), outSize);
  }

  const cv::Mat nI = NormalizeMap(Ibar), nO = NormalizeMap(Obar);
  cv::Mat nC = result.UsedColor ? NormalizeMap(Cbar) : cv::Mat();
  double weights =
    p.IntensityWeight + p.OrientationWeight + (result.UsedColor ? p.ColorWeight : 0.0);
  cv::Mat S = p.IntensityWeight * nI + p.OrientationWeight * nO;
  if (result.UsedColor)
  {
    S += p.ColorWeight * nC;
  }
  if (weights > 0.0)
  {
    S /= weights;
  }
  result.Saliency = ToFullResolution(S, fullSize);
  if (conspicuity)
  {
    result.Intensity = ToFullResolution(nI, fullSize);
    result.Orientation = ToFullResolution(nO, fullSize);
    result.Color =
      result.UsedColor ? ToFullResolution(nC, fullSize) : cv::Mat(fullSize, CV_32F, cv::Scalar(0));
  }
  return result;
}

} // namespace core
} // namespace accentpencil
