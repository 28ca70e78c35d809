// SPDX-License-Identifier: BSD-3-Clause
#include "DrawMap.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

namespace accentpencil
{
namespace core
{

cv::Mat LargeGaussianBlur(const cv::Mat& image, double sigma)
{
  cv::Mat out;
  if (!(sigma > 0.0) || image.empty())
  {
    return image.clone();
  }
  const double factor = std::max(1.0, sigma / 4.0);
  const cv::Size small(std::max(1, static_cast<int>(std::lround(image.cols / factor))),
    std::max(1, static_cast<int>(std::lround(image.rows / factor))));
  if (factor <= 1.0 || small == image.size())
  {
    cv::GaussianBlur(image, out, cv::Size(), sigma, sigma, cv::BORDER_REFLECT101);
    return out;
  }
  cv::Mat reduced, blurred;
  cv::resize(image, reduced, small, 0, 0, cv::INTER_AREA);
  const double sx = sigma * small.width / image.cols, sy = sigma * small.height / image.rows;
  cv::GaussianBlur(reduced, blurred, cv::Size(), sx, sy, cv::BORDER_REFLECT101);
  cv::resize(blurred, out, image.size(), 0, 0, cv::INTER_LINEAR);
  return out;
}

cv::Mat ComputeDrawMap(const cv::Mat& saliency, const DrawMapParameters& p)
{
  cv::Mat s;
  cv::max(saliency, 0.0, s);
  cv::pow(s, p.Exponent, s);
  const double sigma = p.SigmaFraction * std::max(saliency.cols, saliency.rows);
  cv::Mat dm = LargeGaussianBlur(s, sigma);
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(dm, &lo, &hi);
  if (!(hi - lo > 1e-12))
  {
    return cv::Mat(saliency.size(), CV_32F, cv::Scalar(1.0));
  }
  dm.convertTo(dm, CV_32F, 1.0 / (hi - lo), -lo / (hi - lo));
  cv::max(dm, 0.0, dm); // rounding must not leave [0, 1] (in place: no temporary)
  cv::min(dm, 1.0, dm);
  return dm;
}

std::vector<double> MapQuantiles(const cv::Mat& map, const std::vector<double>& shares)
{
  CV_Assert(map.empty() || map.type() == CV_32FC1);
  constexpr int bins = 4096;
  // One histogram for every share, counted in row bands side by side and merged (integer
  // counts: the same whatever the split).
  std::vector<long> histogram(bins, 0);
  std::mutex merging;
  cv::parallel_for_(cv::Range(0, map.rows),
    [&](const cv::Range& rows)
    {
      std::vector<long> local(bins, 0);
      for (int j = rows.start; j < rows.end; ++j)
      {
        const float* row = map.ptr<float>(j);
        for (int i = 0; i < map.cols; ++i)
        {
          const float v = std::min(1.f, std::max(0.f, row[i]));
          ++local[std::min(bins - 1, static_cast<int>(v * bins))];
        }
      }
      std::lock_guard<std::mutex> guard(merging);
      for (int b = 0; b < bins; ++b)
      {
        histogram[b] += local[b];
      }
    });
  std::vector<double> quantiles;
  for (const double share : shares)
  {
    const double target = std::min(1.0, std::max(0.0, share)) * map.total();
    double below = 0.0, quantile = 1.0;
    for (int b = 0; b < bins; ++b)
    {
      if (below + histogram[b] >= target && histogram[b] > 0)
      {
        // Interpolated inside the bin, as if its values were spread evenly.
        quantile = (b + (target - below) / histogram[b]) / bins;
        break;
      }
      below += histogram[b];
    }
    quantiles.push_back(quantile);
  }
  return quantiles;
}

double MapQuantile(const cv::Mat& map, double share)
{
  return MapQuantiles(map, { share })[0];
}

cv::Mat DetailLevel(const cv::Mat& drawMap, const DetailParameters& p)
{
  if (p.Mapping == DetailMapping::Linear || drawMap.empty())
  {
    return drawMap.clone();
  }
  const std::vector<double> quantiles =
    MapQuantiles(drawMap, { 1.0 - p.FullDetailShare, p.OmittedShare });
  const double focus = quantiles[0];
  const double omit = std::min(focus, quantiles[1]);
  cv::Mat level(drawMap.size(), CV_32F);
  const double span = focus - omit;
  if (!(span > 1e-6))
  {
    // The two quantiles coincide (a constant map): keep the values at or above them.
    level = drawMap.clone();
    level.setTo(0.f, drawMap < focus);
    return level;
  }
  cv::parallel_for_(cv::Range(0, drawMap.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const float* dm = drawMap.ptr<float>(j);
        float* out = level.ptr<float>(j);
        for (int i = 0; i < drawMap.cols; ++i)
        {
          const double t = std::min(1.0, std::max(0.0, (dm[i] - omit) / span));
          out[i] = static_cast<float>(t * t * (3.0 - 2.0 * t));
        }
      }
    });
  return level;
}

cv::Mat FocusSpot(const cv::Size& size, double cx, double cy, double radius)
{
  cv::Mat spot(size, CV_32F);
  const double inv = radius > 0.0 ? 1.0 / (2.0 * radius * radius) : 0.0;
  for (int j = 0; j < size.height; ++j)
  {
    float* row = spot.ptr<float>(j);
    for (int i = 0; i < size.width; ++i)
    {
      const double d2 = (i - cx) * (i - cx) + (j - cy) * (j - cy);
      row[i] = radius > 0.0 ? static_cast<float>(std::exp(-d2 * inv)) : (d2 < 0.25 ? 1.f : 0.f);
    }
  }
  return spot;
}

cv::Mat FocusedDrawMap(const cv::Mat& attention, const FocusParameters& focus,
  const DrawMapParameters& drawMap, const DetailParameters& detail, bool uniform)
{
  if (uniform)
  {
    return cv::Mat(attention.size(), CV_32F, cv::Scalar(1.0));
  }
  cv::Mat saliency = attention;
  if (focus.Mode != FocusMode::None)
  {
    cv::Mat spot;
    if (focus.Radius > 0.0)
    {
      spot = FocusSpot(attention.size(), focus.X, focus.Y, focus.Radius);
    }
    if (!focus.Mask.empty())
    {
      cv::Mat mask;
      cv::min(cv::max(focus.Mask, 0.0), 1.0, mask);
      spot = spot.empty() ? mask : cv::max(spot, mask);
    }
    if (!spot.empty()) // no spot and no mask: the attention alone
    {
      saliency = focus.Mode == FocusMode::Replace
        ? spot
        : cv::Mat((1.0 - focus.Weight) * attention + focus.Weight * spot);
    }
  }
  return DetailLevel(ComputeDrawMap(saliency, drawMap), detail);
}

} // namespace core
} // namespace accentpencil
