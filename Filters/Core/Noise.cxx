// SPDX-License-Identifier: BSD-3-Clause
#include "Noise.h"

#include <opencv2/core.hpp>

namespace accentpencil
{
namespace core
{

void FillWhiteNoise(float* out, int width, int height, std::int64_t originX, std::int64_t originY,
  std::int64_t k, std::uint64_t seed)
{
  cv::parallel_for_(cv::Range(0, height),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        float* row = out + static_cast<std::int64_t>(j) * width;
        for (int i = 0; i < width; ++i)
        {
          row[i] = WhiteNoise(seed, originX + i, originY + j, k);
        }
      }
    });
}

} // namespace core
} // namespace accentpencil
