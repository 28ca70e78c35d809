// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Strokes.h
 * @brief Steps 6-7 of Hata et al. (2012): the dithered noise pyramid and the multi-resolution LIC
 * strokes (vtkPencilStrokes).
 *
 * Conventions (all of the pencil steps): grey images CV_32FC1 in [0, 1] (1 = white
 * paper); orientation fields CV_32FC2 (vx, vy) in index units of their own image,
 * sign-free; Draw Maps CV_32FC1 in [0, 1]; layers numbered as in Pyramid.h (N = full
 * resolution).
 */
#ifndef accentpencil_core_Strokes_h
#define accentpencil_core_Strokes_h

#include "LineIntegralConvolution.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace accentpencil
{
namespace core
{

// --- Steps 6-7: strokes ---------------------------------------------------------------

struct StrokeParameters
{
  int Depth = 3;
  int KernelHalfLength = 10; ///< at every layer, in that layer's pixels
  std::uint64_t Seed = 1;
  LICAlgorithm Algorithm = LICAlgorithm::StreamlineReuse; ///< the drawing's default
};

/**
 * The noise pyramid NP(0..N) by the paper's dithering rule: NP(n) = 0 (black) where
 * 1 + (n / N)(PI(n) - 1) < T, else 1, T uniform in [0, 1) from (Seed, n, pixel). A black
 * pixel has probability (n / N)(1 - PI(n)): none at layer 0, the full tone at layer N.
 */
std::vector<cv::Mat> NoisePyramid(const std::vector<cv::Mat>& pyramid, std::uint64_t seed);

/**
 * The strokes: each noise layer convolved along the field resampled to that layer, the
 * layers up-sampled and blended by the Draw Map (the multi-resolution LIC). Also
 * returns the noise pyramid when asked. The field is taken by value: moved in, it goes
 * once the last layer's LIC has its copy. `progress` is told the fraction of the layers'
 * pixels done; when it returns false the run stops and an empty Mat is returned.
 */
cv::Mat PencilStrokes(const std::vector<cv::Mat>& pyramid, cv::Mat field, const cv::Mat& drawMap,
  const StrokeParameters& p, std::vector<cv::Mat>* noise = nullptr,
  const LICProgress& progress = LICProgress());

/**
 * The strokes of several tones along the same field at once (the pencil layers of a
 * colour drawing, at most LICMaxTextures): element k is, bit for bit, PencilStrokes of
 * pyramids[k] with Seed = seeds[k], but the field is resampled once for all and each
 * streamline traced once for all. The pyramids are taken by value: moved in, each goes
 * as soon as its noise is made.
 */
std::vector<cv::Mat> PencilStrokes(std::vector<std::vector<cv::Mat>> pyramids,
  const std::vector<std::uint64_t>& seeds, cv::Mat field, const cv::Mat& drawMap,
  const StrokeParameters& p, const LICProgress& progress = LICProgress());

} // namespace core
} // namespace accentpencil

#endif
