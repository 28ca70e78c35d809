// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSaliencyMap.h"

#include "AccentPencilImagePlumbing.h"
#include "Core/Saliency.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

namespace core = accentpencil::core;
namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkSaliencyMap);

//------------------------------------------------------------------------------
vtkSaliencyMap::vtkSaliencyMap()
{
  this->SetOutputArrayName("Saliency");
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkSaliencyMap::~vtkSaliencyMap()
{
  this->SetOutputArrayName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkSaliencyMap::ExecuteStage(vtkInformationVector** inputVector, vtkImageData* input,
  vtkImageData* output, const int inExt[6], const int outExt[6])
{
  vtkDataArray* pixels = this->GetStageArray(0, inputVector, input, nullptr, "image", 1, 2, 3, 4);
  if (!pixels)
  {
    return false;
  }
  vtkIdType nonFinite = 0;
  std::string error;
  const cv::Mat image = plumbing::ImageOf(pixels, input, nonFinite, error);
  if (image.empty())
  {
    vtkErrorMacro("Cannot compute a saliency map: " << error << ".");
    return false;
  }
  if (nonFinite > 0)
  {
    vtkWarningMacro(<< nonFinite << " non-finite pixel value(s) were taken as 0.");
  }

  core::SaliencyParameters p;
  p.PyramidLevels = this->PyramidLevels;
  p.CenterMin = this->CenterMin;
  p.CenterMax = std::max(this->CenterMin, this->CenterMax);
  p.DeltaMin = this->DeltaMin;
  p.DeltaMax = std::max(this->DeltaMin, this->DeltaMax);
  p.OutputScale = this->OutputScale;
  p.IntensityWeight = this->IntensityWeight;
  p.ColorWeight = this->ColorWeight;
  p.OrientationWeight = this->OrientationWeight;
  p.Gabor.Wavelength = this->GaborWavelength;
  p.Gabor.Sigma = this->GaborSigma;
  p.Gabor.AspectRatio = this->GaborAspectRatio;
  const core::SaliencyResult result = core::ComputeSaliency(image, p, this->ConspicuityMaps != 0);
  for (const std::string& warning : result.Warnings)
  {
    vtkWarningMacro(<< "Saliency: " << warning << ".");
  }

  const char* name = this->OutputArrayName ? this->OutputArrayName : "Saliency";
  plumbing::AddMap(output, name, result.Saliency, inExt, outExt);
  output->GetPointData()->SetActiveScalars(name);
  if (this->ConspicuityMaps)
  {
    plumbing::AddMap(output, "IntensityConspicuity", result.Intensity, inExt, outExt);
    plumbing::AddMap(output, "ColorConspicuity", result.Color, inExt, outExt);
    plumbing::AddMap(output, "OrientationConspicuity", result.Orientation, inExt, outExt);
  }
  vtkNew<vtkStringArray> channels;
  channels->SetName("SaliencyChannels");
  channels->InsertNextValue(
    result.UsedColor ? "intensity color orientation" : "intensity orientation");
  output->GetFieldData()->AddArray(channels);
  return true;
}

//------------------------------------------------------------------------------
void vtkSaliencyMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PyramidLevels: " << this->PyramidLevels << "\n";
  os << indent << "Center: [" << this->CenterMin << ", " << this->CenterMax << "]\n";
  os << indent << "Delta: [" << this->DeltaMin << ", " << this->DeltaMax << "]\n";
  os << indent << "OutputScale: " << this->OutputScale << "\n";
  os << indent << "Weights (I, C, O): " << this->IntensityWeight << ", " << this->ColorWeight
     << ", " << this->OrientationWeight << "\n";
  os << indent << "Gabor (wavelength, sigma, aspect): " << this->GaborWavelength << ", "
     << this->GaborSigma << ", " << this->GaborAspectRatio << "\n";
  os << indent << "ConspicuityMaps: " << this->ConspicuityMaps << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
}
