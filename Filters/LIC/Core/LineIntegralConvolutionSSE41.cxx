// SPDX-License-Identifier: BSD-3-Clause
// The SSE4.1 batch tracer of LineIntegralConvolution, for x86-64 CPUs without AVX2
// (before Haswell, Bulldozer to Steamroller, the Atoms): the 32 half-streamlines of a
// batch as eight groups of four lanes. It is the AVX2 tracer at half the width, step for
// step: a lookup loads each lane's cell rows and transposes them in registers
// (_MM_TRANSPOSE4_PS), and each phase of a step runs for all eight groups before the
// next, so that their chains of dependent lookups are in flight together. SSE has no
// masked store and no gather: a ring column is blended with what it held, and the idle
// test reads its four coverages one by one.
// Only this file is compiled with -msse4.1 (and, like the portable tracer, with
// -ffp-contract=off), and the library picks it at run time. Each float operation is the
// one TraceLICBatchPortable does, in the same order (no FMA; IEEE sqrt and division), so
// all tracers give the same bits: tested.
// Nothing inline from the shared header is called here: an -msse4.1 copy of it could be
// the one the linker keeps for the portable code.
#include "LineIntegralConvolutionTracer.h"

#include <smmintrin.h>

namespace accentpencil
{
namespace core
{
namespace detail
{
namespace
{

/// Four lanes of a FieldStepper: the window's constants as vectors.
struct Window4
{
  template <LICVectorMode Mode, LICBoundary Bound>
  Window4(const FieldStepper<Mode, Bound>& f, int ringPlane)
    : V(f.V)
    , T(f.T)
    , S(_mm_set1_epi32(static_cast<int>(f.S)))
    , OX(_mm_set1_epi32(f.OX))
    , OY(_mm_set1_epi32(f.OY))
    , IMax(_mm_set1_epi32(f.IMax))
    , JMax(_mm_set1_epi32(f.JMax))
    , XMin(_mm_set1_ps(f.XMin))
    , YMin(_mm_set1_ps(f.YMin))
    , XMax(_mm_set1_ps(f.XMax))
    , YMax(_mm_set1_ps(f.YMax))
    , Step(_mm_set1_ps(f.Step))
    , WidthF(_mm_set1_ps(static_cast<float>(f.W)))
    , HeightF(_mm_set1_ps(static_cast<float>(f.H)))
    , InverseWidth(_mm_set1_ps(1.f / static_cast<float>(f.W)))
    , InverseHeight(_mm_set1_ps(1.f / static_cast<float>(f.H)))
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
  __m128i S, OX, OY, IMax, JMax;
  __m128 XMin, YMin, XMax, YMax, Step;
  __m128 WidthF, HeightF, InverseWidth, InverseHeight; ///< for Periodic's wrapping
  bool Normalize;
  bool TextureFinite;
  int Planes;               ///< textures (FieldStepper::Planes)
  std::int64_t PlaneStride; ///< floats from one texture's padded plane to the next
  int RingPlane;            ///< floats from one texture's ring plane to the next
  int RowFloats;            ///< floats per padded vector row
  int Stride;               ///< floats per padded texture row
};

struct Cell4
{
  __m128i Id;
  __m128 Fx, Fy;
};

template <LICBoundary Bound>
inline __m128 Inside(const Window4& w, __m128 x, __m128 y)
{
  if (Bound == LICBoundary::Periodic)
  {
    return _mm_castsi128_ps(_mm_set1_epi32(-1));
  }
  // Ordered comparisons: NaN is outside, as in FieldStepper::Inside.
  const __m128 inx = _mm_and_ps(_mm_cmpge_ps(x, w.XMin), _mm_cmple_ps(x, w.XMax));
  const __m128 iny = _mm_and_ps(_mm_cmpge_ps(y, w.YMin), _mm_cmple_ps(y, w.YMax));
  return _mm_and_ps(inx, iny);
}

/// Wrap(i, n) per lane, in float arithmetic, exact for |i| < 2^22 (RunPass checks): there
/// floor(i * (1 / n)) is the quotient, or one less at a multiple of n, where the remainder
/// comes out as n (the rounding error is below 1 / n).
inline __m128i WrapIndex(__m128i i, __m128 n, __m128 inverse)
{
  const __m128 fi = _mm_cvtepi32_ps(i);
  const __m128 q = _mm_floor_ps(_mm_mul_ps(fi, inverse));
  const __m128 r = _mm_sub_ps(fi, _mm_mul_ps(q, n));
  return _mm_cvttps_epi32(_mm_sub_ps(r, _mm_and_ps(n, _mm_cmpge_ps(r, n))));
}

/// FieldStepper::Locate for the lanes in `valid`; the other lanes get the window's
/// first cell, so that every load stays inside the buffers.
template <LICBoundary Bound>
inline Cell4 Locate(const Window4& w, __m128 x, __m128 y, __m128 valid)
{
  x = _mm_blendv_ps(w.XMin, x, valid);
  y = _mm_blendv_ps(w.YMin, y, valid);
  const __m128i gx = _mm_cvttps_epi32(_mm_floor_ps(x));
  const __m128i gy = _mm_cvttps_epi32(_mm_floor_ps(y));
  Cell4 c;
  __m128i i0, j0;
  if (Bound == LICBoundary::Periodic)
  {
    c.Fx = _mm_sub_ps(x, _mm_cvtepi32_ps(gx));
    c.Fy = _mm_sub_ps(y, _mm_cvtepi32_ps(gy));
    i0 = WrapIndex(_mm_sub_epi32(gx, w.OX), w.WidthF, w.InverseWidth);
    j0 = WrapIndex(_mm_sub_epi32(gy, w.OY), w.HeightF, w.InverseHeight);
  }
  else
  {
    i0 = _mm_min_epi32(_mm_sub_epi32(gx, w.OX), w.IMax);
    j0 = _mm_min_epi32(_mm_sub_epi32(gy, w.OY), w.JMax);
    c.Fx = _mm_sub_ps(x, _mm_cvtepi32_ps(_mm_add_epi32(i0, w.OX)));
    c.Fy = _mm_sub_ps(y, _mm_cvtepi32_ps(_mm_add_epi32(j0, w.OY)));
  }
  c.Id = _mm_add_epi32(_mm_mullo_epi32(j0, w.S), i0);
  return c;
}

inline __m128 Lerp(__m128 a, __m128 b, __m128 t)
{
  return _mm_add_ps(a, _mm_mul_ps(t, _mm_sub_ps(b, a)));
}

/// Four floats per lane, `quad(l)` for lane l, transposed: `out[k]` holds float k of
/// every lane.
template <typename Quad>
inline void TransposeQuads(const Quad& quad, __m128 (&out)[4])
{
  __m128 r0 = quad(0), r1 = quad(1), r2 = quad(2), r3 = quad(3);
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
  out[0] = r0;
  out[1] = r1;
  out[2] = r2;
  out[3] = r3;
}

/// FieldStepper::Texture.
inline __m128 Texture(const Window4& w, const Cell4& c, int k)
{
  const float* T = w.T + k * w.PlaneStride;
  alignas(16) int id[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(id), c.Id);
  // Per lane (t00 t10 t01 t11): two texels of each of the cell's rows. A pair starts at
  // any float, so it is read as 64 unaligned bits (_mm_load_sd would read a double).
  __m128 t[4];
  TransposeQuads(
    [&](int l)
    {
      const float* p = T + id[l];
      return _mm_loadh_pi(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))),
        reinterpret_cast<const __m64*>(p + w.Stride));
    },
    t);
  const __m128 t00 = t[0], t10 = t[1], t01 = t[2], t11 = t[3];
  __m128 a = Lerp(t00, t10, c.Fx), b = Lerp(t01, t11, c.Fx);
  if (w.TextureFinite)
  {
    return Lerp(a, b, c.Fy);
  }
  const __m128 noFx = _mm_cmpeq_ps(c.Fx, _mm_setzero_ps());
  a = _mm_blendv_ps(a, t00, noFx);
  b = _mm_blendv_ps(b, t01, noFx);
  const __m128 noFy = _mm_cmpeq_ps(c.Fy, _mm_setzero_ps());
  return _mm_blendv_ps(Lerp(a, b, c.Fy), a, noFy);
}

/// FieldStepper::Direction: the step (dx, dy) in cell `c`, and the lanes where the
/// vector is not zero.
template <LICVectorMode Mode>
inline __m128 Direction(
  const Window4& w, const Cell4& c, __m128 sign, __m128 rx, __m128 ry, __m128& dx, __m128& dy)
{
  // Interleaved (vx, vy): each row of the cell is four floats, (x0 y0 x1 y1).
  alignas(16) int id[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(id), c.Id);
  __m128 r0[4], r1[4];
  TransposeQuads([&](int l) { return _mm_loadu_ps(w.V + 2 * id[l]); }, r0);
  TransposeQuads([&](int l) { return _mm_loadu_ps(w.V + 2 * id[l] + w.RowFloats); }, r1);
  __m128 x00 = r0[0], y00 = r0[1], x10 = r0[2], y10 = r0[3];
  __m128 x01 = r1[0], y01 = r1[1], x11 = r1[2], y11 = r1[3];
  if (Mode == LICVectorMode::Orientation)
  {
    const __m128 signBit = _mm_set1_ps(-0.f);
    auto align = [&](__m128& cx, __m128& cy)
    {
      const __m128 dot = _mm_add_ps(_mm_mul_ps(cx, rx), _mm_mul_ps(cy, ry));
      const __m128 flip = _mm_and_ps(_mm_cmplt_ps(dot, _mm_setzero_ps()), signBit);
      cx = _mm_xor_ps(cx, flip);
      cy = _mm_xor_ps(cy, flip);
    };
    align(x00, y00);
    align(x10, y10);
    align(x01, y01);
    align(x11, y11);
  }
  // Vertically, then horizontally: the order of the SSE2 lookup.
  const __m128 lx = Lerp(x00, x01, c.Fy), ly = Lerp(y00, y01, c.Fy);
  const __m128 rxv = Lerp(x10, x11, c.Fy), ryv = Lerp(y10, y11, c.Fy);
  __m128 vx = Lerp(lx, rxv, c.Fx), vy = Lerp(ly, ryv, c.Fx);
  if (Mode == LICVectorMode::Velocity)
  {
    vx = _mm_mul_ps(vx, sign);
    vy = _mm_mul_ps(vy, sign);
  }
  const __m128 len2 = _mm_add_ps(_mm_mul_ps(vx, vx), _mm_mul_ps(vy, vy));
  const __m128 nonZero = _mm_cmpgt_ps(len2, _mm_set1_ps(1e-20f));
  const __m128 divided = _mm_div_ps(w.Step, _mm_sqrt_ps(len2));
  const __m128 scale =
    w.Normalize ? divided : _mm_blendv_ps(w.Step, divided, _mm_cmpgt_ps(len2, _mm_set1_ps(1.f)));
  dx = _mm_mul_ps(vx, scale);
  dy = _mm_mul_ps(vy, scale);
  return nonZero;
}

/// Four lanes of a batch and their state.
struct Group4
{
  __m128 X, Y, RX, RY, Sign, Alive, Stopped;
  __m128 BoxX0, BoxX1, BoxY0, BoxY1;
  __m128i Steps, MaxSteps;
  __m128i PixelX0, PixelY0, PixelW, PixelH, PixelSink;
  Cell4 C;
  __m128i Idle, CoverageOffset, IdleLimit; ///< see LICTraceBatch::IdleLimit
};

/// A direction lookup at x + f * k for the lanes of `g` where `ok` still holds and the
/// point is inside; `ok` loses the others.
template <LICVectorMode Mode, LICBoundary Bound>
inline void Lookup(const Window4& w, const Group4& g, __m128 f, __m128 kx, __m128 ky, __m128& ok,
  __m128& outx, __m128& outy)
{
  const __m128 mx = _mm_add_ps(g.X, _mm_mul_ps(f, kx));
  const __m128 my = _mm_add_ps(g.Y, _mm_mul_ps(f, ky));
  ok = _mm_and_ps(ok, Inside<Bound>(w, mx, my));
  const Cell4 c = Locate<Bound>(w, mx, my, ok);
  ok = _mm_and_ps(ok, Direction<Mode>(w, c, g.Sign, kx, ky, outx, outy));
}

/// Where a group records its samples: its columns of one ring row (LICTraceBatch).
struct RingRow4
{
  float* Tex;
  int* Pixel; ///< PackPixels(nearest, crossed)
  float* Distance;
  float* CrossedDistance;
};

inline RingRow4 Columns(const LICTraceBatch& b, int row, int first)
{
  const int at = row * LICTraceBatch::Lanes + first;
  return { b.Tex + at, b.Pixel + at, b.Distance + at, b.CrossedDistance + at };
}

inline RingRow4 Group(const RingRow4& r, int i)
{
  return { r.Tex + 4 * i, r.Pixel + 4 * i, r.Distance + 4 * i, r.CrossedDistance + 4 * i };
}

/// A masked store: the lanes in `mask` get `v`, the others keep what they held (another
/// sample of theirs may be there, from an earlier turn of the ring).
inline void StoreLanes(float* p, __m128i mask, __m128 v)
{
  _mm_storeu_ps(p, _mm_blendv_ps(_mm_loadu_ps(p), v, _mm_castsi128_ps(mask)));
}
inline void StoreLanes(int* p, __m128i mask, __m128i v)
{
  __m128i* q = reinterpret_cast<__m128i*>(p);
  _mm_storeu_si128(q, _mm_blendv_epi8(_mm_loadu_si128(q), v, mask));
}

/// PackPixels, lane by lane.
inline __m128i PackPixels(__m128i nearest, __m128i crossed)
{
  return _mm_or_si128(_mm_slli_epi32(crossed, 16), _mm_and_si128(nearest, _mm_set1_epi32(0xFFFF)));
}

/// The nearest pixel centre, floor(x + 0.5).
inline __m128i NearestCentre(__m128 x)
{
  return _mm_cvttps_epi32(_mm_floor_ps(_mm_add_ps(x, _mm_set1_ps(0.5f))));
}

inline __m128 Abs(__m128 x)
{
  return _mm_andnot_ps(_mm_set1_ps(-0.f), x);
}

/// The index in the lanes' blocks of a pixel at global (gi, gj), or the sink, and whether
/// it is inside (NearestPixel's last part; the compares against -1 and the size are the
/// unsigned range check).
template <LICBoundary Bound>
inline __m128i BlockIndex(
  const Window4& w, const Group4& g, __m128i gi, __m128i gj, __m128i& inside)
{
  if (Bound == LICBoundary::Periodic)
  {
    gi = _mm_add_epi32(WrapIndex(_mm_sub_epi32(gi, w.OX), w.WidthF, w.InverseWidth), w.OX);
    gj = _mm_add_epi32(WrapIndex(_mm_sub_epi32(gj, w.OY), w.HeightF, w.InverseHeight), w.OY);
  }
  const __m128i ti = _mm_sub_epi32(gi, g.PixelX0), tj = _mm_sub_epi32(gj, g.PixelY0);
  const __m128i none = _mm_set1_epi32(-1);
  inside = _mm_and_si128(_mm_and_si128(_mm_cmpgt_epi32(ti, none), _mm_cmpgt_epi32(g.PixelW, ti)),
    _mm_and_si128(_mm_cmpgt_epi32(tj, none), _mm_cmpgt_epi32(g.PixelH, tj)));
  const __m128i q = _mm_add_epi32(_mm_mullo_epi32(tj, g.PixelW), ti);
  return _mm_blendv_epi8(g.PixelSink, q, inside);
}

/// CrossedPixel for steps from (x0, y0) to (x, y), whose nearest centres are (gi, gj).
template <LICBoundary Bound>
inline __m128i Crossed(const Window4& w, const Group4& g, __m128 x0, __m128 y0, __m128 x, __m128 y,
  __m128i gi, __m128i gj, __m128& d)
{
  const __m128i gi0 = NearestCentre(x0), gj0 = NearestCentre(y0);
  const __m128i sx = _mm_sub_epi32(gi, gi0), sy = _mm_sub_epi32(gj, gj0);
  const __m128i zero = _mm_setzero_si128(), one = _mm_set1_epi32(1);
  const __m128 halfPixel = _mm_set1_ps(0.5f), minusHalf = _mm_set1_ps(-0.5f);
  const __m128 hx =
    _mm_blendv_ps(minusHalf, halfPixel, _mm_castsi128_ps(_mm_cmpgt_epi32(sx, zero)));
  const __m128 hy =
    _mm_blendv_ps(minusHalf, halfPixel, _mm_castsi128_ps(_mm_cmpgt_epi32(sy, zero)));
  const __m128 ax = Abs(_mm_sub_ps(_mm_add_ps(_mm_cvtepi32_ps(gi0), hx), x0));
  const __m128 ay = Abs(_mm_sub_ps(_mm_add_ps(_mm_cvtepi32_ps(gj0), hy), y0));
  const __m128 meetColumn = _mm_mul_ps(ax, Abs(_mm_sub_ps(y, y0)));
  const __m128 meetRow = _mm_mul_ps(ay, Abs(_mm_sub_ps(x, x0)));
  // _mm_cmpneq_ps is the unordered compare: NaN counts as different, as `!=` does.
  const __m128i diagonal = _mm_and_si128(
    _mm_and_si128(_mm_cmpeq_epi32(_mm_abs_epi32(sx), one), _mm_cmpeq_epi32(_mm_abs_epi32(sy), one)),
    _mm_castps_si128(_mm_cmpneq_ps(meetColumn, meetRow)));
  const __m128i columnFirst = _mm_castps_si128(_mm_cmplt_ps(meetColumn, meetRow));
  const __m128i ci = _mm_blendv_epi8(gi0, gi, columnFirst);
  const __m128i cj = _mm_blendv_epi8(gj, gj0, columnFirst);
  const __m128 cx = _mm_cvtepi32_ps(ci), cy = _mm_cvtepi32_ps(cj);
  const __m128 ex = _mm_sub_ps(x, cx), ey = _mm_sub_ps(y, cy);
  const __m128 sx0 = _mm_sub_ps(x0, cx), sy0 = _mm_sub_ps(y0, cy);
  const __m128 dEnd = _mm_add_ps(_mm_mul_ps(ex, ex), _mm_mul_ps(ey, ey));
  const __m128 dStart = _mm_add_ps(_mm_mul_ps(sx0, sx0), _mm_mul_ps(sy0, sy0));
  const __m128 fromStart = _mm_cmplt_ps(dStart, dEnd);
  d = _mm_blendv_ps(dEnd, dStart, fromStart);
  __m128i inside;
  const __m128i q = BlockIndex<Bound>(w, g, ci, cj, inside);
  const __m128i code = _mm_xor_si128(q, _mm_castps_si128(fromStart)); // ~q where set
  return _mm_blendv_epi8(g.PixelSink, code, _mm_and_si128(diagonal, inside));
}

/// The end of FieldStepper::Advance for the lanes of `g`: those where `ok` holds and the
/// step (dx, dy) stays in their box move and record their new position and texture sample
/// (and with recordPixels the pixels) in the ring row `ring`.
template <LICBoundary Bound>
inline void Move(const Window4& w, Group4& g, __m128 ok, __m128 dx, __m128 dy, bool recordPixels,
  const float* coverage, const RingRow4& ring)
{
  const __m128 x0 = g.X, y0 = g.Y;
  const __m128 nx = _mm_add_ps(g.X, dx), ny = _mm_add_ps(g.Y, dy);
  ok = _mm_and_ps(ok, Inside<Bound>(w, nx, ny));
  // A lane that was alive and failed a lookup or left the window stopped for real.
  g.Stopped = _mm_or_ps(g.Stopped, _mm_andnot_ps(ok, g.Alive));
  const __m128 outOfBox = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(nx, g.BoxX0), _mm_cmpgt_ps(nx, g.BoxX1)),
    _mm_or_ps(_mm_cmplt_ps(ny, g.BoxY0), _mm_cmpgt_ps(ny, g.BoxY1)));
  const __m128 go = _mm_andnot_ps(outOfBox, ok);
  const __m128i goi = _mm_castps_si128(go);
  if (_mm_movemask_ps(go) == 0)
  {
    // No lane moves: nothing to record, and Alive goes as in the general case.
    g.Alive = go;
    return;
  }
  g.X = _mm_blendv_ps(g.X, nx, go);
  g.Y = _mm_blendv_ps(g.Y, ny, go);
  g.RX = _mm_blendv_ps(g.RX, dx, go);
  g.RY = _mm_blendv_ps(g.RY, dy, go);
  g.C = Locate<Bound>(w, g.X, g.Y, go);
  g.Steps = _mm_sub_epi32(g.Steps, goi); // a true lane is -1
  g.Alive = _mm_and_ps(go, _mm_castsi128_ps(_mm_cmpgt_epi32(g.MaxSteps, g.Steps)));
  for (int k = 0; k < w.Planes; ++k)
  {
    StoreLanes(ring.Tex + k * w.RingPlane, goi, Texture(w, g.C, k));
  }
  if (recordPixels)
  {
    const __m128i gi = NearestCentre(g.X), gj = NearestCentre(g.Y);
    const __m128 ex = _mm_sub_ps(g.X, _mm_cvtepi32_ps(gi));
    const __m128 ey = _mm_sub_ps(g.Y, _mm_cvtepi32_ps(gj));
    const __m128 d = _mm_add_ps(_mm_mul_ps(ex, ex), _mm_mul_ps(ey, ey));
    __m128 crossedDistance;
    const __m128i crossed = Crossed<Bound>(w, g, x0, y0, g.X, g.Y, gi, gj, crossedDistance);
    StoreLanes(ring.CrossedDistance, goi, crossedDistance);
    __m128i inside;
    const __m128i q = BlockIndex<Bound>(w, g, gi, gj, inside);
    StoreLanes(ring.Pixel, goi, PackPixels(q, crossed));
    StoreLanes(ring.Distance, goi, d);
    if (coverage)
    {
      // A sample is useful if it is nearer its pixel than that pixel's best so far.
      const __m128i in = _mm_and_si128(goi, inside);
      alignas(16) int at[4], lanes[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(at), _mm_add_epi32(g.CoverageOffset, q));
      _mm_store_si128(reinterpret_cast<__m128i*>(lanes), in);
      alignas(16) float best[4];
      for (int l = 0; l < 4; ++l)
      {
        best[l] = lanes[l] ? coverage[at[l]] : 0.f;
      }
      const __m128i useful =
        _mm_castps_si128(_mm_and_ps(_mm_castsi128_ps(in), _mm_cmplt_ps(d, _mm_load_ps(best))));
      g.Idle = _mm_sub_epi32(g.Idle, goi); // a true lane is -1
      g.Idle = _mm_andnot_si128(useful, g.Idle);
      // Ended: moved, and Idle >= IdleLimit, i.e. not IdleLimit > Idle.
      const __m128i ended = _mm_andnot_si128(_mm_cmpgt_epi32(g.IdleLimit, g.Idle), goi);
      g.Alive = _mm_andnot_ps(_mm_castsi128_ps(ended), g.Alive);
    }
  }
}

/// FieldStepper::Advance for the live lanes of G groups, each phase for every group before
/// the next, so that their chains of dependent lookups are in flight together; group i
/// records in Group(ring, i).
template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator, int G>
inline void Advance(
  const Window4& w, Group4* g, bool recordPixels, const float* coverage, const RingRow4& ring)
{
  __m128 k1x[G], k1y[G], dx[G], dy[G], ok[G];
  for (int i = 0; i < G; ++i)
  {
    ok[i] = _mm_and_ps(
      g[i].Alive, Direction<Mode>(w, g[i].C, g[i].Sign, g[i].RX, g[i].RY, k1x[i], k1y[i]));
    dx[i] = k1x[i];
    dy[i] = k1y[i];
  }
  if (Integrator == LICIntegrator::RungeKutta2)
  {
    const __m128 half = _mm_set1_ps(0.5f);
    for (int i = 0; i < G; ++i)
    {
      Lookup<Mode, Bound>(w, g[i], half, k1x[i], k1y[i], ok[i], dx[i], dy[i]);
    }
  }
  else if (Integrator == LICIntegrator::RungeKutta4)
  {
    const __m128 half = _mm_set1_ps(0.5f);
    __m128 k2x[G], k2y[G], k3x[G], k3y[G], k4x[G], k4y[G];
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
      Lookup<Mode, Bound>(w, g[i], _mm_set1_ps(1.f), k3x[i], k3y[i], ok[i], k4x[i], k4y[i]);
    }
    const __m128 two = _mm_set1_ps(2.f), six = _mm_set1_ps(6.f);
    for (int i = 0; i < G; ++i)
    {
      dx[i] = _mm_div_ps(
        _mm_add_ps(_mm_add_ps(k1x[i], _mm_mul_ps(two, _mm_add_ps(k2x[i], k3x[i]))), k4x[i]), six);
      dy[i] = _mm_div_ps(
        _mm_add_ps(_mm_add_ps(k1y[i], _mm_mul_ps(two, _mm_add_ps(k2y[i], k3y[i]))), k4y[i]), six);
    }
  }
  for (int i = 0; i < G; ++i)
  {
    Move<Bound>(w, g[i], ok[i], dx[i], dy[i], recordPixels, coverage, Group(ring, i));
  }
}

template <LICBoundary Bound>
Group4 Load(const LICTraceBatch& b, const Window4& w, int first)
{
  auto loadInts = [&](const int* p) { return _mm_load_si128(reinterpret_cast<const __m128i*>(p)); };
  Group4 g;
  g.X = _mm_load_ps(b.X + first);
  g.Y = _mm_load_ps(b.Y + first);
  g.RX = _mm_load_ps(b.RX + first);
  g.RY = _mm_load_ps(b.RY + first);
  g.Sign = _mm_load_ps(b.Sign + first);
  g.BoxX0 = _mm_load_ps(b.BoxX0 + first);
  g.BoxX1 = _mm_load_ps(b.BoxX1 + first);
  g.BoxY0 = _mm_load_ps(b.BoxY0 + first);
  g.BoxY1 = _mm_load_ps(b.BoxY1 + first);
  g.Steps = loadInts(b.Steps + first);
  g.Idle = loadInts(b.Idle + first);
  g.CoverageOffset = loadInts(b.CoverageOffset + first);
  g.IdleLimit = _mm_set1_epi32(b.IdleLimit);
  g.MaxSteps = _mm_set1_epi32(b.MaxSteps);
  g.PixelX0 = loadInts(b.PixelX0 + first);
  g.PixelY0 = loadInts(b.PixelY0 + first);
  g.PixelW = loadInts(b.PixelW + first);
  g.PixelH = loadInts(b.PixelH + first);
  g.PixelSink = _mm_mullo_epi32(g.PixelW, g.PixelH);
  // Lane l's bit of Alive, as a lane mask.
  const __m128i bits = _mm_setr_epi32(1, 2, 4, 8);
  const __m128i alive =
    _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(static_cast<int>(b.Alive >> first)), bits), bits);
  g.Alive = _mm_castsi128_ps(_mm_and_si128(alive, _mm_cmpgt_epi32(g.MaxSteps, g.Steps)));
  g.Stopped = _mm_setzero_ps();
  g.C = Locate<Bound>(w, g.X, g.Y, g.Alive);
  return g;
}

void Store(const Group4& g, LICTraceBatch& b, int first)
{
  _mm_store_ps(b.X + first, g.X);
  _mm_store_ps(b.Y + first, g.Y);
  _mm_store_ps(b.RX + first, g.RX);
  _mm_store_ps(b.RY + first, g.RY);
  _mm_store_si128(reinterpret_cast<__m128i*>(b.Steps + first), g.Steps);
  _mm_store_si128(reinterpret_cast<__m128i*>(b.Idle + first), g.Idle);
  const auto alive = static_cast<std::uint32_t>(_mm_movemask_ps(g.Alive));
  const auto stopped = static_cast<std::uint32_t>(_mm_movemask_ps(g.Stopped));
  b.Alive = (b.Alive & ~(std::uint32_t{ 0xF } << first)) | alive << first;
  b.Stopped |= stopped << first;
}

} // namespace

template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
void TraceLICBatchSSE41(const FieldStepper<Mode, Bound>& f, LICTraceBatch& b)
{
  static_assert(LICTraceBatch::Lanes == 32, "eight groups of four lanes");
  constexpr int Groups = 8;
  if (b.MaxSteps <= 0)
  {
    return;
  }
  const Window4 w(f, b.MaxSteps * LICTraceBatch::Lanes);
  const float* coverage = b.RecordPixels && b.IdleLimit > 0 ? b.Coverage : nullptr;
  Group4 g[Groups];
  for (int i = 0; i < Groups; ++i)
  {
    g[i] = Load<Bound>(b, w, 4 * i);
  }
  // A table, not __builtin_popcount: -msse4.1 does not imply POPCNT, and without it the
  // count is a library call.
  static constexpr int lanesIn[16] = { 0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4 };
  auto alive = [&]
  {
    int n = 0;
    for (int i = 0; i < Groups; ++i)
    {
      n += lanesIn[_mm_movemask_ps(g[i].Alive)];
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
      live |= (_mm_movemask_ps(g[i].Alive) != 0) << i;
    }
    if ((live & 0xF0) == 0 || (live & 0x0F) == 0)
    {
      const int k = (live & 0x0F) == 0 ? 4 : 0;
      Advance<Mode, Bound, Integrator, Groups / 2>(
        w, g + k, b.RecordPixels, coverage, Columns(b, row, 4 * k));
    }
    else
    {
      Advance<Mode, Bound, Integrator, Groups>(w, g, b.RecordPixels, coverage, Columns(b, row, 0));
    }
  }
  for (int i = 0; i < Groups; ++i)
  {
    Store(g[i], b, 4 * i);
  }
}

#define ACCENTPENCIL_LIC_SSE41(mode, boundary, integrator)                                         \
  template void                                                                                    \
  TraceLICBatchSSE41<LICVectorMode::mode, LICBoundary::boundary, LICIntegrator::integrator>(       \
    const FieldStepper<LICVectorMode::mode, LICBoundary::boundary>&, LICTraceBatch&);
#define ACCENTPENCIL_LIC_SSE41_BOUNDARIES(mode, integrator)                                        \
  ACCENTPENCIL_LIC_SSE41(mode, Stop, integrator)                                                   \
  ACCENTPENCIL_LIC_SSE41(mode, Periodic, integrator)
ACCENTPENCIL_LIC_SSE41_BOUNDARIES(Velocity, Euler)
ACCENTPENCIL_LIC_SSE41_BOUNDARIES(Velocity, RungeKutta2)
ACCENTPENCIL_LIC_SSE41_BOUNDARIES(Velocity, RungeKutta4)
ACCENTPENCIL_LIC_SSE41_BOUNDARIES(Orientation, Euler)
ACCENTPENCIL_LIC_SSE41_BOUNDARIES(Orientation, RungeKutta2)
ACCENTPENCIL_LIC_SSE41_BOUNDARIES(Orientation, RungeKutta4)
#undef ACCENTPENCIL_LIC_SSE41_BOUNDARIES
#undef ACCENTPENCIL_LIC_SSE41

} // namespace detail
} // namespace core
} // namespace accentpencil
