// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGaborOrientationField.h"

#include "AccentPencilImagePlumbing.h"
#include "AccentPencilSetMacros.h"
#include "Core/Drawing.h"
#include "Core/OrientationField.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

namespace core = accentpencil::core;
namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkGaborOrientationField);

accentPencilSetClampedDoubleMacro(vtkGaborOrientationField, GaborWavelength, 1.0, 64.0);
accentPencilSetClampedDoubleMacro(vtkGaborOrientationField, GaborSigma, 0.3, 32.0);
accentPencilSetClampedDoubleMacro(vtkGaborOrientationField, GaborAspectRatio, 0.05, 4.0);
accentPencilSetClampedDoubleMacro(vtkGaborOrientationField, Smoothing, 0.0, 32.0);

vtkGaborOrientationField::vtkGaborOrientationField()
{
  const accentpencil::core::DrawingParameters defaults; // the one source of the defaults
  this->Depth = defaults.Depth;
  this->GaborWavelength = defaults.Gabor.Wavelength;
  this->GaborSigma = defaults.Gabor.Sigma;
  this->GaborAspectRatio = defaults.Gabor.AspectRatio;
  this->Smoothing = defaults.FieldSmoothing;
  this->SetOutputArrayName("Orientation");
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "DrawMap");
}

vtkGaborOrientationField::~vtkGaborOrientationField()
{
  this->SetOutputArrayName(nullptr);
}

bool vtkGaborOrientationField::ExecuteStage(vtkInformationVector** inputVector, vtkImageData* input,
  vtkImageData* output, const int[6], const int outExt[6])
{
  vtkDataArray* pixels = this->GetStageArray(0, inputVector, input, nullptr, "image", 1, 2, 3, 4);
  vtkDataArray* drawMap = this->GetStageArray(1, inputVector, input, "DrawMap", "Draw Map", 1);
  if (!pixels || !drawMap)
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
  core::GaborParameters gabor;
  gabor.Wavelength = this->GaborWavelength;
  gabor.Sigma = this->GaborSigma;
  gabor.AspectRatio = this->GaborAspectRatio;
  const cv::Mat field = core::AccentedOrientationField(
    grey, plumbing::ArrayToMap(drawMap, w, h), this->Depth, gabor, this->Smoothing);
  const char* name = this->OutputArrayName ? this->OutputArrayName : "Orientation";
  plumbing::AddField(output, name, field, input, outExt);
  output->GetPointData()->SetActiveVectors(name);
  return true;
}

void vtkGaborOrientationField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Depth: " << this->Depth << "\n";
  os << indent << "Gabor (wavelength, sigma, aspect): " << this->GaborWavelength << ", "
     << this->GaborSigma << ", " << this->GaborAspectRatio << "\n";
  os << indent << "Smoothing: " << this->Smoothing << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
}
