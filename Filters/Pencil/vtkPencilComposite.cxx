// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPencilComposite.h"

#include "AccentPencilImagePlumbing.h"
#include "AccentPencilPencilInputs.h"
#include "AccentPencilSetMacros.h"
#include "Core/Composite.h"
#include "Core/Drawing.h" // the defaults
#include "Noise.h"        // the LIC core

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <opencv2/core.hpp>

namespace core = accentpencil::core;
namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkPencilComposite);

accentPencilSetClampedDoubleMacro(vtkPencilComposite, PaperStrength, 0.0, 1.0);

vtkPencilComposite::vtkPencilComposite()
{
  const accentpencil::core::DrawingParameters defaults; // the one source of the defaults
  this->PaperStrength = defaults.PaperStrength;
  this->Seed = static_cast<int>(defaults.Seed);
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Edges");
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Strokes");
}

vtkPencilComposite::~vtkPencilComposite() = default;

int vtkPencilComposite::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

bool vtkPencilComposite::ExecuteStage(vtkInformationVector** inputVector, vtkImageData* input,
  vtkImageData* output, const int inExt[6], const int outExt[6])
{
  vtkDataArray* edges = this->GetStageArray(0, inputVector, input, "Edges", "edge", 1);
  vtkDataArray* strokes = this->GetStageArray(1, inputVector, input, "Strokes", "stroke", 1);
  if (!edges || !strokes)
  {
    return false;
  }
  int w = 0, h = 0;
  plumbing::ImageSize(input, w, h);
  cv::Mat paper;
  if (vtkImageData* texture = vtkImageData::GetData(inputVector[1]))
  {
    std::string error;
    const cv::Mat tile = plumbing::PaperTile(texture, error);
    if (tile.empty())
    {
      vtkErrorMacro("Cannot use the paper texture (port 1): " << error << ".");
      return false;
    }
    paper = core::TiledPaper(tile, cv::Size(w, h));
  }
  else
  {
    paper = core::ProceduralPaper(cv::Size(w, h), static_cast<std::uint64_t>(this->Seed));
  }
  const cv::Mat pencil = core::PencilComposite(plumbing::ArrayToMap(edges, w, h),
    plumbing::ArrayToMap(strokes, w, h), paper, this->PaperStrength);
  plumbing::AddPencil(output, pencil, inExt, outExt);
  return true;
}

void vtkPencilComposite::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PaperStrength: " << this->PaperStrength << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
