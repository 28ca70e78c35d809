// SPDX-License-Identifier: BSD-3-Clause
#include "LineIntegralConvolution.h"
#include "LineIntegralConvolutionTracer.h"
#include "Noise.h"
#include "TargetClones.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace accentpencil
{
namespace core
{
namespace
{
using namespace detail;

/// Make `n` interleaved vectors what the tracers want: zero if not finite, and of unit
/// length if `normalize` (so that bilinear interpolation weighs directions, not
/// magnitudes), whatever their magnitude: a vector whose squared length would underflow
/// or overflow a float (|v| below about 1e-10 or above 1e15, e.g. a field in SI units
/// on a fine grid) is first divided by its larger component. Written without branches
/// (x / 1 and x * 1 are x), on blocks split into x and y arrays, so that it vectorises
/// with every lane a vector (2.4x faster than on the interleaved pairs, same bits).
ACCENTPENCIL_X86_64_V4_CLONE
void PrepareVectors(float* v, std::int64_t n, bool normalize)
{
  constexpr int Block = 64;
  for (std::int64_t i0 = 0; i0 < n; i0 += Block)
  {
    const int m = static_cast<int>(std::min<std::int64_t>(Block, n - i0));
    float* pairs = v + 2 * i0;
    float x[Block], y[Block];
    for (int i = 0; i < m; ++i)
    {
      x[i] = pairs[2 * i];
      y[i] = pairs[2 * i + 1];
    }
    for (int i = 0; i < m; ++i)
    {
      const bool finite = std::isfinite(x[i]) && std::isfinite(y[i]);
      float vx = finite ? x[i] : 0.f, vy = finite ? y[i] : 0.f;
      const float larger = std::max(std::fabs(vx), std::fabs(vy));
      const float raw2 = vx * vx + vy * vy;
      const bool rescale = normalize && larger > 0.f && !(raw2 > 1e-20f && raw2 < 1e30f);
      const float divisor = rescale ? larger : 1.f;
      vx /= divisor;
      vy /= divisor;
      const float len2 = vx * vx + vy * vy;
      const float inv = normalize && len2 > 1e-20f ? 1.f / std::sqrt(len2) : 1.f;
      x[i] = vx * inv;
      y[i] = vy * inv;
    }
    for (int i = 0; i < m; ++i)
    {
      pairs[2 * i] = x[i];
      pairs[2 * i + 1] = y[i];
    }
  }
}

/**
 * Finish a (W + 1) x (H + 1) buffer of `components`-vectors whose first W columns of
 * the first H rows hold a window: the extra column and row repeat the last ones (Stop)
 * or the first ones (Periodic), so that the four corners of every bilinear cell are at
 * Id, Id + 1, Id + S, Id + S + 1 (S = W + 1): no edge cases, and each row pair is one
 * contiguous load. Vectors (components == 2) are prepared on the way (PrepareVectors);
 * for scalars, returns whether every value is finite (true at once if `knownFinite`).
 */
bool FinishPadding(float* buffer, int W, int H, int components, bool periodic, bool normalize,
  bool knownFinite = false)
{
  const std::int64_t S = W + 1;
  std::atomic<bool> finite{ true };
  cv::parallel_for_(cv::Range(0, H),
    [&](const cv::Range& rows)
    {
      bool rowsFinite = true;
      for (int j = rows.start; j < rows.end; ++j)
      {
        float* row = buffer + j * S * components;
        if (components == 2)
        {
          PrepareVectors(row, W, normalize);
        }
        else if (!knownFinite)
        {
          for (std::int64_t i = 0; i < std::int64_t{ W } * components; ++i)
          {
            rowsFinite &= row[i] - row[i] == 0.f; // false for NaN and infinities
          }
        }
        const float* extra = row + (periodic ? 0 : std::int64_t{ W - 1 } * components);
        std::copy(extra, extra + components, row + std::int64_t{ W } * components);
      }
      if (!rowsFinite)
      {
        finite = false;
      }
    });
  // Copies of prepared values: the bits of preparing the same values again.
  const float* last = buffer + (periodic ? 0 : (H - 1) * S * components);
  std::copy(last, last + S * components, buffer + H * S * components);
  return finite;
}

/// Copy a W x H window of `components`-vectors into the first W columns of the first H
/// rows of a (W + 1) x (H + 1) buffer (see FinishPadding).
void CopyIntoPadded(const float* src, int W, int H, int components, float* dst)
{
  const std::int64_t S = W + 1;
  cv::parallel_for_(cv::Range(0, H),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const float* in = src + std::int64_t{ j } * W * components;
        std::copy(in, in + std::int64_t{ W } * components, dst + j * S * components);
      }
    });
}

/// Runs runBlock(begin, end) on `blocks` consecutive blocks of [0, count), reporting
/// progress after each; false if progress asked to stop.
template <typename RunBlock>
bool ForBlocks(int count, int blocks, double doneBefore, double share, const LICProgress& progress,
  const RunBlock& runBlock)
{
  if (count <= 0)
  {
    return true;
  }
  blocks = std::max(1, std::min(count, blocks));
  for (int b = 0; b < blocks; ++b)
  {
    runBlock(static_cast<int>(static_cast<std::int64_t>(count) * b / blocks),
      static_cast<int>(static_cast<std::int64_t>(count) * (b + 1) / blocks));
    if (progress && !progress(doneBefore + share * (b + 1) / blocks))
    {
      return false;
    }
  }
  return true;
}

/// The index of the lowest set bit of a non-zero mask.
inline int LowestBit(std::uint32_t mask)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctz(mask);
#else
  int i = 0;
  while (!(mask & 1u))
  {
    mask >>= 1;
    ++i;
  }
  return i;
#endif
}

/// `condition ? a : b` computed with a mask the compiler cannot see through: left as a
/// select, GCC turns the two stores that depend on one comparison back into a branch,
/// which the serve loop would mispredict for about one sample in five.
inline int SelectIndex(bool condition, int a, int b)
{
  int mask = -static_cast<int>(condition);
#if defined(__GNUC__) || defined(__clang__)
  __asm__("" : "+r"(mask));
#endif
  return b ^ ((a ^ b) & mask);
}

/// Adds to s[l] and ws[l], for each of N lanes l whose samples start at ring column
/// `ring + l`, its samples k = 1..steps[l] weighted by w[k] and those weights (finite
/// samples only, unless `finite` says all are), in the order of k. The lanes must have
/// started in one ring row, `first`, so that sample k of every lane is in ring row
/// (first + k - 1) % maxSteps (LICTraceBatch::ForEachSample): the lanes are summed side by
/// side, a row at a time, with the float operations of one lane summed alone.
template <int N>
void AddRingSamples(const float* ring, int rowStride, int first, int maxSteps, const float* w,
  const int* steps, bool finite, float* s, float* ws)
{
#if defined(__SSE2__)
  static_assert(N % 4 == 0, "groups of four lanes");
  __m128 sv[N / 4], wsv[N / 4];
  for (int q = 0; q < N / 4; ++q)
  {
    sv[q] = _mm_loadu_ps(s + 4 * q);
    wsv[q] = _mm_loadu_ps(ws + 4 * q);
  }
  const __m128i absMask = _mm_set1_epi32(0x7FFFFFFF), infinity = _mm_set1_epi32(0x7F800000);
  for (int k = 1, row = first; k <= maxSteps; ++k, row = row + 1 == maxSteps ? 0 : row + 1)
  {
    const float* samples = ring + static_cast<std::int64_t>(row) * rowStride;
    const __m128 wk = _mm_set1_ps(w[k]);
    const __m128i before = _mm_set1_epi32(k - 1);
    for (int q = 0; q < N / 4; ++q)
    {
      const __m128 t = _mm_loadu_ps(samples + 4 * q);
      __m128i use =
        _mm_cmpgt_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(steps + 4 * q)), before);
      if (!finite)
      {
        // Finite: the magnitude's bits are below infinity's.
        use = _mm_and_si128(
          use, _mm_cmplt_epi32(_mm_and_si128(_mm_castps_si128(t), absMask), infinity));
      }
      const __m128 m = _mm_castsi128_ps(use);
      sv[q] =
        _mm_or_ps(_mm_and_ps(m, _mm_add_ps(sv[q], _mm_mul_ps(wk, t))), _mm_andnot_ps(m, sv[q]));
      wsv[q] = _mm_or_ps(_mm_and_ps(m, _mm_add_ps(wsv[q], wk)), _mm_andnot_ps(m, wsv[q]));
    }
  }
  for (int q = 0; q < N / 4; ++q)
  {
    _mm_storeu_ps(s + 4 * q, sv[q]);
    _mm_storeu_ps(ws + 4 * q, wsv[q]);
  }
#else
  for (int k = 1, row = first; k <= maxSteps; ++k, row = row + 1 == maxSteps ? 0 : row + 1)
  {
    const float* samples = ring + static_cast<std::int64_t>(row) * rowStride;
    for (int l = 0; l < N; ++l)
    {
      const float t = samples[l];
      if (k <= steps[l] && (finite || std::isfinite(t)))
      {
        s[l] += w[k] * t;
        ws[l] += w[k];
      }
    }
  }
#endif
}

/// The caller's side of a LICTraceBatch: its ring buffers, and the tracer it runs.
template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
struct BatchTracer
{
  BatchTracer(int maxSteps, int planes, LICTracer kind)
    : Tex(static_cast<size_t>(std::max(maxSteps, 1)) * LICTraceBatch::Lanes * planes)
    , Distance(Tex.size() / planes)
    , CrossedDistance(Distance.size())
    , Pixel(Distance.size())
    , Kind(kind)
  {
    Batch.MaxSteps = maxSteps;
    Batch.Tex = Tex.data();
    Batch.Distance = Distance.data();
    Batch.Pixel = Pixel.data();
    Batch.CrossedDistance = CrossedDistance.data();
    const float inf = std::numeric_limits<float>::infinity();
    for (int l = 0; l < LICTraceBatch::Lanes; ++l)
    {
      Batch.BoxX0[l] = Batch.BoxY0[l] = -inf;
      Batch.BoxX1[l] = Batch.BoxY1[l] = inf;
      Batch.PixelX0[l] = Batch.PixelY0[l] = Batch.PixelW[l] = Batch.PixelH[l] = 0;
      Start(l, 0.f, 0.f, 1.f, 0.f, 0.f, false);
    }
  }

  /// Lane `lane` starts at global position (x, y) going `sign` along (sx, sy); a lane
  /// that is not `alive` ends at once, as a real stop.
  void Start(int lane, float x, float y, float sign, float sx, float sy, bool alive)
  {
    Batch.X[lane] = x;
    Batch.Y[lane] = y;
    Batch.RX[lane] = sign * sx;
    Batch.RY[lane] = sign * sy;
    Batch.Sign[lane] = sign;
    const std::uint32_t bit = std::uint32_t{ 1 } << lane;
    Batch.Alive = alive ? Batch.Alive | bit : Batch.Alive & ~bit;
    Batch.Steps[lane] = 0;
    Batch.Idle[lane] = 0;
    Batch.Stopped = alive ? Batch.Stopped & ~bit : Batch.Stopped | bit;
    Batch.First[lane] = Batch.Row;
  }

  void Trace(const FieldStepper<Mode, Bound>& f)
  {
#if defined(ACCENTPENCIL_HAVE_AVX512_TRACER)
    if (Kind == LICTracer::AVX512)
    {
      TraceLICBatchAVX512<Mode, Bound, Integrator>(f, Batch);
      return;
    }
#endif
#if defined(ACCENTPENCIL_HAVE_AVX2_TRACER)
    if (Kind == LICTracer::AVX2)
    {
      TraceLICBatchAVX2<Mode, Bound, Integrator>(f, Batch);
      return;
    }
#endif
#if defined(ACCENTPENCIL_HAVE_SSE41_TRACER)
    if (Kind == LICTracer::SSE41)
    {
      TraceLICBatchSSE41<Mode, Bound, Integrator>(f, Batch);
      return;
    }
#endif
    TraceLICBatchPortable<Mode, Bound, Integrator>(f, Batch);
  }

  std::vector<float> Tex, Distance, CrossedDistance; ///< the ring (see LICTraceBatch)
  std::vector<int> Pixel;
  LICTraceBatch Batch;
  LICTracer Kind; ///< one this CPU has (see ResolveTracer)
};

template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
struct LICPass
{
  using Stepper = FieldStepper<Mode, Bound>;
  using Tracer = BatchTracer<Mode, Bound, Integrator>;
  static constexpr int Lanes = LICTraceBatch::Lanes;
  /// Pixels per batch: each traces a forward (lane l) and a backward (lane l + Half) half.
  static constexpr int Half = Lanes / 2;
  /// Every lane's bit (the lane masks of Reuse are 32 bits).
  static_assert(Lanes >= 1 && Lanes <= 32, "lane masks are 32 bits");
  static constexpr std::uint32_t LaneMask = ~std::uint32_t{ 0 } >> (32 - Lanes);

  /// PerPixel: every pixel of `region` integrates its own streamline.
  static bool PerPixel(const Stepper& f, const std::vector<float>& w, const LICRegion& region,
    LICTracer kind, float* const* out, double doneBefore, double share, const LICProgress& progress)
  {
    const int L = static_cast<int>(w.size()) - 1;
    const int planes = f.Planes;
    auto rows = [&](int begin, int end)
    {
      Tracer tracer(L, planes, kind);
      const int ringPlane = tracer.Batch.MaxSteps * Lanes;
      for (int j = begin; j < end; ++j)
      {
        for (int i0 = region.X0; i0 < region.X1; i0 += Half)
        {
          const int n = std::min(Half, region.X1 - i0);
          float sum[LICMaxTextures][Half], wsum[LICMaxTextures][Half];
          for (int l = 0; l < Half; ++l)
          {
            float sx = 0.f, sy = 0.f;
            const bool seeded = l < n && f.Seed(i0 + l, j, sx, sy);
            const int i = l < n ? i0 + l : i0;
            const float x = static_cast<float>(f.OX + i), y = static_cast<float>(f.OY + j);
            tracer.Start(l, x, y, 1.f, sx, sy, seeded);
            tracer.Start(l + Half, x, y, -1.f, sx, sy, seeded);
            for (int p = 0; p < planes; ++p)
            {
              const float tc = f.TextureAt(i, j, p);
              const bool ok = std::isfinite(tc);
              sum[p][l] = ok ? w[0] * tc : 0.f;
              wsum[p][l] = ok ? w[0] : 0.f;
            }
          }
          tracer.Trace(f);
          // The lanes started together (see AddRingSamples); each pixel sums its forward
          // half, then its backward one.
          const int first = tracer.Batch.First[0];
          for (int p = 0; p < planes; ++p)
          {
            const float* tex = tracer.Batch.Tex + p * ringPlane;
            float* s = sum[p];
            float* ws = wsum[p];
            for (const int half : { 0, Half })
            {
              AddRingSamples<Half>(tex + half, Lanes, first, L, w.data(), tracer.Batch.Steps + half,
                f.TextureFinite, s, ws);
            }
            for (int l = 0; l < n; ++l)
            {
              out[p][static_cast<std::int64_t>(j) * f.W + i0 + l] =
                ws[l] > 0.f ? s[l] / ws[l] : 0.f;
            }
          }
        }
      }
    };
    return ForBlocks(region.Y1 - region.Y0, 16, doneBefore, share, progress,
      [&](int begin, int end)
      {
        cv::parallel_for_(cv::Range(region.Y0 + begin, region.Y0 + end),
          [&](const cv::Range& r) { rows(r.start, r.end); });
      });
  }

  /// True (and the values) if every texture is one finite constant over [x0, x1) x
  /// [y0, y1) clipped to the window.
  static bool ConstantTexture(const Stepper& f, int x0, int x1, int y0, int y1, float* values)
  {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, f.W);
    y1 = std::min(y1, f.H);
    for (int p = 0; p < f.Planes; ++p)
    {
      const float value = values[p] = f.TextureAt(x0, y0, p);
      if (!std::isfinite(value))
      {
        return false;
      }
      for (int j = y0; j < y1; ++j)
      {
        for (int i = x0; i < x1; ++i)
        {
          if (f.TextureAt(i, j, p) != value)
          {
            return false;
          }
        }
      }
    }
    return true;
  }

  /// One tile of StreamlineReuse in progress: its pixels (window coordinates, clipped to
  /// the window), per pixel the value of the streamline sample nearest its centre so far,
  /// and the streamline of its current seed. Keeping the nearest sample (rather than
  /// averaging every hit) keeps the variance of a noise LIC uniform, so tile seams and
  /// seed rows do not show.
  struct ReuseTile
  {
    bool Active = false;
    int X0 = 0, X1 = 0, Y0 = 0, Y1 = 0, TW = 0;
    int Pixels = 0; ///< TW x height; Best and BestDistance have one more, a sink
    int Cursor = 0; ///< next tile pixel (row-major) that may still need a seed
    int SeedI = 0, SeedJ = 0;
    float SX = 0.f, SY = 0.f; ///< the seed's direction
    int HalvesLeft = 0;       ///< halves of the streamline still being traced
    int Reach[2] = { 0, 0 };  ///< samples traced forward, backward
    bool Stopped[2] = { true, true };
    /// The streamline, the seed at index c = L + M: per sample the tile pixel it falls in
    /// (the sink: outside the tile) and its squared distance to that centre; its texture
    /// only goes into running box sums, taken from the seed outward so that each half's
    /// are summed as it is collected: the samples [a, b) add up to Sum[b] - Sum[a], where
    /// Sum[c] = 0, Sum[c + k + 1] = Sum[c + k] + sample c + k, Sum[c - k] = Sum[c - k + 1]
    /// - sample c - k. Count likewise counts the finite samples (a non-finite one adds 0).
    /// With several textures, Sum and Count hold one plane of SumStride per texture, and
    /// Best one of Pixels + 1 (its sink included).
    std::vector<float> Distance;
    std::vector<int> Pixel;
    std::vector<double> Sum;
    std::vector<int> Count;
    int SumStride = 0;
    std::vector<float> Best;
    /// Per half (0 forward, 1 backward), in the order traced, the steps that crossed a
    /// pixel of the tile without a sample in it (CrossedPixel in LICTraceBatch): the step's
    /// number k (it ends at sample c + k or c - k), the pixel (complemented if the step's
    /// start is the nearer sample) and the squared distance.
    struct Crossings
    {
      std::vector<int> Step, Pixel;
      std::vector<float> Distance;
      int Count = 0;
    };
    Crossings Crossed[2];
    /// Per pixel (and the sink) the squared distance of its best sample so far. It lives
    /// in this tile slot's part of the worker's coverage buffer, which the tracer reads
    /// to end idle halves (LICTraceBatch::Coverage).
    float* BestDistance = nullptr;
  };

  /// StreamlineReuse (FastLIC) over the global tiles that meet `region`. Within a tile
  /// this is the sequential algorithm (seed at the first pixel no streamline came near
  /// yet, trace, serve, repeat), so the result does not depend on how many tiles are in
  /// flight, on the thread count or on the piece. Each worker keeps Slots tiles in flight
  /// and feeds the halves of their streamlines to the lanes of one batch tracer as lanes
  /// free up.
  static bool Reuse(const Stepper& f, const LICWindow& win, int L, int M, const LICRegion& region,
    LICTracer kind, float* const* out, double doneBefore, double share, const LICProgress& progress)
  {
    const int planes = f.Planes;
    // Tiles in flight per worker. Each offers at most its two halves to the lanes; as many
    // tiles as lanes keep about 90 % of the lanes busy on the benchmark vortex; more tiles
    // only take more cache.
    constexpr int Slots = Lanes;
    const int T = LICReuseTileSize;
    static_assert(LICReuseTileSize * LICReuseTileSize < LICMaxBlockPixels,
      "a tile and its sink are a tracer's block (LICTraceBatch)");
    const int tx0 = FloorDiv(win.OriginX + region.X0, T);
    const int tx1 = FloorDiv(win.OriginX + region.X1 - 1, T) + 1;
    const int ty0 = FloorDiv(win.OriginY + region.Y0, T);
    const int ty1 = FloorDiv(win.OriginY + region.Y1 - 1, T) + 1;
    const int ntx = tx1 - tx0;
    const int ntiles = ntx * (ty1 - ty0);
    const int maxSamples = L + M;
    const float margin = static_cast<float>(L * f.Step + 1.0);
    const float unserved = std::numeric_limits<float>::infinity(); // a pixel's first distance
    // Tiles cost very different amounts (flat paper costs nothing), so the workers pull
    // them from a shared counter; blocks of tiles only pace the progress reports.
    const int workers = std::max(1, cv::getNumThreads());
    const int blocks = std::min(16, std::max(1, ntiles / (workers * Slots * 4)));
    std::atomic<int> nextTile{ 0 };
    int end = 0;
    // Tiles each worker starts with: all its slots, but in a block of fewer tiles than
    // the workers' slots only its share, so that a small image (a coarse layer of the
    // drawing: 12 tiles) is not all taken by the first worker to wake. Each tile's seeds
    // are served in their own order whoever traces them, so this changes no bit.
    int startSlots = Slots;
    // 1 / n for every count of samples a box can hold (0 for 0: see ServeSamples).
    std::vector<double> inverse(2 * static_cast<size_t>(maxSamples) + 2, 0.0);
    for (size_t n = 1; n < inverse.size(); ++n)
    {
      inverse[n] = 1.0 / static_cast<double>(n);
    }
    auto writeTile = [&](const ReuseTile& tile)
    {
      const int rx0 = std::max(tile.X0, region.X0), rx1 = std::min(tile.X1, region.X1);
      const int ry0 = std::max(tile.Y0, region.Y0), ry1 = std::min(tile.Y1, region.Y1);
      const size_t plane = tile.Best.size() / planes;
      for (int p = 0; p < planes; ++p)
      {
        for (int j = ry0; j < ry1; ++j)
        {
          const float* best = tile.Best.data() + p * plane + (j - tile.Y0) * tile.TW - tile.X0;
          std::copy(
            best + rx0, best + rx1, out[p] + static_cast<std::int64_t>(j) * win.Width + rx0);
        }
      }
    };
    // Give `tile` the next tile that needs tracing; false if none is left. Tiles whose
    // texture is constant within reach are filled at once.
    auto startTile = [&](ReuseTile& tile)
    {
      for (int t = nextTile++; t < end; t = nextTile++)
      {
        const int gx = (tx0 + t % ntx) * T - win.OriginX;
        const int gy = (ty0 + t / ntx) * T - win.OriginY;
        tile.X0 = std::max(gx, 0);
        tile.X1 = std::min(gx + T, win.Width);
        tile.Y0 = std::max(gy, 0);
        tile.Y1 = std::min(gy + T, win.Height);
        tile.TW = tile.X1 - tile.X0;
        const int th = tile.Y1 - tile.Y0;
        if (tile.TW <= 0 || th <= 0 ||
          (region.Needed && !region.Needed(tile.X0, tile.X1, tile.Y0, tile.Y1)))
        {
          continue;
        }
        // Streamlines serving this tile read the texture only within `margin` (+ the
        // bilinear neighbour) of it. If it is constant there, so is the LIC (blank
        // paper, flat regions). Periodic windows wrap: only Stop takes the shortcut.
        // (With several textures, only if all are: a trace serves them all at once.)
        float constant[LICMaxTextures];
        const int reach = static_cast<int>(margin) + 2;
        if (Bound == LICBoundary::Stop &&
          ConstantTexture(
            f, tile.X0 - reach, tile.X1 + reach, tile.Y0 - reach, tile.Y1 + reach, constant))
        {
          const size_t pixels = static_cast<size_t>(tile.TW) * th;
          tile.Best.resize(pixels * planes);
          for (int p = 0; p < planes; ++p)
          {
            std::fill(
              tile.Best.begin() + p * pixels, tile.Best.begin() + (p + 1) * pixels, constant[p]);
          }
          writeTile(tile);
          continue;
        }
        // The extra element takes the samples outside the tile: its distance never
        // improves, so serving needs no branch for them (see ServeSamples).
        tile.Pixels = tile.TW * th;
        tile.Best.assign((static_cast<size_t>(tile.Pixels) + 1) * planes, 0.f);
        std::fill(tile.BestDistance, tile.BestDistance + tile.Pixels, unserved);
        tile.BestDistance[tile.Pixels] = -1.f;
        tile.Cursor = 0;
        tile.Active = true;
        return true;
      }
      tile.Active = false;
      return false;
    };
    auto work = [&]()
    {
      Tracer tracer(maxSamples, planes, kind);
      tracer.Batch.ReturnAfterStops = 2;
      tracer.Batch.RecordPixels = true;
      // A half that served no pixel for L + 1 samples in a row ends there: its last
      // useful sample has its whole kernel, and what follows would only pass pixels that
      // nearer samples already serve (the benchmark vortex: 12 % fewer steps).
      tracer.Batch.IdleLimit = L + 1;
      const int coverageSlot = T * T + 1;
      std::vector<float> coverage(static_cast<size_t>(Slots) * coverageSlot);
      tracer.Batch.Coverage = coverage.data();
      std::vector<ReuseTile> tiles(Slots);
      for (ReuseTile& tile : tiles)
      {
        tile.BestDistance = coverage.data() + (&tile - tiles.data()) * coverageSlot;
        tile.Distance.resize(2 * maxSamples + 1);
        tile.Pixel.resize(2 * maxSamples + 1);
        tile.SumStride = 2 * maxSamples + 2;
        tile.Sum.resize(static_cast<size_t>(tile.SumStride) * planes);
        tile.Count.resize(tile.Sum.size());
        for (typename ReuseTile::Crossings& crossed : tile.Crossed)
        {
          // One more than a half's steps: CollectHalf writes before it counts.
          crossed.Step.resize(maxSamples + 1);
          crossed.Pixel.resize(maxSamples + 1);
          crossed.Distance.resize(maxSamples + 1);
        }
      }
      std::vector<int> pending; // halves waiting for a lane: slot * 2 + side
      size_t pendingHead = 0;
      int laneTask[Lanes];
      // Move the tile in `slot` on to its next seed with a streamline to trace, serving
      // seeds with nothing to trace at once; false once the slot has no tile left.
      auto nextSeed = [&](int slot)
      {
        ReuseTile& tile = tiles[slot];
        for (;;)
        {
          if (!tile.Active && !startTile(tile))
          {
            return false;
          }
          const int npix = tile.Pixels;
          // A pixel that any streamline served needs no seed.
          while (tile.Cursor < npix && tile.BestDistance[tile.Cursor] < unserved)
          {
            ++tile.Cursor;
          }
          if (tile.Cursor >= npix)
          {
            writeTile(tile);
            tile.Active = false;
            continue;
          }
          tile.SeedI = tile.X0 + tile.Cursor % tile.TW;
          tile.SeedJ = tile.Y0 + tile.Cursor / tile.TW;
          ++tile.Cursor;
          const int c = maxSamples;
          tile.Pixel[c] = tile.Cursor - 1;
          tile.Distance[c] = 0.f;
          for (int p = 0; p < planes; ++p)
          {
            const float tc = f.TextureAt(tile.SeedI, tile.SeedJ, p);
            const bool finite = f.TextureFinite || std::isfinite(tc);
            double* sum = tile.Sum.data() + p * tile.SumStride;
            int* count = tile.Count.data() + p * tile.SumStride;
            sum[c] = 0.0;
            sum[c + 1] = finite ? tc : 0.f;
            count[c] = 0;
            count[c + 1] = finite ? 1 : 0;
          }
          tile.Crossed[0].Count = tile.Crossed[1].Count = 0;
          if (!f.Seed(tile.SeedI, tile.SeedJ, tile.SX, tile.SY))
          {
            tile.Reach[0] = tile.Reach[1] = 0;
            tile.Stopped[0] = tile.Stopped[1] = true;
            ServeSeed(f, L, maxSamples, tile, inverse);
            continue;
          }
          tile.HalvesLeft = 2;
          pending.push_back(2 * slot);
          pending.push_back(2 * slot + 1);
          return true;
        }
      };
      for (int slot = 0; slot < startSlots; ++slot)
      {
        nextSeed(slot);
      }
      // Bit l: lane l has a task. Lanes are visited through masks, lowest first: a call
      // ends only a few of them.
      std::uint32_t busy = 0;
      for (;;)
      {
        for (std::uint32_t free = ~busy & LaneMask; free && pendingHead < pending.size();
             free &= free - 1)
        {
          const int l = LowestBit(free);
          const int task = laneTask[l] = pending[pendingHead++];
          const ReuseTile& tile = tiles[task / 2];
          tracer.Start(l, static_cast<float>(f.OX + tile.SeedI),
            static_cast<float>(f.OY + tile.SeedJ), task % 2 ? -1.f : 1.f, tile.SX, tile.SY, true);
          tracer.Batch.BoxX0[l] = static_cast<float>(tile.X0 + win.OriginX) - margin;
          tracer.Batch.BoxX1[l] = static_cast<float>(tile.X1 + win.OriginX) + margin;
          tracer.Batch.BoxY0[l] = static_cast<float>(tile.Y0 + win.OriginY) - margin;
          tracer.Batch.BoxY1[l] = static_cast<float>(tile.Y1 + win.OriginY) + margin;
          tracer.Batch.PixelX0[l] = tile.X0 + win.OriginX;
          tracer.Batch.PixelY0[l] = tile.Y0 + win.OriginY;
          tracer.Batch.PixelW[l] = tile.TW;
          tracer.Batch.PixelH[l] = tile.Y1 - tile.Y0;
          tracer.Batch.CoverageOffset[l] = task / 2 * coverageSlot;
          busy |= std::uint32_t{ 1 } << l;
        }
        if (pendingHead == pending.size())
        {
          pending.clear();
          pendingHead = 0;
        }
        if (busy == 0)
        {
          break;
        }
        tracer.Trace(f);
        for (std::uint32_t ended = busy & ~tracer.Batch.Alive; ended; ended &= ended - 1)
        {
          const int l = LowestBit(ended);
          busy &= ~(std::uint32_t{ 1 } << l);
          const int slot = laneTask[l] / 2, side = laneTask[l] % 2;
          ReuseTile& tile = tiles[slot];
          tile.Reach[side] = tracer.Batch.Steps[l];
          tile.Stopped[side] = (tracer.Batch.Stopped >> l & 1u) != 0;
          if (f.TextureFinite)
          {
            CollectHalf<true>(tracer.Batch, l, side, maxSamples, planes, tile);
          }
          else
          {
            CollectHalf<false>(tracer.Batch, l, side, maxSamples, planes, tile);
          }
          if (--tile.HalvesLeft == 0)
          {
            ServeSeed(f, L, maxSamples, tile, inverse);
            nextSeed(slot);
          }
        }
      }
    };
    return ForBlocks(ntiles, blocks, doneBefore, share, progress,
      [&](int begin, int blockEnd)
      {
        nextTile = begin;
        end = blockEnd;
        startSlots = std::min(Slots, std::max(1, (blockEnd - begin + workers - 1) / workers));
        cv::parallel_for_(
          cv::Range(0, workers),
          [&](const cv::Range& r)
          {
            for (int i = r.start; i < r.end; ++i)
            {
              work();
            }
          },
          workers);
      });
  }

  /// Take the half `side` (0 forward, 1 backward) of `tile`'s streamline from lane `lane`
  /// of the batch: its pixels and distances go next to the seed, at index c (= L + M) + k
  /// or c - k for the k-th, its running sums go on from the seed (ReuseTile::Sum), and
  /// its steps that crossed a pixel of the tile go to ReuseTile::Crossed. Summing while
  /// copying keeps the chain of dependent additions off the serve loop's path.
  /// `Finite`: the texture has no NaN or infinity: nothing to check or count. With
  /// several textures each gets its own sums; the pixels are the first one's loop.
  template <bool Finite>
  static void CollectHalf(
    const LICTraceBatch& batch, int lane, int side, int c, int planes, ReuseTile& tile)
  {
    const int step = side ? -1 : 1;
    float* distance = tile.Distance.data() + c;
    int* pixel = tile.Pixel.data() + c;
    const int ringPlane = batch.MaxSteps * LICTraceBatch::Lanes;
    auto collect = [&](int p, auto withPixels)
    {
      const float* tex = batch.Tex + p * ringPlane;
      // Sample k forward ends the sum at c + k + 1, backward the one at c - k.
      double* sum = tile.Sum.data() + p * tile.SumStride + c + (side ? 0 : 1);
      int* count = tile.Count.data() + p * tile.SumStride + c + (side ? 0 : 1);
      double running = sum[0];
      int n = count[0];
      batch.ForEachSample(lane,
        [&](int k, int index)
        {
          const float t = tex[index];
          if (decltype(withPixels)::value)
          {
            pixel[k * step] = NearestOf(batch.Pixel[index]);
            distance[k * step] = batch.Distance[index];
          }
          const bool ok = Finite || std::isfinite(t);
          // + (-t) is - t exactly: both halves round as a sum outward from the seed.
          running += static_cast<double>(step) * (ok ? t : 0.f);
          sum[k * step] = running;
          if (!Finite)
          {
            n += ok ? step : 0;
            count[k * step] = n;
          }
        });
    };
    collect(0, std::true_type());
    for (int p = 1; p < planes; ++p)
    {
      collect(p, std::false_type());
    }
    // The steps that crossed a pixel of the tile (about a quarter), kept without a
    // branch; a loop of its own, as the one above already needs every register.
    typename ReuseTile::Crossings& crossed = tile.Crossed[side];
    int* crossedStep = crossed.Step.data();
    int* crossedPixel = crossed.Pixel.data();
    float* crossedDistance = crossed.Distance.data();
    int kept = 0;
    const int sink = tile.Pixels;
    batch.ForEachSample(lane,
      [&](int k, int index)
      {
        const int code = CrossedOf(batch.Pixel[index]);
        crossedStep[kept] = k;
        crossedPixel[kept] = code;
        crossedDistance[kept] = batch.CrossedDistance[index];
        kept += code != sink ? 1 : 0;
      });
    crossed.Count = kept;
  }

  /// Hand the box-kernel value of every sample of `tile`'s current streamline, both
  /// halves collected, to the tile pixel it falls in (and to the pixel a step next to it
  /// crossed, if it is that step's nearer end), if it is the nearest to that pixel's
  /// centre so far. `inverse[n]` is 1 / n (0 for 0).
  static void ServeSeed(
    const Stepper& f, int L, int maxSamples, ReuseTile& tile, const std::vector<double>& inverse)
  {
    // The texture count is a template argument, so that one texture's serve loop is the
    // plain one.
    switch (f.Planes)
    {
      case 1:
        ServeFor<1>(f, L, maxSamples, tile, inverse);
        break;
      case 2:
        ServeFor<2>(f, L, maxSamples, tile, inverse);
        break;
      case 3:
        ServeFor<3>(f, L, maxSamples, tile, inverse);
        break;
      default:
        ServeFor<LICMaxTextures>(f, L, maxSamples, tile, inverse);
        break;
    }
  }

  template <int Planes>
  static void ServeFor(
    const Stepper& f, int L, int maxSamples, ReuseTile& tile, const std::vector<double>& inverse)
  {
    if (f.TextureFinite)
    {
      ServeSamples<true, Planes>(L, maxSamples, tile, inverse.data());
    }
    else
    {
      ServeSamples<false, Planes>(L, maxSamples, tile, inverse.data());
    }
  }

  /// ServeSeed; `Finite` as in CollectHalf (the counts are then the lengths). Which
  /// sample is nearest is one decision for all `Planes` textures.
  template <bool Finite, int Planes>
  static void ServeSamples(int L, int c, ReuseTile& tile, const double* inverse)
  {
    static_assert(Planes >= 1 && Planes <= LICMaxTextures, "a texture count LICInput allows");
    const double* sum = tile.Sum.data();
    const int* count = tile.Count.data();
    const int sumStride = tile.SumStride;
    const float* distance = tile.Distance.data();
    const int* pixel = tile.Pixel.data();
    float* best = tile.Best.data();
    const int bestStride = tile.Pixels + 1;
    float* bestDistance = tile.BestDistance;
    const int first = c - tile.Reach[1], last = c + tile.Reach[0];
    // Only samples whose whole kernel was traced (or cut by a real stop) serve.
    const int lo = tile.Stopped[1] ? first : first + L;
    const int hi = tile.Stopped[0] ? last : last - L;
    // Whether a sample is nearer than its pixel's best so far is a coin toss for a branch
    // predictor, so there is no branch: samples outside the tile (whose pixel is the
    // sink), and samples that lose, write to the sink (so the pixel's value is never
    // loaded), and the mean is a multiplication (inverse[0] = 0 gives the 0 of a pixel
    // with no valid sample).
    const int sink = tile.Pixels;
    // Pixel q gets the mean of the box [a, b) (cut at the ends of the streamline) if d is
    // nearer than its best so far.
    auto offer = [&](int q, float d, int a, int b)
    {
      const float before = bestDistance[q];
      const bool nearer = d < before;
      bestDistance[q] = nearer ? d : before;
      const int at = SelectIndex(nearer, q, sink);
      for (int p = 0; p < Planes; ++p)
      {
        const double* s = sum + p * sumStride;
        const int* n = count + p * sumStride;
        const int nv = Finite ? b - a : n[b] - n[a];
        best[p * bestStride + at] = static_cast<float>((s[b] - s[a]) * inverse[nv]);
      }
    };
    auto serve = [&](int s, int a, int b) { offer(pixel[s], distance[s], a, b); };
    // Most boxes are whole: those need no cutting (the same a and b).
    const int wholeLo = std::max(lo, first + L), wholeHi = std::min(hi, last - L);
    int s = lo;
    for (; s <= hi && s < wholeLo; ++s)
    {
      serve(s, first, std::min(last, s + L) + 1);
    }
    for (; s <= wholeHi; ++s)
    {
      serve(s, s - L, s + L + 1);
    }
    for (; s <= hi; ++s)
    {
      serve(s, std::max(first, s - L), last + 1);
    }
    // The pixels whose corner a diagonal step cut take the nearer end sample's value on
    // the same terms, so that a streamline serves every pixel it passes through and fewer
    // are left for new seeds (the benchmark vortex: 28 % fewer seeds and steps).
    for (int side = 0; side < 2; ++side)
    {
      const int step = side ? -1 : 1;
      const typename ReuseTile::Crossings& crossed = tile.Crossed[side];
      for (int i = 0; i < crossed.Count; ++i)
      {
        // Step k goes from sample c + (k - 1) * step to c + k * step.
        const int code = crossed.Pixel[i];
        const bool fromStart = code < 0;
        const int at = c + (crossed.Step[i] - (fromStart ? 1 : 0)) * step;
        if (at >= lo && at <= hi)
        {
          offer(fromStart ? ~code : code, crossed.Distance[i], std::max(first, at - L),
            std::min(last, at + L) + 1);
        }
      }
    }
  }
};

/// The tracer to run for `requested`: itself if this CPU has it, else the fastest one.
LICTracer ResolveTracer(LICTracer requested)
{
  return requested != LICTracer::Fastest && LICHasTracer(requested) ? requested
                                                                    : LICFastestTracer();
}

/// A pass's input: the padded window (see FinishPadding).
struct PaddedInput
{
  const float* Vectors;
  const float* Texture; ///< Planes textures, PlaneStride floats apart
  bool TextureFinite;
  int Planes;
  std::int64_t PlaneStride;
};

template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
bool RunPass(const LICWindow& win, const PaddedInput& in, const LICParameters& p,
  const std::vector<float>& w, bool reuse, const LICRegion& region, float* const* out,
  double doneBefore, double share, const LICProgress& progress)
{
  FieldStepper<Mode, Bound> f{ win.Width, win.Height, in.Vectors, in.Texture,
    static_cast<float>(p.StepSize), p.NormalizeVectors, win.OriginX, win.OriginY };
  f.TextureFinite = in.TextureFinite;
  f.Planes = in.Planes;
  f.PlaneStride = in.PlaneStride;
  using Pass = LICPass<Mode, Bound, Integrator>;
  // The vector tracers index the padded window with 32-bit offsets of floats, and wrap
  // periodic indices in float arithmetic (exact for indices below 2^22 in magnitude).
  const bool fits =
    static_cast<std::int64_t>(win.Width + 1) * (win.Height + 1) < (std::int64_t(1) << 29) &&
    (Bound == LICBoundary::Stop ||
      std::int64_t{ std::max(win.Width, win.Height) } + LICInputReach(p) < (1 << 21));
  const LICTracer kind = fits ? ResolveTracer(p.Tracer) : LICTracer::Portable;
  return reuse ? Pass::Reuse(f, win, p.KernelHalfLength, p.StreamlineExtension, region, kind, out,
                   doneBefore, share, progress)
               : Pass::PerPixel(f, w, region, kind, out, doneBefore, share, progress);
}

template <LICVectorMode Mode, LICBoundary Bound>
bool DispatchIntegrator(LICIntegrator integrator, const LICWindow& win, const PaddedInput& in,
  const LICParameters& p, const std::vector<float>& w, bool reuse, const LICRegion& region,
  float* const* out, double done, double share, const LICProgress& progress)
{
  switch (integrator)
  {
    case LICIntegrator::Euler:
      return RunPass<Mode, Bound, LICIntegrator::Euler>(
        win, in, p, w, reuse, region, out, done, share, progress);
    case LICIntegrator::RungeKutta4:
      return RunPass<Mode, Bound, LICIntegrator::RungeKutta4>(
        win, in, p, w, reuse, region, out, done, share, progress);
    default:
      return RunPass<Mode, Bound, LICIntegrator::RungeKutta2>(
        win, in, p, w, reuse, region, out, done, share, progress);
  }
}

bool Dispatch(const LICWindow& win, const PaddedInput& in, const LICParameters& p,
  const std::vector<float>& w, bool reuse, const LICRegion& region, float* const* out, double done,
  double share, const LICProgress& progress)
{
  const bool orientation = p.VectorMode == LICVectorMode::Orientation;
  const bool periodic = p.Boundary == LICBoundary::Periodic;
  if (orientation)
  {
    return periodic ? DispatchIntegrator<LICVectorMode::Orientation, LICBoundary::Periodic>(
                        p.Integrator, win, in, p, w, reuse, region, out, done, share, progress)
                    : DispatchIntegrator<LICVectorMode::Orientation, LICBoundary::Stop>(
                        p.Integrator, win, in, p, w, reuse, region, out, done, share, progress);
  }
  return periodic ? DispatchIntegrator<LICVectorMode::Velocity, LICBoundary::Periodic>(
                      p.Integrator, win, in, p, w, reuse, region, out, done, share, progress)
                  : DispatchIntegrator<LICVectorMode::Velocity, LICBoundary::Stop>(
                      p.Integrator, win, in, p, w, reuse, region, out, done, share, progress);
}

bool ValidArguments(
  const LICWindow& win, const LICParameters& p, const LICRegion& region, const float* output)
{
  return win.Width > 0 && win.Height > 0 && output && region.X0 >= 0 && region.Y0 >= 0 &&
    region.X1 <= win.Width && region.Y1 <= win.Height && p.StepSize > 0.0 &&
    p.KernelHalfLength >= 0 && p.StreamlineExtension >= 0;
}

bool UsesReuse(const LICParameters& p)
{
  return p.Algorithm == LICAlgorithm::StreamlineReuse && p.KernelShape == LICKernelShape::Box &&
    p.KernelHalfLength > 0;
}

} // namespace

int LICInputReach(const LICParameters& p)
{
  const int samples = p.KernelHalfLength + (UsesReuse(p) ? p.StreamlineExtension : 0);
  // +2: the last position is within samples * step, bilinear lookups need one more.
  int reach = static_cast<int>(std::ceil(samples * p.StepSize)) + 2;
  if (UsesReuse(p))
  {
    reach += LICReuseTileSize; // intermediate iterations are computed tile by tile
  }
  return std::max(1, p.Iterations) * reach;
}

void LICAlignRegionToTiles(int& x0, int& x1, int& y0, int& y1)
{
  const int T = LICReuseTileSize;
  x0 = FloorDiv(x0, T) * T;
  y0 = FloorDiv(y0, T) * T;
  x1 = (FloorDiv(x1 - 1, T) + 1) * T;
  y1 = (FloorDiv(y1 - 1, T) + 1) * T;
}

std::vector<float> LICKernelWeights(LICKernelShape shape, int halfLength)
{
  const int L = std::max(0, halfLength);
  std::vector<float> w(L + 1, 1.f);
  const double pi = 3.14159265358979323846;
  for (int k = 0; k <= L; ++k)
  {
    const double u = static_cast<double>(k) / (L + 1); // in [0, 1): never a zero weight
    switch (shape)
    {
      case LICKernelShape::Triangle:
        w[k] = static_cast<float>(1.0 - u);
        break;
      case LICKernelShape::Hann:
        w[k] = static_cast<float>(0.5 * (1.0 + std::cos(pi * u)));
        break;
      case LICKernelShape::Gaussian:
      {
        const double sigma = std::max(L, 1) / 2.5;
        w[k] = static_cast<float>(std::exp(-0.5 * (k / sigma) * (k / sigma)));
        break;
      }
      default:
        break;
    }
  }
  return w;
}

bool LICHasTracer(LICTracer tracer)
{
  switch (tracer)
  {
    case LICTracer::AVX2:
#if defined(ACCENTPENCIL_HAVE_AVX2_TRACER)
      return __builtin_cpu_supports("avx2");
#else
      return false;
#endif
    case LICTracer::SSE41:
#if defined(ACCENTPENCIL_HAVE_SSE41_TRACER)
      return __builtin_cpu_supports("sse4.1");
#else
      return false;
#endif
    case LICTracer::AVX512:
#if defined(ACCENTPENCIL_HAVE_AVX512_TRACER)
      // GCC and Clang also check that the OS saves the mask and 512-bit registers.
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#else
      return false;
#endif
    default:
      return true;
  }
}

double LICTracerTime(LICTracer tracer, int width, int height, int runs)
{
  if (!LICHasTracer(tracer) || tracer == LICTracer::Fastest || width < 1 || height < 1)
  {
    return -1.0;
  }
  // A swirl with a wavy part (every direction, streamlines of every length) and white
  // noise: the per-pixel LIC of the benchmark's kind, box 21, RK2.
  std::vector<float> vectors(2 * static_cast<std::size_t>(width) * height);
  std::vector<float> texture(static_cast<std::size_t>(width) * height), output(texture.size());
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const std::size_t at = static_cast<std::size_t>(j) * width + i;
      vectors[2 * at] = static_cast<float>(-(j - 0.47 * height) + 0.3 * width * std::sin(0.1 * i));
      vectors[2 * at + 1] = static_cast<float>(i - 0.53 * width);
    }
  }
  FillWhiteNoise(texture.data(), width, height, 0, 0, 0, 1, width);
  LICWindow window;
  window.Width = width;
  window.Height = height;
  LICParameters p;
  p.Tracer = tracer;
  const LICRegion all{ 0, width, 0, height };
  double best = -1.0;
  for (int r = 0; r < std::max(1, runs); ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    ComputeLineIntegralConvolution(window, vectors.data(), texture.data(), p, all, output.data());
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    best = best < 0.0 ? ms : std::min(best, ms);
  }
  return best;
}

namespace
{
struct TracerChoice
{
  LICTracer Tracer = LICTracer::Portable;
  std::string Why;
};

/// The tracer LICTracer::Fastest stands for: ACCENTPENCIL_LIC_TRACER (portable, sse41,
/// avx2, avx512) if set and available, else the faster of the two widest available in a
/// calibration of a few milliseconds. Which wins depends on the micro-architecture more
/// than on the instruction set (wide vectors pay off on some CPUs and not on others), and
/// all give the same bits, so the choice never changes a picture.
TracerChoice ChooseTracer()
{
  const LICTracer all[] = { LICTracer::AVX512, LICTracer::AVX2, LICTracer::SSE41,
    LICTracer::Portable };
  const char* names[] = { "avx512", "avx2", "sse41", "portable" };
  constexpr int kinds = 4;
  if (const char* forced = std::getenv("ACCENTPENCIL_LIC_TRACER"))
  {
    for (int k = 0; k < kinds; ++k)
    {
      if (std::string(forced) == names[k] && LICHasTracer(all[k]))
      {
        return { all[k], std::string("forced by ACCENTPENCIL_LIC_TRACER=") + forced };
      }
    }
  }
  // Only the two widest vector tracers the CPU has are timed, so that the calibration
  // stays at a few milliseconds: a narrower one is slower (here SSE4.1 takes 1.4 times
  // AVX2's time; the benchmark prints them all), and the portable one several times
  // slower than any.
  std::vector<int> candidates;
  for (int k = 0; k + 1 < kinds && candidates.size() < 2; ++k)
  {
    if (LICHasTracer(all[k]))
    {
      candidates.push_back(k);
    }
  }
  if (candidates.empty())
  {
    return { LICTracer::Portable, "the only one this CPU and build have" };
  }
  if (candidates.size() == 1)
  {
    return { all[candidates[0]], "the only vector tracer this CPU and build have" };
  }
  TracerChoice choice;
  double best = -1.0;
  std::string times;
  for (int k : candidates)
  {
    const double ms = LICTracerTime(all[k], 64, 48, 2);
    char line[64];
    std::snprintf(line, sizeof(line), "%s%s %.2f ms", times.empty() ? "" : ", ", names[k], ms);
    times += line;
    if (best < 0.0 || ms < best)
    {
      best = ms;
      choice.Tracer = all[k];
    }
  }
  choice.Why = "calibrated (" + times + ")";
  return choice;
}

const TracerChoice& Choice()
{
  static const TracerChoice choice = ChooseTracer();
  return choice;
}
} // namespace

LICTracer LICFastestTracer()
{
  return Choice().Tracer;
}

const char* LICTracerChoice()
{
  return Choice().Why.c_str();
}

LICInput::LICInput(int width, int height, int textures)
  : W(std::max(width, 0))
  , H(std::max(height, 0))
  , Planes(std::min(LICMaxTextures, std::max(1, textures)))
{
  // Every element the tracers read is written (by the caller, or the padding): no
  // zeroing, which std::vector would do, of buffers this big.
  const size_t cells = (static_cast<size_t>(this->W) + 1) * (static_cast<size_t>(this->H) + 1);
  this->Vectors.reset(new float[2 * cells]);
  this->Texture.reset(new float[cells * this->Planes]);
}

void LICInput::FillTextureWithWhiteNoise(
  std::int64_t originX, std::int64_t originY, std::int64_t k, std::uint64_t seed)
{
  FillWhiteNoise(
    this->TextureRow(0), this->W, this->H, originX, originY, k, seed, this->TextureStride());
  this->TextureFinite = this->Planes == 1; // the others are the caller's, still to check
}

bool ComputeLineIntegralConvolution(const LICWindow& win, const float* vectors,
  const float* texture, const LICParameters& p, const LICRegion& region, float* output,
  const LICProgress& progress)
{
  return ComputeLineIntegralConvolution(win, vectors, std::vector<const float*>{ texture }, p,
    region, std::vector<float*>{ output }, progress);
}

bool ComputeLineIntegralConvolution(const LICWindow& win, const float* vectors,
  const std::vector<const float*>& textures, const LICParameters& p, const LICRegion& region,
  const std::vector<float*>& outputs, const LICProgress& progress)
{
  const int planes = static_cast<int>(textures.size());
  if (!vectors || planes < 1 || planes > LICMaxTextures || outputs.size() != textures.size() ||
    std::count(textures.begin(), textures.end(), nullptr) > 0 ||
    std::count(outputs.begin(), outputs.end(), nullptr) > 0 ||
    !ValidArguments(win, p, region, outputs[0]))
  {
    return false;
  }
  if (region.X1 <= region.X0 || region.Y1 <= region.Y0)
  {
    return true;
  }
  LICInput input(win.Width, win.Height, planes);
  CopyIntoPadded(vectors, win.Width, win.Height, 2, input.VectorRow(0));
  for (int k = 0; k < planes; ++k)
  {
    CopyIntoPadded(textures[k], win.Width, win.Height, 1, input.TextureRow(0, k));
  }
  return ComputeLineIntegralConvolution(win, input, p, region, outputs, progress);
}

bool ComputeLineIntegralConvolution(const LICWindow& win, LICInput& input, const LICParameters& p,
  const LICRegion& region, float* output, const LICProgress& progress)
{
  return ComputeLineIntegralConvolution(
    win, input, p, region, std::vector<float*>{ output }, progress);
}

bool ComputeLineIntegralConvolution(const LICWindow& win, LICInput& input, const LICParameters& p,
  const LICRegion& region, const std::vector<float*>& outputs, const LICProgress& progress)
{
  const int planes = input.Planes;
  if (input.W != win.Width || input.H != win.Height || input.Finished ||
    static_cast<int>(outputs.size()) != planes ||
    std::count(outputs.begin(), outputs.end(), nullptr) > 0 ||
    !ValidArguments(win, p, region, outputs[0]))
  {
    return false;
  }
  if (region.X1 <= region.X0 || region.Y1 <= region.Y0)
  {
    return true;
  }
  input.Finished = true;
  const std::vector<float> w = LICKernelWeights(p.KernelShape, p.KernelHalfLength);
  const bool reuse = UsesReuse(p);
  const int iterations = std::max(1, p.Iterations);
  const LICRegion all{ 0, win.Width, 0, win.Height };
  const bool periodic = p.Boundary == LICBoundary::Periodic;
  FinishPadding(input.Vectors.get(), win.Width, win.Height, 2, periodic, p.NormalizeVectors);
  const size_t pixels = static_cast<size_t>(win.Width) * win.Height;
  std::vector<float> next;
  std::vector<float*> intermediate(planes);
  for (int it = 0; it < iterations; ++it)
  {
    const bool lastPass = it + 1 == iterations;
    if (!lastPass && next.empty())
    {
      next.resize(pixels * planes);
      for (int k = 0; k < planes; ++k)
      {
        intermediate[k] = next.data() + k * pixels;
      }
    }
    bool finite = true;
    for (int k = 0; k < planes; ++k)
    {
      if (it > 0) // this pass convolves the last one's result
      {
        CopyIntoPadded(intermediate[k], win.Width, win.Height, 1, input.TextureRow(0, k));
      }
      // A LIC's result is always finite, so only the caller's texture needs the check.
      finite &= FinishPadding(input.TextureRow(0, k), win.Width, win.Height, 1, periodic, false,
        it > 0 || input.TextureFinite);
    }
    const PaddedInput in{ input.Vectors.get(), input.Texture.get(), finite, planes,
      input.PlaneStride() };
    if (!Dispatch(win, in, p, w, reuse, lastPass ? region : all,
          lastPass ? outputs.data() : intermediate.data(), static_cast<double>(it) / iterations,
          1.0 / iterations, progress))
    {
      return false;
    }
  }
  return true;
}

} // namespace core
} // namespace accentpencil
