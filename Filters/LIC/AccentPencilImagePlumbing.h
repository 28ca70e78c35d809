// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AccentPencilImagePlumbing.h
 * @brief The plumbing every AccentPencil filter shares between vtkImageData and the
 * VTK-free cores (private, not wrapped): extent negotiation (AccentPencilImageExtents.h)
 * and array conversion (AccentPencilImageArrays.h).
 */
#ifndef AccentPencilImagePlumbing_h
#define AccentPencilImagePlumbing_h

#include "AccentPencilImageArrays.h"
#include "AccentPencilImageExtents.h"

#endif
