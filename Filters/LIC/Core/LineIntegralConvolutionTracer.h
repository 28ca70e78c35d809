// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LineIntegralConvolutionTracer.h
 * @brief Internal to LineIntegralConvolution: the streamline stepper and the batch tracer.
 *
 * Not installed. A streamline is a chain of dependent lookups, so one at a time the CPU
 * mostly waits; the LIC passes therefore hand the tracer batches of independent
 * half-streamlines (LICTraceBatch), traced with AVX-512, AVX2 or SSE4.1 vectors where the
 * CPU has them (TraceLICBatchAVX512, TraceLICBatchAVX2, TraceLICBatchSSE41 in
 * LineIntegralConvolutionAVX512.cxx, LineIntegralConvolutionAVX2.cxx,
 * LineIntegralConvolutionSSE41.cxx; the last two are one template for any vector width,
 * LineIntegralConvolutionVectorTracer.h) and lane by lane in turn otherwise
 * (TraceLICBatchPortable), with the same float operations in the same order, so all
 * give the same bits.
 */
#ifndef accentpencil_core_LineIntegralConvolutionTracer_h
#define accentpencil_core_LineIntegralConvolutionTracer_h

#include "LineIntegralConvolution.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace accentpencil
{
namespace core
{
namespace detail
{

inline int FloorDiv(int a, int b)
{
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

inline int Wrap(int i, int n)
{
  const int r = i % n;
  return r < 0 ? r + n : r;
}

/// floor() for finite floats that fit an int. Without SSE4.1 std::floor is a long
/// software sequence, and it sits in the innermost loop.
inline int FastFloor(float x)
{
  const int i = static_cast<int>(x);
  return x < static_cast<float>(i) ? i - 1 : i;
}

/// A bilinear lookup: the padded index of the lower-left corner and the fractions.
struct Cell
{
  std::int64_t Id;
  float Fx, Fy;
};

/// Bilinear sampling of the window, and one integration step along the field.
/// Templated on what changes the inner loop, so the hot path has no mode branches.
template <LICVectorMode Mode, LICBoundary Bound>
struct FieldStepper
{
  FieldStepper(
    int w, int h, const float* v, const float* t, float step, bool normalize, int ox, int oy)
    : W(w)
    , H(h)
    , S(w + 1)
    , V(v)
    , T(t)
    , Step(step)
    , Normalize(normalize)
    , OX(ox)
    , OY(oy)
    , XMin(static_cast<float>(ox))
    , YMin(static_cast<float>(oy))
    , XMax(static_cast<float>(ox + w - 1))
    , YMax(static_cast<float>(oy + h - 1))
    , IMax(std::max(w - 2, 0))
    , JMax(std::max(h - 2, 0))
  {
  }

  int W, H;
  std::int64_t S; ///< row stride of the padded buffers (see FinishPadding)
  const float* V; ///< padded vectors, interleaved
  const float* T; ///< padded texture
  float Step;
  bool Normalize;
  /// Global index of window pixel (0, 0). Positions are kept in global coordinates so
  /// that every piece of an image does exactly the same float arithmetic as the whole.
  int OX, OY;
  float XMin, YMin, XMax, YMax; ///< the window in global coordinates
  int IMax, JMax;               ///< the last lower-left corner of a bilinear cell
  /// T holds no NaN or infinity, so no texture sample is ever skipped (set by the pass).
  bool TextureFinite = false;
  /// Textures traced along the same streamlines (1..LICMaxTextures): texture k's padded
  /// plane starts at T + k * PlaneStride.
  int Planes = 1;
  std::int64_t PlaneStride = 0;

  /// True if (x, y) may be sampled: inside the window (Stop), always (Periodic).
  /// Comparisons with NaN are false, so NaN positions are outside.
  inline bool Inside(float x, float y) const
  {
    return Bound == LICBoundary::Periodic || (x >= XMin && y >= YMin && x <= XMax && y <= YMax);
  }

  /// The bilinear cell of (x, y), which must be Inside.
  inline Cell Locate(float x, float y) const
  {
    Cell c;
    if (Bound == LICBoundary::Periodic)
    {
      // The cell of the pixel below and left of (x, y), wrapped into the window (the whole
      // domain here); the fractions are exact, as for Stop.
      const int gx = FastFloor(x), gy = FastFloor(y);
      c.Fx = x - static_cast<float>(gx);
      c.Fy = y - static_cast<float>(gy);
      c.Id = Wrap(gy - OY, H) * S + Wrap(gx - OX, W);
      return c;
    }
    const int i0 = std::min(FastFloor(x) - OX, IMax);
    const int j0 = std::min(FastFloor(y) - OY, JMax);
    c.Fx = x - static_cast<float>(i0 + OX);
    c.Fy = y - static_cast<float>(j0 + OY);
    c.Id = j0 * S + i0;
    return c;
  }

  /// The bilinear texture sample in cell `c`. A corner whose weight is 0 takes no part
  /// even if it is not finite (0 * NaN is NaN), so that a sample at a pixel centre is that
  /// pixel's value; for a finite texture that changes nothing, so only the other needs it.
  inline float Texture(const Cell& c, int k = 0) const
  {
    const float* r0 = T + k * PlaneStride + c.Id;
    const float* r1 = r0 + S;
    const bool noFx = !TextureFinite && c.Fx == 0.f;
    const float a = noFx ? r0[0] : r0[0] + c.Fx * (r0[1] - r0[0]);
    const float b = noFx ? r1[0] : r1[0] + c.Fx * (r1[1] - r1[0]);
    return !TextureFinite && c.Fy == 0.f ? a : a + c.Fy * (b - a);
  }

  /// Texture k at window pixel (i, j).
  inline float TextureAt(int i, int j, int k = 0) const { return T[k * PlaneStride + j * S + i]; }

  /// The step vector in cell `c`: `sign` orients a velocity field (+1 forward, -1
  /// backward); an orientation field is flipped to agree with (rx, ry) instead.
  /// False at a zero vector.
  inline bool Direction(const Cell& c, float sign, float rx, float ry, float& dx, float& dy) const
  {
    // Rows of the cell: (x00 y00 x10 y10) and (x01 y01 x11 y11), interpolated
    // vertically, then horizontally.
    float vx, vy;
#if defined(__SSE2__)
    __m128 lo = _mm_loadu_ps(V + 2 * c.Id);
    __m128 hi = _mm_loadu_ps(V + 2 * (c.Id + S));
    if (Mode == LICVectorMode::Orientation)
    {
      // A line field has no sign: align every corner with the reference direction
      // before interpolating, or opposite corners would cancel.
      const __m128 r = _mm_setr_ps(rx, ry, rx, ry);
      const __m128 signBit = _mm_set1_ps(-0.f);
      auto align = [&](__m128 row)
      {
        const __m128 p = _mm_mul_ps(row, r);
        const __m128 dot = _mm_add_ps(p, _mm_shuffle_ps(p, p, _MM_SHUFFLE(2, 3, 0, 1)));
        return _mm_xor_ps(row, _mm_and_ps(_mm_cmplt_ps(dot, _mm_setzero_ps()), signBit));
      };
      lo = align(lo);
      hi = align(hi);
    }
    const __m128 col = _mm_add_ps(lo, _mm_mul_ps(_mm_set1_ps(c.Fy), _mm_sub_ps(hi, lo)));
    const __m128 right = _mm_movehl_ps(col, col);
    const __m128 v = _mm_add_ps(col, _mm_mul_ps(_mm_set1_ps(c.Fx), _mm_sub_ps(right, col)));
    vx = _mm_cvtss_f32(v);
    vy = _mm_cvtss_f32(_mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 1, 1, 1)));
#else
    float lo[4], hi[4];
    std::copy(V + 2 * c.Id, V + 2 * c.Id + 4, lo);
    std::copy(V + 2 * (c.Id + S), V + 2 * (c.Id + S) + 4, hi);
    if (Mode == LICVectorMode::Orientation)
    {
      for (float* row : { lo, hi })
      {
        for (int k = 0; k < 4; k += 2)
        {
          if (row[k] * rx + row[k + 1] * ry < 0.f)
          {
            row[k] = -row[k];
            row[k + 1] = -row[k + 1];
          }
        }
      }
    }
    float col[4];
    for (int k = 0; k < 4; ++k)
    {
      col[k] = lo[k] + c.Fy * (hi[k] - lo[k]);
    }
    vx = col[0] + c.Fx * (col[2] - col[0]);
    vy = col[1] + c.Fx * (col[3] - col[1]);
#endif
    if (Mode == LICVectorMode::Velocity)
    {
      vx *= sign;
      vy *= sign;
    }
    const float len2 = vx * vx + vy * vy;
    if (!(len2 > 1e-20f))
    {
      return false;
    }
    float scale = Step;
    if (this->Normalize || len2 > 1.f)
    {
      scale /= std::sqrt(len2);
    }
    dx = vx * scale;
    dy = vy * scale;
    return true;
  }

  /// The step vector at (x, y); false outside the domain or at a zero vector.
  inline bool DirectionAt(
    float x, float y, float sign, float rx, float ry, float& dx, float& dy) const
  {
    return Inside(x, y) && Direction(Locate(x, y), sign, rx, ry, dx, dy);
  }

  /// The first direction at a pixel centre, or false for a zero vector. An
  /// orientation is made canonical (x > 0, or x == 0 and y > 0) so the result does
  /// not depend on the sign stored at the seed.
  inline bool Seed(int i, int j, float& rx, float& ry) const
  {
    const float* c = V + 2 * (j * S + i);
    rx = c[0];
    ry = c[1];
    if (!(rx * rx + ry * ry > 1e-20f))
    {
      return false;
    }
    if (Mode == LICVectorMode::Orientation && (rx < 0.f || (rx == 0.f && ry < 0.f)))
    {
      rx = -rx;
      ry = -ry;
    }
    return true;
  }
};

/// Most pixels a lane's block may have (LICTraceBatch): its indices, the sink and the
/// complemented ones of CrossedPixel all fit 16 signed bits.
constexpr int LICMaxBlockPixels = (1 << 15) - 1;

/// A sample's nearest pixel (0 .. LICMaxBlockPixels) in the low 16 bits, the pixel its step
/// crossed (CrossedPixel: -LICMaxBlockPixels - 1 .. LICMaxBlockPixels) in the high 16.
inline int PackPixels(int nearest, int crossed)
{
  return static_cast<int>(
    static_cast<std::uint32_t>(crossed) << 16 | (static_cast<std::uint32_t>(nearest) & 0xFFFFu));
}
inline int NearestOf(int packed)
{
  return packed & 0xFFFF;
}
inline int CrossedOf(int packed)
{
  return static_cast<std::int16_t>(static_cast<std::uint32_t>(packed) >> 16);
}

/**
 * Lanes of half-streamlines traced in lockstep, resumable: a caller starts a lane,
 * traces, collects the lanes that ended, starts new ones in their place and traces
 * again, so the lanes stay busy although streamlines end after very different lengths.
 *
 * Lane l runs from (X[l], Y[l]), a position inside the window, with previous direction
 * (RX[l], RY[l]) (what an orientation field is aligned with) and orientation Sign[l]
 * (+1 forward, -1 backward), while bit l of Alive is set. It ends at a real stop (zero or
 * NaN vector, the window edge: bit l of Stopped set), when it leaves its box [BoxX0,
 * BoxX1] x [BoxY0, BoxY1] (that position is not recorded; Stopped is left) or after
 * MaxSteps steps. The tracer changes only lanes that are alive: X, Y, RX, RY continue,
 * Steps counts.
 *
 * Samples go to a ring of MaxSteps rows of Lanes columns: what the k-th position (k = 1..
 * Steps[l]) of lane l gave is in row (First[l] + k - 1) % MaxSteps, column l: the texture
 * there and, with RecordPixels, the pixel nearest to it (its row-major index in the lane's
 * block of PixelW[l] x PixelH[l] pixels whose first is global pixel (PixelX0[l],
 * PixelY0[l]), or PixelW[l] * PixelH[l], the block's sink, outside it) and the squared
 * distance to that pixel's centre, and the pixel the step into it crossed without a
 * sample (see CrossedPixel) with its distance. The two pixels share one int of Pixel
 * (PackPixels): one array fewer for the tracer to write and the caller to read, so blocks
 * have at most LICMaxBlockPixels pixels. A caller starting a lane sets First[l] = Row, the
 * ring row written next.
 */
struct LICTraceBatch
{
  /// Two groups of 16 AVX-512 lanes stepped together, four groups of 8 AVX2 lanes or eight
  /// of 4 SSE4.1 lanes: a step is a chain of dependent lookups, so one group alone mostly
  /// waits.
  static constexpr int Lanes = 32;
  int MaxSteps = 0;
  /// Return once this many lanes ended in the call (0: only when every lane has).
  int ReturnAfterStops = 0;
  int Row = 0;
  alignas(64) float X[Lanes];
  alignas(64) float Y[Lanes];
  alignas(64) float RX[Lanes];
  alignas(64) float RY[Lanes];
  alignas(64) float Sign[Lanes];
  alignas(64) float BoxX0[Lanes];
  alignas(64) float BoxX1[Lanes];
  alignas(64) float BoxY0[Lanes];
  alignas(64) float BoxY1[Lanes];
  std::uint32_t Alive = 0; ///< bit l: lane l is alive
  alignas(64) int Steps[Lanes];
  std::uint32_t Stopped = 0; ///< bit l: lane l stopped for real
  int First[Lanes];
  bool RecordPixels = false;
  alignas(64) int PixelX0[Lanes];
  alignas(64) int PixelY0[Lanes];
  alignas(64) int PixelW[Lanes];
  alignas(64) int PixelH[Lanes];
  /// With RecordPixels and IdleLimit > 0, a lane also ends (not as a real stop: Stopped
  /// stays 0) after IdleLimit samples in a row that improve no pixel: not nearer than
  /// Coverage[CoverageOffset[l] + pixel]. Idle counts them. The sink's coverage must be
  /// negative, so that the samples outside the block never improve it.
  int IdleLimit = 0;
  const float* Coverage = nullptr;
  alignas(64) int CoverageOffset[Lanes] = {};
  alignas(64) int Idle[Lanes] = {};
  /// The ring, MaxSteps * Lanes elements each, owned by the caller (the last three only
  /// with RecordPixels). Tex has one such plane per texture of the stepper (Planes): the
  /// sample of texture k is at index + k * MaxSteps * Lanes.
  float* Tex = nullptr;
  int* Pixel = nullptr; ///< PackPixels(nearest pixel, crossed pixel)
  float* Distance = nullptr;
  float* CrossedDistance = nullptr;

  /// Calls visit(k, index) for the samples k = 1..Steps[lane] of `lane`, where index is
  /// the sample's place in Tex, Pixel and Distance: the ring in at most two runs of rows.
  template <typename Visit>
  void ForEachSample(int lane, const Visit& visit) const
  {
    for (int k = 1, row = First[lane]; k <= Steps[lane]; row = 0)
    {
      const int run = std::min(Steps[lane] - k + 1, MaxSteps - row);
      for (int i = 0, index = row * Lanes + lane; i < run; ++i, ++k, index += Lanes)
      {
        visit(k, index);
      }
    }
  }
};

/// The pixel of lane l's block nearest the global position (x, y) and the squared
/// distance to its centre (see LICTraceBatch); the block's sink if that pixel is not in it.
template <LICVectorMode Mode, LICBoundary Bound>
inline int NearestPixel(
  const FieldStepper<Mode, Bound>& f, const LICTraceBatch& b, int l, float x, float y, float& d)
{
  int gi = FastFloor(x + 0.5f), gj = FastFloor(y + 0.5f);
  const float ex = x - static_cast<float>(gi), ey = y - static_cast<float>(gj);
  d = ex * ex + ey * ey;
  if (Bound == LICBoundary::Periodic)
  {
    gi = Wrap(gi - f.OX, f.W) + f.OX;
    gj = Wrap(gj - f.OY, f.H) + f.OY;
  }
  // The unsigned compares also catch the left and top.
  const unsigned ti = static_cast<unsigned>(gi - b.PixelX0[l]);
  const unsigned tj = static_cast<unsigned>(gj - b.PixelY0[l]);
  const bool inside =
    ti < static_cast<unsigned>(b.PixelW[l]) && tj < static_cast<unsigned>(b.PixelH[l]);
  return static_cast<int>(inside ? tj * b.PixelW[l] + ti : b.PixelW[l] * b.PixelH[l]);
}

/// A step from (x0, y0) to (x, y) between diagonal neighbour pixels (the nearest centres
/// differ by one in x and in y) passes through a third pixel without a sample in it, the
/// corner it cuts: the one whose edge the segment meets first. Returns that pixel's index
/// in lane l's block (as NearestPixel) and in `d` its squared distance to the nearer of the
/// two samples; the index is complemented (~q < 0) if the nearer is the step's start. The
/// block's sink if the step is not diagonal, passes exactly through a corner, or that
/// pixel is outside the block.
template <LICVectorMode Mode, LICBoundary Bound>
inline int CrossedPixel(const FieldStepper<Mode, Bound>& f, const LICTraceBatch& b, int l, float x0,
  float y0, float x, float y, float& d)
{
  const int gi0 = FastFloor(x0 + 0.5f), gj0 = FastFloor(y0 + 0.5f);
  int gi = FastFloor(x + 0.5f), gj = FastFloor(y + 0.5f);
  const int sx = gi - gi0, sy = gj - gj0;
  // The segment meets the edge between the columns at parameter ax / |x - x0|, the one
  // between the rows at ay / |y - y0|: compared multiplied by both lengths, no division.
  const float ax = std::fabs(static_cast<float>(gi0) + (sx > 0 ? 0.5f : -0.5f) - x0);
  const float ay = std::fabs(static_cast<float>(gj0) + (sy > 0 ? 0.5f : -0.5f) - y0);
  const float meetColumn = ax * std::fabs(y - y0), meetRow = ay * std::fabs(x - x0);
  const bool diagonal = (sx == 1 || sx == -1) && (sy == 1 || sy == -1) && meetColumn != meetRow;
  // Meeting the column edge first enters the new column in the old row.
  if (meetColumn < meetRow)
  {
    gj = gj0;
  }
  else
  {
    gi = gi0;
  }
  const float cx = static_cast<float>(gi), cy = static_cast<float>(gj);
  const float ex = x - cx, ey = y - cy, sx0 = x0 - cx, sy0 = y0 - cy;
  const float dEnd = ex * ex + ey * ey, dStart = sx0 * sx0 + sy0 * sy0;
  const bool fromStart = dStart < dEnd;
  d = fromStart ? dStart : dEnd;
  if (Bound == LICBoundary::Periodic)
  {
    gi = Wrap(gi - f.OX, f.W) + f.OX;
    gj = Wrap(gj - f.OY, f.H) + f.OY;
  }
  const unsigned ti = static_cast<unsigned>(gi - b.PixelX0[l]);
  const unsigned tj = static_cast<unsigned>(gj - b.PixelY0[l]);
  const int sink = b.PixelW[l] * b.PixelH[l];
  if (!diagonal || ti >= static_cast<unsigned>(b.PixelW[l]) ||
    tj >= static_cast<unsigned>(b.PixelH[l]))
  {
    return sink;
  }
  const int q = static_cast<int>(tj * b.PixelW[l] + ti);
  return fromStart ? ~q : q;
}

/// Trace every live lane of `batch` to its end (any mode, boundary and integrator). Each
/// phase of a step (the first direction, each further lookup, the move and the sample)
/// runs for every live lane before the next, as in the vector tracers: one lane's step is
/// a chain of dependent lookups, the lanes' chains are independent, so the CPU overlaps
/// them (1.1-1.8 times faster here than stepping the lanes one whole step after another).
template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
void TraceLICBatchPortable(const FieldStepper<Mode, Bound>& f, LICTraceBatch& b)
{
  constexpr int Lanes = LICTraceBatch::Lanes;
  const int ringPlane = b.MaxSteps * Lanes;
  Cell cell[Lanes];
  int live[Lanes], n = 0;
  for (int l = 0; l < Lanes; ++l)
  {
    if ((b.Alive >> l & 1u) && b.Steps[l] < b.MaxSteps)
    {
      cell[l] = f.Locate(b.X[l], b.Y[l]);
      live[n++] = l;
    }
  }
  b.Alive = 0;
  // Per live lane i: whether its step still goes on, the step (dx, dy) and the directions
  // k1 .. k4 of the integrator's stages (a failed lookup leaves its output as it was).
  bool ok[Lanes] = {};
  float dx[Lanes] = {}, dy[Lanes] = {}, k1x[Lanes] = {}, k1y[Lanes] = {};
  float k2x[Lanes] = {}, k2y[Lanes] = {}, k3x[Lanes] = {}, k3y[Lanes] = {};
  float k4x[Lanes] = {}, k4y[Lanes] = {};
  // The direction at x + h * k for the lanes still ok, aligned with k.
  auto stage = [&](const float* kx, const float* ky, float h, float* ox, float* oy)
  {
    for (int i = 0; i < n; ++i)
    {
      const int l = live[i];
      ok[i] = ok[i] &&
        f.DirectionAt(
          b.X[l] + h * kx[i], b.Y[l] + h * ky[i], b.Sign[l], kx[i], ky[i], ox[i], oy[i]);
    }
  };
  while (n > 0)
  {
    for (int i = 0; i < n; ++i)
    {
      const int l = live[i];
      ok[i] = f.Direction(cell[l], b.Sign[l], b.RX[l], b.RY[l], k1x[i], k1y[i]);
      dx[i] = k1x[i];
      dy[i] = k1y[i];
    }
    if (Integrator == LICIntegrator::RungeKutta2)
    {
      stage(k1x, k1y, 0.5f, dx, dy);
    }
    else if (Integrator == LICIntegrator::RungeKutta4)
    {
      stage(k1x, k1y, 0.5f, k2x, k2y);
      stage(k2x, k2y, 0.5f, k3x, k3y);
      // x + k3, written as x + 1 * k3: the same rounding (1 * k is exact).
      stage(k3x, k3y, 1.f, k4x, k4y);
      for (int i = 0; i < n; ++i)
      {
        dx[i] = (k1x[i] + 2.f * (k2x[i] + k3x[i]) + k4x[i]) / 6.f;
        dy[i] = (k1y[i] + 2.f * (k2y[i] + k3y[i]) + k4y[i]) / 6.f;
      }
    }
    int kept = 0;
    for (int i = 0; i < n; ++i)
    {
      const int l = live[i];
      const float x = b.X[l] + dx[i], y = b.Y[l] + dy[i];
      if (!ok[i] || !f.Inside(x, y))
      {
        b.Stopped |= std::uint32_t{ 1 } << l;
        continue;
      }
      if (x < b.BoxX0[l] || x > b.BoxX1[l] || y < b.BoxY0[l] || y > b.BoxY1[l])
      {
        continue; // left the box: not recorded
      }
      b.RX[l] = dx[i];
      b.RY[l] = dy[i];
      cell[l] = f.Locate(x, y);
      const int s = ((b.First[l] + b.Steps[l]++) % b.MaxSteps) * Lanes + l;
      for (int k = 0; k < f.Planes; ++k)
      {
        b.Tex[s + k * ringPlane] = f.Texture(cell[l], k);
      }
      const int crossed =
        b.RecordPixels ? CrossedPixel(f, b, l, b.X[l], b.Y[l], x, y, b.CrossedDistance[s]) : 0;
      b.X[l] = x;
      b.Y[l] = y;
      if (b.RecordPixels)
      {
        const int q = NearestPixel(f, b, l, x, y, b.Distance[s]);
        b.Pixel[s] = PackPixels(q, crossed);
        if (b.IdleLimit > 0)
        {
          const bool useful = b.Distance[s] < b.Coverage[b.CoverageOffset[l] + q];
          b.Idle[l] = useful ? 0 : b.Idle[l] + 1;
          if (b.Idle[l] >= b.IdleLimit)
          {
            continue; // ended, not stopped
          }
        }
      }
      if (b.Steps[l] < b.MaxSteps)
      {
        live[kept++] = l;
      }
    }
    n = kept;
  }
}

namespace
{
// Internal linkage: the vector tracers' files are built for other instruction sets, and
// none may lend the others its copy.

/// A FieldStepper's constants as vectors: V::F of floats, V::I of ints, made by V::Set.
template <class V>
struct VectorWindow
{
  using F = typename V::F;
  using I = typename V::I;
  template <LICVectorMode Mode, LICBoundary Bound>
  VectorWindow(const FieldStepper<Mode, Bound>& f, int ringPlane)
    : Vectors(f.V)
    , Texels(f.T)
    , S(V::Set(static_cast<int>(f.S)))
    , OX(V::Set(f.OX))
    , OY(V::Set(f.OY))
    , IMax(V::Set(f.IMax))
    , JMax(V::Set(f.JMax))
    , XMin(V::Set(f.XMin))
    , YMin(V::Set(f.YMin))
    , XMax(V::Set(f.XMax))
    , YMax(V::Set(f.YMax))
    , Step(V::Set(f.Step))
    , WidthF(V::Set(static_cast<float>(f.W)))
    , HeightF(V::Set(static_cast<float>(f.H)))
    , InverseWidth(V::Set(1.f / static_cast<float>(f.W)))
    , InverseHeight(V::Set(1.f / static_cast<float>(f.H)))
    , Normalize(f.Normalize)
    , TextureFinite(f.TextureFinite)
    , Planes(f.Planes)
    , PlaneStride(f.PlaneStride)
    , RingPlane(ringPlane)
    , RowFloats(static_cast<int>(2 * f.S))
    , Stride(static_cast<int>(f.S))
  {
  }
  const float* Vectors; ///< FieldStepper::V
  const float* Texels;  ///< FieldStepper::T
  I S, OX, OY, IMax, JMax;
  F XMin, YMin, XMax, YMax, Step;
  F WidthF, HeightF, InverseWidth, InverseHeight; ///< for Periodic's wrapping
  bool Normalize;
  bool TextureFinite;
  int Planes;               ///< textures (FieldStepper::Planes)
  std::int64_t PlaneStride; ///< floats from one texture's padded plane to the next
  int RingPlane;            ///< floats from one texture's ring plane to the next
  int RowFloats;            ///< floats per padded vector row
  int Stride;               ///< floats per padded texture row
};

/// Where a group records its samples: its columns of one ring row (LICTraceBatch).
struct RingColumns
{
  float* Tex;
  int* Pixel; ///< PackPixels(nearest, crossed)
  float* Distance;
  float* CrossedDistance;

  /// The columns of the lanes first, first + 1, ... of ring row `row`.
  static RingColumns At(const LICTraceBatch& b, int row, int first)
  {
    const int at = row * LICTraceBatch::Lanes + first;
    return { b.Tex + at, b.Pixel + at, b.Distance + at, b.CrossedDistance + at };
  }
  /// These columns moved on by n lanes.
  RingColumns operator+(int n) const
  {
    return { Tex + n, Pixel + n, Distance + n, CrossedDistance + n };
  }
};

} // namespace

/// The vector tracers, for windows of fewer than 2^29 padded pixels (RunPass checks) and,
/// with Boundary::Periodic, streamlines that stay within 2^21 pixels of the window's
/// origin; bit-identical to TraceLICBatchPortable. Only call one if LICHasTracer() says
/// the CPU has it.
template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
void TraceLICBatchAVX2(const FieldStepper<Mode, Bound>& f, LICTraceBatch& b);
template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
void TraceLICBatchAVX512(const FieldStepper<Mode, Bound>& f, LICTraceBatch& b);
template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
void TraceLICBatchSSE41(const FieldStepper<Mode, Bound>& f, LICTraceBatch& b);

/// Instantiates the vector tracer `tracer` (one of the three above) for every mode,
/// boundary and integrator, in the file that defines it.
#define ACCENTPENCIL_LIC_INSTANTIATE_TRACER_1(tracer, mode, boundary, integrator)                  \
  template void tracer<LICVectorMode::mode, LICBoundary::boundary, LICIntegrator::integrator>(     \
    const FieldStepper<LICVectorMode::mode, LICBoundary::boundary>&, LICTraceBatch&);
#define ACCENTPENCIL_LIC_INSTANTIATE_TRACER_3(tracer, mode, boundary)                              \
  ACCENTPENCIL_LIC_INSTANTIATE_TRACER_1(tracer, mode, boundary, Euler)                             \
  ACCENTPENCIL_LIC_INSTANTIATE_TRACER_1(tracer, mode, boundary, RungeKutta2)                       \
  ACCENTPENCIL_LIC_INSTANTIATE_TRACER_1(tracer, mode, boundary, RungeKutta4)
#define ACCENTPENCIL_LIC_INSTANTIATE_TRACER(tracer)                                                \
  ACCENTPENCIL_LIC_INSTANTIATE_TRACER_3(tracer, Velocity, Stop)                                    \
  ACCENTPENCIL_LIC_INSTANTIATE_TRACER_3(tracer, Velocity, Periodic)                                \
  ACCENTPENCIL_LIC_INSTANTIATE_TRACER_3(tracer, Orientation, Stop)                                 \
  ACCENTPENCIL_LIC_INSTANTIATE_TRACER_3(tracer, Orientation, Periodic)

} // namespace detail
} // namespace core
} // namespace accentpencil

#endif
