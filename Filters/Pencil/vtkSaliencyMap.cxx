// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSaliencyMap.h"

#include "AccentPencilImagePlumbing.h"
#include "AccentPencilSetMacros.h"
#include "Core/Attention.h"

static_assert(
  static_cast<int>(accentpencil::core::AttentionModel::Itti1998) == vtkSaliencyMap::ITTI_1998 &&
    static_cast<int>(accentpencil::core::AttentionModel::IttiWithCues) ==
      vtkSaliencyMap::ITTI_WITH_CUES &&
    static_cast<int>(accentpencil::core::SaliencyNormalization::Global1998) ==
      vtkSaliencyMap::GLOBAL_1998 &&
    static_cast<int>(accentpencil::core::SaliencyNormalization::Iterative2001) ==
      vtkSaliencyMap::ITERATIVE_2001,
  "vtkSaliencyMap's enums name the core's values");

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

namespace core = accentpencil::core;
namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkSaliencyMap);

accentPencilSetClampedDoubleMacro(vtkSaliencyMap, SaliencyWeight, 0.0, 10.0);
accentPencilSetClampedDoubleMacro(vtkSaliencyMap, FaceWeight, 0.0, 10.0);
accentPencilSetClampedDoubleMacro(vtkSaliencyMap, CenterPriorWeight, 0.0, 10.0);
accentPencilSetClampedDoubleMacro(vtkSaliencyMap, CenterPriorSigma, 0.01, 10.0);
accentPencilSetClampedDoubleMacro(vtkSaliencyMap, IntensityWeight, 0.0, 10.0);
accentPencilSetClampedDoubleMacro(vtkSaliencyMap, ColorWeight, 0.0, 10.0);
accentPencilSetClampedDoubleMacro(vtkSaliencyMap, OrientationWeight, 0.0, 10.0);
accentPencilSetClampedDoubleMacro(vtkSaliencyMap, GaborWavelength, 1.0, 64.0);
accentPencilSetClampedDoubleMacro(vtkSaliencyMap, GaborSigma, 0.3, 32.0);
accentPencilSetClampedDoubleMacro(vtkSaliencyMap, GaborAspectRatio, 0.05, 4.0);

//------------------------------------------------------------------------------
vtkSaliencyMap::vtkSaliencyMap()
{
  const core::AttentionParameters defaults; // the one source of the defaults
  this->Model = static_cast<int>(defaults.Model);
  this->Normalization = static_cast<int>(defaults.Saliency.Normalization);
  this->NormalizationIterations = defaults.Saliency.NormalizationIterations;
  this->WorkingSize = defaults.Saliency.WorkingSize;
  this->SaliencyWeight = defaults.SaliencyWeight;
  this->FaceWeight = defaults.FaceWeight;
  this->CenterPriorWeight = defaults.CenterWeight;
  this->CenterPriorSigma = defaults.CenterSigma;
  this->DetectHumanFaces = defaults.Faces.HumanFaces;
  this->DetectCatFaces = defaults.Faces.CatFaces;
  this->SetOutputArrayName("Saliency");
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkSaliencyMap::~vtkSaliencyMap()
{
  this->SetOutputArrayName(nullptr);
  this->SetFaceCascadeDirectory(nullptr);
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
  plumbing::PixelReading reading;
  std::string error;
  const cv::Mat image = plumbing::ImageOf(pixels, input, reading, error);
  if (image.empty())
  {
    vtkErrorMacro("Cannot compute a saliency map: " << error << ".");
    return false;
  }
  this->Warn(reading.Warning());

  core::AttentionParameters attention;
  attention.Model = static_cast<core::AttentionModel>(this->Model);
  attention.SaliencyWeight = this->SaliencyWeight;
  attention.FaceWeight = this->FaceWeight;
  attention.CenterWeight = this->CenterPriorWeight;
  attention.CenterSigma = this->CenterPriorSigma;
  attention.Faces.HumanFaces = this->DetectHumanFaces != 0;
  attention.Faces.CatFaces = this->DetectCatFaces != 0;
  attention.Faces.CascadeDirectory = this->FaceCascadeDirectory ? this->FaceCascadeDirectory : "";
  // The plane's second axis points up, so its row 0 is the picture's bottom.
  attention.Faces.RowsFromBottom = true;
  core::SaliencyParameters& p = attention.Saliency;
  p.Normalization = static_cast<core::SaliencyNormalization>(this->Normalization);
  p.NormalizationIterations = this->NormalizationIterations;
  p.WorkingSize = this->WorkingSize;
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
  const core::AttentionResult attended =
    core::ComputeAttention(image, attention, this->ConspicuityMaps != 0);
  for (const std::string& warning : attended.Warnings)
  {
    vtkWarningMacro(<< "Saliency: " << warning << ".");
  }
  const core::SaliencyResult& result = attended.Itti;

  const char* name = this->OutputArrayName ? this->OutputArrayName : "Saliency";
  plumbing::AddMap(output, name, attended.Attention, inExt, outExt);
  if (this->Model == ITTI_WITH_CUES)
  {
    plumbing::AddMap(output, "IttiSaliency", result.Saliency, inExt, outExt);
    if (!attended.Faces.empty())
    {
      plumbing::AddMap(output, "FaceAttention", attended.Faces, inExt, outExt);
    }
    if (!attended.CenterPrior.empty())
    {
      plumbing::AddMap(output, "CenterPrior", attended.CenterPrior, inExt, outExt);
    }
  }
  output->GetPointData()->SetActiveScalars(name);
  if (this->ConspicuityMaps)
  {
    plumbing::AddMap(output, "IntensityConspicuity", result.Intensity, inExt, outExt);
    plumbing::AddMap(output, "ColorConspicuity", result.Color, inExt, outExt);
    plumbing::AddMap(output, "OrientationConspicuity", result.Orientation, inExt, outExt);
  }
  plumbing::AddAttentionFieldData(output,
    this->Model == ITTI_WITH_CUES ? static_cast<int>(attended.Detections.size()) : -1,
    result.UsedColor);
  return true;
}

//------------------------------------------------------------------------------
void vtkSaliencyMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Model: " << (this->Model == ITTI_1998 ? "ITTI_1998" : "ITTI_WITH_CUES") << "\n";
  os << indent
     << "Normalization: " << (this->Normalization == GLOBAL_1998 ? "GLOBAL_1998" : "ITERATIVE_2001")
     << "\n";
  os << indent << "NormalizationIterations: " << this->NormalizationIterations << "\n";
  os << indent << "WorkingSize: " << this->WorkingSize << "\n";
  os << indent << "Cue weights (saliency, faces, centre prior): " << this->SaliencyWeight << ", "
     << this->FaceWeight << ", " << this->CenterPriorWeight << "\n";
  os << indent << "CenterPriorSigma: " << this->CenterPriorSigma << "\n";
  os << indent << "DetectHumanFaces: " << this->DetectHumanFaces << "\n";
  os << indent << "DetectCatFaces: " << this->DetectCatFaces << "\n";
  os << indent << "FaceCascadeDirectory: "
     << (this->FaceCascadeDirectory ? this->FaceCascadeDirectory : "(built-in)") << "\n";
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
