// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAccentedPencilDrawing.h"

#include "AccentPencilImagePlumbing.h"
#include "AccentPencilSetMacros.h"
#include "Core/Attention.h"
#include "Core/DrawMap.h"
#include "vtkDrawMap.h"
#include "vtkGaborOrientationField.h"
#include "vtkMultiResolutionImage.h"
#include "vtkPencilComposite.h"
#include "vtkPencilEdges.h"
#include "vtkPencilStrokes.h"
#include "vtkSaliencyMap.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkTrivialProducer.h"

#include <algorithm>
#include <string>
#include <vector>

namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkAccentedPencilDrawing);

accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, FaceWeight, 0.0, 100.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, CenterPriorWeight, 0.0, 100.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, FullDetailShare, 0.0, 1.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, OmittedShare, 0.0, 1.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, EdgeOffset, -1.0, 1.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, EdgeNoiseThreshold, 0.0, 1.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, FieldSmoothing, 0.0, 32.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, SigmaFraction, 0.0, 1.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, ContrastTop, 0.0, 4.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, ContrastBottom, 0.0, 4.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, FocusRadius, 0.0, VTK_DOUBLE_MAX);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, FocusWeight, 0.0, 1.0);
accentPencilSetClampedDoubleMacro(vtkAccentedPencilDrawing, PaperStrength, 0.0, 1.0);
accentPencilSetFiniteVector3Macro(vtkAccentedPencilDrawing, FocusPoint);

vtkAccentedPencilDrawing::vtkAccentedPencilDrawing()
{
  const accentpencil::core::AttentionParameters attention;
  const accentpencil::core::DetailParameters detail;
  this->AttentionModel = static_cast<int>(attention.Model);
  this->FaceWeight = attention.FaceWeight;
  this->CenterPriorWeight = attention.CenterWeight;
  this->DetailMapping = static_cast<int>(detail.Mapping);
  this->FullDetailShare = detail.FullDetailShare;
  this->OmittedShare = detail.OmittedShare;
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkAccentedPencilDrawing::~vtkAccentedPencilDrawing()
{
  this->SetFocusMaskArrayName(nullptr);
}

int vtkAccentedPencilDrawing::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkAccentedPencilDrawing::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), VTK_UNSIGNED_CHAR, 3);
  return 1;
}

int vtkAccentedPencilDrawing::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  plumbing::RequestWholeExtent(inputVector[0]);
  plumbing::RequestWholeExtent(inputVector[1]);
  return 1;
}

int vtkAccentedPencilDrawing::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  plumbing::ClearStaleAbort(this);
  plumbing::ImageRequest request;
  std::string error;
  const int begun = plumbing::BeginImageRequest(inputVector, outputVector, request, error);
  if (begun <= 0)
  {
    if (begun < 0)
    {
      vtkErrorMacro("Cannot draw: " << error << ".");
    }
    return begun == 0 ? 1 : 0;
  }

  // The internal pipeline runs on a shallow copy of the whole input. Every stage that
  // reads the photograph names its array: the active scalars change along the chain.
  int association = -1;
  vtkDataArray* pixels = plumbing::FallBackToDefaultArray(
    this->GetInputArrayToProcess(0, inputVector, association), this->GetInputArrayInformation(0),
    request.Input, vtkDataSetAttributes::SCALARS, nullptr, association);
  if (!plumbing::CheckInputArray(pixels, association, "image", { 1, 2, 3, 4 }, error))
  {
    vtkErrorMacro("Cannot draw: " << error << ".");
    return 0;
  }
  vtkNew<vtkImageData> photo;
  photo->ShallowCopy(request.Input);
  std::string pixelsName = pixels->GetName() ? pixels->GetName() : "";
  if (pixelsName.empty())
  {
    pixelsName = "Photograph";
    vtkSmartPointer<vtkDataArray> named;
    named.TakeReference(pixels->NewInstance());
    named->ShallowCopy(pixels);
    named->SetName(pixelsName.c_str());
    photo->GetPointData()->AddArray(named);
  }
  vtkNew<vtkTrivialProducer> source;
  source->SetOutput(photo);

  vtkNew<vtkSaliencyMap> saliency;
  saliency->SetInputConnection(source->GetOutputPort());
  saliency->SetModel(this->AttentionModel);
  if (this->AttentionModel == vtkSaliencyMap::ITTI_1998)
  {
    saliency->SetNormalizationToGlobal1998(); // the paper's model exactly
  }
  saliency->SetFaceWeight(this->FaceWeight);
  saliency->SetCenterPriorWeight(this->CenterPriorWeight);
  saliency->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, pixelsName.c_str());
  vtkNew<vtkDrawMap> drawMap;
  drawMap->SetInputConnection(saliency->GetOutputPort());
  drawMap->SetSigmaFraction(this->SigmaFraction);
  drawMap->SetUniform(this->Uniform);
  drawMap->SetDetailMapping(this->DetailMapping);
  drawMap->SetFullDetailShare(this->FullDetailShare);
  drawMap->SetOmittedShare(this->OmittedShare);
  drawMap->SetFocusMode(this->FocusMode);
  drawMap->SetFocusPoint(this->FocusPoint);
  drawMap->SetFocusRadius(this->FocusRadius);
  drawMap->SetFocusWeight(this->FocusWeight);
  drawMap->SetFocusMaskArrayName(this->FocusMaskArrayName);
  vtkNew<vtkGaborOrientationField> field;
  field->SetInputConnection(drawMap->GetOutputPort());
  field->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, pixelsName.c_str());
  field->SetDepth(this->Depth);
  // Uniform is Mao et al. 2001 as published, the baseline the accentuation is judged
  // against: the paper's field (no smoothing) and the photo's contrast at every layer.
  const bool published = this->Uniform != 0;
  field->SetSmoothing(published ? 0.0 : this->FieldSmoothing);
  vtkNew<vtkMultiResolutionImage> multiResolution;
  multiResolution->SetInputConnection(field->GetOutputPort());
  multiResolution->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, pixelsName.c_str());
  multiResolution->SetDepth(this->Depth);
  multiResolution->SetContrastTop(published ? 1.0 : this->ContrastTop);
  multiResolution->SetContrastBottom(published ? 1.0 : this->ContrastBottom);
  vtkNew<vtkPencilEdges> edges;
  edges->SetInputConnection(multiResolution->GetOutputPort());
  edges->SetOffset(this->EdgeOffset);
  edges->SetNoiseThreshold(this->EdgeNoiseThreshold);
  edges->SetKernelHalfLength(this->EdgeLength);
  edges->SetAlgorithm(this->LICAlgorithm);
  vtkNew<vtkPencilStrokes> strokes;
  strokes->SetInputConnection(edges->GetOutputPort());
  strokes->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, pixelsName.c_str());
  strokes->SetDepth(this->Depth);
  strokes->SetContrastTop(published ? 1.0 : this->ContrastTop);
  strokes->SetContrastBottom(published ? 1.0 : this->ContrastBottom);
  strokes->SetKernelHalfLength(this->StrokeLength);
  strokes->SetSeed(this->Seed);
  strokes->SetAlgorithm(this->LICAlgorithm);
  vtkNew<vtkPencilComposite> composite;
  composite->SetInputConnection(strokes->GetOutputPort());
  composite->SetPaperStrength(this->PaperStrength);
  composite->SetSeed(this->Seed);
  vtkNew<vtkTrivialProducer> paperSource;
  if (vtkImageData* paper = vtkImageData::GetData(inputVector[1]))
  {
    paperSource->SetOutput(paper);
    composite->SetInputConnection(1, paperSource->GetOutputPort());
  }

  // Each stage's progress is a share of ours; errors surface as ours.
  vtkAlgorithm* stages[] = { saliency, drawMap, field, multiResolution, edges, strokes, composite };
  const double shares[] = { 0.1, 0.02, 0.2, 0.03, 0.2, 0.4, 0.05 };
  // What a user reads beside the progress bar (ParaView shows the progress text).
  const char* labels[] = { "Pencil drawing: saliency map", "Pencil drawing: Draw Map",
    "Pencil drawing: orientation field", "Pencil drawing: multi-resolution image",
    "Pencil drawing: edges", "Pencil drawing: strokes", "Pencil drawing: composite" };
  struct Relay
  {
    vtkAccentedPencilDrawing* Self;
    double Start, Share;
    const char* Label;
  };
  std::vector<Relay> relays;
  relays.reserve(7);
  double start = 0.0;
  std::vector<vtkSmartPointer<vtkCallbackCommand>> callbacks;
  for (int s = 0; s < 7; ++s)
  {
    relays.push_back({ this, start, shares[s], labels[s] });
    start += shares[s];
    auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
    cb->SetClientData(&relays.back());
    cb->SetCallback(
      [](vtkObject* caller, unsigned long, void* client, void*)
      {
        auto* relay = static_cast<Relay*>(client);
        auto* stage = static_cast<vtkAlgorithm*>(caller);
        relay->Self->SetProgressText(relay->Label);
        relay->Self->UpdateProgress(relay->Start + relay->Share * stage->GetProgress());
        // After our own progress event, so an abort asked in answer to it (ParaView's
        // Abort, a script's observer) stops the running stage at once.
        if (relay->Self->GetAbortExecute())
        {
          stage->SetAbortExecute(1);
        }
      });
    stages[s]->AddObserver(vtkCommand::ProgressEvent, cb);
    callbacks.push_back(cb);
  }
  // A stage's error and warnings become ours, in its own words: observers of the drawing
  // (ParaView's Output Messages, a script) hear what went wrong, not only that something
  // did, and a warning several stages give (about the photograph) is given once.
  struct Heard
  {
    std::string FirstError;
    std::vector<std::string> Warnings;
  } heard;
  auto onMessage = vtkSmartPointer<vtkCallbackCommand>::New();
  onMessage->SetClientData(&heard);
  onMessage->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void* message)
    {
      if (!message)
      {
        return;
      }
      // "ERROR: In <file>, line <n>\n<class> (<address>): <what>": keep <what>.
      std::string text = static_cast<const char*>(message);
      const size_t at = text.find("): ");
      text = at == std::string::npos ? text : text.substr(at + 3);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      {
        text.pop_back();
      }
      auto* to = static_cast<Heard*>(client);
      if (event == vtkCommand::ErrorEvent && to->FirstError.empty())
      {
        to->FirstError = text;
      }
      else if (event == vtkCommand::WarningEvent &&
        std::find(to->Warnings.begin(), to->Warnings.end(), text) == to->Warnings.end())
      {
        to->Warnings.push_back(text);
      }
    });
  for (vtkAlgorithm* stage : stages)
  {
    for (vtkObject* speaker :
      { static_cast<vtkObject*>(stage), static_cast<vtkObject*>(stage->GetExecutive()) })
    {
      speaker->AddObserver(vtkCommand::ErrorEvent, onMessage);
      speaker->AddObserver(vtkCommand::WarningEvent, onMessage);
    }
  }
  composite->Update();
  this->SetProgressText(nullptr);
  for (const std::string& warning : heard.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (this->GetAbortExecute())
  {
    return plumbing::EndAborted(this, request.Output);
  }
  vtkImageData* drawing = composite->GetOutput();
  if (!drawing || !drawing->GetPointData()->GetArray("PencilRGB"))
  {
    vtkErrorMacro(
      "Cannot draw: " << (heard.FirstError.empty() ? "a stage failed" : heard.FirstError));
    return 0;
  }
  plumbing::PassImageData(drawing, request.Output);
  request.Output->GetPointData()->SetActiveScalars("PencilRGB");
  return 1;
}

void vtkAccentedPencilDrawing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AttentionModel: " << this->AttentionModel << "\n";
  os << indent << "FaceWeight: " << this->FaceWeight << "\n";
  os << indent << "CenterPriorWeight: " << this->CenterPriorWeight << "\n";
  os << indent << "DetailMapping: " << this->DetailMapping << "\n";
  os << indent << "FullDetailShare: " << this->FullDetailShare << "\n";
  os << indent << "OmittedShare: " << this->OmittedShare << "\n";
  os << indent << "Depth: " << this->Depth << "\n";
  os << indent << "StrokeLength: " << this->StrokeLength << "\n";
  os << indent << "EdgeOffset: " << this->EdgeOffset << "\n";
  os << indent << "EdgeNoiseThreshold: " << this->EdgeNoiseThreshold << "\n";
  os << indent << "EdgeLength: " << this->EdgeLength << "\n";
  os << indent << "SigmaFraction: " << this->SigmaFraction << "\n";
  os << indent << "FieldSmoothing: " << this->FieldSmoothing << "\n";
  os << indent << "Contrast (top, bottom): " << this->ContrastTop << ", " << this->ContrastBottom
     << "\n";
  os << indent << "FocusMode: " << this->FocusMode << "\n";
  os << indent << "FocusPoint: " << this->FocusPoint[0] << ", " << this->FocusPoint[1] << ", "
     << this->FocusPoint[2] << "\n";
  os << indent << "FocusRadius: " << this->FocusRadius << "\n";
  os << indent << "FocusWeight: " << this->FocusWeight << "\n";
  os << indent
     << "FocusMaskArrayName: " << (this->FocusMaskArrayName ? this->FocusMaskArrayName : "(none)")
     << "\n";
  os << indent << "PaperStrength: " << this->PaperStrength << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Uniform: " << this->Uniform << "\n";
  os << indent << "LICAlgorithm: " << this->LICAlgorithm << "\n";
}
