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
int vtkSaliencyMap::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSaliencyMap::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  plumbing::RequestWholeExtent(inputVector[0]); // N(.) is a global operator
  return 1;
}

//------------------------------------------------------------------------------
int vtkSaliencyMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  plumbing::ImageRequest request;
  std::string error;
  const int begun = plumbing::BeginImageRequest(inputVector, outputVector, request, error);
  if (begun <= 0)
  {
    if (begun < 0)
    {
      vtkErrorMacro("Cannot compute a saliency map: " << error << ".");
    }
    return begun == 0 ? 1 : 0;
  }
  int association = -1;
  vtkDataArray* pixels = plumbing::FallBackToDefaultArray(
    this->GetInputArrayToProcess(0, inputVector, association), this->GetInputArrayInformation(0),
    request.Input, vtkDataSetAttributes::SCALARS, nullptr, association);
  if (!plumbing::CheckInputArray(pixels, association, "image", { 1, 2, 3, 4 }, error))
  {
    vtkErrorMacro("Cannot compute a saliency map: " << error << ".");
    return 0;
  }
  vtkIdType nonFinite = 0;
  const cv::Mat image =
    plumbing::ArrayToImage(pixels, request.Width, request.Height, nonFinite, error);
  if (image.empty())
  {
    vtkErrorMacro("Cannot compute a saliency map: " << error << ".");
    return 0;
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
  this->UpdateProgress(0.1);
  const core::SaliencyResult result = core::ComputeSaliency(image, p, this->ConspicuityMaps != 0);
  for (const std::string& warning : result.Warnings)
  {
    vtkWarningMacro(<< "Saliency: " << warning << ".");
  }

  const char* name = this->OutputArrayName ? this->OutputArrayName : "Saliency";
  plumbing::AddMapToOutput(request, name, result.Saliency);
  request.Output->GetPointData()->SetActiveScalars(name);
  if (this->ConspicuityMaps)
  {
    plumbing::AddMapToOutput(request, "IntensityConspicuity", result.Intensity);
    plumbing::AddMapToOutput(request, "ColorConspicuity", result.Color);
    plumbing::AddMapToOutput(request, "OrientationConspicuity", result.Orientation);
  }
  vtkNew<vtkStringArray> channels;
  channels->SetName("SaliencyChannels");
  channels->InsertNextValue(
    result.UsedColor ? "intensity color orientation" : "intensity orientation");
  request.Output->GetFieldData()->AddArray(channels);
  this->UpdateProgress(1.0);
  return 1;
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
