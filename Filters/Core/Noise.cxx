// SPDX-License-Identifier: BSD-3-Clause
#include "Noise.h"

#include <opencv2/core.hpp>

namespace accentpencil
{
namespace core
{

namespace
{

// Four 64-bit hashes per pixel, which compilers vectorise only with AVX-512DQ's 64-bit
// multiply: on x86-64 with GCC the row is also built for x86-64-v4 and picked at load
// time (the same integer arithmetic, so the same bits).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
__attribute__((target_clones("arch=x86-64-v4", "default")))
#endif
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
  std::int64_t k, std::uint64_t seed)
{
  cv::parallel_for_(cv::Range(0, height),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        FillWhiteNoiseRow(
          out + static_cast<std::int64_t>(j) * width, width, originX, originY + j, k, seed);
      }
    });
}

} // namespace core
} // namespace accentpencil
