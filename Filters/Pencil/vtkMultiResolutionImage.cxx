// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMultiResolutionImage.h"

#include "AccentPencilImagePlumbing.h"
#include "AccentPencilSetMacros.h"
#include "Core/MultiResolution.h"
#include "Core/Pyramid.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

namespace core = accentpencil::core;
namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkMultiResolutionImage);

accentPencilSetClampedDoubleMacro(vtkMultiResolutionImage, ContrastTop, 0.0, 4.0);
accentPencilSetClampedDoubleMacro(vtkMultiResolutionImage, ContrastBottom, 0.0, 4.0);

vtkMultiResolutionImage::vtkMultiResolutionImage()
{
  const accentpencil::core::MultiResolutionParameters defaults; // the one source
  this->Depth = defaults.Depth;
  this->ContrastTop = defaults.ContrastTop;
  this->ContrastBottom = defaults.ContrastBottom;
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "DrawMap");
}

vtkMultiResolutionImage::~vtkMultiResolutionImage() = default;

bool vtkMultiResolutionImage::ExecuteStage(vtkInformationVector** inputVector, vtkImageData* input,
  vtkImageData* output, const int inExt[6], const int outExt[6])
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
  core::MultiResolutionParameters p;
  p.Depth = this->Depth;
  p.ContrastTop = this->ContrastTop;
  p.ContrastBottom = this->ContrastBottom;
  const cv::Mat mi = core::MultiResolutionImage(
    core::MultiContrastPyramid(grey, p), plumbing::ArrayToMap(drawMap, w, h));
  plumbing::AddMap(output, "MultiResolution", mi, inExt, outExt);
  output->GetPointData()->SetActiveScalars("MultiResolution");
  return true;
}

void vtkMultiResolutionImage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Depth: " << this->Depth << "\n";
  os << indent << "ContrastTop: " << this->ContrastTop << "\n";
  os << indent << "ContrastBottom: " << this->ContrastBottom << "\n";
}
