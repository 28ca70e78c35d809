// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LineIntegralConvolutionVectorTracer.h
 * @brief Internal to LineIntegralConvolution: the batch tracer of the SSE4.1 and AVX2
 * files, written once for any vector width.
 *
 * Not installed, and included only by LineIntegralConvolutionSSE41.cxx and
 * LineIntegralConvolutionAVX2.cxx, each compiled for its instruction set. Everything here
 * has internal linkage, so that no copy built for one instruction set can be the one the
 * linker keeps for another; nothing inline with external linkage from
 * LineIntegralConvolutionTracer.h is called, for the same reason.
 *
 * The 32 half-streamlines of a batch are 32 / V::Width groups of V::Width lanes. A lookup
 * loads each lane's cell rows (four floats of a vector row, two texels of a texture row)
 * and transposes them in registers: no gathers, which cost several cycles per element on
 * many CPUs. Each phase of a step (the first direction, each further lookup, the move and
 * the samples) runs for every group before the next, so that their chains of dependent
 * lookups are in flight together. Each float operation is the one TraceLICBatchPortable
 * does, in the same order (no FMA; IEEE sqrt and division), so all tracers give the same
 * bits: tested.
 *
 * `V` names the instruction set's vectors and operations (see SSE41Vectors and
 * AVX2Vectors): F, a vector of V::Width floats, whose comparisons give lane masks (all
 * bits set or none); I, as many ints; and Set, Add, Sub, Mul, Div, Sqrt, Floor, And, Or,
 * Xor, AndNot (~a & b), Blend (mask ? b : a), the ordered comparisons GE, LE, LT, GT, EQ
 * and the unordered NE, Load and Store (aligned), Mask (one bit per lane), Count (lanes
 * in a Mask), ToFloat, Truncate, AsInt and AsFloat (the bits), MulLow, Min, Abs,
 * ShiftLeft16, TransposeQuads, StoreLanes (a masked store) and GatherOr0 (a masked
 * gather, 0 elsewhere), with int overloads where both exist.
 */
#ifndef accentpencil_core_LineIntegralConvolutionVectorTracer_h
#define accentpencil_core_LineIntegralConvolutionVectorTracer_h

#include "LineIntegralConvolutionTracer.h"

#include <emmintrin.h>

namespace accentpencil
{
namespace core
{
namespace detail
{
namespace
{

template <class V>
struct VectorCell
{
  typename V::I Id;
  typename V::F Fx, Fy;
};

/// Lane masks of every lane and of none.
template <class V>
inline typename V::F AllLanes()
{
  return V::AsFloat(V::Set(-1));
}

template <class V, LICBoundary Bound>
inline typename V::F Inside(const VectorWindow<V>& w, typename V::F x, typename V::F y)
{
  if (Bound == LICBoundary::Periodic)
  {
    return AllLanes<V>();
  }
  // Ordered comparisons: NaN is outside, as in FieldStepper::Inside.
  return V::And(
    V::And(V::GE(x, w.XMin), V::LE(x, w.XMax)), V::And(V::GE(y, w.YMin), V::LE(y, w.YMax)));
}

/// Wrap(i, n) per lane, in float arithmetic, exact for |i| < 2^22 (RunPass checks): there
/// floor(i * (1 / n)) is the quotient, or one less at a multiple of n, where the remainder
/// comes out as n (the rounding error is below 1 / n).
template <class V>
inline typename V::I WrapIndex(typename V::I i, typename V::F n, typename V::F inverse)
{
  const typename V::F fi = V::ToFloat(i);
  const typename V::F q = V::Floor(V::Mul(fi, inverse));
  const typename V::F r = V::Sub(fi, V::Mul(q, n));
  return V::Truncate(V::Sub(r, V::And(n, V::GE(r, n))));
}

/// FieldStepper::Locate for the lanes in `valid`; the other lanes get the window's
/// first cell, so that every load stays inside the buffers.
template <class V, LICBoundary Bound>
inline VectorCell<V> Locate(
  const VectorWindow<V>& w, typename V::F x, typename V::F y, typename V::F valid)
{
  using I = typename V::I;
  x = V::Blend(w.XMin, x, valid);
  y = V::Blend(w.YMin, y, valid);
  const I gx = V::Truncate(V::Floor(x));
  const I gy = V::Truncate(V::Floor(y));
  VectorCell<V> c;
  I i0, j0;
  if (Bound == LICBoundary::Periodic)
  {
    c.Fx = V::Sub(x, V::ToFloat(gx));
    c.Fy = V::Sub(y, V::ToFloat(gy));
    i0 = WrapIndex<V>(V::Sub(gx, w.OX), w.WidthF, w.InverseWidth);
    j0 = WrapIndex<V>(V::Sub(gy, w.OY), w.HeightF, w.InverseHeight);
  }
  else
  {
    i0 = V::Min(V::Sub(gx, w.OX), w.IMax);
    j0 = V::Min(V::Sub(gy, w.OY), w.JMax);
    c.Fx = V::Sub(x, V::ToFloat(V::Add(i0, w.OX)));
    c.Fy = V::Sub(y, V::ToFloat(V::Add(j0, w.OY)));
  }
  c.Id = V::Add(V::MulLow(j0, w.S), i0);
  return c;
}

template <class V>
inline typename V::F Lerp(typename V::F a, typename V::F b, typename V::F t)
{
  return V::Add(a, V::Mul(t, V::Sub(b, a)));
}

/// FieldStepper::Texture.
template <class V>
inline typename V::F Texture(const VectorWindow<V>& w, const VectorCell<V>& c, int k)
{
  using F = typename V::F;
  const float* T = w.Texels + k * w.PlaneStride;
  alignas(64) int id[V::Width];
  V::Store(id, c.Id);
  // Per lane (t00 t10 t01 t11): two texels of each of the cell's rows. A pair starts at
  // any float, so it is read as 64 unaligned bits (_mm_load_sd would read a double).
  F t[4];
  V::TransposeQuads(
    [&](int l)
    {
      const float* p = T + id[l];
      return _mm_loadh_pi(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))),
        reinterpret_cast<const __m64*>(p + w.Stride));
    },
    t);
  const F t00 = t[0], t10 = t[1], t01 = t[2], t11 = t[3];
  F a = Lerp<V>(t00, t10, c.Fx), b = Lerp<V>(t01, t11, c.Fx);
  if (w.TextureFinite)
  {
    return Lerp<V>(a, b, c.Fy);
  }
  const F noFx = V::EQ(c.Fx, V::Set(0.f));
  a = V::Blend(a, t00, noFx);
  b = V::Blend(b, t01, noFx);
  const F noFy = V::EQ(c.Fy, V::Set(0.f));
  return V::Blend(Lerp<V>(a, b, c.Fy), a, noFy);
}

/// FieldStepper::Direction: the step (dx, dy) in cell `c`, and the lanes where the
/// vector is not zero.
template <class V, LICVectorMode Mode>
inline typename V::F Direction(const VectorWindow<V>& w, const VectorCell<V>& c, typename V::F sign,
  typename V::F rx, typename V::F ry, typename V::F& dx, typename V::F& dy)
{
  using F = typename V::F;
  // Interleaved (vx, vy): each row of the cell is four floats, (x0 y0 x1 y1).
  alignas(64) int id[V::Width];
  V::Store(id, c.Id);
  F r0[4], r1[4];
  V::TransposeQuads([&](int l) { return _mm_loadu_ps(w.Vectors + 2 * id[l]); }, r0);
  V::TransposeQuads([&](int l) { return _mm_loadu_ps(w.Vectors + 2 * id[l] + w.RowFloats); }, r1);
  F x00 = r0[0], y00 = r0[1], x10 = r0[2], y10 = r0[3];
  F x01 = r1[0], y01 = r1[1], x11 = r1[2], y11 = r1[3];
  if (Mode == LICVectorMode::Orientation)
  {
    const F signBit = V::Set(-0.f);
    auto align = [&](F& cx, F& cy)
    {
      const F dot = V::Add(V::Mul(cx, rx), V::Mul(cy, ry));
      const F flip = V::And(V::LT(dot, V::Set(0.f)), signBit);
      cx = V::Xor(cx, flip);
      cy = V::Xor(cy, flip);
    };
    align(x00, y00);
    align(x10, y10);
    align(x01, y01);
    align(x11, y11);
  }
  // Vertically, then horizontally: the order of the SSE2 lookup.
  const F lx = Lerp<V>(x00, x01, c.Fy), ly = Lerp<V>(y00, y01, c.Fy);
  const F rxv = Lerp<V>(x10, x11, c.Fy), ryv = Lerp<V>(y10, y11, c.Fy);
  F vx = Lerp<V>(lx, rxv, c.Fx), vy = Lerp<V>(ly, ryv, c.Fx);
  if (Mode == LICVectorMode::Velocity)
  {
    vx = V::Mul(vx, sign);
    vy = V::Mul(vy, sign);
  }
  const F len2 = V::Add(V::Mul(vx, vx), V::Mul(vy, vy));
  const F nonZero = V::GT(len2, V::Set(1e-20f));
  const F divided = V::Div(w.Step, V::Sqrt(len2));
  const F scale = w.Normalize ? divided : V::Blend(w.Step, divided, V::GT(len2, V::Set(1.f)));
  dx = V::Mul(vx, scale);
  dy = V::Mul(vy, scale);
  return nonZero;
}

/// V::Width lanes of a batch and their state.
template <class V>
struct VectorGroup
{
  using F = typename V::F;
  using I = typename V::I;
  F X, Y, RX, RY, Sign, Alive, Stopped;
  F BoxX0, BoxX1, BoxY0, BoxY1;
  I Steps, MaxSteps;
  I PixelX0, PixelY0, PixelW, PixelH, PixelSink;
  VectorCell<V> C;
  I Idle, CoverageOffset, IdleLimit; ///< see LICTraceBatch::IdleLimit
};

/// A direction lookup at x + f * k for the lanes of `g` where `ok` still holds and the
/// point is inside; `ok` loses the others.
template <class V, LICVectorMode Mode, LICBoundary Bound>
inline void Lookup(const VectorWindow<V>& w, const VectorGroup<V>& g, typename V::F f,
  typename V::F kx, typename V::F ky, typename V::F& ok, typename V::F& outx, typename V::F& outy)
{
  const typename V::F mx = V::Add(g.X, V::Mul(f, kx));
  const typename V::F my = V::Add(g.Y, V::Mul(f, ky));
  ok = V::And(ok, Inside<V, Bound>(w, mx, my));
  const VectorCell<V> c = Locate<V, Bound>(w, mx, my, ok);
  ok = V::And(ok, Direction<V, Mode>(w, c, g.Sign, kx, ky, outx, outy));
}

/// PackPixels, lane by lane.
template <class V>
inline typename V::I PackPixels(typename V::I nearest, typename V::I crossed)
{
  return V::Or(V::ShiftLeft16(crossed), V::And(nearest, V::Set(0xFFFF)));
}

/// The nearest pixel centre, floor(x + 0.5).
template <class V>
inline typename V::I NearestCentre(typename V::F x)
{
  return V::Truncate(V::Floor(V::Add(x, V::Set(0.5f))));
}

/// The index in the lanes' blocks of a pixel at global (gi, gj), or the sink, and whether
/// it is inside (NearestPixel's last part; the compares against -1 and the size are the
/// unsigned range check).
template <class V, LICBoundary Bound>
inline typename V::I BlockIndex(const VectorWindow<V>& w, const VectorGroup<V>& g, typename V::I gi,
  typename V::I gj, typename V::I& inside)
{
  using I = typename V::I;
  if (Bound == LICBoundary::Periodic)
  {
    gi = V::Add(WrapIndex<V>(V::Sub(gi, w.OX), w.WidthF, w.InverseWidth), w.OX);
    gj = V::Add(WrapIndex<V>(V::Sub(gj, w.OY), w.HeightF, w.InverseHeight), w.OY);
  }
  const I ti = V::Sub(gi, g.PixelX0), tj = V::Sub(gj, g.PixelY0);
  const I none = V::Set(-1);
  inside = V::And(
    V::And(V::GT(ti, none), V::GT(g.PixelW, ti)), V::And(V::GT(tj, none), V::GT(g.PixelH, tj)));
  const I q = V::Add(V::MulLow(tj, g.PixelW), ti);
  return V::Blend(g.PixelSink, q, inside);
}

/// CrossedPixel for steps from (x0, y0) to (x, y), whose nearest centres are (gi, gj).
template <class V, LICBoundary Bound>
inline typename V::I Crossed(const VectorWindow<V>& w, const VectorGroup<V>& g, typename V::F x0,
  typename V::F y0, typename V::F x, typename V::F y, typename V::I gi, typename V::I gj,
  typename V::F& d)
{
  using F = typename V::F;
  using I = typename V::I;
  const I gi0 = NearestCentre<V>(x0), gj0 = NearestCentre<V>(y0);
  const I sx = V::Sub(gi, gi0), sy = V::Sub(gj, gj0);
  const I zero = V::Set(0), one = V::Set(1);
  const F halfPixel = V::Set(0.5f), minusHalf = V::Set(-0.5f);
  const F hx = V::Blend(minusHalf, halfPixel, V::AsFloat(V::GT(sx, zero)));
  const F hy = V::Blend(minusHalf, halfPixel, V::AsFloat(V::GT(sy, zero)));
  const F ax = V::Abs(V::Sub(V::Add(V::ToFloat(gi0), hx), x0));
  const F ay = V::Abs(V::Sub(V::Add(V::ToFloat(gj0), hy), y0));
  const F meetColumn = V::Mul(ax, V::Abs(V::Sub(y, y0)));
  const F meetRow = V::Mul(ay, V::Abs(V::Sub(x, x0)));
  // NE is unordered: NaN counts as different, as `!=` does.
  const I diagonal = V::And(
    V::And(V::EQ(V::Abs(sx), one), V::EQ(V::Abs(sy), one)), V::AsInt(V::NE(meetColumn, meetRow)));
  const I columnFirst = V::AsInt(V::LT(meetColumn, meetRow));
  const I ci = V::Blend(gi0, gi, columnFirst);
  const I cj = V::Blend(gj, gj0, columnFirst);
  const F cx = V::ToFloat(ci), cy = V::ToFloat(cj);
  const F ex = V::Sub(x, cx), ey = V::Sub(y, cy);
  const F sx0 = V::Sub(x0, cx), sy0 = V::Sub(y0, cy);
  const F dEnd = V::Add(V::Mul(ex, ex), V::Mul(ey, ey));
  const F dStart = V::Add(V::Mul(sx0, sx0), V::Mul(sy0, sy0));
  const F fromStart = V::LT(dStart, dEnd);
  d = V::Blend(dEnd, dStart, fromStart);
  I inside;
  const I q = BlockIndex<V, Bound>(w, g, ci, cj, inside);
  const I code = V::Xor(q, V::AsInt(fromStart)); // ~q where set
  return V::Blend(g.PixelSink, code, V::And(diagonal, inside));
}

/// The end of FieldStepper::Advance for the lanes of `g`: those where `ok` holds and the
/// step (dx, dy) stays in their box move and record their new position and texture sample
/// (and with recordPixels the pixels) in the ring columns `ring`.
template <class V, LICBoundary Bound>
inline void Move(const VectorWindow<V>& w, VectorGroup<V>& g, typename V::F ok, typename V::F dx,
  typename V::F dy, bool recordPixels, const float* coverage, const RingColumns& ring)
{
  using F = typename V::F;
  using I = typename V::I;
  const F x0 = g.X, y0 = g.Y;
  const F nx = V::Add(g.X, dx), ny = V::Add(g.Y, dy);
  ok = V::And(ok, Inside<V, Bound>(w, nx, ny));
  // A lane that was alive and failed a lookup or left the window stopped for real.
  g.Stopped = V::Or(g.Stopped, V::AndNot(ok, g.Alive));
  const F outOfBox = V::Or(
    V::Or(V::LT(nx, g.BoxX0), V::GT(nx, g.BoxX1)), V::Or(V::LT(ny, g.BoxY0), V::GT(ny, g.BoxY1)));
  const F go = V::AndNot(outOfBox, ok);
  if (V::Mask(go) == 0)
  {
    g.Alive = go; // no lane moves: nothing to record
    return;
  }
  const I goi = V::AsInt(go);
  g.X = V::Blend(g.X, nx, go);
  g.Y = V::Blend(g.Y, ny, go);
  g.RX = V::Blend(g.RX, dx, go);
  g.RY = V::Blend(g.RY, dy, go);
  g.C = Locate<V, Bound>(w, g.X, g.Y, go);
  g.Steps = V::Sub(g.Steps, goi); // a true lane is -1
  g.Alive = V::And(go, V::AsFloat(V::GT(g.MaxSteps, g.Steps)));
  for (int k = 0; k < w.Planes; ++k)
  {
    V::StoreLanes(ring.Tex + k * w.RingPlane, goi, Texture<V>(w, g.C, k));
  }
  if (recordPixels)
  {
    const I gi = NearestCentre<V>(g.X), gj = NearestCentre<V>(g.Y);
    const F ex = V::Sub(g.X, V::ToFloat(gi));
    const F ey = V::Sub(g.Y, V::ToFloat(gj));
    const F d = V::Add(V::Mul(ex, ex), V::Mul(ey, ey));
    F crossedDistance;
    const I crossed = Crossed<V, Bound>(w, g, x0, y0, g.X, g.Y, gi, gj, crossedDistance);
    V::StoreLanes(ring.CrossedDistance, goi, crossedDistance);
    I inside;
    const I q = BlockIndex<V, Bound>(w, g, gi, gj, inside);
    V::StoreLanes(ring.Pixel, goi, PackPixels<V>(q, crossed));
    V::StoreLanes(ring.Distance, goi, d);
    if (coverage)
    {
      // A sample is useful if it is nearer its pixel than that pixel's best so far.
      const F in = V::AsFloat(V::And(goi, inside));
      const F best = V::GatherOr0(coverage, V::Add(g.CoverageOffset, q), in);
      const I useful = V::AsInt(V::And(in, V::LT(d, best)));
      g.Idle = V::Sub(g.Idle, goi); // a true lane is -1
      g.Idle = V::AndNot(useful, g.Idle);
      // Ended: moved, and Idle >= IdleLimit, i.e. not IdleLimit > Idle.
      const I ended = V::AndNot(V::GT(g.IdleLimit, g.Idle), goi);
      g.Alive = V::AndNot(V::AsFloat(ended), g.Alive);
    }
  }
}

/// FieldStepper::Advance for the live lanes of G groups, each phase for every group before
/// the next, so that their chains of dependent lookups are in flight together; group i
/// records in the columns ring + i * V::Width.
template <class V, LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator, int G>
inline void Advance(const VectorWindow<V>& w, VectorGroup<V>* g, bool recordPixels,
  const float* coverage, const RingColumns& ring)
{
  using F = typename V::F;
  F k1x[G], k1y[G], dx[G], dy[G], ok[G];
  for (int i = 0; i < G; ++i)
  {
    ok[i] = V::And(
      g[i].Alive, Direction<V, Mode>(w, g[i].C, g[i].Sign, g[i].RX, g[i].RY, k1x[i], k1y[i]));
    dx[i] = k1x[i];
    dy[i] = k1y[i];
  }
  if (Integrator == LICIntegrator::RungeKutta2)
  {
    const F half = V::Set(0.5f);
    for (int i = 0; i < G; ++i)
    {
      Lookup<V, Mode, Bound>(w, g[i], half, k1x[i], k1y[i], ok[i], dx[i], dy[i]);
    }
  }
  else if (Integrator == LICIntegrator::RungeKutta4)
  {
    const F half = V::Set(0.5f);
    F k2x[G], k2y[G], k3x[G], k3y[G], k4x[G], k4y[G];
    for (int i = 0; i < G; ++i)
    {
      Lookup<V, Mode, Bound>(w, g[i], half, k1x[i], k1y[i], ok[i], k2x[i], k2y[i]);
    }
    for (int i = 0; i < G; ++i)
    {
      Lookup<V, Mode, Bound>(w, g[i], half, k2x[i], k2y[i], ok[i], k3x[i], k3y[i]);
    }
    for (int i = 0; i < G; ++i)
    {
      // x + k3, written as x + 1 * k3: the same rounding (1 * k is exact).
      Lookup<V, Mode, Bound>(w, g[i], V::Set(1.f), k3x[i], k3y[i], ok[i], k4x[i], k4y[i]);
    }
    const F two = V::Set(2.f), six = V::Set(6.f);
    for (int i = 0; i < G; ++i)
    {
      dx[i] = V::Div(V::Add(V::Add(k1x[i], V::Mul(two, V::Add(k2x[i], k3x[i]))), k4x[i]), six);
      dy[i] = V::Div(V::Add(V::Add(k1y[i], V::Mul(two, V::Add(k2y[i], k3y[i]))), k4y[i]), six);
    }
  }
  for (int i = 0; i < G; ++i)
  {
    Move<V, Bound>(w, g[i], ok[i], dx[i], dy[i], recordPixels, coverage, ring + i * V::Width);
  }
}

/// Lanes first .. first + V::Width - 1 of `b`.
template <class V, LICBoundary Bound>
VectorGroup<V> LoadGroup(const LICTraceBatch& b, const VectorWindow<V>& w, int first)
{
  using I = typename V::I;
  VectorGroup<V> g;
  g.X = V::Load(b.X + first);
  g.Y = V::Load(b.Y + first);
  g.RX = V::Load(b.RX + first);
  g.RY = V::Load(b.RY + first);
  g.Sign = V::Load(b.Sign + first);
  g.BoxX0 = V::Load(b.BoxX0 + first);
  g.BoxX1 = V::Load(b.BoxX1 + first);
  g.BoxY0 = V::Load(b.BoxY0 + first);
  g.BoxY1 = V::Load(b.BoxY1 + first);
  g.Steps = V::Load(b.Steps + first);
  g.Idle = V::Load(b.Idle + first);
  g.CoverageOffset = V::Load(b.CoverageOffset + first);
  g.IdleLimit = V::Set(b.IdleLimit);
  g.MaxSteps = V::Set(b.MaxSteps);
  g.PixelX0 = V::Load(b.PixelX0 + first);
  g.PixelY0 = V::Load(b.PixelY0 + first);
  g.PixelW = V::Load(b.PixelW + first);
  g.PixelH = V::Load(b.PixelH + first);
  g.PixelSink = V::MulLow(g.PixelW, g.PixelH);
  // Lane l's bit of Alive, as a lane mask.
  alignas(64) int bit[V::Width];
  for (int l = 0; l < V::Width; ++l)
  {
    bit[l] = 1 << l;
  }
  const I bits = V::Load(bit);
  const I alive = V::EQ(V::And(V::Set(static_cast<int>(b.Alive >> first)), bits), bits);
  g.Alive = V::AsFloat(V::And(alive, V::GT(g.MaxSteps, g.Steps)));
  g.Stopped = V::Set(0.f);
  g.C = Locate<V, Bound>(w, g.X, g.Y, g.Alive);
  return g;
}

template <class V>
void StoreGroup(const VectorGroup<V>& g, LICTraceBatch& b, int first)
{
  V::Store(b.X + first, g.X);
  V::Store(b.Y + first, g.Y);
  V::Store(b.RX + first, g.RX);
  V::Store(b.RY + first, g.RY);
  V::Store(b.Steps + first, g.Steps);
  V::Store(b.Idle + first, g.Idle);
  constexpr std::uint32_t lanes = (std::uint32_t{ 1 } << V::Width) - 1;
  const auto alive = static_cast<std::uint32_t>(V::Mask(g.Alive));
  const auto stopped = static_cast<std::uint32_t>(V::Mask(g.Stopped));
  b.Alive = (b.Alive & ~(lanes << first)) | alive << first;
  b.Stopped |= stopped << first;
}

/// TraceLICBatchPortable's contract (LineIntegralConvolutionTracer.h), with vectors of V.
template <class V, LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
void TraceLICBatchVector(const FieldStepper<Mode, Bound>& f, LICTraceBatch& b)
{
  constexpr int Groups = LICTraceBatch::Lanes / V::Width;
  static_assert(Groups * V::Width == LICTraceBatch::Lanes && Groups % 2 == 0,
    "the batch is an even number of groups");
  constexpr std::uint32_t lowHalf = (std::uint32_t{ 1 } << Groups / 2) - 1;
  if (b.MaxSteps <= 0)
  {
    return;
  }
  const VectorWindow<V> w(f, b.MaxSteps * LICTraceBatch::Lanes);
  const float* coverage = b.RecordPixels && b.IdleLimit > 0 ? b.Coverage : nullptr;
  VectorGroup<V> g[Groups];
  for (int i = 0; i < Groups; ++i)
  {
    g[i] = LoadGroup<V, Bound>(b, w, V::Width * i);
  }
  auto alive = [&]
  {
    int n = 0;
    for (int i = 0; i < Groups; ++i)
    {
      n += V::Count(V::Mask(g[i].Alive));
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
    std::uint32_t live = 0;
    for (int i = 0; i < Groups; ++i)
    {
      live |= static_cast<std::uint32_t>(V::Mask(g[i].Alive) != 0) << i;
    }
    const RingColumns ring = RingColumns::At(b, row, 0);
    if ((live & ~lowHalf) == 0 || (live & lowHalf) == 0)
    {
      const int k = (live & lowHalf) == 0 ? Groups / 2 : 0;
      Advance<V, Mode, Bound, Integrator, Groups / 2>(
        w, g + k, b.RecordPixels, coverage, ring + V::Width * k);
    }
    else
    {
      Advance<V, Mode, Bound, Integrator, Groups>(w, g, b.RecordPixels, coverage, ring);
    }
  }
  for (int i = 0; i < Groups; ++i)
  {
    StoreGroup<V>(g[i], b, V::Width * i);
  }
}

} // namespace
} // namespace detail
} // namespace core
} // namespace accentpencil

#endif
