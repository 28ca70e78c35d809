// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Pencil.h
 * @brief The steps of the accentuated pencil drawing (Hata, Toyoura & Mao 2012, §4.3),
 * on cv::Mat, without VTK: one header per step, mirroring the VTK stage filters.
 *
 * - MultiResolution.h: steps 2-3 (vtkMultiResolutionImage)
 * - Edges.h: step 4 (vtkPencilEdges)
 * - OrientationField.h: step 5 (vtkGaborOrientationField) and the LIC along the field
 * - Strokes.h: steps 6-7 (vtkPencilStrokes)
 * - Composite.h: steps 8-9 (vtkPencilComposite)
 * Attention and the Draw Map (step 1) are in Attention.h and DrawMap.h, the whole drawing
 * in Drawing.h (Documentation/Architecture.md maps them all).
 */
#ifndef accentpencil_core_Pencil_h
#define accentpencil_core_Pencil_h

#include "Composite.h"
#include "Edges.h"
#include "MultiResolution.h"
#include "OrientationField.h"
#include "Pyramid.h"
#include "Strokes.h"

#endif
