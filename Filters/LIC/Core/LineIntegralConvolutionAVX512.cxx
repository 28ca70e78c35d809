// SPDX-License-Identifier: BSD-3-Clause
// The AVX-512 batch tracer of LineIntegralConvolution: the 32 half-streamlines of a batch
// in two groups of 16-float vectors. A step is a chain of dependent lookups (position,
// loads, interpolation, square root and division, midpoint, loads again), and one
// group's step nearly fills the out-of-order window, so each phase of a step (the first
// direction, each further lookup, the move and the samples) runs for both groups before
// the next: the two chains are then in flight together. Masks stand in for blends; floor
// and conversion are one rounding-mode conversion. A lookup loads each lane's cell rows and
// transposes them in registers (TransposeQuads) rather than gathering: a gather costs
// several cycles per element on many x86-64 CPUs (an 8-element one about 37 cycles on
// the Skylake host this was measured on).
// Only this file is compiled with -mavx512f -mavx512dq (and, like the portable tracer,
// with -ffp-contract=off), and the library picks it at run time. Each float operation is
// the one TraceLICBatchPortable does, in the same order (no FMA; IEEE sqrt and division),
// so all tracers give the same bits: tested. Measurements: Documentation/Performance.md.
// Nothing inline with external linkage from the shared header is called here: an AVX-512
// copy of it could be the one the linker keeps for the portable code.
#include "LineIntegralConvolutionTracer.h"

#include <immintrin.h>

namespace accentpencil
{
namespace core
{
namespace detail
{
namespace
{

static_assert(LICTraceBatch::Lanes == 32, "two groups of sixteen lanes");

/// The window's constants as 16-lane vectors.
struct AVX512Vectors
{
  using F = __m512;
  using I = __m512i;
  static F Set(float x) { return _mm512_set1_ps(x); }
  static I Set(int x) { return _mm512_set1_epi32(x); }
};
using Window16 = VectorWindow<AVX512Vectors>;

struct Cell16
{
  __m512i Id;
  __m512 Fx, Fy;
};

template <LICBoundary Bound>
inline __mmask16 Inside(const Window16& w, __m512 x, __m512 y, __mmask16 m)
{
  if (Bound == LICBoundary::Periodic)
  {
    return m;
  }
  // Ordered comparisons: NaN is outside, as in FieldStepper::Inside. (GCC turns the
  // ands back into a chain of masked compares; written either way, no difference shows.)
  const __mmask16 inx =
    _mm512_cmp_ps_mask(x, w.XMin, _CMP_GE_OQ) & _mm512_cmp_ps_mask(x, w.XMax, _CMP_LE_OQ);
  const __mmask16 iny =
    _mm512_cmp_ps_mask(y, w.YMin, _CMP_GE_OQ) & _mm512_cmp_ps_mask(y, w.YMax, _CMP_LE_OQ);
  return m & inx & iny;
}

/// Wrap(i, n) per lane, in float arithmetic, exact for |i| < 2^22 (RunPass checks): there
/// floor(i * (1 / n)) is the quotient, or one less at a multiple of n, where the remainder
/// comes out as n (the rounding error is below 1 / n).
inline __m512i WrapIndex(__m512i i, __m512 n, __m512 inverse)
{
  const __m512 fi = _mm512_cvtepi32_ps(i);
  const __m512 q =
    _mm512_roundscale_ps(_mm512_mul_ps(fi, inverse), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  const __m512 r = _mm512_sub_ps(fi, _mm512_mul_ps(q, n));
  return _mm512_cvttps_epi32(_mm512_mask_sub_ps(r, _mm512_cmp_ps_mask(r, n, _CMP_GE_OQ), r, n));
}

/// FieldStepper::Locate for the lanes in `valid`; the other lanes get the window's
/// first cell, so that every index stays inside the buffers.
template <LICBoundary Bound>
inline Cell16 Locate(const Window16& w, __m512 x, __m512 y, __mmask16 valid)
{
  x = _mm512_mask_mov_ps(w.XMin, valid, x);
  y = _mm512_mask_mov_ps(w.YMin, valid, y);
  // Rounding toward -inf in the conversion is FastFloor (finite, in-range positions).
  const __m512i gx = _mm512_cvt_roundps_epi32(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  const __m512i gy = _mm512_cvt_roundps_epi32(y, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  Cell16 c;
  __m512i i0, j0;
  if (Bound == LICBoundary::Periodic)
  {
    c.Fx = _mm512_sub_ps(x, _mm512_cvtepi32_ps(gx));
    c.Fy = _mm512_sub_ps(y, _mm512_cvtepi32_ps(gy));
    i0 = WrapIndex(_mm512_sub_epi32(gx, w.OX), w.WidthF, w.InverseWidth);
    j0 = WrapIndex(_mm512_sub_epi32(gy, w.OY), w.HeightF, w.InverseHeight);
  }
  else
  {
    i0 = _mm512_min_epi32(_mm512_sub_epi32(gx, w.OX), w.IMax);
    j0 = _mm512_min_epi32(_mm512_sub_epi32(gy, w.OY), w.JMax);
    c.Fx = _mm512_sub_ps(x, _mm512_cvtepi32_ps(_mm512_add_epi32(i0, w.OX)));
    c.Fy = _mm512_sub_ps(y, _mm512_cvtepi32_ps(_mm512_add_epi32(j0, w.OY)));
  }
  c.Id = _mm512_add_epi32(_mm512_mullo_epi32(j0, w.S), i0);
  return c;
}

inline __m512 Lerp(__m512 a, __m512 b, __m512 t)
{
  return _mm512_add_ps(a, _mm512_mul_ps(t, _mm512_sub_ps(b, a)));
}

/// Four floats per lane, `quad(l)` for lane l, transposed: `out[k]` holds float k of
/// every lane. Loads and in-register shuffles, no gather: on many x86-64 CPUs a gather
/// costs several cycles per element.
template <typename Quad>
inline void TransposeQuads(const Quad& quad, __m512 (&out)[4])
{
  __m512 r[4];
  for (int q = 0; q < 4; ++q)
  {
    // 128-bit block k of r[q] is lane 4k + q.
    __m512 z = _mm512_castps128_ps512(quad(q));
    z = _mm512_insertf32x4(z, quad(q + 4), 1);
    z = _mm512_insertf32x4(z, quad(q + 8), 2);
    r[q] = _mm512_insertf32x4(z, quad(q + 12), 3);
  }
  const __m512d t0 = _mm512_castps_pd(_mm512_unpacklo_ps(r[0], r[1]));
  const __m512d t1 = _mm512_castps_pd(_mm512_unpackhi_ps(r[0], r[1]));
  const __m512d t2 = _mm512_castps_pd(_mm512_unpacklo_ps(r[2], r[3]));
  const __m512d t3 = _mm512_castps_pd(_mm512_unpackhi_ps(r[2], r[3]));
  out[0] = _mm512_castpd_ps(_mm512_unpacklo_pd(t0, t2));
  out[1] = _mm512_castpd_ps(_mm512_unpackhi_pd(t0, t2));
  out[2] = _mm512_castpd_ps(_mm512_unpacklo_pd(t1, t3));
  out[3] = _mm512_castpd_ps(_mm512_unpackhi_pd(t1, t3));
}

/// FieldStepper::Texture.
inline __m512 Texture(const Window16& w, const Cell16& c, int k)
{
  const float* T = w.Texels + k * w.PlaneStride;
  alignas(64) int id[16];
  _mm512_store_si512(id, c.Id);
  // Per lane (t00 t10 t01 t11): two texels of each of the cell's rows. A pair starts at
  // any float, so it is read as 64 unaligned bits (_mm_load_sd would read a double).
  __m512 t[4];
  TransposeQuads(
    [&](int l)
    {
      const float* p = T + id[l];
      return _mm_loadh_pi(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))),
        reinterpret_cast<const __m64*>(p + w.Stride));
    },
    t);
  const __m512 t00 = t[0], t10 = t[1], t01 = t[2], t11 = t[3];
  __m512 a = Lerp(t00, t10, c.Fx), b = Lerp(t01, t11, c.Fx);
  if (w.TextureFinite)
  {
    return Lerp(a, b, c.Fy);
  }
  const __mmask16 noFx = _mm512_cmp_ps_mask(c.Fx, _mm512_setzero_ps(), _CMP_EQ_OQ);
  a = _mm512_mask_mov_ps(a, noFx, t00);
  b = _mm512_mask_mov_ps(b, noFx, t01);
  const __mmask16 noFy = _mm512_cmp_ps_mask(c.Fy, _mm512_setzero_ps(), _CMP_EQ_OQ);
  return _mm512_mask_mov_ps(Lerp(a, b, c.Fy), noFy, a);
}

/// FieldStepper::Direction: the step (dx, dy) in cell `c`, and the lanes where the
/// vector is not zero.
template <LICVectorMode Mode>
inline __mmask16 Direction(
  const Window16& w, const Cell16& c, __m512 sign, __m512 rx, __m512 ry, __m512& dx, __m512& dy)
{
  // Interleaved (vx, vy): each row of the cell is four floats, (x0 y0 x1 y1).
  alignas(64) int id[16];
  _mm512_store_si512(id, c.Id);
  __m512 r0[4], r1[4];
  TransposeQuads([&](int l) { return _mm_loadu_ps(w.Vectors + 2 * id[l]); }, r0);
  TransposeQuads([&](int l) { return _mm_loadu_ps(w.Vectors + 2 * id[l] + w.RowFloats); }, r1);
  __m512 x00 = r0[0], y00 = r0[1], x10 = r0[2], y10 = r0[3];
  __m512 x01 = r1[0], y01 = r1[1], x11 = r1[2], y11 = r1[3];
  if (Mode == LICVectorMode::Orientation)
  {
    const __m512 signBit = _mm512_set1_ps(-0.f);
    auto align = [&](__m512& cx, __m512& cy)
    {
      const __m512 dot = _mm512_add_ps(_mm512_mul_ps(cx, rx), _mm512_mul_ps(cy, ry));
      const __mmask16 flip = _mm512_cmp_ps_mask(dot, _mm512_setzero_ps(), _CMP_LT_OQ);
      cx = _mm512_mask_xor_ps(cx, flip, cx, signBit);
      cy = _mm512_mask_xor_ps(cy, flip, cy, signBit);
    };
    align(x00, y00);
    align(x10, y10);
    align(x01, y01);
    align(x11, y11);
  }
  // Vertically, then horizontally: the order of the SSE2 lookup.
  const __m512 lx = Lerp(x00, x01, c.Fy), ly = Lerp(y00, y01, c.Fy);
  const __m512 rxv = Lerp(x10, x11, c.Fy), ryv = Lerp(y10, y11, c.Fy);
  __m512 vx = Lerp(lx, rxv, c.Fx), vy = Lerp(ly, ryv, c.Fx);
  if (Mode == LICVectorMode::Velocity)
  {
    vx = _mm512_mul_ps(vx, sign);
    vy = _mm512_mul_ps(vy, sign);
  }
  const __m512 len2 = _mm512_add_ps(_mm512_mul_ps(vx, vx), _mm512_mul_ps(vy, vy));
  const __mmask16 nonZero = _mm512_cmp_ps_mask(len2, _mm512_set1_ps(1e-20f), _CMP_GT_OQ);
  const __m512 divided = _mm512_div_ps(w.Step, _mm512_sqrt_ps(len2));
  const __m512 scale = w.Normalize
    ? divided
    : _mm512_mask_mov_ps(
        w.Step, _mm512_cmp_ps_mask(len2, _mm512_set1_ps(1.f), _CMP_GT_OQ), divided);
  dx = _mm512_mul_ps(vx, scale);
  dy = _mm512_mul_ps(vy, scale);
  return nonZero;
}

/// The lanes of a batch and their state.
struct Group16
{
  __m512 X, Y, RX, RY, Sign;
  __m512 BoxX0, BoxX1, BoxY0, BoxY1;
  __m512i Steps, MaxSteps;
  __m512i PixelX0, PixelY0, PixelW, PixelH, PixelSink;
  __mmask16 Alive, Stopped;
  Cell16 C;
  __m512i Idle, CoverageOffset, IdleLimit; ///< see LICTraceBatch::IdleLimit
};

/// A direction lookup at x + f * k for the lanes of `g` where `ok` still holds and the
/// point is inside; `ok` loses the others.
template <LICVectorMode Mode, LICBoundary Bound>
inline void Lookup(const Window16& w, const Group16& g, __m512 f, __m512 kx, __m512 ky,
  __mmask16& ok, __m512& outx, __m512& outy)
{
  const __m512 mx = _mm512_add_ps(g.X, _mm512_mul_ps(f, kx));
  const __m512 my = _mm512_add_ps(g.Y, _mm512_mul_ps(f, ky));
  ok = Inside<Bound>(w, mx, my, ok);
  const Cell16 c = Locate<Bound>(w, mx, my, ok);
  ok &= Direction<Mode>(w, c, g.Sign, kx, ky, outx, outy);
}

/// PackPixels, lane by lane.
inline __m512i PackPixels(__m512i nearest, __m512i crossed)
{
  return _mm512_or_si512(
    _mm512_slli_epi32(crossed, 16), _mm512_and_si512(nearest, _mm512_set1_epi32(0xFFFF)));
}

/// The index in the lanes' blocks of a pixel at global (gi, gj), or the sink, and whether
/// it is inside (NearestPixel's last part).
template <LICBoundary Bound>
inline __m512i BlockIndex(
  const Window16& w, const Group16& g, __m512i gi, __m512i gj, __mmask16& inside)
{
  if (Bound == LICBoundary::Periodic)
  {
    gi = _mm512_add_epi32(WrapIndex(_mm512_sub_epi32(gi, w.OX), w.WidthF, w.InverseWidth), w.OX);
    gj = _mm512_add_epi32(WrapIndex(_mm512_sub_epi32(gj, w.OY), w.HeightF, w.InverseHeight), w.OY);
  }
  const __m512i ti = _mm512_sub_epi32(gi, g.PixelX0), tj = _mm512_sub_epi32(gj, g.PixelY0);
  // The unsigned compares also catch the left and top, as in NearestPixel.
  inside = _mm512_cmplt_epu32_mask(ti, g.PixelW) & _mm512_cmplt_epu32_mask(tj, g.PixelH);
  return _mm512_mask_mov_epi32(
    g.PixelSink, inside, _mm512_add_epi32(_mm512_mullo_epi32(tj, g.PixelW), ti));
}

/// CrossedPixel for steps from (x0, y0) to (x, y), whose nearest centres are (gi, gj).
template <LICBoundary Bound>
inline __m512i Crossed(const Window16& w, const Group16& g, __m512 x0, __m512 y0, __m512 x,
  __m512 y, __m512i gi, __m512i gj, __m512& d)
{
  const __m512 halfPixel = _mm512_set1_ps(0.5f), minusHalf = _mm512_set1_ps(-0.5f);
  const __m512i gi0 = _mm512_cvt_roundps_epi32(
    _mm512_add_ps(x0, halfPixel), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  const __m512i gj0 = _mm512_cvt_roundps_epi32(
    _mm512_add_ps(y0, halfPixel), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  const __m512i sx = _mm512_sub_epi32(gi, gi0), sy = _mm512_sub_epi32(gj, gj0);
  const __m512i zero = _mm512_setzero_si512(), one = _mm512_set1_epi32(1);
  const __m512 hx = _mm512_mask_mov_ps(minusHalf, _mm512_cmpgt_epi32_mask(sx, zero), halfPixel);
  const __m512 hy = _mm512_mask_mov_ps(minusHalf, _mm512_cmpgt_epi32_mask(sy, zero), halfPixel);
  const __m512 ax = _mm512_abs_ps(_mm512_sub_ps(_mm512_add_ps(_mm512_cvtepi32_ps(gi0), hx), x0));
  const __m512 ay = _mm512_abs_ps(_mm512_sub_ps(_mm512_add_ps(_mm512_cvtepi32_ps(gj0), hy), y0));
  const __m512 meetColumn = _mm512_mul_ps(ax, _mm512_abs_ps(_mm512_sub_ps(y, y0)));
  const __m512 meetRow = _mm512_mul_ps(ay, _mm512_abs_ps(_mm512_sub_ps(x, x0)));
  const __mmask16 diagonal = _mm512_cmpeq_epi32_mask(_mm512_abs_epi32(sx), one) &
    _mm512_cmpeq_epi32_mask(_mm512_abs_epi32(sy), one) &
    _mm512_cmp_ps_mask(meetColumn, meetRow, _CMP_NEQ_UQ);
  const __mmask16 columnFirst = _mm512_cmp_ps_mask(meetColumn, meetRow, _CMP_LT_OQ);
  const __m512i ci = _mm512_mask_mov_epi32(gi0, columnFirst, gi);
  const __m512i cj = _mm512_mask_mov_epi32(gj, columnFirst, gj0);
  const __m512 cx = _mm512_cvtepi32_ps(ci), cy = _mm512_cvtepi32_ps(cj);
  const __m512 ex = _mm512_sub_ps(x, cx), ey = _mm512_sub_ps(y, cy);
  const __m512 sx0 = _mm512_sub_ps(x0, cx), sy0 = _mm512_sub_ps(y0, cy);
  const __m512 dEnd = _mm512_add_ps(_mm512_mul_ps(ex, ex), _mm512_mul_ps(ey, ey));
  const __m512 dStart = _mm512_add_ps(_mm512_mul_ps(sx0, sx0), _mm512_mul_ps(sy0, sy0));
  const __mmask16 fromStart = _mm512_cmp_ps_mask(dStart, dEnd, _CMP_LT_OQ);
  d = _mm512_mask_mov_ps(dEnd, fromStart, dStart);
  __mmask16 inside;
  const __m512i q = BlockIndex<Bound>(w, g, ci, cj, inside);
  const __m512i code = _mm512_mask_xor_epi32(q, fromStart, q, _mm512_set1_epi32(-1));
  return _mm512_mask_mov_epi32(g.PixelSink, diagonal & inside, code);
}

/// The end of FieldStepper::Advance for the lanes of `g`: those where `ok` holds and the
/// step (dx, dy) stays in their box move and record their new position and texture sample
/// (and with recordPixels the pixels) in the ring row `ring`.
template <LICBoundary Bound>
inline void Move(const Window16& w, Group16& g, __mmask16 ok, __m512 dx, __m512 dy,
  bool recordPixels, const float* coverage, const RingColumns& ring)
{
  const __m512 x0 = g.X, y0 = g.Y;
  const __m512 nx = _mm512_add_ps(g.X, dx), ny = _mm512_add_ps(g.Y, dy);
  ok = Inside<Bound>(w, nx, ny, ok);
  // A lane that was alive and failed a lookup or left the window stopped for real.
  g.Stopped |= g.Alive & ~ok;
  const __mmask16 inBoxX =
    _mm512_cmp_ps_mask(nx, g.BoxX0, _CMP_GE_OQ) & _mm512_cmp_ps_mask(nx, g.BoxX1, _CMP_LE_OQ);
  const __mmask16 inBoxY =
    _mm512_cmp_ps_mask(ny, g.BoxY0, _CMP_GE_OQ) & _mm512_cmp_ps_mask(ny, g.BoxY1, _CMP_LE_OQ);
  const __mmask16 go = ok & inBoxX & inBoxY;
  g.X = _mm512_mask_mov_ps(g.X, go, nx);
  g.Y = _mm512_mask_mov_ps(g.Y, go, ny);
  g.RX = _mm512_mask_mov_ps(g.RX, go, dx);
  g.RY = _mm512_mask_mov_ps(g.RY, go, dy);
  g.C = Locate<Bound>(w, g.X, g.Y, go);
  g.Steps = _mm512_mask_add_epi32(g.Steps, go, g.Steps, _mm512_set1_epi32(1));
  g.Alive = _mm512_mask_cmpgt_epi32_mask(go, g.MaxSteps, g.Steps);
  for (int k = 0; k < w.Planes; ++k)
  {
    _mm512_mask_storeu_ps(ring.Tex + k * w.RingPlane, go, Texture(w, g.C, k));
  }
  if (recordPixels)
  {
    // NearestPixel: floor(x + 0.5) is the nearest centre.
    const __m512 halfPixel = _mm512_set1_ps(0.5f);
    const __m512i gi = _mm512_cvt_roundps_epi32(
      _mm512_add_ps(g.X, halfPixel), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    const __m512i gj = _mm512_cvt_roundps_epi32(
      _mm512_add_ps(g.Y, halfPixel), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    const __m512 ex = _mm512_sub_ps(g.X, _mm512_cvtepi32_ps(gi));
    const __m512 ey = _mm512_sub_ps(g.Y, _mm512_cvtepi32_ps(gj));
    const __m512 d = _mm512_add_ps(_mm512_mul_ps(ex, ex), _mm512_mul_ps(ey, ey));
    __m512 crossedDistance;
    const __m512i crossed = Crossed<Bound>(w, g, x0, y0, g.X, g.Y, gi, gj, crossedDistance);
    _mm512_mask_storeu_ps(ring.CrossedDistance, go, crossedDistance);
    __mmask16 inside;
    const __m512i q = BlockIndex<Bound>(w, g, gi, gj, inside);
    _mm512_mask_storeu_epi32(ring.Pixel, go, PackPixels(q, crossed));
    _mm512_mask_storeu_ps(ring.Distance, go, d);
    if (coverage)
    {
      // A sample is useful if it is nearer its pixel than that pixel's best so far.
      const __mmask16 in = go & inside;
      const __m512 best = _mm512_mask_i32gather_ps(
        _mm512_setzero_ps(), in, _mm512_add_epi32(g.CoverageOffset, q), coverage, 4);
      const __mmask16 useful = _mm512_mask_cmp_ps_mask(in, d, best, _CMP_LT_OQ);
      g.Idle =
        _mm512_mask_mov_epi32(_mm512_mask_add_epi32(g.Idle, go, g.Idle, _mm512_set1_epi32(1)),
          useful, _mm512_setzero_si512());
      g.Alive &= ~_mm512_mask_cmpge_epi32_mask(go, g.Idle, g.IdleLimit);
    }
  }
}

/// FieldStepper::Advance for the live lanes of G groups, each phase for all before the
/// next (see the top of this file); group i records in ring + 16 * i.
template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator, int G>
inline void Advance(
  const Window16& w, Group16* g, bool recordPixels, const float* coverage, const RingColumns& ring)
{
  __m512 k1x[G], k1y[G], dx[G], dy[G];
  __mmask16 ok[G];
  for (int i = 0; i < G; ++i)
  {
    ok[i] = g[i].Alive & Direction<Mode>(w, g[i].C, g[i].Sign, g[i].RX, g[i].RY, k1x[i], k1y[i]);
    dx[i] = k1x[i];
    dy[i] = k1y[i];
  }
  if (Integrator == LICIntegrator::RungeKutta2)
  {
    const __m512 half = _mm512_set1_ps(0.5f);
    for (int i = 0; i < G; ++i)
    {
      Lookup<Mode, Bound>(w, g[i], half, k1x[i], k1y[i], ok[i], dx[i], dy[i]);
    }
  }
  else if (Integrator == LICIntegrator::RungeKutta4)
  {
    const __m512 half = _mm512_set1_ps(0.5f);
    __m512 k2x[G], k2y[G], k3x[G], k3y[G], k4x[G], k4y[G];
    for (int i = 0; i < G; ++i)
    {
      Lookup<Mode, Bound>(w, g[i], half, k1x[i], k1y[i], ok[i], k2x[i], k2y[i]);
    }
    for (int i = 0; i < G; ++i)
    {
      Lookup<Mode, Bound>(w, g[i], half, k2x[i], k2y[i], ok[i], k3x[i], k3y[i]);
    }
    for (int i = 0; i < G; ++i)
    {
      // x + k3, written as x + 1 * k3: the same rounding (1 * k is exact).
      Lookup<Mode, Bound>(w, g[i], _mm512_set1_ps(1.f), k3x[i], k3y[i], ok[i], k4x[i], k4y[i]);
    }
    const __m512 two = _mm512_set1_ps(2.f), six = _mm512_set1_ps(6.f);
    for (int i = 0; i < G; ++i)
    {
      dx[i] = _mm512_div_ps(
        _mm512_add_ps(
          _mm512_add_ps(k1x[i], _mm512_mul_ps(two, _mm512_add_ps(k2x[i], k3x[i]))), k4x[i]),
        six);
      dy[i] = _mm512_div_ps(
        _mm512_add_ps(
          _mm512_add_ps(k1y[i], _mm512_mul_ps(two, _mm512_add_ps(k2y[i], k3y[i]))), k4y[i]),
        six);
    }
  }
  for (int i = 0; i < G; ++i)
  {
    Move<Bound>(w, g[i], ok[i], dx[i], dy[i], recordPixels, coverage, ring + 16 * i);
  }
}

/// Lanes first .. first + 15 of `b`.
template <LICBoundary Bound>
Group16 Load(const LICTraceBatch& b, const Window16& w, int first)
{
  Group16 g;
  g.X = _mm512_load_ps(b.X + first);
  g.Y = _mm512_load_ps(b.Y + first);
  g.RX = _mm512_load_ps(b.RX + first);
  g.RY = _mm512_load_ps(b.RY + first);
  g.Sign = _mm512_load_ps(b.Sign + first);
  g.BoxX0 = _mm512_load_ps(b.BoxX0 + first);
  g.BoxX1 = _mm512_load_ps(b.BoxX1 + first);
  g.BoxY0 = _mm512_load_ps(b.BoxY0 + first);
  g.BoxY1 = _mm512_load_ps(b.BoxY1 + first);
  g.Steps = _mm512_load_si512(b.Steps + first);
  g.Idle = _mm512_load_si512(b.Idle + first);
  g.CoverageOffset = _mm512_load_si512(b.CoverageOffset + first);
  g.IdleLimit = _mm512_set1_epi32(b.IdleLimit);
  g.MaxSteps = _mm512_set1_epi32(b.MaxSteps);
  g.PixelX0 = _mm512_load_si512(b.PixelX0 + first);
  g.PixelY0 = _mm512_load_si512(b.PixelY0 + first);
  g.PixelW = _mm512_load_si512(b.PixelW + first);
  g.PixelH = _mm512_load_si512(b.PixelH + first);
  g.PixelSink = _mm512_mullo_epi32(g.PixelW, g.PixelH);
  const __mmask16 alive = static_cast<__mmask16>(b.Alive >> first);
  g.Alive = _mm512_mask_cmpgt_epi32_mask(alive, g.MaxSteps, g.Steps);
  g.Stopped = 0;
  g.C = Locate<Bound>(w, g.X, g.Y, g.Alive);
  return g;
}

void Store(const Group16& g, LICTraceBatch& b, int first)
{
  _mm512_store_ps(b.X + first, g.X);
  _mm512_store_ps(b.Y + first, g.Y);
  _mm512_store_ps(b.RX + first, g.RX);
  _mm512_store_ps(b.RY + first, g.RY);
  _mm512_store_si512(b.Steps + first, g.Steps);
  _mm512_store_si512(b.Idle + first, g.Idle);
  b.Alive = (b.Alive & ~(std::uint32_t{ 0xFFFF } << first)) | std::uint32_t{ g.Alive } << first;
  b.Stopped |= std::uint32_t{ g.Stopped } << first;
}

} // namespace

template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
void TraceLICBatchAVX512(const FieldStepper<Mode, Bound>& f, LICTraceBatch& b)
{
  if (b.MaxSteps <= 0)
  {
    return;
  }
  const Window16 w(f, b.MaxSteps * LICTraceBatch::Lanes);
  Group16 g[2] = { Load<Bound>(b, w, 0), Load<Bound>(b, w, 16) };
  const float* coverage = b.RecordPixels && b.IdleLimit > 0 ? b.Coverage : nullptr;
  auto alive = [&] { return __builtin_popcount(g[0].Alive) + __builtin_popcount(g[1].Alive); };
  const int aliveBefore = alive();
  const int returnAt = b.ReturnAfterStops > 0 && aliveBefore > b.ReturnAfterStops
    ? aliveBefore - b.ReturnAfterStops
    : 0;
  while (alive() > returnAt)
  {
    const int row = b.Row;
    b.Row = b.Row + 1 == b.MaxSteps ? 0 : b.Row + 1;
    // Near the end of a pass few lanes are left, the new ones in the first group (lanes
    // are handed out lowest first): step only a group that has some.
    if (g[1].Alive == 0 || g[0].Alive == 0)
    {
      const int k = g[0].Alive == 0 ? 1 : 0;
      Advance<Mode, Bound, Integrator, 1>(
        w, g + k, b.RecordPixels, coverage, RingColumns::At(b, row, 16 * k));
    }
    else
    {
      Advance<Mode, Bound, Integrator, 2>(
        w, g, b.RecordPixels, coverage, RingColumns::At(b, row, 0));
    }
  }
  Store(g[0], b, 0);
  Store(g[1], b, 16);
}

ACCENTPENCIL_LIC_INSTANTIATE_TRACER(TraceLICBatchAVX512)

} // namespace detail
} // namespace core
} // namespace accentpencil
