// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDrawMap.h"

#include "AccentPencilImagePlumbing.h"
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

//------------------------------------------------------------------------------
vtkDrawMap::vtkDrawMap()
{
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
int vtkDrawMap::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkDrawMap::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  plumbing::RequestWholeExtent(inputVector[0]); // the blur spans half the image
  return 1;
}

//------------------------------------------------------------------------------
int vtkDrawMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  plumbing::ImageRequest request;
  std::string error;
  const int begun = plumbing::BeginImageRequest(inputVector, outputVector, request, error);
  if (begun <= 0)
  {
    if (begun < 0)
    {
      vtkErrorMacro("Cannot compute a Draw Map: " << error << ".");
    }
    return begun == 0 ? 1 : 0;
  }
  int association = -1;
  vtkDataArray* saliencyArray = plumbing::FallBackToDefaultArray(
    this->GetInputArrayToProcess(0, inputVector, association), this->GetInputArrayInformation(0),
    request.Input, vtkDataSetAttributes::SCALARS, "Saliency", association);
  if (!plumbing::CheckInputArray(saliencyArray, association, "saliency", { 1 }, error))
  {
    vtkErrorMacro("Cannot compute a Draw Map: " << error
                                                << " (run a Saliency Map first, or choose the "
                                                   "array).");
    return 0;
  }
  cv::Mat saliency = plumbing::ArrayToMap(saliencyArray, request.Width, request.Height);

  if (this->FocusMode != NO_FOCUS)
  {
    cv::Mat focus;
    if (this->FocusRadius > 0.0)
    {
      // The focus point and radius in index units of the plane.
      const double* origin = request.Input->GetOrigin();
      const double* spacing = request.Input->GetSpacing();
      const int a = request.Plane.Axes[0], b = request.Plane.Axes[1];
      const double cx = (this->FocusPoint[a] - origin[a]) / spacing[a] - request.InputExtent[2 * a];
      const double cy = (this->FocusPoint[b] - origin[b]) / spacing[b] - request.InputExtent[2 * b];
      const double r = this->FocusRadius / std::sqrt(std::abs(spacing[a] * spacing[b]));
      focus = core::FocusSpot(saliency.size(), cx, cy, r);
    }
    if (this->FocusMaskArrayName && *this->FocusMaskArrayName)
    {
      vtkDataArray* mask = request.Input->GetPointData()->GetArray(this->FocusMaskArrayName);
      if (!mask)
      {
        vtkErrorMacro("Cannot compute a Draw Map: no point array '" << this->FocusMaskArrayName
                                                                    << "' for the focus mask.");
        return 0;
      }
      cv::Mat m = plumbing::ArrayToMap(mask, request.Width, request.Height);
      cv::min(cv::max(m, 0.0), 1.0, m);
      focus = focus.empty() ? m : cv::max(focus, m);
    }
    if (focus.empty())
    {
      vtkWarningMacro("FocusMode is on but there is no focus: set FocusRadius > 0 or "
                      "FocusMaskArrayName; using the saliency alone.");
    }
    else if (this->FocusMode == REPLACE)
    {
      saliency = focus;
    }
    else
    {
      saliency = (1.0 - this->FocusWeight) * saliency + this->FocusWeight * focus;
    }
  }

  core::DrawMapParameters p;
  p.Exponent = this->Exponent;
  p.SigmaFraction = this->SigmaFraction;
  const char* name = this->OutputArrayName ? this->OutputArrayName : "DrawMap";
  plumbing::AddMapToOutput(request, name,
    this->Uniform ? cv::Mat(saliency.size(), CV_32F, cv::Scalar(1.0))
                  : core::ComputeDrawMap(saliency, p));
  request.Output->GetPointData()->SetActiveScalars(name);
  return 1;
}

//------------------------------------------------------------------------------
void vtkDrawMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Exponent: " << this->Exponent << "\n";
  os << indent << "SigmaFraction: " << this->SigmaFraction << "\n";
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
