// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AccentPencilSetMacros.h
 * @brief Setter bodies for the filters' floating-point parameters that refuse NaN.
 *
 * vtkSetClampMacro lets NaN through (every comparison with NaN is false), and a NaN
 * parameter silently changes a drawing. A filter declares `virtual void SetX(double);`
 * in its header (so the Python wrappers and ParaView see an ordinary setter) and defines
 * it in its .cxx with one of these macros (followed by a semicolon): NaN is refused with an error
 * and the old value kept; other values are clamped to the range, as vtkSetClampMacro does.
 */
#ifndef AccentPencilSetMacros_h
#define AccentPencilSetMacros_h

#include "vtkSetGet.h"

#include <algorithm>
#include <cmath>

// NOLINTBEGIN(bugprone-macro-parentheses)
#define accentPencilSetClampedDoubleMacro(Class, Name, Min, Max)                                   \
  void Class::Set##Name(double value)                                                              \
  {                                                                                                \
    if (std::isnan(value))                                                                         \
    {                                                                                              \
      vtkErrorMacro("Set" #Name "(NaN) refused: " #Name " stays " << this->Name << ".");           \
      return;                                                                                      \
    }                                                                                              \
    value = std::min<double>(std::max<double>(value, Min), Max);                                   \
    if (this->Name != value)                                                                       \
    {                                                                                              \
      this->Name = value;                                                                          \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  static_assert(true, "a semicolon follows")

#define accentPencilSetFiniteVector3Macro(Class, Name)                                             \
  void Class::Set##Name(double x, double y, double z)                                              \
  {                                                                                                \
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))                               \
    {                                                                                              \
      vtkErrorMacro("Set" #Name "(" << x << ", " << y << ", " << z << ") refused: a point needs "  \
                                    << "finite coordinates; " #Name " stays as it was.");          \
      return;                                                                                      \
    }                                                                                              \
    if (this->Name[0] != x || this->Name[1] != y || this->Name[2] != z)                            \
    {                                                                                              \
      this->Name[0] = x;                                                                           \
      this->Name[1] = y;                                                                           \
      this->Name[2] = z;                                                                           \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  void Class::Set##Name(const double value[3])                                                     \
  {                                                                                                \
    this->Set##Name(value[0], value[1], value[2]);                                                 \
  }
// NOLINTEND(bugprone-macro-parentheses)

#endif
