// SPDX-License-Identifier: BSD-3-Clause
#include "Edges.h"

#include "OrientationField.h"
#include "RowBands.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace accentpencil
{
namespace core
{

cv::Mat AdaptiveThresholdEdges(const cv::Mat& multiResolution, const EdgeParameters& p)
{
  // Two 5 x 5 windows in a row (the threshold's mean, then the specks' count) reach 4
  // rows: the bands side by side give the whole image's edges.
  return InRowBands(multiResolution, 4,
    [&p](const cv::Mat& band)
    {
      cv::Mat bytes, ath;
      band.convertTo(bytes, CV_8U, 255.0);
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
    });
}

cv::Mat PencilEdges(cv::Mat multiResolution, const cv::Mat& field, const EdgeParameters& p,
  const LICProgress& progress)
{
  LICParameters lic;
  lic.KernelHalfLength = p.KernelHalfLength;
  lic.Algorithm = p.Algorithm;
  cv::Mat edges = AdaptiveThresholdEdges(multiResolution, p);
  multiResolution.release(); // the last reference if the caller moved it in
  // The multi-texture form takes the edge image too: it goes once the LIC has its copy.
  std::vector<cv::Mat> out = ConvolveAlongField(
    std::vector<cv::Mat>{ std::move(edges) }, field, lic, cv::Rect(0, 0, -1, -1), progress);
  return out.empty() ? cv::Mat() : out[0];
}

} // namespace core
} // namespace accentpencil
