// SPDX-License-Identifier: BSD-3-Clause
#include "ContrastEnhancement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace accentpencil
{
namespace core
{

void EnhanceContrast(float* values, std::int64_t count, ContrastEnhancement mode, int bins)
{
  if (mode == ContrastEnhancement::None || count <= 0)
  {
    return;
  }
  float lo = std::numeric_limits<float>::max();
  float hi = std::numeric_limits<float>::lowest();
  for (std::int64_t i = 0; i < count; ++i)
  {
    if (std::isfinite(values[i]))
    {
      lo = std::min(lo, values[i]);
      hi = std::max(hi, values[i]);
    }
  }
  if (!(hi > lo))
  {
    for (std::int64_t i = 0; i < count; ++i)
    {
      values[i] = std::isfinite(values[i]) ? 0.5f : 0.f;
    }
    return;
  }
  const double scale = 1.0 / (static_cast<double>(hi) - lo);
  if (mode == ContrastEnhancement::MinMaxStretch)
  {
    for (std::int64_t i = 0; i < count; ++i)
    {
      values[i] = std::isfinite(values[i]) ? static_cast<float>((values[i] - lo) * scale) : 0.f;
    }
    return;
  }
  bins = std::max(2, bins);
  auto binOf = [&](float v)
  { return std::min(bins - 1, static_cast<int>((v - lo) * scale * bins)); };
  std::vector<double> cdf(bins, 0.0);
  std::int64_t finite = 0;
  for (std::int64_t i = 0; i < count; ++i)
  {
    if (std::isfinite(values[i]))
    {
      cdf[binOf(values[i])] += 1.0;
      ++finite;
    }
  }
  // Map a bin to the middle of its cumulative range, so the output spans [0, 1]
  // symmetrically and equal inputs keep equal outputs.
  double below = 0.0;
  for (int b = 0; b < bins; ++b)
  {
    const double n = cdf[b];
    cdf[b] = (below + 0.5 * n) / finite;
    below += n;
  }
  const double first = cdf[binOf(lo)], last = cdf[binOf(hi)];
  const double span = last > first ? last - first : 1.0;
  for (std::int64_t i = 0; i < count; ++i)
  {
    values[i] =
      std::isfinite(values[i]) ? static_cast<float>((cdf[binOf(values[i])] - first) / span) : 0.f;
  }
}

} // namespace core
} // namespace accentpencil
