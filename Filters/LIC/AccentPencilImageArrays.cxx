// SPDX-License-Identifier: BSD-3-Clause
#include "AccentPencilImageArrays.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numeric>
#include <type_traits>

namespace accentpencil
{
namespace plumbing
{

namespace
{

/// Runs copyRow(j) for the rows j of a width x height image, in parallel blocks of rows
/// where `parallel`.
template <typename CopyRow>
void ForImageRows(int width, int height, bool parallel, const CopyRow& copyRow)
{
  // About 16384 tuples a block: at 962 x 642 the vector copy alone took 3.4 ms on one
  // thread.
  const int rowsPerBlock = std::max(1, 16384 / std::max(width, 1));
  const int blocks = (height + rowsPerBlock - 1) / rowsPerBlock;
  auto copy = [&](const cv::Range& r)
  {
    for (int j = r.start * rowsPerBlock; j < std::min(height, r.end * rowsPerBlock); ++j)
    {
      copyRow(j);
    }
  };
  if (parallel)
  {
    cv::parallel_for_(cv::Range(0, blocks), copy);
  }
  else
  {
    copy(cv::Range(0, blocks));
  }
}

struct PlaneVectorsWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const ImagePlane& plane, const double spacing[3], int width,
    int height, float* out, std::int64_t rowStride, bool parallel, bool directionOnly,
    VectorReading& reading)
  {
    const int nc = array->GetNumberOfComponents();
    const int ca = nc == 2 ? 0 : plane.Axes[0];
    const int cb = nc == 2 ? 1 : plane.Axes[1];
    const double sa = spacing[plane.Axes[0]] != 0.0 ? 1.0 / spacing[plane.Axes[0]] : 1.0;
    const double sb = spacing[plane.Axes[1]] != 0.0 ? 1.0 / spacing[plane.Axes[1]] : 1.0;
    std::vector<double> longest(height, 0.0);
    std::vector<vtkIdType> beyond(height, 0);
    // Only typed arrays in parallel: the generic vtkDataArray API may use a shared tuple
    // buffer.
    ForImageRows(width, height, parallel,
      [&](int j)
      {
        float* row = out + j * rowStride;
        const vtkIdType first = static_cast<vtkIdType>(j) * width;
        for (const auto tuple : vtk::DataArrayTupleRange(array, first, first + width))
        {
          double a = static_cast<double>(tuple[ca]) * sa;
          double b = static_cast<double>(tuple[cb]) * sb;
          const double m = std::max(std::fabs(a), std::fabs(b));
          if (std::isfinite(m) && m > 0.0)
          {
            // |v|^2 in double unless it would overflow or underflow (hypot is slow).
            const bool ordinary = m < 1e150 && m > 1e-150;
            const double length =
              ordinary ? std::sqrt(a * a + b * b) : m * std::hypot(a / m, b / m);
            longest[j] = std::max(longest[j], length);
            // Beyond float's range (or deep in its denormals) a float keeps no
            // direction: where only the direction counts, scale in double first.
            // Inside that range the values pass unchanged (the LIC scales them itself).
            const bool outside = m > 1e38 || m < 1e-37;
            if (outside && directionOnly)
            {
              a /= m;
              b /= m;
            }
            beyond[j] += outside && !directionOnly && m > std::numeric_limits<float>::max();
          }
          row[0] = static_cast<float>(a);
          row[1] = static_cast<float>(b);
          row += 2;
        }
      });
    reading.Longest = *std::max_element(longest.begin(), longest.end());
    reading.BeyondFloat = std::accumulate(beyond.begin(), beyond.end(), vtkIdType{ 0 });
  }
};

struct ImageWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, cv::Mat& out, PixelReading& reading)
  {
    using T = vtk::GetAPIType<ArrayT>;
    // What white is: 8- and 16-bit types by their type (a dark 16-bit photo stays
    // dark); wider integers (numpy's default int64, VTK's int) by the smallest of 255,
    // 65535 and the type's maximum that holds their values, since such arrays nearly
    // always carry an 8-bit photo; floating point as 0..1. A stage always sees the
    // whole image, so the choice does not depend on how the work is split.
    double white = 1.0;
    if (std::is_integral<T>::value)
    {
      white = static_cast<double>(std::numeric_limits<T>::max());
      if (sizeof(T) > 2)
      {
        double largest = 0.0;
        for (int c = 0; c < array->GetNumberOfComponents(); ++c)
        {
          largest = std::max(largest, array->GetRange(c)[1]);
        }
        white = largest <= 255.0 ? 255.0 : (largest <= 65535.0 ? 65535.0 : white);
        reading.WideIntegers = true;
      }
    }
    reading.White = white;
    const double scale = 1.0 / white;
    const int nc = array->GetNumberOfComponents();
    const int channels = out.channels();
    float* dst = out.ptr<float>();
    vtkIdType i = 0, bad = 0;
    double largest = -std::numeric_limits<double>::infinity();
    for (const auto tuple : vtk::DataArrayTupleRange(array))
    {
      for (int c = 0; c < channels; ++c)
      {
        const double v = static_cast<double>(tuple[std::min(c, nc - 1)]) * scale;
        const bool ok = std::isfinite(v);
        bad += ok ? 0 : 1;
        largest = ok ? std::max(largest, v) : largest;
        dst[i * channels + c] = ok ? static_cast<float>(v) : 0.f;
      }
      ++i;
    }
    reading.NonFinite = bad;
    reading.Largest = largest;
  }
};

struct ComponentWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, int component, int width, int height, float* out,
    std::int64_t rowStride, bool parallel)
  {
    ForImageRows(width, height, parallel,
      [&](int j)
      {
        float* row = out + j * rowStride;
        const vtkIdType first = static_cast<vtkIdType>(j) * width;
        for (const auto tuple : vtk::DataArrayTupleRange(array, first, first + width))
        {
          *row++ = static_cast<float>(tuple[component]);
        }
      });
  }
};

/// Replace NaN and infinities in a continuous float matrix (any channel count) by 0.
void ZeroNonFinite(cv::Mat& m)
{
  CV_Assert(m.depth() == CV_32F && m.isContinuous());
  float* v = m.ptr<float>();
  for (size_t i = 0, n = m.total() * m.channels(); i < n; ++i)
  {
    v[i] = std::isfinite(v[i]) ? v[i] : 0.f;
  }
}

} // namespace

bool ExtractPlaneVectors(vtkDataArray* array, const ImagePlane& plane, const double spacing[3],
  int width, int height, float* out, std::int64_t rowStride, bool directionOnly,
  VectorReading* reading)
{
  if (array->GetNumberOfTuples() != static_cast<vtkIdType>(width) * height || height <= 0)
  {
    return false;
  }
  VectorReading ignored;
  VectorReading& to = reading ? *reading : ignored;
  PlaneVectorsWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        array, worker, plane, spacing, width, height, out, rowStride, true, directionOnly, to))
  {
    // The generic API, on one thread.
    worker(array, plane, spacing, width, height, out, rowStride, false, directionOnly, to);
  }
  return true;
}

bool ExtractComponent(
  vtkDataArray* array, int component, int width, int height, float* out, std::int64_t rowStride)
{
  if (array->GetNumberOfTuples() != static_cast<vtkIdType>(width) * height)
  {
    return false;
  }
  ComponentWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        array, worker, component, width, height, out, rowStride, true))
  {
    worker(array, component, width, height, out, rowStride, false);
  }
  return true;
}

std::string PixelReading::Warning() const
{
  std::string text;
  if (this->NonFinite > 0)
  {
    text = std::to_string(this->NonFinite) + " non-finite pixel value(s) were taken as 0.";
  }
  if (!this->WideIntegers && this->White == 1.0 && this->Largest > 2.0)
  {
    char largest[32];
    std::snprintf(largest, sizeof(largest), "%g", this->Largest);
    text += std::string(text.empty() ? "" : " ") + "The pixel values reach " + largest +
      ", but floating-point images are read as 0..1 (white at 1 and above): divide a "
      "0..255 photograph by 255.";
  }
  return text;
}

cv::Mat ArrayToImage(
  vtkDataArray* array, int width, int height, PixelReading& reading, std::string& error)
{
  const int nc = array->GetNumberOfComponents();
  if (nc < 1 || nc > 4)
  {
    error = "the array '" + std::string(array->GetName() ? array->GetName() : "") + "' has " +
      std::to_string(nc) +
      " components; an image has 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA)";
    return cv::Mat();
  }
  if (array->GetNumberOfTuples() != static_cast<vtkIdType>(width) * height)
  {
    error = "the array does not cover the image";
    return cv::Mat();
  }
  cv::Mat image(height, width, nc >= 3 ? CV_32FC3 : CV_32FC1);
  ImageWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker, image, reading))
  {
    worker(array, image, reading);
  }
  return image;
}

cv::Mat ImageOf(vtkDataArray* array, vtkImageData* image, PixelReading& reading, std::string& error)
{
  int w = 0, h = 0;
  ImageSize(image, w, h);
  return ArrayToImage(array, w, h, reading, error);
}

cv::Mat GreyOf(vtkDataArray* array, vtkImageData* image, PixelReading& reading, std::string& error)
{
  const cv::Mat pixels = ImageOf(array, image, reading, error);
  if (pixels.empty() || pixels.channels() == 1)
  {
    return pixels;
  }
  cv::Mat grey;
  cv::cvtColor(pixels, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

cv::Mat ArrayToMap(vtkDataArray* array, int width, int height, int component)
{
  cv::Mat map(height, width, CV_32F);
  if (!ExtractComponent(array, component, width, height, map.ptr<float>(), width))
  {
    map = 0.f;
  }
  ZeroNonFinite(map);
  return map;
}

bool CheckInputArray(vtkDataArray* array, int association, const char* role,
  const std::vector<int>& components, std::string& error)
{
  if (!array)
  {
    error = std::string("No ") + role + " array: select a point-data array with " +
      "SetInputArrayToProcess(0, ...) (or the Input Array property in ParaView)";
    return false;
  }
  const std::string name = array->GetName() ? array->GetName() : "";
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    error = "the " + std::string(role) + " array '" + name +
      "' is not point data; convert it first (Cell Data to Point Data)";
    return false;
  }
  const int nc = array->GetNumberOfComponents();
  if (!components.empty() &&
    std::find(components.begin(), components.end(), nc) == components.end())
  {
    std::string allowed;
    for (int c : components)
    {
      allowed += (allowed.empty() ? "" : " or ") + std::to_string(c);
    }
    error = "the " + std::string(role) + " array '" + name + "' has " + std::to_string(nc) +
      " component(s); it needs " + allowed;
    return false;
  }
  return true;
}

vtkDataArray* FallBackToDefaultArray(vtkDataArray* found, vtkInformation* arrayInfo,
  vtkDataSet* input, int attribute, const char* fallbackName, int& association)
{
  if (found || !input)
  {
    return found;
  }
  const char* named = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME())
    ? arrayInfo->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  // ParaView leaves the index ("0", "1", ...) as the name when the proxy was made before
  // its input had data: that is no name either.
  const bool placeholder = named && *named &&
    std::all_of(named, named + std::strlen(named), [](char c) { return c >= '0' && c <= '9'; });
  if (named && *named && !placeholder)
  {
    return nullptr; // the user asked for an array that is not there: an error
  }
  vtkDataArray* array = fallbackName ? input->GetPointData()->GetArray(fallbackName)
                                     : input->GetPointData()->GetAttribute(attribute);
  if (array)
  {
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  }
  return array;
}

namespace
{
/// The part of a window buffer of `components` values a pixel (laid out on
/// `windowExtent`) that lies in `outputExtent`, into `out`, row by row.
template <typename T>
void CropWindow(
  const T* window, int components, const int windowExtent[6], const int outputExtent[6], T* out)
{
  const vtkIdType nx = outputExtent[1] - outputExtent[0] + 1;
  const vtkIdType ny = outputExtent[3] - outputExtent[2] + 1;
  const vtkIdType nz = outputExtent[5] - outputExtent[4] + 1;
  const vtkIdType wx = windowExtent[1] - windowExtent[0] + 1;
  const vtkIdType wy = windowExtent[3] - windowExtent[2] + 1;
  for (vtkIdType k = 0; k < nz; ++k)
  {
    for (vtkIdType j = 0; j < ny; ++j)
    {
      const T* src = window +
        (((k + outputExtent[4] - windowExtent[4]) * wy + (j + outputExtent[2] - windowExtent[2])) *
            wx +
          (outputExtent[0] - windowExtent[0])) *
          components;
      std::copy(src, src + nx * components, out + (k * ny + j) * nx * components);
    }
  }
}

vtkIdType ExtentPoints(const int extent[6])
{
  return static_cast<vtkIdType>(extent[1] - extent[0] + 1) * (extent[3] - extent[2] + 1) *
    (extent[5] - extent[4] + 1);
}
} // namespace

void AddMap(vtkImageData* output, const char* name, const cv::Mat& map, const int inputExtent[6],
  const int outputExtent[6])
{
  CV_Assert(map.type() == CV_32FC1 && map.isContinuous());
  output->GetPointData()->AddArray(
    CropToFloatArray(name, map.ptr<float>(), inputExtent, outputExtent));
}

void AddByteMap(vtkImageData* output, const char* name, const cv::Mat& map,
  const int inputExtent[6], const int outputExtent[6])
{
  CV_Assert(map.type() == CV_8UC1 && map.isContinuous());
  vtkNew<vtkUnsignedCharArray> bytes;
  bytes->SetName(name);
  bytes->SetNumberOfTuples(ExtentPoints(outputExtent));
  CropWindow(map.ptr<unsigned char>(), 1, inputExtent, outputExtent, bytes->GetPointer(0));
  output->GetPointData()->AddArray(bytes);
}

cv::Mat ArrayToField(vtkDataArray* array, vtkImageData* image)
{
  ImagePlane plane;
  std::string error;
  int extent[6], w = 0, h = 0;
  image->GetExtent(extent);
  FindImagePlane(extent, plane, error);
  PlaneSize(extent, plane, w, h);
  cv::Mat field(h, w, CV_32FC2);
  if (!ExtractPlaneVectors(array, plane, image->GetSpacing(), w, h, field.ptr<float>(), 2 * w))
  {
    field = cv::Scalar(0, 0);
  }
  ZeroNonFinite(field);
  return field;
}

void AddField(vtkImageData* output, const char* name, const cv::Mat& field, vtkImageData* input,
  const int outputExtent[6])
{
  CV_Assert(field.type() == CV_32FC2 && field.isContinuous());
  int inExt[6];
  input->GetExtent(inExt);
  ImagePlane plane;
  std::string error;
  FindImagePlane(inExt, plane, error);
  const double* spacing = input->GetSpacing();
  std::vector<cv::Mat> xy;
  cv::split(field, xy);
  auto a = CropToFloatArray("x", xy[0].ptr<float>(), inExt, outputExtent);
  auto b = CropToFloatArray("y", xy[1].ptr<float>(), inExt, outputExtent);
  auto vectors = vtkSmartPointer<vtkFloatArray>::New();
  vectors->SetName(name);
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    float t[3] = { 0.f, 0.f, 0.f };
    t[plane.Axes[0]] = static_cast<float>(a->GetValue(i) * spacing[plane.Axes[0]]);
    t[plane.Axes[1]] = static_cast<float>(b->GetValue(i) * spacing[plane.Axes[1]]);
    vectors->SetTypedTuple(i, t);
  }
  output->GetPointData()->AddArray(vectors);
}

vtkSmartPointer<vtkFloatArray> CropToFloatArray(const char* name, const float* window,
  const int windowExtent[6], const int outputExtent[6], int components)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(ExtentPoints(outputExtent));
  CropWindow(window, components, windowExtent, outputExtent, array->GetPointer(0));
  return array;
}

ScopedThreadCount::ScopedThreadCount(int n)
  : Previous(cv::getNumThreads())
  , Changed(n > 0)
{
  if (this->Changed)
  {
    cv::setNumThreads(n);
  }
}

ScopedThreadCount::~ScopedThreadCount()
{
  if (this->Changed)
  {
    cv::setNumThreads(this->Previous);
  }
}

void AddPencil(
  vtkImageData* output, const cv::Mat& pencil, const int inputExtent[6], const int outputExtent[6])
{
  AddMap(output, "Pencil", pencil, inputExtent, outputExtent);
  auto* grey = vtkFloatArray::SafeDownCast(output->GetPointData()->GetArray("Pencil"));
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("PencilRGB");
  rgb->SetNumberOfComponents(3);
  const vtkIdType n = grey->GetNumberOfTuples();
  rgb->SetNumberOfTuples(n);
  const float* g = grey->GetPointer(0);
  unsigned char* out = rgb->GetPointer(0);
  // Rows of the output extent's first axis, in parallel blocks (one thread of typed
  // accessors took about 4 ms at 962 x 642).
  const int width = std::max(1, outputExtent[1] - outputExtent[0] + 1);
  const int rowLength = n % width == 0 ? width : 1; // the array is the output extent
  ForImageRows(rowLength, static_cast<int>(n / rowLength), true,
    [&](int j)
    {
      for (vtkIdType i = vtkIdType{ j } * rowLength; i < vtkIdType{ j + 1 } * rowLength; ++i)
      {
        const auto v = static_cast<unsigned char>(g[i] * 255.0 + 0.5);
        out[3 * i] = v;
        out[3 * i + 1] = v;
        out[3 * i + 2] = v;
      }
    });
  output->GetPointData()->AddArray(rgb);
  output->GetPointData()->SetActiveScalars("PencilRGB");
}

void AddColorPencil(
  vtkImageData* output, const cv::Mat& color, const int inputExtent[6], const int outputExtent[6])
{
  CV_Assert(color.type() == CV_32FC3);
  cv::Mat bytes;
  color.convertTo(bytes, CV_8UC3, 255.0); // rounded, saturated to 0..255
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("PencilColor");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(ExtentPoints(outputExtent));
  CropWindow(bytes.ptr<unsigned char>(), 3, inputExtent, outputExtent, rgb->GetPointer(0));
  output->GetPointData()->AddArray(rgb);
  output->GetPointData()->SetActiveScalars("PencilColor");
}

void AddAttentionFieldData(vtkImageData* output, int faceCount, bool usedColor)
{
  if (faceCount >= 0)
  {
    vtkNew<vtkIntArray> faces;
    faces->SetName("FaceCount");
    faces->InsertNextValue(faceCount);
    output->GetFieldData()->AddArray(faces);
  }
  vtkNew<vtkStringArray> channels;
  channels->SetName("SaliencyChannels");
  channels->InsertNextValue(usedColor ? "intensity color orientation" : "intensity orientation");
  output->GetFieldData()->AddArray(channels);
}

} // namespace plumbing
} // namespace accentpencil
