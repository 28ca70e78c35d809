// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineIntegralConvolution.h"

#include "AccentPencilImagePlumbing.h"
#include "AccentPencilSetMacros.h"
#include "Core/ContrastEnhancement.h"
#include "Core/LineIntegralConvolution.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProbeFilter.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace core = accentpencil::core;
namespace plumbing = accentpencil::plumbing;

vtkStandardNewMacro(vtkLineIntegralConvolution);

// The filter's enumerations are the core's, value for value.
static_assert(
  vtkLineIntegralConvolution::GAUSSIAN == static_cast<int>(core::LICKernelShape::Gaussian) &&
    vtkLineIntegralConvolution::HANN == static_cast<int>(core::LICKernelShape::Hann) &&
    vtkLineIntegralConvolution::TRIANGLE == static_cast<int>(core::LICKernelShape::Triangle),
  "kernel shapes");
static_assert(
  vtkLineIntegralConvolution::RUNGE_KUTTA_4 == static_cast<int>(core::LICIntegrator::RungeKutta4) &&
    vtkLineIntegralConvolution::RUNGE_KUTTA_2 == static_cast<int>(core::LICIntegrator::RungeKutta2),
  "integrators");
static_assert(
  vtkLineIntegralConvolution::ORIENTATION == static_cast<int>(core::LICVectorMode::Orientation) &&
    vtkLineIntegralConvolution::PERIODIC == static_cast<int>(core::LICBoundary::Periodic) &&
    vtkLineIntegralConvolution::STREAMLINE_REUSE ==
      static_cast<int>(core::LICAlgorithm::StreamlineReuse) &&
    vtkLineIntegralConvolution::PER_PIXEL == static_cast<int>(core::LICAlgorithm::PerPixel),
  "vector modes, boundaries, algorithms");

accentPencilSetClampedDoubleMacro(vtkLineIntegralConvolution, StepSize, 0.01, 10.0);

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
  if (port == 0)
  {
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData"); // a planar slice
  }
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineIntegralConvolution::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataSet"); // the input's type
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkLineIntegralConvolution::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetNumberOfInformationObjects() > 0
    ? inputVector[0]->GetInformationObject(0)
    : nullptr;
  vtkDataObject* input = inInfo ? inInfo->Get(vtkDataObject::DATA_OBJECT()) : nullptr;
  const bool surface = vtkPolyData::SafeDownCast(input) != nullptr;
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    // The output is of the input's type: an image, or the planar surface with its LIC.
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    vtkDataObject* output = outInfo->Get(vtkDataObject::DATA_OBJECT());
    const char* type = surface ? "vtkPolyData" : "vtkImageData";
    if (!output || !output->IsA(type))
    {
      vtkSmartPointer<vtkDataObject> created;
      if (surface)
      {
        created = vtkSmartPointer<vtkPolyData>::New();
      }
      else
      {
        created = vtkSmartPointer<vtkImageData>::New();
      }
      outInfo->Set(vtkDataObject::DATA_OBJECT(), created);
    }
    return 1;
  }
  if (!surface)
  {
    return this->Superclass::ProcessRequest(request, inputVector, outputVector);
  }
  // A surface: no extents to translate (the executive passes the requested piece on).
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestSurfaceData(inputVector, outputVector);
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
  plumbing::ClearStaleAbort(this);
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

  // The vectors are taken in pixels per unit length: the spacing must be a length.
  const double* spacing = input->GetSpacing();
  for (int a : plane.Axes)
  {
    if (!std::isfinite(spacing[a]) || spacing[a] == 0.0)
    {
      vtkErrorMacro("Cannot compute a LIC: the image spacing along axis "
        << a << " is " << spacing[a] << "; it must be a finite, non-zero length.");
      return 0;
    }
  }
  const core::LICParameters p = MakeParameters(this);
  plumbing::ScopedThreadCount threads(this->NumberOfThreads);
  core::LICWindow window;
  window.Width = request.Width;
  window.Height = request.Height;
  window.OriginX = inExt[2 * plane.Axes[0]];
  window.OriginY = inExt[2 * plane.Axes[1]];

  // The texture first: each of its components (at most LICMaxTextures) is convolved
  // along the same streamlines, traced once.
  vtkDataArray* tex = nullptr;
  if (this->GetNumberOfInputConnections(1) > 0)
  {
    vtkImageData* texImage = vtkImageData::GetData(inputVector[1]);
    // Look the array up on the texture itself: ParaView's array property may not
    // carry port 1 in its (idx, port, connection, association, name) tuple.
    int texAssociation = -1;
    tex = texImage ? this->GetInputArrayToProcess(1, texImage, texAssociation) : nullptr;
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
    if (tex->GetNumberOfComponents() < 1 || tex->GetNumberOfComponents() > core::LICMaxTextures)
    {
      vtkErrorMacro("The texture array '"
        << (tex->GetName() ? tex->GetName() : "") << "' has " << tex->GetNumberOfComponents()
        << " components; it must have 1 to " << core::LICMaxTextures << ".");
      return 0;
    }
  }
  const int components = tex ? tex->GetNumberOfComponents() : 1;

  // The arrays go straight into the layout the LIC reads (no intermediate copies).
  core::LICInput licInput(window.Width, window.Height, components);
  plumbing::VectorReading found;
  if (!plumbing::ExtractPlaneVectors(vectors, plane, input->GetSpacing(), window.Width,
        window.Height, licInput.VectorRow(0), licInput.VectorStride(), p.NormalizeVectors, &found))
  {
    vtkErrorMacro("Cannot compute a LIC: the vector array does not cover the image.");
    return 0;
  }
  this->WarnAboutSpeeds(found.Longest, found.BeyondFloat, std::max(window.Width, window.Height));
  if (tex)
  {
    for (int k = 0; k < components; ++k)
    {
      if (!plumbing::ExtractComponent(tex, k, window.Width, window.Height,
            licInput.TextureRow(0, k), licInput.TextureStride()))
      {
        vtkErrorMacro("The texture array '" << (tex->GetName() ? tex->GetName() : "")
                                            << "' does not cover the image.");
        return 0;
      }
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
  // (padded) input window or has several components (the LIC writes one plane each).
  const char* name = this->OutputArrayName ? this->OutputArrayName : "LIC";
  const bool crop = !std::equal(inExt, inExt + 6, outExt);
  const vtkIdType pixels = static_cast<vtkIdType>(window.Width) * window.Height;
  vtkSmartPointer<vtkFloatArray> result;
  std::vector<float> planes;
  std::vector<float*> lic(components);
  if (crop || components > 1)
  {
    planes.assign(static_cast<size_t>(pixels) * components, 0.f);
    for (int k = 0; k < components; ++k)
    {
      lic[k] = planes.data() + k * pixels;
    }
  }
  else
  {
    result = vtkSmartPointer<vtkFloatArray>::New();
    result->SetName(name);
    result->SetNumberOfTuples(pixels);
    lic[0] = result->GetPointer(0);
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
    // Statistics of the whole image (RequestUpdateExtent asked for it), not the piece;
    // each component on its own.
    for (float* component : lic)
    {
      core::EnhanceContrast(
        component, pixels, static_cast<core::ContrastEnhancement>(this->ContrastEnhancement));
    }
  }
  if (components > 1)
  {
    // Interleaved as VTK keeps tuples, in place of the planes.
    std::vector<float> tuples(planes.size());
    for (vtkIdType i = 0; i < pixels; ++i)
    {
      for (int k = 0; k < components; ++k)
      {
        tuples[i * components + k] = lic[k][i];
      }
    }
    result = plumbing::CropToFloatArray(name, tuples.data(), inExt, outExt, components);
  }
  else if (crop)
  {
    result = plumbing::CropToFloatArray(name, lic[0], inExt, outExt);
  }
  output->GetPointData()->AddArray(result);
  output->GetPointData()->SetActiveScalars(result->GetName());
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
namespace
{
// The plane a surface lies in: a point on it, its unit normal and two in-plane axes.
// The axes follow the world's where they can (a z-normal slice gets u = x, v = y), so
// an axis-aligned slice is resampled unrotated.
struct SurfacePlane
{
  double Center[3], Normal[3], U[3], V[3];
  double Flatness = 0.0; ///< the largest distance of a point from the plane
};

SurfacePlane FitPlane(vtkPoints* points)
{
  SurfacePlane plane{};
  const vtkIdType n = points->GetNumberOfPoints();
  double c[3] = { 0, 0, 0 };
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    for (int k = 0; k < 3; ++k)
    {
      c[k] += p[k] / n;
    }
  }
  double cov[3][3] = {};
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        cov[a][b] += (p[a] - c[a]) * (p[b] - c[b]);
      }
    }
  }
  double* rows[3] = { cov[0], cov[1], cov[2] };
  double values[3], vectorsStore[3][3];
  double* vectors[3] = { vectorsStore[0], vectorsStore[1], vectorsStore[2] };
  vtkMath::Jacobi(rows, values, vectors); // sorted by decreasing eigenvalue, in columns
  double* normal = plane.Normal;
  for (int k = 0; k < 3; ++k)
  {
    normal[k] = vectors[k][2];
  }
  // A canonical sign: the dominant component positive.
  int dominant = 0, least = 0;
  for (int k = 1; k < 3; ++k)
  {
    dominant = std::abs(normal[k]) > std::abs(normal[dominant]) ? k : dominant;
    least = std::abs(normal[k]) < std::abs(normal[least]) ? k : least;
  }
  if (normal[dominant] < 0)
  {
    for (int k = 0; k < 3; ++k)
    {
      normal[k] = -normal[k];
    }
  }
  double axis[3] = { 0, 0, 0 };
  axis[least] = 1.0;
  const double along = vtkMath::Dot(axis, normal);
  for (int k = 0; k < 3; ++k)
  {
    plane.U[k] = axis[k] - along * normal[k];
    plane.Center[k] = c[k];
  }
  vtkMath::Normalize(plane.U);
  vtkMath::Cross(normal, plane.U, plane.V);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const double d[3] = { p[0] - c[0], p[1] - c[1], p[2] - c[2] };
    plane.Flatness = std::max(plane.Flatness, std::abs(vtkMath::Dot(d, normal)));
  }
  return plane;
}

// The area of the surface's polygons projected on the plane (fans from each first
// point; degenerate slivers, common in Slice output, just add nothing).
double SurfaceArea(vtkPolyData* surface, const double normal[3])
{
  double area = 0.0;
  vtkCellArray* polys = surface->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    double p0[3], a[3], b[3];
    surface->GetPoint(ids->GetId(0), p0);
    for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
    {
      surface->GetPoint(ids->GetId(k), a);
      surface->GetPoint(ids->GetId(k + 1), b);
      const double da[3] = { a[0] - p0[0], a[1] - p0[1], a[2] - p0[2] };
      const double db[3] = { b[0] - p0[0], b[1] - p0[1], b[2] - p0[2] };
      double cross[3];
      vtkMath::Cross(da, db, cross);
      area += 0.5 * std::abs(vtkMath::Dot(cross, normal));
    }
  }
  return area;
}
} // namespace

int vtkLineIntegralConvolution::RequestSurfaceData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  plumbing::ClearStaleAbort(this);
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->ShallowCopy(input);
  const vtkIdType count = input->GetNumberOfPoints();
  if (count == 0)
  {
    return 1; // an empty piece is no error
  }
  if (this->GetNumberOfInputConnections(1) > 0)
  {
    vtkErrorMacro("Cannot compute a LIC on a surface with a texture input: the texture is "
                  "for image input; on a surface the LIC convolves seeded noise.");
    return 0;
  }
  int association = -1;
  vtkDataArray* vectors = plumbing::FallBackToDefaultArray(
    this->GetInputArrayToProcess(0, inputVector, association), this->GetInputArrayInformation(0),
    input, vtkDataSetAttributes::VECTORS, nullptr, association);
  std::string error;
  if (!plumbing::CheckInputArray(vectors, association, "vector", { 3 }, error))
  {
    vtkErrorMacro("Cannot compute a LIC on the surface: " << error << ".");
    return 0;
  }
  const SurfacePlane plane = FitPlane(input->GetPoints());
  const double diagonal = std::max(input->GetLength(), 1e-300);
  if (plane.Flatness > 1e-4 * diagonal || input->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("Cannot compute a LIC on this surface: it is not a planar set of polygons ("
      << plane.Flatness << " from its best plane). The LIC works on 2D images and on planar "
      << "slices (ParaView's Slice); for a curved surface use ParaView's Surface LIC "
      << "representation.");
    return 0;
  }

  // The points in the plane's coordinates (s along U, t along V).
  std::vector<float> s(count), t(count);
  double s0 = VTK_DOUBLE_MAX, s1 = -VTK_DOUBLE_MAX, t0 = VTK_DOUBLE_MAX, t1 = -VTK_DOUBLE_MAX;
  for (vtkIdType i = 0; i < count; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    const double d[3] = { p[0] - plane.Center[0], p[1] - plane.Center[1], p[2] - plane.Center[2] };
    const double a = vtkMath::Dot(d, plane.U), b = vtkMath::Dot(d, plane.V);
    s[i] = static_cast<float>(a);
    t[i] = static_cast<float>(b);
    s0 = std::min(s0, a), s1 = std::max(s1, a), t0 = std::min(t0, b), t1 = std::max(t1, b);
  }
  // The grid: SliceResolution, else the surface's own point spacing.
  constexpr int largest = 8192;
  const double pointSpacing =
    std::sqrt(std::max(SurfaceArea(input, plane.Normal), 1e-300) / static_cast<double>(count));
  int size[2];
  const double extent[2] = { s1 - s0, t1 - t0 };
  double h = 0.0;
  for (int a = 0; a < 2; ++a)
  {
    size[a] = this->SliceResolution[a] > 0
      ? this->SliceResolution[a]
      : static_cast<int>(std::ceil(extent[a] / pointSpacing)) + 1;
    size[a] = std::max(2, std::min(size[a], largest));
    h = std::max(h, extent[a] / (size[a] - 1)); // square pixels covering both sides
  }
  if (!(h > 0.0))
  {
    vtkErrorMacro("Cannot compute a LIC on a surface of zero extent.");
    return 0;
  }
  for (int a = 0; a < 2; ++a)
  {
    size[a] = std::min(largest, static_cast<int>(std::ceil(extent[a] / h - 1e-9)) + 1);
  }
  const int w = size[0], gh = size[1];

  // Probe the surface's vectors at the grid's points, placed in 3D on the plane.
  vtkNew<vtkPoints> gridPoints;
  gridPoints->SetDataTypeToDouble();
  gridPoints->SetNumberOfPoints(static_cast<vtkIdType>(w) * gh);
  for (int j = 0; j < gh; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double a = s0 + i * h, b = t0 + j * h;
      gridPoints->SetPoint(static_cast<vtkIdType>(j) * w + i,
        plane.Center[0] + a * plane.U[0] + b * plane.V[0],
        plane.Center[1] + a * plane.U[1] + b * plane.V[1],
        plane.Center[2] + a * plane.U[2] + b * plane.V[2]);
    }
  }
  vtkNew<vtkPolyData> grid;
  grid->SetPoints(gridPoints);
  vtkNew<vtkPolyData> source;
  source->CopyStructure(input);
  source->GetPointData()->AddArray(vectors);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(grid);
  probe->SetSourceData(source);
  probe->Update();
  vtkDataArray* sampled = probe->GetOutput()->GetPointData()->GetArray(vectors->GetName());
  vtkDataArray* valid =
    probe->GetOutput()->GetPointData()->GetArray(probe->GetValidPointMaskArrayName());
  if (!sampled || !valid)
  {
    vtkErrorMacro("Cannot compute a LIC on the surface: resampling its vectors failed.");
    return 0;
  }

  // The in-plane vectors in grid pixels, zero off the surface (streamlines stop there).
  core::LICInput licInput(w, gh);
  for (int j = 0; j < gh; ++j)
  {
    float* row = licInput.VectorRow(j);
    for (int i = 0; i < w; ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * w + i;
      double v[3] = { 0, 0, 0 };
      if (valid->GetComponent(id, 0) != 0.0)
      {
        sampled->GetTuple(id, v);
      }
      row[2 * i] = static_cast<float>(vtkMath::Dot(v, plane.U) / h);
      row[2 * i + 1] = static_cast<float>(vtkMath::Dot(v, plane.V) / h);
    }
  }
  licInput.FillTextureWithWhiteNoise(0, 0, 0, static_cast<std::uint64_t>(this->Seed));
  plumbing::ScopedThreadCount threads(this->NumberOfThreads);
  cv::Mat image(gh, w, CV_32F);
  this->UpdateProgress(0.0);
  const bool done = core::ComputeLineIntegralConvolution(core::LICWindow{ w, gh, 0, 0 }, licInput,
    MakeParameters(this), core::LICRegion{ 0, w, 0, gh }, image.ptr<float>(),
    [this](double f)
    {
      this->UpdateProgress(0.95 * f);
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

  // Back onto the surface's points, bilinearly.
  cv::Mat mapX(static_cast<int>(count), 1, CV_32F), mapY(static_cast<int>(count), 1, CV_32F);
  for (vtkIdType i = 0; i < count; ++i)
  {
    mapX.at<float>(static_cast<int>(i)) = static_cast<float>((s[i] - s0) / h);
    mapY.at<float>(static_cast<int>(i)) = static_cast<float>((t[i] - t0) / h);
  }
  cv::Mat onSurface;
  cv::remap(image, onSurface, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  vtkNew<vtkFloatArray> result;
  result->SetName(this->OutputArrayName ? this->OutputArrayName : "LIC");
  result->SetNumberOfTuples(count);
  std::copy(onSurface.ptr<float>(), onSurface.ptr<float>() + count, result->GetPointer(0));
  if (this->ContrastEnhancement != NO_ENHANCEMENT)
  {
    core::EnhanceContrast(result->GetPointer(0), count,
      static_cast<core::ContrastEnhancement>(this->ContrastEnhancement));
  }
  output->GetPointData()->AddArray(result);
  output->GetPointData()->SetActiveScalars(result->GetName());
  // The grid the slice was drawn on, for the user (Information panel) and for tests.
  vtkNew<vtkIntArray> resolution;
  resolution->SetName("LICSliceResolution");
  resolution->SetNumberOfComponents(2);
  resolution->InsertNextTypedTuple(size);
  output->GetFieldData()->AddArray(resolution);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
const char* vtkLineIntegralConvolution::GetTracerChoice()
{
  return core::LICTracerChoice();
}

const char* vtkLineIntegralConvolution::GetTracerName()
{
  switch (core::LICFastestTracer())
  {
    case core::LICTracer::AVX512:
      return "AVX-512";
    case core::LICTracer::AVX2:
      return "AVX2";
    case core::LICTracer::SSE41:
      return "SSE4.1";
    default:
      return "portable";
  }
}

//------------------------------------------------------------------------------
void vtkLineIntegralConvolution::WarnAboutSpeeds(
  double longest, vtkIdType beyondFloat, int windowSize)
{
  if (this->NormalizeVectors)
  {
    return; // only directions count
  }
  if (beyondFloat > 0)
  {
    vtkWarningMacro(<< beyondFloat
                    << " vector(s) are longer than a float holds (3.4e38) and were taken as "
                       "no flow: turn NormalizeVectors on, or scale the vectors.");
  }
  else if (longest * this->StepSize > windowSize)
  {
    vtkWarningMacro("With NormalizeVectors off, the longest vectors ("
      << longest << " pixels per unit length) leave the image in one step of " << this->StepSize
      << ": their pixels stay unsmoothed noise. Turn NormalizeVectors on, or scale the "
         "vectors.");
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
  os << indent << "SliceResolution: " << this->SliceResolution[0] << " x "
     << this->SliceResolution[1] << "\n";
  os << indent << "Tracer (this CPU): " << vtkLineIntegralConvolution::GetTracerName() << ", "
     << vtkLineIntegralConvolution::GetTracerChoice() << "\n";
}
