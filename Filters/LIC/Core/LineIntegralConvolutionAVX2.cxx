// SPDX-License-Identifier: BSD-3-Clause
// The AVX2 batch tracer of LineIntegralConvolution: the vector tracer
// (LineIntegralConvolutionVectorTracer.h) with four groups of eight lanes; the idle test's
// coverages are one masked gather (measurements: Documentation/Performance.md).
// Only this file is compiled with -mavx2 (and, like the portable tracer, with
// -ffp-contract=off), and the library picks it at run time, so it still runs on any
// x86-64.
#include "LineIntegralConvolutionVectorTracer.h"

#include <immintrin.h>

namespace accentpencil
{
namespace core
{
namespace detail
{
namespace
{

/// Eight-lane vectors (see LineIntegralConvolutionVectorTracer.h).
struct AVX2Vectors
{
  using F = __m256;
  using I = __m256i;
  static constexpr int Width = 8;

  static F Set(float x) { return _mm256_set1_ps(x); }
  static I Set(int x) { return _mm256_set1_epi32(x); }
  static F Load(const float* p) { return _mm256_load_ps(p); }
  static I Load(const int* p) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(p)); }
  static void Store(float* p, F a) { _mm256_store_ps(p, a); }
  static void Store(int* p, I a) { _mm256_store_si256(reinterpret_cast<__m256i*>(p), a); }

  static F Add(F a, F b) { return _mm256_add_ps(a, b); }
  static I Add(I a, I b) { return _mm256_add_epi32(a, b); }
  static F Sub(F a, F b) { return _mm256_sub_ps(a, b); }
  static I Sub(I a, I b) { return _mm256_sub_epi32(a, b); }
  static F Mul(F a, F b) { return _mm256_mul_ps(a, b); }
  static I MulLow(I a, I b) { return _mm256_mullo_epi32(a, b); }
  static F Div(F a, F b) { return _mm256_div_ps(a, b); }
  static F Sqrt(F a) { return _mm256_sqrt_ps(a); }
  static F Floor(F a) { return _mm256_floor_ps(a); }
  static I Min(I a, I b) { return _mm256_min_epi32(a, b); }
  static F Abs(F a) { return _mm256_andnot_ps(_mm256_set1_ps(-0.f), a); }
  static I Abs(I a) { return _mm256_abs_epi32(a); }
  static I ShiftLeft16(I a) { return _mm256_slli_epi32(a, 16); }

  static F And(F a, F b) { return _mm256_and_ps(a, b); }
  static I And(I a, I b) { return _mm256_and_si256(a, b); }
  static F Or(F a, F b) { return _mm256_or_ps(a, b); }
  static I Or(I a, I b) { return _mm256_or_si256(a, b); }
  static F Xor(F a, F b) { return _mm256_xor_ps(a, b); }
  static I Xor(I a, I b) { return _mm256_xor_si256(a, b); }
  static F AndNot(F a, F b) { return _mm256_andnot_ps(a, b); }
  static I AndNot(I a, I b) { return _mm256_andnot_si256(a, b); }
  static F Blend(F a, F b, F mask) { return _mm256_blendv_ps(a, b, mask); }
  static I Blend(I a, I b, I mask) { return _mm256_blendv_epi8(a, b, mask); }

  static F GE(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_GE_OQ); }
  static F LE(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
  static F LT(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  static F GT(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
  static I GT(I a, I b) { return _mm256_cmpgt_epi32(a, b); }
  static F EQ(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
  static I EQ(I a, I b) { return _mm256_cmpeq_epi32(a, b); }
  static F NE(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_NEQ_UQ); }

  static F ToFloat(I a) { return _mm256_cvtepi32_ps(a); }
  static I Truncate(F a) { return _mm256_cvttps_epi32(a); }
  static I AsInt(F a) { return _mm256_castps_si256(a); }
  static F AsFloat(I a) { return _mm256_castsi256_ps(a); }
  static int Mask(F a) { return _mm256_movemask_ps(a); }
  static int Count(int mask) { return __builtin_popcount(mask); }

  /// Four floats per lane, `quad(l)` for lane l, transposed: `out[k]` holds float k of
  /// every lane. Loads and in-register shuffles, no gather: on many x86-64 CPUs a gather
  /// costs several cycles per element.
  template <typename Quad>
  static void TransposeQuads(const Quad& quad, F (&out)[4])
  {
    F r[4];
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

  /// The lanes in `mask` get `v`, the others keep what they held.
  static void StoreLanes(float* p, I mask, F v) { _mm256_maskstore_ps(p, mask, v); }
  static void StoreLanes(int* p, I mask, I v) { _mm256_maskstore_epi32(p, mask, v); }

  /// base[index] in the lanes of `mask`, 0 in the others.
  static F GatherOr0(const float* base, I index, F mask)
  {
    return _mm256_mask_i32gather_ps(_mm256_setzero_ps(), base, index, mask, 4);
  }
};

} // namespace

template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
void TraceLICBatchAVX2(const FieldStepper<Mode, Bound>& f, LICTraceBatch& b)
{
  TraceLICBatchVector<AVX2Vectors, Mode, Bound, Integrator>(f, b);
}

ACCENTPENCIL_LIC_INSTANTIATE_TRACER(TraceLICBatchAVX2)

} // namespace detail
} // namespace core
} // namespace accentpencil
