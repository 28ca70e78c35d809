// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineIntegralConvolution.h"

#include "AccentPencilImagePlumbing.h"
#include "Core/ContrastEnhancement.h"
#include "Core/LineIntegralConvolution.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <vector>

namespace core = accentpencil::core;
namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkLineIntegralConvolution);

namespace
{
core::LICParameters MakeParameters(vtkLineIntegralConvolution* self)
{
  core::LICParameters p;
  p.KernelHalfLength = self->GetKernelHalfLength();
  p.StepSize = self->GetStepSize();
  p.KernelShape = static_cast<core::LICKernelShape>(self->GetKernelShape());
  p.Integrator = static_cast<core::LICIntegrator>(self->GetIntegrator());
  p.VectorMode = static_cast<core::LICVectorMode>(self->GetVectorMode());
  p.Boundary = static_cast<core::LICBoundary>(self->GetBoundary());
  p.Algorithm = static_cast<core::LICAlgorithm>(self->GetAlgorithm());
  p.NormalizeVectors = self->GetNormalizeVectors() != 0;
  p.Iterations = self->GetNumberOfIterations();
  p.StreamlineExtension = self->GetStreamlineExtension();
  return p;
}
} // namespace

//------------------------------------------------------------------------------
vtkLineIntegralConvolution::vtkLineIntegralConvolution()
{
  this->SetNumberOfInputPorts(2);
  this->SetOutputArrayName("LIC");
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
  this->SetInputArrayToProcess(
    1, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkLineIntegralConvolution::~vtkLineIntegralConvolution()
{
  this->SetOutputArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkLineIntegralConvolution::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineIntegralConvolution::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineIntegralConvolution::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int whole[6], ext[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  plumbing::RequestedOutputExtent(outInfo, whole, ext);

  plumbing::ImagePlane plane;
  std::string error;
  if (plumbing::FindImagePlane(whole, plane, error) && ext[0] <= ext[1] && ext[2] <= ext[3] &&
    ext[4] <= ext[5])
  {
    const core::LICParameters p = MakeParameters(this);
    if (p.Boundary == core::LICBoundary::Periodic || this->ContrastEnhancement != NO_ENHANCEMENT)
    {
      std::copy(whole, whole + 6, ext);
    }
    else
    {
      if (p.Algorithm == core::LICAlgorithm::StreamlineReuse)
      {
        // Reuse works on whole tiles of the global grid: round out before padding.
        int a0 = ext[2 * plane.Axes[0]], a1 = ext[2 * plane.Axes[0] + 1] + 1;
        int b0 = ext[2 * plane.Axes[1]], b1 = ext[2 * plane.Axes[1] + 1] + 1;
        core::LICAlignRegionToTiles(a0, a1, b0, b1);
        ext[2 * plane.Axes[0]] = a0;
        ext[2 * plane.Axes[0] + 1] = a1 - 1;
        ext[2 * plane.Axes[1]] = b0;
        ext[2 * plane.Axes[1] + 1] = b1 - 1;
      }
      plumbing::PadExtent(ext, plane, core::LICInputReach(p), whole);
    }
  }
  // Otherwise (a 3D volume, an empty request) pass the request on; RequestData reports.
  plumbing::RequestInputExtent(inputVector[0], ext);
  plumbing::RequestInputExtent(inputVector[1], ext);
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineIntegralConvolution::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  plumbing::ImageRequest request;
  std::string error;
  const int begun = plumbing::BeginImageRequest(inputVector, outputVector, request, error);
  if (begun <= 0)
  {
    if (begun < 0)
    {
      vtkErrorMacro("Cannot compute a LIC: " << error << ".");
    }
    return begun == 0 ? 1 : 0; // an empty piece (e.g. a rank without data) is no error
  }
  vtkImageData* input = request.Input;
  vtkImageData* output = request.Output;
  const int* inExt = request.InputExtent;
  const int* outExt = request.OutputExtent;
  const plumbing::ImagePlane& plane = request.Plane;
  int association = -1;
  vtkDataArray* vectors = plumbing::FallBackToDefaultArray(
    this->GetInputArrayToProcess(0, inputVector, association), this->GetInputArrayInformation(0),
    input, vtkDataSetAttributes::VECTORS, nullptr, association);
  if (!plumbing::CheckInputArray(vectors, association, "vector", { 2, 3 }, error))
  {
    vtkErrorMacro("Cannot compute a LIC: " << error << ".");
    return 0;
  }

  const core::LICParameters p = MakeParameters(this);
  plumbing::ScopedThreadCount threads(this->NumberOfThreads);
  core::LICWindow window;
  window.Width = request.Width;
  window.Height = request.Height;
  window.OriginX = inExt[2 * plane.Axes[0]];
  window.OriginY = inExt[2 * plane.Axes[1]];

  // The arrays go straight into the layout the LIC reads (no intermediate copies).
  core::LICInput licInput(window.Width, window.Height);
  if (!plumbing::ExtractPlaneVectors(vectors, plane, input->GetSpacing(), window.Width,
        window.Height, licInput.VectorRow(0), licInput.VectorStride()))
  {
    vtkErrorMacro("Cannot compute a LIC: the vector array does not cover the image.");
    return 0;
  }
  if (this->GetNumberOfInputConnections(1) > 0)
  {
    vtkImageData* texImage = vtkImageData::GetData(inputVector[1]);
    // Look the array up on the texture itself: ParaView's array property may not
    // carry port 1 in its (idx, port, connection, association, name) tuple.
    int texAssociation = -1;
    vtkDataArray* tex =
      texImage ? this->GetInputArrayToProcess(1, texImage, texAssociation) : nullptr;
    if (!tex && texImage && texImage->GetPointData()->GetScalars())
    {
      // No array named (ParaView's hidden selector leaves it empty): the active scalars.
      tex = texImage->GetPointData()->GetScalars();
      texAssociation = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    }
    int texExt[6] = { 0, -1, 0, -1, 0, -1 };
    if (texImage)
    {
      texImage->GetExtent(texExt);
    }
    if (!tex || texAssociation != vtkDataObject::FIELD_ASSOCIATION_POINTS)
    {
      vtkErrorMacro("The texture input (port 1) has no point-data array to convolve: select "
                    "one with SetInputArrayToProcess(1, ...).");
      return 0;
    }
    if (!std::equal(texExt, texExt + 6, inExt))
    {
      vtkErrorMacro("The texture input (port 1) must have the same extent as the vector "
                    "field.");
      return 0;
    }
    if (tex->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro("The texture array '" << (tex->GetName() ? tex->GetName() : "") << "' has "
                                          << tex->GetNumberOfComponents()
                                          << " components; it must be a scalar.");
      return 0;
    }
    if (!plumbing::ExtractComponent(
          tex, 0, window.Width, window.Height, licInput.TextureRow(0), licInput.TextureStride()))
    {
      vtkErrorMacro("The texture array '" << (tex->GetName() ? tex->GetName() : "")
                                          << "' does not cover the image.");
      return 0;
    }
  }
  else
  {
    licInput.FillTextureWithWhiteNoise(window.OriginX, window.OriginY, inExt[2 * plane.Normal],
      static_cast<std::uint64_t>(this->Seed));
  }

  core::LICRegion region;
  region.X0 = outExt[2 * plane.Axes[0]] - window.OriginX;
  region.X1 = outExt[2 * plane.Axes[0] + 1] - window.OriginX + 1;
  region.Y0 = outExt[2 * plane.Axes[1]] - window.OriginY;
  region.Y1 = outExt[2 * plane.Axes[1] + 1] - window.OriginY + 1;
  if (this->ContrastEnhancement != NO_ENHANCEMENT)
  {
    region = core::LICRegion{ 0, window.Width, 0, window.Height }; // for global statistics
  }
  // The LIC goes straight into the output array unless the output is a crop of the
  // (padded) input window.
  const char* name = this->OutputArrayName ? this->OutputArrayName : "LIC";
  const bool crop = !std::equal(inExt, inExt + 6, outExt);
  const vtkIdType pixels = static_cast<vtkIdType>(window.Width) * window.Height;
  vtkSmartPointer<vtkFloatArray> result;
  std::vector<float> padded;
  float* lic = nullptr;
  if (crop)
  {
    padded.assign(static_cast<size_t>(pixels), 0.f);
    lic = padded.data();
  }
  else
  {
    result = vtkSmartPointer<vtkFloatArray>::New();
    result->SetName(name);
    result->SetNumberOfTuples(pixels);
    lic = result->GetPointer(0);
  }
  this->UpdateProgress(0.0);
  const bool done = core::ComputeLineIntegralConvolution(window, licInput, p, region, lic,
    [this](double f)
    {
      this->UpdateProgress(f);
      return !this->GetAbortExecute();
    });
  if (!done)
  {
    if (this->GetAbortExecute())
    {
      return plumbing::EndAborted(this, output);
    }
    vtkErrorMacro("The LIC kernel rejected its arguments.");
    return 0;
  }

  if (this->ContrastEnhancement != NO_ENHANCEMENT)
  {
    // Statistics of the whole image (RequestUpdateExtent asked for it), not the piece.
    core::EnhanceContrast(
      lic, pixels, static_cast<core::ContrastEnhancement>(this->ContrastEnhancement));
  }
  if (crop)
  {
    result = plumbing::CropToFloatArray(name, lic, inExt, outExt);
  }
  output->GetPointData()->AddArray(result);
  output->GetPointData()->SetActiveScalars(result->GetName());
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
const char* vtkLineIntegralConvolution::GetTracerName()
{
  switch (core::LICFastestTracer())
  {
    case core::LICTracer::AVX512:
      return "AVX-512";
    case core::LICTracer::AVX2:
      return "AVX2";
    default:
      return "portable";
  }
}

//------------------------------------------------------------------------------
void vtkLineIntegralConvolution::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "KernelHalfLength: " << this->KernelHalfLength << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "KernelShape: " << this->KernelShape << "\n";
  os << indent << "Integrator: " << this->Integrator << "\n";
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "NormalizeVectors: " << this->NormalizeVectors << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "Boundary: " << this->Boundary << "\n";
  os << indent << "ContrastEnhancement: " << this->ContrastEnhancement << "\n";
  os << indent << "Algorithm: " << this->Algorithm << "\n";
  os << indent << "StreamlineExtension: " << this->StreamlineExtension << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Tracer (this CPU): " << vtkLineIntegralConvolution::GetTracerName() << "\n";
}
