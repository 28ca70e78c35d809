// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Noise.h
 * @brief Seeded white noise that is a pure function of (seed, global pixel index).
 *
 * Because a pixel's value depends only on its global index and the seed, any piece of
 * an image gets exactly the noise of the same region of the whole image, whatever the
 * piece split or the thread count.
 */
#ifndef accentpencil_core_Noise_h
#define accentpencil_core_Noise_h

#include <cstdint>

namespace accentpencil
{
namespace core
{

/// SplitMix64 finaliser: a cheap, well-mixed 64-bit hash.
inline std::uint64_t HashMix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Uniform white noise in [0, 1) at global index (i, j, k) for `seed`.
inline float WhiteNoise(std::uint64_t seed, std::int64_t i, std::int64_t j, std::int64_t k = 0)
{
  std::uint64_t h = HashMix64(seed);
  h = HashMix64(h ^ static_cast<std::uint64_t>(i));
  h = HashMix64(h ^ static_cast<std::uint64_t>(j));
  h = HashMix64(h ^ static_cast<std::uint64_t>(k));
  // The top 24 bits give every float in [0, 1) with a step of 2^-24.
  return static_cast<float>(h >> 40) * (1.0f / 16777216.0f);
}

/**
 * Fill a W x H window whose pixel (0, 0) is global pixel (originX, originY) with
 * white noise; `k` is the global index along the collapsed third axis. Row j starts at
 * out + j * rowStride (rowStride 0: width).
 */
void FillWhiteNoise(float* out, int width, int height, std::int64_t originX, std::int64_t originY,
  std::int64_t k, std::uint64_t seed, std::int64_t rowStride = 0);

} // namespace core
} // namespace accentpencil

#endif
