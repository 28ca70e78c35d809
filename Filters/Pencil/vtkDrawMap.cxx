// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDrawMap.h"

#include "AccentPencilImagePlumbing.h"
#include "AccentPencilPencilInputs.h"
#include "AccentPencilSetMacros.h"
#include "Core/DrawMap.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

namespace core = accentpencil::core;
namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkDrawMap);

static_assert(vtkDrawMap::NO_FOCUS == static_cast<int>(accentpencil::core::FocusMode::None) &&
    vtkDrawMap::BLEND == static_cast<int>(accentpencil::core::FocusMode::Blend) &&
    vtkDrawMap::REPLACE == static_cast<int>(accentpencil::core::FocusMode::Replace),
  "the focus modes are the core's");

accentPencilSetClampedDoubleMacro(vtkDrawMap, FullDetailShare, 0.0, 1.0);
accentPencilSetClampedDoubleMacro(vtkDrawMap, OmittedShare, 0.0, 1.0);
accentPencilSetClampedDoubleMacro(vtkDrawMap, Exponent, 0.05, 4.0);
accentPencilSetClampedDoubleMacro(vtkDrawMap, SigmaFraction, 0.0, 1.0);
accentPencilSetClampedDoubleMacro(vtkDrawMap, FocusRadius, 0.0, VTK_DOUBLE_MAX);
accentPencilSetClampedDoubleMacro(vtkDrawMap, FocusWeight, 0.0, 1.0);
accentPencilSetFiniteVector3Macro(vtkDrawMap, FocusPoint);

//------------------------------------------------------------------------------
static_assert(static_cast<int>(accentpencil::core::DetailMapping::Linear) == vtkDrawMap::LINEAR &&
    static_cast<int>(accentpencil::core::DetailMapping::Plateau) == vtkDrawMap::PLATEAU,
  "vtkDrawMap's enum names the core's values");

vtkDrawMap::vtkDrawMap()
{
  const accentpencil::core::DrawMapParameters drawMap; // the one source of the defaults
  const accentpencil::core::FocusParameters focus;
  this->Exponent = drawMap.Exponent;
  this->SigmaFraction = drawMap.SigmaFraction;
  this->FocusWeight = focus.Weight;
  const accentpencil::core::DetailParameters defaults; // the one source of the defaults
  this->DetailMapping = static_cast<int>(defaults.Mapping);
  this->FullDetailShare = defaults.FullDetailShare;
  this->OmittedShare = defaults.OmittedShare;
  this->SetOutputArrayName("DrawMap");
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Saliency");
}

//------------------------------------------------------------------------------
vtkDrawMap::~vtkDrawMap()
{
  this->SetOutputArrayName(nullptr);
  this->SetFocusMaskArrayName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkDrawMap::ExecuteStage(vtkInformationVector** inputVector, vtkImageData* input,
  vtkImageData* output, const int inExt[6], const int outExt[6])
{
  vtkDataArray* saliencyArray =
    this->GetStageArray(0, inputVector, input, "Saliency", "saliency", 1);
  if (!saliencyArray)
  {
    return false;
  }
  int width = 0, height = 0;
  plumbing::ImageSize(input, width, height);
  const cv::Mat saliency = plumbing::ArrayToMap(saliencyArray, width, height);

  core::FocusParameters focus;
  focus.Mode = static_cast<core::FocusMode>(this->FocusMode);
  focus.Weight = this->FocusWeight;
  std::string error, warning;
  if (this->FocusMode != NO_FOCUS &&
    !plumbing::FocusInPixels(input, inExt, this->FocusPoint, this->FocusRadius,
      this->FocusMaskArrayName, focus, error, warning))
  {
    vtkErrorMacro("Cannot compute a Draw Map: " << error << ".");
    return false;
  }
  core::DrawMapParameters p;
  p.Exponent = this->Exponent;
  p.SigmaFraction = this->SigmaFraction;
  core::DetailParameters detail;
  detail.Mapping = static_cast<core::DetailMapping>(this->DetailMapping);
  detail.FullDetailShare = this->FullDetailShare;
  detail.OmittedShare = this->OmittedShare;
  const cv::Mat level = core::FocusedDrawMap(saliency, focus, p, detail, this->Uniform != 0);
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  const char* name = this->OutputArrayName ? this->OutputArrayName : "DrawMap";
  plumbing::AddMap(output, name, level, inExt, outExt);
  output->GetPointData()->SetActiveScalars(name);
  return true;
}

//------------------------------------------------------------------------------
void vtkDrawMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Exponent: " << this->Exponent << "\n";
  os << indent << "SigmaFraction: " << this->SigmaFraction << "\n";
  os << indent << "DetailMapping: " << (this->DetailMapping == LINEAR ? "LINEAR" : "PLATEAU")
     << "\n";
  os << indent << "FullDetailShare: " << this->FullDetailShare << "\n";
  os << indent << "OmittedShare: " << this->OmittedShare << "\n";
  os << indent << "FocusMode: " << this->FocusMode << "\n";
  os << indent << "FocusPoint: " << this->FocusPoint[0] << ", " << this->FocusPoint[1] << ", "
     << this->FocusPoint[2] << "\n";
  os << indent << "FocusRadius: " << this->FocusRadius << "\n";
  os << indent
     << "FocusMaskArrayName: " << (this->FocusMaskArrayName ? this->FocusMaskArrayName : "(none)")
     << "\n";
  os << indent << "FocusWeight: " << this->FocusWeight << "\n";
  os << indent << "Uniform: " << this->Uniform << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
}
