// SPDX-License-Identifier: BSD-3-Clause
#include "AccentPencilImagePlumbing.h"

#include "vtkArrayDispatch.h"
#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <opencv2/core.hpp>

#include <algorithm>

namespace accentpencil
{
namespace plumbing
{
namespace
{

struct PlaneVectorsWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const ImagePlane& plane, const double spacing[3], float* out)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const int nc = array->GetNumberOfComponents();
    const int ca = nc == 2 ? 0 : plane.Axes[0];
    const int cb = nc == 2 ? 1 : plane.Axes[1];
    const double sa = spacing[plane.Axes[0]] != 0.0 ? 1.0 / spacing[plane.Axes[0]] : 1.0;
    const double sb = spacing[plane.Axes[1]] != 0.0 ? 1.0 / spacing[plane.Axes[1]] : 1.0;
    vtkIdType i = 0;
    for (const auto tuple : tuples)
    {
      out[2 * i] = static_cast<float>(static_cast<double>(tuple[ca]) * sa);
      out[2 * i + 1] = static_cast<float>(static_cast<double>(tuple[cb]) * sb);
      ++i;
    }
  }
};

struct ComponentWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, int component, float* out)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    vtkIdType i = 0;
    for (const auto tuple : tuples)
    {
      out[i++] = static_cast<float>(tuple[component]);
    }
  }
};

} // namespace

bool FindImagePlane(const int extent[6], ImagePlane& plane, std::string& error)
{
  const int n[3] = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
    extent[5] - extent[4] + 1 };
  for (int normal : { 2, 1, 0 })
  {
    if (n[normal] == 1)
    {
      plane.Normal = normal;
      plane.Axes[0] = normal == 0 ? 1 : 0;
      plane.Axes[1] = normal == 2 ? 1 : 2;
      return true;
    }
  }
  error = "the input is a 3D volume (" + std::to_string(n[0]) + " x " + std::to_string(n[1]) +
    " x " + std::to_string(n[2]) +
    "); this filter works on 2D images in the XY, XZ or YZ plane: take a slice first "
    "(e.g. vtkExtractVOI, or ParaView's Slice / Extract Subset)";
  return false;
}

void PlaneSize(const int extent[6], const ImagePlane& plane, int& width, int& height)
{
  width = extent[2 * plane.Axes[0] + 1] - extent[2 * plane.Axes[0]] + 1;
  height = extent[2 * plane.Axes[1] + 1] - extent[2 * plane.Axes[1]] + 1;
}

void PadExtent(int extent[6], const ImagePlane& plane, int pad, const int whole[6])
{
  for (int axis : plane.Axes)
  {
    extent[2 * axis] = std::max(whole[2 * axis], extent[2 * axis] - pad);
    extent[2 * axis + 1] = std::min(whole[2 * axis + 1], extent[2 * axis + 1] + pad);
  }
}

void ExtractPlaneVectors(vtkDataArray* array, const ImagePlane& plane, const double spacing[3],
  std::vector<float>& vectors)
{
  vectors.resize(2 * static_cast<size_t>(array->GetNumberOfTuples()));
  PlaneVectorsWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker, plane, spacing, vectors.data()))
  {
    worker(array, plane, spacing, vectors.data()); // generic vtkDataArray API fallback
  }
}

void ExtractComponent(vtkDataArray* array, int component, std::vector<float>& values)
{
  values.resize(static_cast<size_t>(array->GetNumberOfTuples()));
  ComponentWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker, component, values.data()))
  {
    worker(array, component, values.data());
  }
}

void PassImageData(vtkImageData* input, vtkImageData* output)
{
  int inExt[6], outExt[6];
  input->GetExtent(inExt);
  output->GetExtent(outExt);
  output->GetFieldData()->PassData(input->GetFieldData());
  if (std::equal(inExt, inExt + 6, outExt))
  {
    output->GetPointData()->PassData(input->GetPointData());
    output->GetCellData()->PassData(input->GetCellData());
    return;
  }
  output->GetPointData()->CopyAllocate(input->GetPointData(), output->GetNumberOfPoints());
  output->GetPointData()->CopyStructuredData(input->GetPointData(), inExt, outExt);
  // Cell extents are one less along every axis that has more than one point.
  int inCells[6], outCells[6];
  for (int a = 0; a < 3; ++a)
  {
    const bool flat = inExt[2 * a] == inExt[2 * a + 1];
    inCells[2 * a] = inExt[2 * a];
    inCells[2 * a + 1] = flat ? inExt[2 * a + 1] : inExt[2 * a + 1] - 1;
    outCells[2 * a] = outExt[2 * a];
    outCells[2 * a + 1] = flat ? outExt[2 * a + 1] : outExt[2 * a + 1] - 1;
  }
  if (output->GetNumberOfCells() > 0 && input->GetCellData()->GetNumberOfArrays() > 0)
  {
    output->GetCellData()->CopyAllocate(input->GetCellData(), output->GetNumberOfCells());
    output->GetCellData()->CopyStructuredData(input->GetCellData(), inCells, outCells);
  }
}

vtkSmartPointer<vtkFloatArray> CropToFloatArray(
  const char* name, const float* window, const int windowExtent[6], const int outputExtent[6])
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  const vtkIdType nx = outputExtent[1] - outputExtent[0] + 1;
  const vtkIdType ny = outputExtent[3] - outputExtent[2] + 1;
  const vtkIdType nz = outputExtent[5] - outputExtent[4] + 1;
  array->SetNumberOfTuples(nx * ny * nz);
  const vtkIdType wx = windowExtent[1] - windowExtent[0] + 1;
  const vtkIdType wy = windowExtent[3] - windowExtent[2] + 1;
  float* out = array->GetPointer(0);
  for (vtkIdType k = 0; k < nz; ++k)
  {
    for (vtkIdType j = 0; j < ny; ++j)
    {
      const float* src = window +
        ((k + outputExtent[4] - windowExtent[4]) * wy + (j + outputExtent[2] - windowExtent[2])) *
          wx +
        (outputExtent[0] - windowExtent[0]);
      std::copy(src, src + nx, out + (k * ny + j) * nx);
    }
  }
  return array;
}

ScopedThreadCount::ScopedThreadCount(int n)
  : Previous(cv::getNumThreads())
  , Changed(n > 0)
{
  if (this->Changed)
  {
    cv::setNumThreads(n);
  }
}

ScopedThreadCount::~ScopedThreadCount()
{
  if (this->Changed)
  {
    cv::setNumThreads(this->Previous);
  }
}

} // namespace plumbing
} // namespace accentpencil
