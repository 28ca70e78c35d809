// SPDX-License-Identifier: BSD-3-Clause
// The SSE4.1 batch tracer of LineIntegralConvolution, for x86-64 CPUs without AVX2
// (before Haswell, Bulldozer to Steamroller, the Atoms): the vector tracer
// (LineIntegralConvolutionVectorTracer.h) with eight groups of four lanes. SSE has no
// masked store and no gather: a ring column is blended with what it held, and the idle
// test reads its coverages one by one.
// Only this file is compiled with -msse4.1 (and, like the portable tracer, with
// -ffp-contract=off), and the library picks it at run time.
#include "LineIntegralConvolutionVectorTracer.h"

#include <smmintrin.h>

namespace accentpencil
{
namespace core
{
namespace detail
{
namespace
{

/// Four-lane vectors (see LineIntegralConvolutionVectorTracer.h).
struct SSE41Vectors
{
  using F = __m128;
  using I = __m128i;
  static constexpr int Width = 4;

  static F Set(float x) { return _mm_set1_ps(x); }
  static I Set(int x) { return _mm_set1_epi32(x); }
  static F Load(const float* p) { return _mm_load_ps(p); }
  static I Load(const int* p) { return _mm_load_si128(reinterpret_cast<const __m128i*>(p)); }
  static void Store(float* p, F a) { _mm_store_ps(p, a); }
  static void Store(int* p, I a) { _mm_store_si128(reinterpret_cast<__m128i*>(p), a); }

  static F Add(F a, F b) { return _mm_add_ps(a, b); }
  static I Add(I a, I b) { return _mm_add_epi32(a, b); }
  static F Sub(F a, F b) { return _mm_sub_ps(a, b); }
  static I Sub(I a, I b) { return _mm_sub_epi32(a, b); }
  static F Mul(F a, F b) { return _mm_mul_ps(a, b); }
  static I MulLow(I a, I b) { return _mm_mullo_epi32(a, b); }
  static F Div(F a, F b) { return _mm_div_ps(a, b); }
  static F Sqrt(F a) { return _mm_sqrt_ps(a); }
  static F Floor(F a) { return _mm_floor_ps(a); }
  static I Min(I a, I b) { return _mm_min_epi32(a, b); }
  static F Abs(F a) { return _mm_andnot_ps(_mm_set1_ps(-0.f), a); }
  static I Abs(I a) { return _mm_abs_epi32(a); }
  static I ShiftLeft16(I a) { return _mm_slli_epi32(a, 16); }

  static F And(F a, F b) { return _mm_and_ps(a, b); }
  static I And(I a, I b) { return _mm_and_si128(a, b); }
  static F Or(F a, F b) { return _mm_or_ps(a, b); }
  static I Or(I a, I b) { return _mm_or_si128(a, b); }
  static F Xor(F a, F b) { return _mm_xor_ps(a, b); }
  static I Xor(I a, I b) { return _mm_xor_si128(a, b); }
  static F AndNot(F a, F b) { return _mm_andnot_ps(a, b); }
  static I AndNot(I a, I b) { return _mm_andnot_si128(a, b); }
  static F Blend(F a, F b, F mask) { return _mm_blendv_ps(a, b, mask); }
  static I Blend(I a, I b, I mask) { return _mm_blendv_epi8(a, b, mask); }

  // _mm_cmpge_ps and the others signal on quiet NaN where AVX's _OQ forms do not; the
  // results, all that is read, are the same.
  static F GE(F a, F b) { return _mm_cmpge_ps(a, b); }
  static F LE(F a, F b) { return _mm_cmple_ps(a, b); }
  static F LT(F a, F b) { return _mm_cmplt_ps(a, b); }
  static F GT(F a, F b) { return _mm_cmpgt_ps(a, b); }
  static I GT(I a, I b) { return _mm_cmpgt_epi32(a, b); }
  static F EQ(F a, F b) { return _mm_cmpeq_ps(a, b); }
  static I EQ(I a, I b) { return _mm_cmpeq_epi32(a, b); }
  static F NE(F a, F b) { return _mm_cmpneq_ps(a, b); }

  static F ToFloat(I a) { return _mm_cvtepi32_ps(a); }
  static I Truncate(F a) { return _mm_cvttps_epi32(a); }
  static I AsInt(F a) { return _mm_castps_si128(a); }
  static F AsFloat(I a) { return _mm_castsi128_ps(a); }
  static int Mask(F a) { return _mm_movemask_ps(a); }
  /// A table, not __builtin_popcount: -msse4.1 does not imply POPCNT, and without it the
  /// count is a library call.
  static int Count(int mask)
  {
    static constexpr int lanes[16] = { 0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4 };
    return lanes[mask & 15];
  }

  /// Four floats per lane, `quad(l)` for lane l, transposed: `out[k]` holds float k of
  /// every lane.
  template <typename Quad>
  static void TransposeQuads(const Quad& quad, F (&out)[4])
  {
    F r0 = quad(0), r1 = quad(1), r2 = quad(2), r3 = quad(3);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    out[0] = r0;
    out[1] = r1;
    out[2] = r2;
    out[3] = r3;
  }

  /// The lanes in `mask` get `v`, the others keep what they held (another sample of
  /// theirs may be there, from an earlier turn of the ring).
  static void StoreLanes(float* p, I mask, F v)
  {
    _mm_storeu_ps(p, _mm_blendv_ps(_mm_loadu_ps(p), v, _mm_castsi128_ps(mask)));
  }
  static void StoreLanes(int* p, I mask, I v)
  {
    __m128i* q = reinterpret_cast<__m128i*>(p);
    _mm_storeu_si128(q, _mm_blendv_epi8(_mm_loadu_si128(q), v, mask));
  }

  /// base[index] in the lanes of `mask`, 0 in the others.
  static F GatherOr0(const float* base, I index, F mask)
  {
    alignas(16) int at[4];
    alignas(16) float value[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(at), index);
    const int in = _mm_movemask_ps(mask);
    for (int l = 0; l < 4; ++l)
    {
      value[l] = in >> l & 1 ? base[at[l]] : 0.f;
    }
    return _mm_load_ps(value);
  }
};

} // namespace

template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
void TraceLICBatchSSE41(const FieldStepper<Mode, Bound>& f, LICTraceBatch& b)
{
  TraceLICBatchVector<SSE41Vectors, Mode, Bound, Integrator>(f, b);
}

ACCENTPENCIL_LIC_INSTANTIATE_TRACER(TraceLICBatchSSE41)

} // namespace detail
} // namespace core
} // namespace accentpencil
