// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPencilStrokes.h"

#include "AccentPencilImagePlumbing.h"
#include "AccentPencilSetMacros.h"
#include "Core/MultiResolution.h"
#include "Core/Pyramid.h"
#include "Core/Strokes.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

namespace core = accentpencil::core;
namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkPencilStrokes);

accentPencilSetClampedDoubleMacro(vtkPencilStrokes, ContrastTop, 0.0, 4.0);
accentPencilSetClampedDoubleMacro(vtkPencilStrokes, ContrastBottom, 0.0, 4.0);

vtkPencilStrokes::vtkPencilStrokes()
{
  const accentpencil::core::StrokeParameters defaults; // the one source of the defaults
  const accentpencil::core::MultiResolutionParameters contrast;
  this->Depth = defaults.Depth;
  this->ContrastTop = contrast.ContrastTop;
  this->ContrastBottom = contrast.ContrastBottom;
  this->KernelHalfLength = defaults.KernelHalfLength;
  this->Seed = static_cast<int>(defaults.Seed);
  this->Algorithm = static_cast<int>(defaults.Algorithm);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "DrawMap");
  this->SetInputArrayToProcess(2, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Orientation");
}

vtkPencilStrokes::~vtkPencilStrokes() = default;

bool vtkPencilStrokes::ExecuteStage(vtkInformationVector** inputVector, vtkImageData* input,
  vtkImageData* output, const int inExt[6], const int outExt[6])
{
  vtkDataArray* pixels = this->GetStageArray(0, inputVector, input, nullptr, "image", 1, 2, 3, 4);
  vtkDataArray* drawMap = this->GetStageArray(1, inputVector, input, "DrawMap", "Draw Map", 1);
  vtkDataArray* field =
    this->GetStageArray(2, inputVector, input, "Orientation", "orientation", 2, 3);
  if (!pixels || !drawMap || !field)
  {
    return false;
  }
  int w = 0, h = 0;
  plumbing::ImageSize(input, w, h);
  std::string error;
  plumbing::PixelReading reading;
  const cv::Mat grey = plumbing::GreyOf(pixels, input, reading, error);
  if (grey.empty())
  {
    vtkErrorMacro("Cannot compute " << this->GetStageName() << ": " << error << ".");
    return false;
  }
  this->Warn(reading.Warning());
  core::MultiResolutionParameters mp;
  mp.Depth = this->Depth;
  mp.ContrastTop = this->ContrastTop;
  mp.ContrastBottom = this->ContrastBottom;
  core::StrokeParameters sp;
  sp.Depth = this->Depth;
  sp.KernelHalfLength = this->KernelHalfLength;
  sp.Seed = static_cast<std::uint64_t>(this->Seed);
  sp.Algorithm = static_cast<core::LICAlgorithm>(this->Algorithm);
  const cv::Mat strokes = core::PencilStrokes(core::MultiContrastPyramid(grey, mp),
    plumbing::ArrayToField(field, input), plumbing::ArrayToMap(drawMap, w, h), sp, nullptr,
    [this](double f) { return this->ReportProgress(f); });
  if (strokes.empty())
  {
    return this->StageStopped();
  }
  plumbing::AddMap(output, "Strokes", strokes, inExt, outExt);
  output->GetPointData()->SetActiveScalars("Strokes");
  return true;
}

void vtkPencilStrokes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Depth: " << this->Depth << "\n";
  os << indent << "Contrast (top, bottom): " << this->ContrastTop << ", " << this->ContrastBottom
     << "\n";
  os << indent << "KernelHalfLength: " << this->KernelHalfLength << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Algorithm: " << this->Algorithm << "\n";
}
