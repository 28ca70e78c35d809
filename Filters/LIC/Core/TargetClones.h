// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TargetClones.h
 * @brief Internal: a function built twice, for a wider instruction set and for any x86-64.
 *
 * GCC builds both clones and the loader picks one for the CPU; elsewhere (Clang, other
 * CPUs) the function is built once.
 * - ACCENTPENCIL_X86_64_V4_CLONE: for loops that compilers vectorise well only with
 *   AVX-512 (64-bit multiplies, masked if-conversion).
 * - ACCENTPENCIL_AVX2_CLONE: for plain float loops, eight lanes instead of four. AVX2
 *   without FMA.
 * The clones do the same arithmetic, so they give the same bits: both cores are built
 * with -ffp-contract=off, because the x86-64-v4 clone has FMA and would otherwise fuse
 * multiply-adds that the default clone rounds twice
 * (PencilCore.NoiseThresholdRoundsAsPlainFloatArithmetic).
 */
#ifndef accentpencil_core_TargetClones_h
#define accentpencil_core_TargetClones_h

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
#define ACCENTPENCIL_X86_64_V4_CLONE __attribute__((target_clones("arch=x86-64-v4", "default")))
#define ACCENTPENCIL_AVX2_CLONE __attribute__((target_clones("avx2", "default")))
#else
#define ACCENTPENCIL_X86_64_V4_CLONE
#define ACCENTPENCIL_AVX2_CLONE
#endif

#endif
