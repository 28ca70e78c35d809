// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AccentPencilImagePlumbing.h
 * @brief The array plumbing every AccentPencil filter shares (private, not wrapped).
 *
 * Between vtkImageData and the VTK-free Core: which plane a 2D image lies in, how
 * far to pad a requested extent, arrays of any scalar type to float windows and back,
 * and passing the input's arrays on to an output of a smaller extent.
 */
#ifndef AccentPencilImagePlumbing_h
#define AccentPencilImagePlumbing_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkFloatArray;
class vtkImageData;

namespace accentpencil
{
namespace plumbing
{

/// The two in-plane axes of a 2D image and the collapsed one.
struct ImagePlane
{
  int Axes[2] = { 0, 1 };
  int Normal = 2;
};

/**
 * The plane of an image with extent `extent`: XY if z is collapsed, else XZ if y is,
 * else YZ if x is. A 3D volume has no plane: false, with a message for the user.
 */
bool FindImagePlane(const int extent[6], ImagePlane& plane, std::string& error);

/// Width and height of `extent` in `plane`.
void PlaneSize(const int extent[6], const ImagePlane& plane, int& width, int& height);

/// Grow `extent` by `pad` pixels along the in-plane axes, clamped to `whole`.
void PadExtent(int extent[6], const ImagePlane& plane, int pad, const int whole[6]);

/**
 * Copy the in-plane components of a 2- or 3-component vector array into interleaved
 * floats in index units (each component divided by the spacing along its axis).
 * 2-component arrays are taken as (in-plane axis 0, in-plane axis 1).
 */
void ExtractPlaneVectors(vtkDataArray* array, const ImagePlane& plane, const double spacing[3],
  std::vector<float>& vectors);

/// Copy component `component` of any array into floats (scalar type converted).
void ExtractComponent(vtkDataArray* array, int component, std::vector<float>& values);

/**
 * Give `output` (whose extent is already set) the input's point, cell and field
 * data: shallow copies if the extents agree, else the arrays cropped to the output.
 */
void PassImageData(vtkImageData* input, vtkImageData* output);

/**
 * A float array named `name` holding the part of a window buffer (laid out on
 * `windowExtent`) that lies in `outputExtent`.
 */
vtkSmartPointer<vtkFloatArray> CropToFloatArray(
  const char* name, const float* window, const int windowExtent[6], const int outputExtent[6]);

/// Sets OpenCV's thread count for a scope (n <= 0 leaves it alone).
class ScopedThreadCount
{
public:
  explicit ScopedThreadCount(int n);
  ~ScopedThreadCount();
  ScopedThreadCount(const ScopedThreadCount&) = delete;
  ScopedThreadCount& operator=(const ScopedThreadCount&) = delete;

private:
  int Previous;
  bool Changed;
};

} // namespace plumbing
} // namespace accentpencil

#endif
