// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ContrastEnhancement.h
 * @brief Global contrast stretches for LIC images, whose values crowd around the mean.
 */
#ifndef accentpencil_core_ContrastEnhancement_h
#define accentpencil_core_ContrastEnhancement_h

#include <cstdint>

namespace accentpencil
{
namespace core
{

enum class ContrastEnhancement
{
  None = 0,                 ///< values as convolved
  MinMaxStretch = 1,        ///< [min, max] mapped linearly to [0, 1]
  HistogramEqualization = 2 ///< values mapped through their cumulative histogram to [0, 1]
};

/**
 * Enhance `count` values in place. Non-finite values are left out of the statistics
 * and become 0. A constant image becomes 0.5 (there is no contrast to stretch).
 * HistogramEqualization uses `bins` bins between the minimum and the maximum.
 */
void EnhanceContrast(float* values, std::int64_t count, ContrastEnhancement mode, int bins = 4096);

} // namespace core
} // namespace accentpencil

#endif
