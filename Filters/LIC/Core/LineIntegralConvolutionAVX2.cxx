// SPDX-License-Identifier: BSD-3-Clause
// The AVX2 batch tracer of LineIntegralConvolution: the 32 half-streamlines of a batch as
// four groups of eight lanes. A lookup loads each lane's cell rows (four floats of a
// vector row, two texels of a texture row) and transposes them in registers: no
// gathers, which cost several cycles per element on many CPUs. As in the AVX-512
// tracer, each phase of a step runs for all four groups before the next, so that their
// chains of dependent lookups are in flight together (measurements:
// Documentation/Performance.md).
// Only this file is compiled with -mavx2 (and, like the portable tracer, with
// -ffp-contract=off), and the library picks it at run time, so it still runs on any
// x86-64. Each float operation is the one TraceLICBatchPortable does, in the same order
// (no FMA; IEEE sqrt and division), so the two tracers give the same bits: tested.
// Nothing inline from the shared header is called here: an -mavx2 copy of it could be
// the one the linker keeps for the portable code.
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

/// Eight lanes of a FieldStepper: the window's constants as vectors.
struct Window8
{
  template <LICVectorMode Mode, LICBoundary Bound>
  Window8(const FieldStepper<Mode, Bound>& f, int ringPlane)
    : V(f.V)
    , T(f.T)
    , S(_mm256_set1_epi32(static_cast<int>(f.S)))
    , OX(_mm256_set1_epi32(f.OX))
    , OY(_mm256_set1_epi32(f.OY))
    , IMax(_mm256_set1_epi32(f.IMax))
    , JMax(_mm256_set1_epi32(f.JMax))
    , XMin(_mm256_set1_ps(f.XMin))
    , YMin(_mm256_set1_ps(f.YMin))
    , XMax(_mm256_set1_ps(f.XMax))
    , YMax(_mm256_set1_ps(f.YMax))
    , Step(_mm256_set1_ps(f.Step))
    , WidthF(_mm256_set1_ps(static_cast<float>(f.W)))
    , HeightF(_mm256_set1_ps(static_cast<float>(f.H)))
    , InverseWidth(_mm256_set1_ps(1.f / static_cast<float>(f.W)))
    , InverseHeight(_mm256_set1_ps(1.f / static_cast<float>(f.H)))
    , Normalize(f.Normalize)
    , TextureFinite(f.TextureFinite)
    , Planes(f.Planes)
    , PlaneStride(f.PlaneStride)
    , RingPlane(ringPlane)
    , RowFloats(static_cast<int>(2 * f.S))
    , Stride(static_cast<int>(f.S))
  {
  }
  const float* V;
  const float* T;
  __m256i S, OX, OY, IMax, JMax;
  __m256 XMin, YMin, XMax, YMax, Step;
  __m256 WidthF, HeightF, InverseWidth, InverseHeight; ///< for Periodic's wrapping
  bool Normalize;
  bool TextureFinite;
  int Planes;               ///< textures (FieldStepper::Planes)
  std::int64_t PlaneStride; ///< floats from one texture's padded plane to the next
  int RingPlane;            ///< floats from one texture's ring plane to the next
  int RowFloats;            ///< floats per padded vector row
  int Stride;               ///< floats per padded texture row
};

struct Cell8
{
  __m256i Id;
  __m256 Fx, Fy;
};

template <LICBoundary Bound>
inline __m256 Inside(const Window8& w, __m256 x, __m256 y)
{
  if (Bound == LICBoundary::Periodic)
  {
    return _mm256_castsi256_ps(_mm256_set1_epi32(-1));
  }
  // Ordered comparisons: NaN is outside, as in FieldStepper::Inside.
  const __m256 inx =
    _mm256_and_ps(_mm256_cmp_ps(x, w.XMin, _CMP_GE_OQ), _mm256_cmp_ps(x, w.XMax, _CMP_LE_OQ));
  const __m256 iny =
    _mm256_and_ps(_mm256_cmp_ps(y, w.YMin, _CMP_GE_OQ), _mm256_cmp_ps(y, w.YMax, _CMP_LE_OQ));
  return _mm256_and_ps(inx, iny);
}

/// Wrap(i, n) per lane, in float arithmetic, exact for |i| < 2^22 (RunPass checks): there
/// floor(i * (1 / n)) is the quotient, or one less at a multiple of n, where the remainder
/// comes out as n (the rounding error is below 1 / n).
inline __m256i WrapIndex(__m256i i, __m256 n, __m256 inverse)
{
  const __m256 fi = _mm256_cvtepi32_ps(i);
  const __m256 q = _mm256_floor_ps(_mm256_mul_ps(fi, inverse));
  const __m256 r = _mm256_sub_ps(fi, _mm256_mul_ps(q, n));
  return _mm256_cvttps_epi32(_mm256_sub_ps(r, _mm256_and_ps(n, _mm256_cmp_ps(r, n, _CMP_GE_OQ))));
}

/// FieldStepper::Locate for the lanes in `valid`; the other lanes get the window's
/// first cell, so that every load stays inside the buffers.
template <LICBoundary Bound>
inline Cell8 Locate(const Window8& w, __m256 x, __m256 y, __m256 valid)
{
  x = _mm256_blendv_ps(w.XMin, x, valid);
  y = _mm256_blendv_ps(w.YMin, y, valid);
  const __m256i gx = _mm256_cvttps_epi32(_mm256_floor_ps(x));
  const __m256i gy = _mm256_cvttps_epi32(_mm256_floor_ps(y));
  Cell8 c;
  __m256i i0, j0;
  if (Bound == LICBoundary::Periodic)
  {
    c.Fx = _mm256_sub_ps(x, _mm256_cvtepi32_ps(gx));
    c.Fy = _mm256_sub_ps(y, _mm256_cvtepi32_ps(gy));
    i0 = WrapIndex(_mm256_sub_epi32(gx, w.OX), w.WidthF, w.InverseWidth);
    j0 = WrapIndex(_mm256_sub_epi32(gy, w.OY), w.HeightF, w.InverseHeight);
  }
  else
  {
    i0 = _mm256_min_epi32(_mm256_sub_epi32(gx, w.OX), w.IMax);
    j0 = _mm256_min_epi32(_mm256_sub_epi32(gy, w.OY), w.JMax);
    c.Fx = _mm256_sub_ps(x, _mm256_cvtepi32_ps(_mm256_add_epi32(i0, w.OX)));
    c.Fy = _mm256_sub_ps(y, _mm256_cvtepi32_ps(_mm256_add_epi32(j0, w.OY)));
  }
  c.Id = _mm256_add_epi32(_mm256_mullo_epi32(j0, w.S), i0);
  return c;
}

inline __m256 Lerp(__m256 a, __m256 b, __m256 t)
{
  return _mm256_add_ps(a, _mm256_mul_ps(t, _mm256_sub_ps(b, a)));
}

/// Four floats per lane, `quad(l)` for lane l, transposed: `out[k]` holds float k of
/// every lane. Loads and in-register shuffles, no gather: on many x86-64 CPUs a gather
/// costs several cycles per element.
template <typename Quad>
inline void TransposeQuads(const Quad& quad, __m256 (&out)[4])
{
  __m256 r[4];
  for (int q = 0; q < 4; ++q)
  {
    // 128-bit half k of r[q] is lane 4k + q.
    r[q] = _mm256_insertf128_ps(_mm256_castps128_ps256(quad(q)), quad(q + 4), 1);
  }
  const __m256d t0 = _mm256_castps_pd(_mm256_unpacklo_ps(r[0], r[1]));
  const __m256d t1 = _mm256_castps_pd(_mm256_unpackhi_ps(r[0], r[1]));
  const __m256d t2 = _mm256_castps_pd(_mm256_unpacklo_ps(r[2], r[3]));
  const __m256d t3 = _mm256_castps_pd(_mm256_unpackhi_ps(r[2], r[3]));
  out[0] = _mm256_castpd_ps(_mm256_unpacklo_pd(t0, t2));
  out[1] = _mm256_castpd_ps(_mm256_unpackhi_pd(t0, t2));
  out[2] = _mm256_castpd_ps(_mm256_unpacklo_pd(t1, t3));
  out[3] = _mm256_castpd_ps(_mm256_unpackhi_pd(t1, t3));
}

/// FieldStepper::Texture.
inline __m256 Texture(const Window8& w, const Cell8& c, int k)
{
  const float* T = w.T + k * w.PlaneStride;
  alignas(32) int id[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(id), c.Id);
  // Per lane (t00 t10 t01 t11): two texels of each of the cell's rows. A pair starts at
  // any float, so it is read as 64 unaligned bits (_mm_load_sd would read a double).
  __m256 t[4];
  TransposeQuads(
    [&](int l)
    {
      const float* p = T + id[l];
      return _mm_loadh_pi(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))),
        reinterpret_cast<const __m64*>(p + w.Stride));
    },
    t);
  const __m256 t00 = t[0], t10 = t[1], t01 = t[2], t11 = t[3];
  __m256 a = Lerp(t00, t10, c.Fx), b = Lerp(t01, t11, c.Fx);
  if (w.TextureFinite)
  {
    return Lerp(a, b, c.Fy);
  }
  const __m256 noFx = _mm256_cmp_ps(c.Fx, _mm256_setzero_ps(), _CMP_EQ_OQ);
  a = _mm256_blendv_ps(a, t00, noFx);
  b = _mm256_blendv_ps(b, t01, noFx);
  const __m256 noFy = _mm256_cmp_ps(c.Fy, _mm256_setzero_ps(), _CMP_EQ_OQ);
  return _mm256_blendv_ps(Lerp(a, b, c.Fy), a, noFy);
}

/// FieldStepper::Direction: the step (dx, dy) in cell `c`, and the lanes where the
/// vector is not zero.
template <LICVectorMode Mode>
inline __m256 Direction(
  const Window8& w, const Cell8& c, __m256 sign, __m256 rx, __m256 ry, __m256& dx, __m256& dy)
{
  // Interleaved (vx, vy): each row of the cell is four floats, (x0 y0 x1 y1).
  alignas(32) int id[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(id), c.Id);
  __m256 r0[4], r1[4];
  TransposeQuads([&](int l) { return _mm_loadu_ps(w.V + 2 * id[l]); }, r0);
  TransposeQuads([&](int l) { return _mm_loadu_ps(w.V + 2 * id[l] + w.RowFloats); }, r1);
  __m256 x00 = r0[0], y00 = r0[1], x10 = r0[2], y10 = r0[3];
  __m256 x01 = r1[0], y01 = r1[1], x11 = r1[2], y11 = r1[3];
  if (Mode == LICVectorMode::Orientation)
  {
    const __m256 signBit = _mm256_set1_ps(-0.f);
    auto align = [&](__m256& cx, __m256& cy)
    {
      const __m256 dot = _mm256_add_ps(_mm256_mul_ps(cx, rx), _mm256_mul_ps(cy, ry));
      const __m256 flip =
        _mm256_and_ps(_mm256_cmp_ps(dot, _mm256_setzero_ps(), _CMP_LT_OQ), signBit);
      cx = _mm256_xor_ps(cx, flip);
      cy = _mm256_xor_ps(cy, flip);
    };
    align(x00, y00);
    align(x10, y10);
    align(x01, y01);
    align(x11, y11);
  }
  // Vertically, then horizontally: the order of the SSE2 lookup.
  const __m256 lx = Lerp(x00, x01, c.Fy), ly = Lerp(y00, y01, c.Fy);
  const __m256 rxv = Lerp(x10, x11, c.Fy), ryv = Lerp(y10, y11, c.Fy);
  __m256 vx = Lerp(lx, rxv, c.Fx), vy = Lerp(ly, ryv, c.Fx);
  if (Mode == LICVectorMode::Velocity)
  {
    vx = _mm256_mul_ps(vx, sign);
    vy = _mm256_mul_ps(vy, sign);
  }
  const __m256 len2 = _mm256_add_ps(_mm256_mul_ps(vx, vx), _mm256_mul_ps(vy, vy));
  const __m256 nonZero = _mm256_cmp_ps(len2, _mm256_set1_ps(1e-20f), _CMP_GT_OQ);
  const __m256 divided = _mm256_div_ps(w.Step, _mm256_sqrt_ps(len2));
  const __m256 scale = w.Normalize
    ? divided
    : _mm256_blendv_ps(w.Step, divided, _mm256_cmp_ps(len2, _mm256_set1_ps(1.f), _CMP_GT_OQ));
  dx = _mm256_mul_ps(vx, scale);
  dy = _mm256_mul_ps(vy, scale);
  return nonZero;
}

/// Eight lanes of a batch and their state.
struct Group8
{
  __m256 X, Y, RX, RY, Sign, Alive, Stopped;
  __m256 BoxX0, BoxX1, BoxY0, BoxY1;
  __m256i Steps, MaxSteps;
  __m256i PixelX0, PixelY0, PixelW, PixelH, PixelSink;
  Cell8 C;
  __m256i Idle, CoverageOffset, IdleLimit; ///< see LICTraceBatch::IdleLimit
};

/// A direction lookup at x + f * k for the lanes of `g` where `ok` still holds and the
/// point is inside; `ok` loses the others.
template <LICVectorMode Mode, LICBoundary Bound>
inline void Lookup(const Window8& w, const Group8& g, __m256 f, __m256 kx, __m256 ky, __m256& ok,
  __m256& outx, __m256& outy)
{
  const __m256 mx = _mm256_add_ps(g.X, _mm256_mul_ps(f, kx));
  const __m256 my = _mm256_add_ps(g.Y, _mm256_mul_ps(f, ky));
  ok = _mm256_and_ps(ok, Inside<Bound>(w, mx, my));
  const Cell8 c = Locate<Bound>(w, mx, my, ok);
  ok = _mm256_and_ps(ok, Direction<Mode>(w, c, g.Sign, kx, ky, outx, outy));
}

/// Where a group records its samples: its columns of one ring row (LICTraceBatch).
struct RingRow8
{
  float* Tex;
  int* Pixel; ///< PackPixels(nearest, crossed)
  float* Distance;
  float* CrossedDistance;
};

inline RingRow8 Columns(const LICTraceBatch& b, int row, int first)
{
  const int at = row * LICTraceBatch::Lanes + first;
  return { b.Tex + at, b.Pixel + at, b.Distance + at, b.CrossedDistance + at };
}

/// PackPixels, lane by lane.
inline __m256i PackPixels(__m256i nearest, __m256i crossed)
{
  return _mm256_or_si256(
    _mm256_slli_epi32(crossed, 16), _mm256_and_si256(nearest, _mm256_set1_epi32(0xFFFF)));
}

inline RingRow8 Group(const RingRow8& r, int i)
{
  return { r.Tex + 8 * i, r.Pixel + 8 * i, r.Distance + 8 * i, r.CrossedDistance + 8 * i };
}

/// The nearest pixel centre, floor(x + 0.5).
inline __m256i NearestCentre(__m256 x)
{
  return _mm256_cvttps_epi32(_mm256_floor_ps(_mm256_add_ps(x, _mm256_set1_ps(0.5f))));
}

inline __m256 Abs(__m256 x)
{
  return _mm256_andnot_ps(_mm256_set1_ps(-0.f), x);
}

/// The index in the lanes' blocks of a pixel at global (gi, gj), or the sink, and whether
/// it is inside (NearestPixel's last part; the compares against -1 and the size are the
/// unsigned range check).
template <LICBoundary Bound>
inline __m256i BlockIndex(
  const Window8& w, const Group8& g, __m256i gi, __m256i gj, __m256i& inside)
{
  if (Bound == LICBoundary::Periodic)
  {
    gi = _mm256_add_epi32(WrapIndex(_mm256_sub_epi32(gi, w.OX), w.WidthF, w.InverseWidth), w.OX);
    gj = _mm256_add_epi32(WrapIndex(_mm256_sub_epi32(gj, w.OY), w.HeightF, w.InverseHeight), w.OY);
  }
  const __m256i ti = _mm256_sub_epi32(gi, g.PixelX0), tj = _mm256_sub_epi32(gj, g.PixelY0);
  const __m256i none = _mm256_set1_epi32(-1);
  inside = _mm256_and_si256(
    _mm256_and_si256(_mm256_cmpgt_epi32(ti, none), _mm256_cmpgt_epi32(g.PixelW, ti)),
    _mm256_and_si256(_mm256_cmpgt_epi32(tj, none), _mm256_cmpgt_epi32(g.PixelH, tj)));
  const __m256i q = _mm256_add_epi32(_mm256_mullo_epi32(tj, g.PixelW), ti);
  return _mm256_blendv_epi8(g.PixelSink, q, inside);
}

/// CrossedPixel for steps from (x0, y0) to (x, y), whose nearest centres are (gi, gj).
template <LICBoundary Bound>
inline __m256i Crossed(const Window8& w, const Group8& g, __m256 x0, __m256 y0, __m256 x, __m256 y,
  __m256i gi, __m256i gj, __m256& d)
{
  const __m256i gi0 = NearestCentre(x0), gj0 = NearestCentre(y0);
  const __m256i sx = _mm256_sub_epi32(gi, gi0), sy = _mm256_sub_epi32(gj, gj0);
  const __m256i zero = _mm256_setzero_si256(), one = _mm256_set1_epi32(1);
  const __m256 halfPixel = _mm256_set1_ps(0.5f), minusHalf = _mm256_set1_ps(-0.5f);
  const __m256 hx =
    _mm256_blendv_ps(minusHalf, halfPixel, _mm256_castsi256_ps(_mm256_cmpgt_epi32(sx, zero)));
  const __m256 hy =
    _mm256_blendv_ps(minusHalf, halfPixel, _mm256_castsi256_ps(_mm256_cmpgt_epi32(sy, zero)));
  const __m256 ax = Abs(_mm256_sub_ps(_mm256_add_ps(_mm256_cvtepi32_ps(gi0), hx), x0));
  const __m256 ay = Abs(_mm256_sub_ps(_mm256_add_ps(_mm256_cvtepi32_ps(gj0), hy), y0));
  const __m256 meetColumn = _mm256_mul_ps(ax, Abs(_mm256_sub_ps(y, y0)));
  const __m256 meetRow = _mm256_mul_ps(ay, Abs(_mm256_sub_ps(x, x0)));
  const __m256i diagonal =
    _mm256_and_si256(_mm256_and_si256(_mm256_cmpeq_epi32(_mm256_abs_epi32(sx), one),
                       _mm256_cmpeq_epi32(_mm256_abs_epi32(sy), one)),
      _mm256_castps_si256(_mm256_cmp_ps(meetColumn, meetRow, _CMP_NEQ_UQ)));
  const __m256i columnFirst = _mm256_castps_si256(_mm256_cmp_ps(meetColumn, meetRow, _CMP_LT_OQ));
  const __m256i ci = _mm256_blendv_epi8(gi0, gi, columnFirst);
  const __m256i cj = _mm256_blendv_epi8(gj, gj0, columnFirst);
  const __m256 cx = _mm256_cvtepi32_ps(ci), cy = _mm256_cvtepi32_ps(cj);
  const __m256 ex = _mm256_sub_ps(x, cx), ey = _mm256_sub_ps(y, cy);
  const __m256 sx0 = _mm256_sub_ps(x0, cx), sy0 = _mm256_sub_ps(y0, cy);
  const __m256 dEnd = _mm256_add_ps(_mm256_mul_ps(ex, ex), _mm256_mul_ps(ey, ey));
  const __m256 dStart = _mm256_add_ps(_mm256_mul_ps(sx0, sx0), _mm256_mul_ps(sy0, sy0));
  const __m256 fromStart = _mm256_cmp_ps(dStart, dEnd, _CMP_LT_OQ);
  d = _mm256_blendv_ps(dEnd, dStart, fromStart);
  __m256i inside;
  const __m256i q = BlockIndex<Bound>(w, g, ci, cj, inside);
  const __m256i code = _mm256_xor_si256(q, _mm256_castps_si256(fromStart)); // ~q where set
  return _mm256_blendv_epi8(g.PixelSink, code, _mm256_and_si256(diagonal, inside));
}

/// The end of FieldStepper::Advance for the lanes of `g`: those where `ok` holds and the
/// step (dx, dy) stays in their box move and record their new position and texture sample
/// (and with recordPixels the pixels) in the ring row `ring`.
template <LICBoundary Bound>
inline void Move(const Window8& w, Group8& g, __m256 ok, __m256 dx, __m256 dy, bool recordPixels,
  const float* coverage, const RingRow8& ring)
{
  const __m256 x0 = g.X, y0 = g.Y;
  const __m256 nx = _mm256_add_ps(g.X, dx), ny = _mm256_add_ps(g.Y, dy);
  ok = _mm256_and_ps(ok, Inside<Bound>(w, nx, ny));
  // A lane that was alive and failed a lookup or left the window stopped for real.
  g.Stopped = _mm256_or_ps(g.Stopped, _mm256_andnot_ps(ok, g.Alive));
  const __m256 outOfBox = _mm256_or_ps(
    _mm256_or_ps(_mm256_cmp_ps(nx, g.BoxX0, _CMP_LT_OQ), _mm256_cmp_ps(nx, g.BoxX1, _CMP_GT_OQ)),
    _mm256_or_ps(_mm256_cmp_ps(ny, g.BoxY0, _CMP_LT_OQ), _mm256_cmp_ps(ny, g.BoxY1, _CMP_GT_OQ)));
  const __m256 go = _mm256_andnot_ps(outOfBox, ok);
  const __m256i goi = _mm256_castps_si256(go);
  g.X = _mm256_blendv_ps(g.X, nx, go);
  g.Y = _mm256_blendv_ps(g.Y, ny, go);
  g.RX = _mm256_blendv_ps(g.RX, dx, go);
  g.RY = _mm256_blendv_ps(g.RY, dy, go);
  g.C = Locate<Bound>(w, g.X, g.Y, go);
  g.Steps = _mm256_sub_epi32(g.Steps, goi); // a true lane is -1
  g.Alive = _mm256_and_ps(go, _mm256_castsi256_ps(_mm256_cmpgt_epi32(g.MaxSteps, g.Steps)));
  for (int k = 0; k < w.Planes; ++k)
  {
    _mm256_maskstore_ps(ring.Tex + k * w.RingPlane, goi, Texture(w, g.C, k));
  }
  if (recordPixels)
  {
    const __m256i gi = NearestCentre(g.X), gj = NearestCentre(g.Y);
    const __m256 ex = _mm256_sub_ps(g.X, _mm256_cvtepi32_ps(gi));
    const __m256 ey = _mm256_sub_ps(g.Y, _mm256_cvtepi32_ps(gj));
    const __m256 d = _mm256_add_ps(_mm256_mul_ps(ex, ex), _mm256_mul_ps(ey, ey));
    __m256 crossedDistance;
    const __m256i crossed = Crossed<Bound>(w, g, x0, y0, g.X, g.Y, gi, gj, crossedDistance);
    _mm256_maskstore_ps(ring.CrossedDistance, goi, crossedDistance);
    __m256i inside;
    const __m256i q = BlockIndex<Bound>(w, g, gi, gj, inside);
    _mm256_maskstore_epi32(ring.Pixel, goi, PackPixels(q, crossed));
    _mm256_maskstore_ps(ring.Distance, goi, d);
    if (coverage)
    {
      // A sample is useful if it is nearer its pixel than that pixel's best so far.
      const __m256 in = _mm256_castsi256_ps(_mm256_and_si256(goi, inside));
      const __m256 best = _mm256_mask_i32gather_ps(
        _mm256_setzero_ps(), coverage, _mm256_add_epi32(g.CoverageOffset, q), in, 4);
      const __m256i useful =
        _mm256_castps_si256(_mm256_and_ps(in, _mm256_cmp_ps(d, best, _CMP_LT_OQ)));
      g.Idle = _mm256_sub_epi32(g.Idle, goi); // a true lane is -1
      g.Idle = _mm256_andnot_si256(useful, g.Idle);
      // Ended: moved, and Idle >= IdleLimit, i.e. not IdleLimit > Idle.
      const __m256i ended = _mm256_andnot_si256(_mm256_cmpgt_epi32(g.IdleLimit, g.Idle), goi);
      g.Alive = _mm256_andnot_ps(_mm256_castsi256_ps(ended), g.Alive);
    }
  }
}

/// FieldStepper::Advance for the live lanes of G groups, each phase for every group before
/// the next, so that their chains of dependent lookups are in flight together (see
/// LineIntegralConvolutionAVX512.cxx); group i records in Group(ring, i).
template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator, int G>
inline void Advance(
  const Window8& w, Group8* g, bool recordPixels, const float* coverage, const RingRow8& ring)
{
  __m256 k1x[G], k1y[G], dx[G], dy[G], ok[G];
  for (int i = 0; i < G; ++i)
  {
    ok[i] = _mm256_and_ps(
      g[i].Alive, Direction<Mode>(w, g[i].C, g[i].Sign, g[i].RX, g[i].RY, k1x[i], k1y[i]));
    dx[i] = k1x[i];
    dy[i] = k1y[i];
  }
  if (Integrator == LICIntegrator::RungeKutta2)
  {
    const __m256 half = _mm256_set1_ps(0.5f);
    for (int i = 0; i < G; ++i)
    {
      Lookup<Mode, Bound>(w, g[i], half, k1x[i], k1y[i], ok[i], dx[i], dy[i]);
    }
  }
  else if (Integrator == LICIntegrator::RungeKutta4)
  {
    const __m256 half = _mm256_set1_ps(0.5f);
    __m256 k2x[G], k2y[G], k3x[G], k3y[G], k4x[G], k4y[G];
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
      Lookup<Mode, Bound>(w, g[i], _mm256_set1_ps(1.f), k3x[i], k3y[i], ok[i], k4x[i], k4y[i]);
    }
    const __m256 two = _mm256_set1_ps(2.f), six = _mm256_set1_ps(6.f);
    for (int i = 0; i < G; ++i)
    {
      dx[i] = _mm256_div_ps(
        _mm256_add_ps(
          _mm256_add_ps(k1x[i], _mm256_mul_ps(two, _mm256_add_ps(k2x[i], k3x[i]))), k4x[i]),
        six);
      dy[i] = _mm256_div_ps(
        _mm256_add_ps(
          _mm256_add_ps(k1y[i], _mm256_mul_ps(two, _mm256_add_ps(k2y[i], k3y[i]))), k4y[i]),
        six);
    }
  }
  for (int i = 0; i < G; ++i)
  {
    Move<Bound>(w, g[i], ok[i], dx[i], dy[i], recordPixels, coverage, Group(ring, i));
  }
}

template <LICBoundary Bound>
Group8 Load(const LICTraceBatch& b, const Window8& w, int first)
{
  Group8 g;
  g.X = _mm256_load_ps(b.X + first);
  g.Y = _mm256_load_ps(b.Y + first);
  g.RX = _mm256_load_ps(b.RX + first);
  g.RY = _mm256_load_ps(b.RY + first);
  g.Sign = _mm256_load_ps(b.Sign + first);
  g.BoxX0 = _mm256_load_ps(b.BoxX0 + first);
  g.BoxX1 = _mm256_load_ps(b.BoxX1 + first);
  g.BoxY0 = _mm256_load_ps(b.BoxY0 + first);
  g.BoxY1 = _mm256_load_ps(b.BoxY1 + first);
  g.Steps = _mm256_load_si256(reinterpret_cast<const __m256i*>(b.Steps + first));
  g.Idle = _mm256_load_si256(reinterpret_cast<const __m256i*>(b.Idle + first));
  g.CoverageOffset = _mm256_load_si256(reinterpret_cast<const __m256i*>(b.CoverageOffset + first));
  g.IdleLimit = _mm256_set1_epi32(b.IdleLimit);
  g.MaxSteps = _mm256_set1_epi32(b.MaxSteps);
  g.PixelX0 = _mm256_load_si256(reinterpret_cast<const __m256i*>(b.PixelX0 + first));
  g.PixelY0 = _mm256_load_si256(reinterpret_cast<const __m256i*>(b.PixelY0 + first));
  g.PixelW = _mm256_load_si256(reinterpret_cast<const __m256i*>(b.PixelW + first));
  g.PixelH = _mm256_load_si256(reinterpret_cast<const __m256i*>(b.PixelH + first));
  g.PixelSink = _mm256_mullo_epi32(g.PixelW, g.PixelH);
  // Lane l's bit of Alive, as a lane mask.
  const __m256i bits = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256i alive = _mm256_cmpeq_epi32(
    _mm256_and_si256(_mm256_set1_epi32(static_cast<int>(b.Alive >> first)), bits), bits);
  g.Alive = _mm256_castsi256_ps(_mm256_and_si256(alive, _mm256_cmpgt_epi32(g.MaxSteps, g.Steps)));
  g.Stopped = _mm256_setzero_ps();
  g.C = Locate<Bound>(w, g.X, g.Y, g.Alive);
  return g;
}

void Store(const Group8& g, LICTraceBatch& b, int first)
{
  _mm256_store_ps(b.X + first, g.X);
  _mm256_store_ps(b.Y + first, g.Y);
  _mm256_store_ps(b.RX + first, g.RX);
  _mm256_store_ps(b.RY + first, g.RY);
  _mm256_store_si256(reinterpret_cast<__m256i*>(b.Steps + first), g.Steps);
  _mm256_store_si256(reinterpret_cast<__m256i*>(b.Idle + first), g.Idle);
  const auto alive = static_cast<std::uint32_t>(_mm256_movemask_ps(g.Alive));
  const auto stopped = static_cast<std::uint32_t>(_mm256_movemask_ps(g.Stopped));
  b.Alive = (b.Alive & ~(std::uint32_t{ 0xFF } << first)) | alive << first;
  b.Stopped |= stopped << first;
}

} // namespace

template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
void TraceLICBatchAVX2(const FieldStepper<Mode, Bound>& f, LICTraceBatch& b)
{
  static_assert(LICTraceBatch::Lanes == 32, "four groups of eight lanes");
  constexpr int Groups = 4;
  if (b.MaxSteps <= 0)
  {
    return;
  }
  const Window8 w(f, b.MaxSteps * LICTraceBatch::Lanes);
  const float* coverage = b.RecordPixels && b.IdleLimit > 0 ? b.Coverage : nullptr;
  Group8 g[Groups];
  for (int i = 0; i < Groups; ++i)
  {
    g[i] = Load<Bound>(b, w, 8 * i);
  }
  auto alive = [&]
  {
    int n = 0;
    for (int i = 0; i < Groups; ++i)
    {
      n += __builtin_popcount(_mm256_movemask_ps(g[i].Alive));
    }
    return n;
  };
  const int aliveBefore = alive();
  const int returnAt = b.ReturnAfterStops > 0 && aliveBefore > b.ReturnAfterStops
    ? aliveBefore - b.ReturnAfterStops
    : 0;
  for (int n = aliveBefore; n > returnAt; n = alive())
  {
    const int row = b.Row;
    b.Row = b.Row + 1 == b.MaxSteps ? 0 : b.Row + 1;
    // Near the end of a pass few lanes are left, the new ones in the first groups (lanes
    // are handed out lowest first): step only the half of the groups that has some.
    int live = 0;
    for (int i = 0; i < Groups; ++i)
    {
      live |= (_mm256_movemask_ps(g[i].Alive) != 0) << i;
    }
    if ((live & 0b1100) == 0 || (live & 0b0011) == 0)
    {
      const int k = (live & 0b0011) == 0 ? 2 : 0;
      Advance<Mode, Bound, Integrator, Groups / 2>(
        w, g + k, b.RecordPixels, coverage, Columns(b, row, 8 * k));
    }
    else
    {
      Advance<Mode, Bound, Integrator, Groups>(w, g, b.RecordPixels, coverage, Columns(b, row, 0));
    }
  }
  for (int i = 0; i < Groups; ++i)
  {
    Store(g[i], b, 8 * i);
  }
}

#define ACCENTPENCIL_LIC_AVX2(mode, boundary, integrator)                                          \
  template void                                                                                    \
  TraceLICBatchAVX2<LICVectorMode::mode, LICBoundary::boundary, LICIntegrator::integrator>(        \
    const FieldStepper<LICVectorMode::mode, LICBoundary::boundary>&, LICTraceBatch&);
#define ACCENTPENCIL_LIC_AVX2_BOUNDARIES(mode, integrator)                                         \
  ACCENTPENCIL_LIC_AVX2(mode, Stop, integrator)                                                    \
  ACCENTPENCIL_LIC_AVX2(mode, Periodic, integrator)
ACCENTPENCIL_LIC_AVX2_BOUNDARIES(Velocity, Euler)
ACCENTPENCIL_LIC_AVX2_BOUNDARIES(Velocity, RungeKutta2)
ACCENTPENCIL_LIC_AVX2_BOUNDARIES(Velocity, RungeKutta4)
ACCENTPENCIL_LIC_AVX2_BOUNDARIES(Orientation, Euler)
ACCENTPENCIL_LIC_AVX2_BOUNDARIES(Orientation, RungeKutta2)
ACCENTPENCIL_LIC_AVX2_BOUNDARIES(Orientation, RungeKutta4)
#undef ACCENTPENCIL_LIC_AVX2_BOUNDARIES
#undef ACCENTPENCIL_LIC_AVX2

} // namespace detail
} // namespace core
} // namespace accentpencil
