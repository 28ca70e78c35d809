// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPencilStageAlgorithm.h"

#include "vtkAbstractArray.h"
#include "vtkInformationIntegerKey.h"
#include "vtkPointData.h"

#include "AccentPencilImagePlumbing.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"

namespace plumbing = accentpencil::plumbing;

//------------------------------------------------------------------------------
vtkPencilStageAlgorithm::vtkPencilStageAlgorithm() = default;
vtkPencilStageAlgorithm::~vtkPencilStageAlgorithm() = default;

//------------------------------------------------------------------------------
int vtkPencilStageAlgorithm::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPencilStageAlgorithm::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    plumbing::RequestWholeExtent(inputVector[port]);
  }
  return 1;
}

vtkInformationKeyMacro(vtkPencilStageAlgorithm, STAGE_OUTPUT, Integer);

//------------------------------------------------------------------------------
int vtkPencilStageAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  plumbing::ClearStaleAbort(this);
  plumbing::ImageRequest request;
  std::string error;
  const int begun = plumbing::BeginImageRequest(inputVector, outputVector, request, error);
  if (begun < 0)
  {
    vtkErrorMacro("Cannot compute " << this->GetStageName() << ": " << error << ".");
    return 0;
  }
  if (begun == 0)
  {
    return 1; // an empty piece is no error
  }
  this->UpdateProgress(0.0);
  const bool ok = !this->GetAbortExecute() &&
    this->ExecuteStage(
      inputVector, request.Input, request.Output, request.InputExtent, request.OutputExtent);
  if (this->GetAbortExecute())
  {
    return plumbing::EndAborted(this, request.Output);
  }
  if (ok)
  {
    MarkStageOutputs(request.Input, request.Output);
  }
  this->UpdateProgress(1.0);
  return ok ? 1 : 0;
}

//------------------------------------------------------------------------------
void vtkPencilStageAlgorithm::MarkStageOutputs(vtkImageData* input, vtkImageData* output)
{
  // The output arrays with a name the input has not (a piece's passed arrays are copies,
  // so pointers would not tell).
  vtkPointData* in = input->GetPointData();
  vtkPointData* out = output->GetPointData();
  for (int a = 0; a < out->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = out->GetAbstractArray(a);
    const char* name = array ? array->GetName() : nullptr;
    if (name && !in->GetAbstractArray(name))
    {
      array->GetInformation()->Set(vtkPencilStageAlgorithm::STAGE_OUTPUT(), 1);
    }
  }
}

//------------------------------------------------------------------------------
bool vtkPencilStageAlgorithm::ReportProgress(double fraction)
{
  this->UpdateProgress(fraction);
  return !this->GetAbortExecute();
}

//------------------------------------------------------------------------------
bool vtkPencilStageAlgorithm::StageStopped()
{
  if (!this->GetAbortExecute())
  {
    vtkErrorMacro(
      "Cannot compute " << this->GetStageName() << ": the LIC kernel rejected its arguments.");
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkPencilStageAlgorithm::Warn(const std::string& text)
{
  if (!text.empty())
  {
    vtkWarningMacro(<< text);
  }
}

//------------------------------------------------------------------------------
vtkDataArray* vtkPencilStageAlgorithm::GetStageArray(int idx, vtkInformationVector** inputVector,
  vtkImageData* input, const char* defaultName, const char* role, int c1, int c2, int c3, int c4)
{
  int association = -1;
  vtkDataArray* array =
    plumbing::FallBackToDefaultArray(this->GetInputArrayToProcess(idx, inputVector, association),
      this->GetInputArrayInformation(idx), input, vtkDataSetAttributes::SCALARS, defaultName,
      association);
  std::vector<int> wanted;
  for (int c : { c1, c2, c3, c4 })
  {
    if (c > 0)
    {
      wanted.push_back(c);
    }
  }
  std::string error;
  const bool ok = plumbing::CheckInputArray(array, association, role, wanted, error);
  if (!ok)
  {
    vtkErrorMacro("Cannot compute " << this->GetStageName() << ": " << error << ".");
    return nullptr;
  }
  return array;
}

//------------------------------------------------------------------------------
void vtkPencilStageAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
