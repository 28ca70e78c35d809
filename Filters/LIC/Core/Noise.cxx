// SPDX-License-Identifier: BSD-3-Clause
#include "Noise.h"
#include "TargetClones.h"

#include <opencv2/core.hpp>

namespace accentpencil
{
namespace core
{

namespace
{

// Four 64-bit hashes per pixel, which compilers vectorise only with AVX-512DQ's 64-bit
// multiply.
ACCENTPENCIL_X86_64_V4_CLONE
void FillWhiteNoiseRow(
  float* row, int width, std::int64_t i0, std::int64_t j, std::int64_t k, std::uint64_t seed)
{
  for (int i = 0; i < width; ++i)
  {
    row[i] = WhiteNoise(seed, i0 + i, j, k);
  }
}

} // namespace

void FillWhiteNoise(float* out, int width, int height, std::int64_t originX, std::int64_t originY,
  std::int64_t k, std::uint64_t seed, std::int64_t rowStride)
{
  const std::int64_t stride = rowStride > 0 ? rowStride : width;
  cv::parallel_for_(cv::Range(0, height),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        FillWhiteNoiseRow(out + j * stride, width, originX, originY + j, k, seed);
      }
    });
}

} // namespace core
} // namespace accentpencil
