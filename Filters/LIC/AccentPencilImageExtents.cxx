// SPDX-License-Identifier: BSD-3-Clause
#include "AccentPencilImageExtents.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <string>

namespace accentpencil
{
namespace plumbing
{

namespace
{
/// Ask one input for `extent`, clamped to its whole extent, as a single piece.
void RequestFromInput(vtkInformation* info, const int extent[6])
{
  int whole[6], ext[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  for (int a = 0; a < 3; ++a)
  {
    ext[2 * a] = std::max(extent[2 * a], whole[2 * a]);
    ext[2 * a + 1] = std::min(extent[2 * a + 1], whole[2 * a + 1]);
  }
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext, 6);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
}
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
    "(e.g. vtkExtractVOI, or ParaView's Extract Subset; the LIC filter also takes "
    "ParaView's Slice directly)";
  return false;
}

void PlaneSize(const int extent[6], const ImagePlane& plane, int& width, int& height)
{
  width = extent[2 * plane.Axes[0] + 1] - extent[2 * plane.Axes[0]] + 1;
  height = extent[2 * plane.Axes[1] + 1] - extent[2 * plane.Axes[1]] + 1;
}

void ImageSize(vtkImageData* image, int& width, int& height)
{
  int extent[6];
  image->GetExtent(extent);
  ImagePlane plane;
  std::string error;
  width = height = 0;
  if (FindImagePlane(extent, plane, error))
  {
    PlaneSize(extent, plane, width, height);
  }
}

void PadExtent(int extent[6], const ImagePlane& plane, int pad, const int whole[6])
{
  for (int axis : plane.Axes)
  {
    extent[2 * axis] = std::max(whole[2 * axis], extent[2 * axis] - pad);
    extent[2 * axis + 1] = std::min(whole[2 * axis + 1], extent[2 * axis + 1] + pad);
  }
}

ImagePlane PlaneOf(vtkImageData* image)
{
  int extent[6];
  image->GetExtent(extent);
  ImagePlane plane;
  std::string error;
  FindImagePlane(extent, plane, error);
  return plane;
}

void RequestedOutputExtent(vtkInformation* outInfo, const int whole[6], int extent[6])
{
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  const int pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  if (pieces > 1 && std::equal(extent, extent + 6, whole))
  {
    const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    vtkNew<vtkExtentTranslator> translator;
    int w[6];
    std::copy(whole, whole + 6, w);
    if (!translator->PieceToExtentThreadSafe(
          piece, pieces, 0, w, extent, vtkExtentTranslator::BLOCK_MODE, 0))
    {
      extent[0] = extent[2] = extent[4] = 0; // this piece is empty
      extent[1] = extent[3] = extent[5] = -1;
    }
  }
}

int BeginImageRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  ImageRequest& request, std::string& error)
{
  request.Input = vtkImageData::GetData(inputVector[0]);
  request.Output = vtkImageData::GetData(outputVector);
  if (!request.Input || !request.Output)
  {
    error = "input and output must be vtkImageData";
    return -1;
  }
  int whole[6];
  inputVector[0]->GetInformationObject(0)->Get(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  RequestedOutputExtent(outputVector->GetInformationObject(0), whole, request.OutputExtent);
  request.Input->GetExtent(request.InputExtent);
  request.Output->SetExtent(request.OutputExtent);
  if (request.Input->GetNumberOfPoints() == 0 || request.Output->GetNumberOfPoints() == 0)
  {
    request.Output->SetExtent(0, -1, 0, -1, 0, -1);
    return 0;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (request.OutputExtent[2 * a] < request.InputExtent[2 * a] ||
      request.OutputExtent[2 * a + 1] > request.InputExtent[2 * a + 1])
    {
      error = "the input does not cover the requested extent";
      return -1;
    }
  }
  PassImageData(request.Input, request.Output);
  if (!FindImagePlane(whole, request.Plane, error))
  {
    return -1;
  }
  PlaneSize(request.InputExtent, request.Plane, request.Width, request.Height);
  return 1;
}

int EndAborted(vtkAlgorithm* algorithm, vtkDataObject* output)
{
  if (output)
  {
    // An image keeps the requested extent: with a smaller one the pipeline would run
    // the filter again at once, in the same update, and the abort would be a restart.
    int extent[6] = { 0, -1, 0, -1, 0, -1 };
    auto* image = vtkImageData::SafeDownCast(output);
    if (image)
    {
      image->GetExtent(extent);
    }
    output->Initialize();
    if (image)
    {
      image->SetExtent(extent);
    }
  }
  algorithm->SetAbortExecute(0);
  return 1;
}

void ClearStaleAbort(vtkAlgorithm* algorithm)
{
  algorithm->SetAbortExecute(0);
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

void RequestInputExtent(vtkInformationVector* portInputs, const int extent[6])
{
  for (int c = 0; c < portInputs->GetNumberOfInformationObjects(); ++c)
  {
    RequestFromInput(portInputs->GetInformationObject(c), extent);
  }
}

void RequestWholeExtent(vtkInformationVector* portInputs)
{
  for (int c = 0; c < portInputs->GetNumberOfInformationObjects(); ++c)
  {
    vtkInformation* info = portInputs->GetInformationObject(c);
    int whole[6];
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    RequestFromInput(info, whole);
  }
}

} // namespace plumbing
} // namespace accentpencil
