// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPencilEdges.h"

#include "AccentPencilImagePlumbing.h"
#include "AccentPencilSetMacros.h"
#include "Core/Edges.h"
#include "Core/OrientationField.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

namespace core = accentpencil::core;
namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkPencilEdges);

accentPencilSetClampedDoubleMacro(vtkPencilEdges, Offset, -1.0, 1.0);
accentPencilSetClampedDoubleMacro(vtkPencilEdges, NoiseThreshold, 0.0, 1.0);

vtkPencilEdges::vtkPencilEdges()
{
  const accentpencil::core::EdgeParameters defaults; // the one source of the defaults
  this->Offset = defaults.Offset;
  this->NoiseThreshold = defaults.NoiseThreshold;
  this->KernelHalfLength = defaults.KernelHalfLength;
  this->Algorithm = static_cast<int>(defaults.Algorithm);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MultiResolution");
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Orientation");
}

vtkPencilEdges::~vtkPencilEdges() = default;

bool vtkPencilEdges::ExecuteStage(vtkInformationVector** inputVector, vtkImageData* input,
  vtkImageData* output, const int inExt[6], const int outExt[6])
{
  vtkDataArray* mi =
    this->GetStageArray(0, inputVector, input, "MultiResolution", "multi-resolution image", 1);
  vtkDataArray* field =
    this->GetStageArray(1, inputVector, input, "Orientation", "orientation", 2, 3);
  if (!mi || !field)
  {
    return false;
  }
  int w = 0, h = 0;
  plumbing::ImageSize(input, w, h);
  core::EdgeParameters p;
  p.Offset = this->Offset;
  p.NoiseThreshold = this->NoiseThreshold;
  p.KernelHalfLength = this->KernelHalfLength;
  p.Algorithm = static_cast<core::LICAlgorithm>(this->Algorithm);
  const cv::Mat edges = core::PencilEdges(plumbing::ArrayToMap(mi, w, h),
    plumbing::ArrayToField(field, input), p, [this](double f) { return this->ReportProgress(f); });
  if (edges.empty())
  {
    return this->StageStopped();
  }
  plumbing::AddMap(output, "Edges", edges, inExt, outExt);
  output->GetPointData()->SetActiveScalars("Edges");
  return true;
}

void vtkPencilEdges::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Offset: " << this->Offset << "\n";
  os << indent << "NoiseThreshold: " << this->NoiseThreshold << "\n";
  os << indent << "KernelHalfLength: " << this->KernelHalfLength << "\n";
  os << indent << "Algorithm: " << this->Algorithm << "\n";
}
