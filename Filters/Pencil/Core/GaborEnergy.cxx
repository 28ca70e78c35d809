// SPDX-License-Identifier: BSD-3-Clause
#include "GaborEnergy.h"

#include "TargetClones.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace accentpencil
{
namespace core
{
namespace
{

struct Tap
{
  int Dx, Dy;
  float Even, Odd; ///< the weights; the pass across the wave uses Even only
};

/// One separable piece of a kernel: the pass across the wave (real, the envelope in
/// y'), then the pass along it (even and odd weights at the same offsets).
struct SeparablePiece
{
  std::vector<Tap> Across, Along;
};

int Reach(const std::vector<Tap>& taps)
{
  int r = 0;
  for (const Tap& t : taps)
  {
    r = std::max({ r, std::abs(t.Dx), std::abs(t.Dy) });
  }
  return r;
}

/**
 * The pieces of the kernel at theta = o * 45 degrees. On an axis a grid point is
 * k a + j b, with a the pixel step along the wave and b across it: x' = k, y' = j, one
 * piece. On a diagonal (|a| = |b| = sqrt 2) the points are k a + j b + parity (0, 1):
 * x' = (2 k + parity) / sqrt 2 and y' = (2 j + parity) / sqrt 2, one piece per parity.
 */
std::vector<SeparablePiece> KernelPieces(int o, const GaborParameters& p)
{
  static const int along[4][2] = { { 1, 0 }, { 1, 1 }, { 0, 1 }, { -1, 1 } };
  static const int across[4][2] = { { 0, 1 }, { -1, 1 }, { 1, 0 }, { 1, 1 } };
  // Three sigmas of the envelope each way: sigma along the wave, sigma / gamma across
  // (a narrow gamma is capped at four times the reach along, to bound the cost).
  const double reachAlong = std::ceil(3.0 * p.Sigma);
  const double reachAcross =
    std::min(std::ceil(3.0 * p.Sigma / std::max(p.AspectRatio, 1e-3)), 4.0 * reachAlong);
  const double omega = 2.0 * CV_PI / p.Wavelength;
  const double s2 = 2.0 * p.Sigma * p.Sigma, gamma2 = p.AspectRatio * p.AspectRatio;
  const bool diagonal = o % 2 == 1;
  const double step = diagonal ? std::sqrt(0.5) : 1.0; // x' or y' per half step
  const auto inReach = [](double t, double reach) { return std::abs(t) <= reach + 1e-9; };
  std::vector<SeparablePiece> pieces;
  for (int parity = 0; parity < (diagonal ? 2 : 1); ++parity)
  {
    SeparablePiece piece;
    std::vector<double> envelope;
    const int limit = static_cast<int>(std::max(reachAlong, reachAcross)) + 1;
    for (int k = -limit; k <= limit; ++k)
    {
      const double t = (diagonal ? 2 * k + parity : k) * step; // x' or y'
      if (inReach(t, reachAcross))
      {
        piece.Across.push_back(Tap{ k * across[o][0], k * across[o][1] + parity,
          static_cast<float>(std::exp(-gamma2 * t * t / s2)), 0.f });
      }
      if (inReach(t, reachAlong))
      {
        envelope.push_back(std::exp(-t * t / s2));
        piece.Along.push_back(Tap{ k * along[o][0], k * along[o][1],
          static_cast<float>(envelope.back() * std::cos(omega * t)),
          static_cast<float>(envelope.back() * std::sin(omega * t)) });
      }
    }
    // Morlet's correction: even = envelope (cos - kappa) sums to zero on this lattice.
    double sumEven = 0.0, sumEnvelope = 0.0;
    for (size_t i = 0; i < envelope.size(); ++i)
    {
      sumEven += piece.Along[i].Even;
      sumEnvelope += envelope[i];
    }
    const double kappa = sumEven / sumEnvelope;
    for (size_t i = 0; i < envelope.size(); ++i)
    {
      piece.Along[i].Even = static_cast<float>(piece.Along[i].Even - kappa * envelope[i]);
    }
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

/// Eight floats as one value (GCC's and Clang's vector extension): one AVX register in
/// the AVX2 clones, two SSE registers otherwise. Read and written in place through
/// Unaligned8, which may sit anywhere and alias floats (as immintrin.h's __m256_u).
using Float8 = float __attribute__((vector_size(32)));
using Unaligned8 = float __attribute__((vector_size(32), aligned(1), may_alias));
#define ACCENTPENCIL_AT8(p) (*reinterpret_cast<Unaligned8*>(p))
#define ACCENTPENCIL_AT8_CONST(p) (*reinterpret_cast<const Unaligned8*>(p))

/// Outputs [i, i + 8 V) of FilterRow for as long as they fit, V vectors of eight at once;
/// returns where it stopped. Every output's sum is taken in tap order, as in the scalar
/// loop, so any V gives the same bits.
template <int V, bool Odd>
__attribute__((always_inline)) inline int FilterBlocks(float* __restrict even,
  float* __restrict odd, const float* const* rows, const float* we, const float* wo, int taps,
  int n, int i)
{
  for (; i + 8 * V <= n; i += 8 * V)
  {
    Float8 e[V], o[V];
    for (int v = 0; v < V; ++v)
    {
      e[v] = ACCENTPENCIL_AT8_CONST(even + i + 8 * v);
      o[v] = Odd ? ACCENTPENCIL_AT8_CONST(odd + i + 8 * v) : Float8{};
    }
    for (int t = 0; t < taps; ++t)
    {
      const float* row = rows[t] + i;
      for (int v = 0; v < V; ++v)
      {
        const Float8 sample = ACCENTPENCIL_AT8_CONST(row + 8 * v);
        e[v] += we[t] * sample;
        if (Odd)
        {
          o[v] += wo[t] * sample;
        }
      }
    }
    for (int v = 0; v < V; ++v)
    {
      ACCENTPENCIL_AT8(even + i + 8 * v) = e[v];
      if (Odd)
      {
        ACCENTPENCIL_AT8(odd + i + 8 * v) = o[v];
      }
    }
  }
  return i;
}

/// even[i] += sum over taps t of we[t] rows[t][i] (and odd[i] with wo, if given), the
/// taps added in order. The outputs stay in registers while every tap is added, so a
/// multiply-add costs one load, not two loads and a store; eight vectors of sums in
/// flight (64 outputs, or 32 with the odd ones) hide the adds' latency, which two
/// vectors left exposed.
ACCENTPENCIL_AVX2_CLONE
void FilterRow(float* __restrict even, float* __restrict odd, const float* const* rows,
  const float* we, const float* wo, int taps, int n)
{
  int i = 0;
  if (odd)
  {
    i = FilterBlocks<4, true>(even, odd, rows, we, wo, taps, n, i);
    i = FilterBlocks<1, true>(even, odd, rows, we, wo, taps, n, i);
  }
  else
  {
    i = FilterBlocks<8, false>(even, odd, rows, we, wo, taps, n, i);
    i = FilterBlocks<1, false>(even, odd, rows, we, wo, taps, n, i);
  }
  for (; i < n; ++i)
  {
    for (int t = 0; t < taps; ++t)
    {
      even[i] += we[t] * rows[t][i];
      if (odd)
      {
        odd[i] += wo[t] * rows[t][i];
      }
    }
  }
}

#undef ACCENTPENCIL_AT8
#undef ACCENTPENCIL_AT8_CONST

/// out(y, x) += sum over taps of w in(origin.y + y + dy, origin.x + x + dx), with the
/// Even weights into `even` and, if given, the Odd ones into `odd`.
void Pass(
  const cv::Mat& in, cv::Point origin, const std::vector<Tap>& taps, cv::Mat& even, cv::Mat* odd)
{
  const int n = static_cast<int>(taps.size());
  std::vector<const float*> rows(n);
  std::vector<float> we(n), wo(n);
  for (int t = 0; t < n; ++t)
  {
    we[t] = taps[t].Even;
    wo[t] = taps[t].Odd;
  }
  for (int y = 0; y < even.rows; ++y)
  {
    for (int t = 0; t < n; ++t)
    {
      rows[t] = in.ptr<float>(origin.y + y + taps[t].Dy) + origin.x + taps[t].Dx;
    }
    FilterRow(even.ptr<float>(y), odd ? odd->ptr<float>(y) : nullptr, rows.data(), we.data(),
      wo.data(), n, even.cols);
  }
}

} // namespace

void ForEachGaborEnergyTile(const cv::Mat& image, const GaborParameters& p, const GaborTileUse& use)
{
  CV_Assert(image.type() == CV_32FC1);
  std::array<std::vector<SeparablePiece>, GaborOrientations> kernels;
  int pad = 0;
  for (int o = 0; o < GaborOrientations; ++o)
  {
    kernels[o] = KernelPieces(o, p);
    for (const SeparablePiece& piece : kernels[o])
    {
      pad = std::max(pad, Reach(piece.Across) + Reach(piece.Along));
    }
  }
  if (image.empty())
  {
    return;
  }
  // Tile by tile, so that a tile's intermediate images stay in the cache between the
  // passes (the pass across the wave is computed again on each tile's margin), and no
  // padded copy of the whole image is made.
  const int tileWidth = std::min(image.cols, 256), tileHeight = std::min(image.rows, 64);
  const int tilesX = (image.cols + tileWidth - 1) / tileWidth;
  const int tilesY = (image.rows + tileHeight - 1) / tileHeight;
  cv::parallel_for_(cv::Range(0, tilesX * tilesY),
    [&](const cv::Range& range)
    {
      cv::Mat input, across, even, odd;
      GaborEnergy energy;
      for (int t = range.start; t < range.end; ++t)
      {
        const cv::Rect tile((t % tilesX) * tileWidth, (t / tilesX) * tileHeight,
          std::min(tileWidth, image.cols - (t % tilesX) * tileWidth),
          std::min(tileHeight, image.rows - (t / tilesX) * tileHeight));
        // The tile and what the kernels reach: the image's own pixels where it has them
        // (a view's are its parent's), reflected beyond.
        cv::copyMakeBorder(image(tile), input, pad, pad, pad, pad, cv::BORDER_REFLECT101);
        for (int o = 0; o < GaborOrientations; ++o)
        {
          even = cv::Mat::zeros(tile.size(), CV_32F);
          odd = cv::Mat::zeros(tile.size(), CV_32F);
          for (const SeparablePiece& piece : kernels[o])
          {
            // Across the wave over the tile and the margin the pass along it reads.
            const int margin = Reach(piece.Along);
            across = cv::Mat::zeros(tile.height + 2 * margin, tile.width + 2 * margin, CV_32F);
            Pass(input, cv::Point(pad - margin, pad - margin), piece.Across, across, nullptr);
            Pass(across, cv::Point(margin, margin), piece.Along, even, &odd);
          }
          cv::magnitude(even, odd, energy[o]);
        }
        use(tile, energy);
      }
    });
}

GaborEnergy ComputeGaborEnergy(const cv::Mat& image, const GaborParameters& p)
{
  GaborEnergy energy;
  for (cv::Mat& e : energy)
  {
    e.create(image.size(), CV_32F);
  }
  ForEachGaborEnergyTile(image, p,
    [&](const cv::Rect& tile, const GaborEnergy& part)
    {
      for (int o = 0; o < GaborOrientations; ++o)
      {
        part[o].copyTo(energy[o](tile));
      }
    });
  return energy;
}

} // namespace core
} // namespace accentpencil
