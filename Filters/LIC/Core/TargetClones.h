// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TargetClones.h
 * @brief Internal: a function built twice, for x86-64-v4 (AVX-512) and for any x86-64.
 *
 * For loops that compilers vectorise well only with AVX-512 (64-bit multiplies, masked
 * if-conversion): GCC builds both clones and the loader picks one for the CPU. The
 * clones do the same arithmetic, so they give the same bits. Elsewhere (Clang, other
 * CPUs) the function is built once.
 */
#ifndef accentpencil_core_TargetClones_h
#define accentpencil_core_TargetClones_h

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
#define ACCENTPENCIL_X86_64_V4_CLONE __attribute__((target_clones("arch=x86-64-v4", "default")))
#else
#define ACCENTPENCIL_X86_64_V4_CLONE
#endif

#endif
