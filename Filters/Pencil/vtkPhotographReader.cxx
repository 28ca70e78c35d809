// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhotographReader.h"

#include "AccentPencilSetMacros.h"

#include "Photograph.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <vtksys/SystemTools.hxx>

#include <cstring>
#include <string>

namespace core = accentpencil::core;

struct vtkPhotographReader::Decoded
{
  std::string Path;
  long ModifiedTime = 0;
  core::DecodeLimits Limits;
  cv::Mat Image; // top-down, CV_8UC1 or CV_8UC3 (R, G, B)
};

vtkStandardNewMacro(vtkPhotographReader);

accentPencilSetClampedDoubleMacro(vtkPhotographReader, MaximumPixels, 1.0, 1.0e12);
accentPencilSetClampedDoubleMacro(vtkPhotographReader, MaximumDecodedBytes, 0.0, 1.0e15);

vtkPhotographReader::vtkPhotographReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPhotographReader::~vtkPhotographReader()
{
  this->SetFileName(nullptr);
}

int vtkPhotographReader::CanReadFile(const char* fileName)
{
  return fileName && core::IsPhotographFile(fileName) ? 1 : 0;
}

int vtkPhotographReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No photograph to read: set FileName.");
    return 0;
  }
  const std::string path = this->FileName;
  const long mtime = static_cast<long>(vtksys::SystemTools::ModifiedTime(path));
  core::DecodeLimits limits;
  limits.MaxPixels = this->MaximumPixels;
  limits.MaxDecodedBytes = this->MaximumDecodedBytes;
  limits.MaxSide = this->MaximumSide;
  const auto& kept = this->Photograph;
  if (!kept || kept->Path != path || kept->ModifiedTime != mtime ||
    kept->Limits.MaxPixels != limits.MaxPixels ||
    kept->Limits.MaxDecodedBytes != limits.MaxDecodedBytes ||
    kept->Limits.MaxSide != limits.MaxSide)
  {
    this->Photograph.reset();
    std::string error;
    core::PhotographInfo info;
    cv::Mat image = core::DecodePhotograph(path, error, &info, limits);
    this->RefusedAsTooLarge = info.TooLarge;
    this->SizeInFile[0] = info.StoredWidth;
    this->SizeInFile[1] = info.StoredHeight;
    if (image.empty())
    {
      vtkErrorMacro("Cannot read the photograph: " << error << ".");
      return 0;
    }
    this->Photograph.reset(new Decoded{ path, mtime, limits, image });
  }
  const cv::Mat& image = this->Photograph->Image;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int whole[6] = { 0, image.cols - 1, 0, image.rows - 1, 0, 0 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, image.channels());
  return 1;
}

int vtkPhotographReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!this->Photograph)
  {
    return 0; // RequestInformation reported why
  }
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  output->SetExtent(extent);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  const cv::Mat& image = this->Photograph->Image;
  const int nc = image.channels();
  const int w = extent[1] - extent[0] + 1;
  const int h = extent[3] - extent[2] + 1;
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetName("Photograph");
  pixels->SetNumberOfComponents(nc);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  unsigned char* out = pixels->GetPointer(0);
  for (int j = 0; j < h; ++j)
  {
    // VTK's row 0 is the bottom one; the photograph's row 0 is its top.
    const int row = image.rows - 1 - (extent[2] + j);
    std::memcpy(out + static_cast<std::size_t>(j) * w * nc,
      image.ptr<unsigned char>(row) + static_cast<std::size_t>(extent[0]) * nc,
      static_cast<std::size_t>(w) * nc);
  }
  output->GetPointData()->SetScalars(pixels);
  return 1;
}

void vtkPhotographReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MaximumPixels: " << this->MaximumPixels << "\n";
  os << indent << "MaximumSide: " << this->MaximumSide << "\n";
  os << indent << "MaximumDecodedBytes: " << this->MaximumDecodedBytes << "\n";
}
