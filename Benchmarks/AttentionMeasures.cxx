// SPDX-License-Identifier: BSD-3-Clause
#include "AttentionMeasures.h"

#include "vtkAccentedPencilDrawing.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/saliency.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

namespace accentpencil
{
namespace measures
{

std::vector<Subject> ReadSubjects(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  // Our own file's shape: "name": {"box": [x0, y0, x1, y1], ...}
  const std::regex entry(
    R"re("([^"_][^"]*)"\s*:\s*\{\s*"box"\s*:\s*\[\s*([0-9.]+)\s*,\s*([0-9.]+)\s*,\s*([0-9.]+)\s*,\s*([0-9.]+)\s*\])re");
  std::vector<Subject> subjects;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), entry); it != std::sregex_iterator();
       ++it)
  {
    const double x0 = std::stod((*it)[2]), y0 = std::stod((*it)[3]);
    const double x1 = std::stod((*it)[4]), y1 = std::stod((*it)[5]);
    subjects.push_back({ (*it)[1], cv::Rect2d(x0, y0, x1 - x0, y1 - y0) });
  }
  return subjects;
}

/// RGB float in [0, 1] (3 channels), or grey (1 channel) for a grey file.
cv::Mat ReadPhoto(const std::string& path)
{
  cv::Mat bgr = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (bgr.empty())
  {
    return bgr;
  }
  cv::Mat rgb;
  if (bgr.channels() == 1)
  {
    rgb = bgr;
  }
  else
  {
    cv::cvtColor(bgr, rgb, bgr.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB);
  }
  rgb.convertTo(rgb, CV_32F, bgr.depth() == CV_16U ? 1.0 / 65535.0 : 1.0 / 255.0);
  return rgb;
}

cv::Mat BoxMask(const cv::Size& size, const cv::Rect2d& box)
{
  cv::Mat mask(size, CV_8U, cv::Scalar(0));
  const cv::Rect r(static_cast<int>(std::lround(box.x * size.width)),
    static_cast<int>(std::lround(box.y * size.height)),
    static_cast<int>(std::lround(box.width * size.width)),
    static_cast<int>(std::lround(box.height * size.height)));
  mask(r & cv::Rect(0, 0, size.width, size.height)).setTo(255);
  return mask;
}

cv::Rect2d CoreOfBox(const cv::Rect2d& box)
{
  return cv::Rect2d(
    box.x + 0.25 * box.width, box.y + 0.25 * box.height, 0.5 * box.width, 0.5 * box.height);
}

double ToneCorrelation(const cv::Mat& pencil, const cv::Mat& photo, const cv::Mat& mask)
{
  cv::Mat grey = photo;
  if (photo.channels() == 3)
  {
    cv::cvtColor(photo, grey, cv::COLOR_RGB2GRAY);
  }
  const double sigma = 0.01 * std::max(photo.cols, photo.rows);
  cv::Mat a, b;
  cv::GaussianBlur(pencil, a, cv::Size(), sigma);
  cv::GaussianBlur(grey, b, cv::Size(), sigma);
  std::vector<float> x, y;
  for (int j = 0; j < mask.rows; ++j)
  {
    for (int i = 0; i < mask.cols; ++i)
    {
      if (mask.at<unsigned char>(j, i))
      {
        x.push_back(a.at<float>(j, i));
        y.push_back(b.at<float>(j, i));
      }
    }
  }
  return Correlation(cv::Mat(x), cv::Mat(y));
}

double BlankShare(const cv::Mat& pencil, const cv::Mat& mask)
{
  const int inside = cv::countNonZero(mask);
  return inside > 0 ? cv::countNonZero((pencil >= 0.8) & mask) / double(inside) : 0.0;
}

double InsideOverOutside(const cv::Mat& map, const cv::Mat& mask)
{
  const double inside = cv::mean(map, mask)[0], outside = cv::mean(map, ~mask)[0];
  return outside > 0.0 ? inside / outside : INFINITY;
}

double Correlation(const cv::Mat& a, const cv::Mat& b)
{
  cv::Scalar ma, sa, mb, sb;
  cv::meanStdDev(a, ma, sa);
  cv::meanStdDev(b, mb, sb);
  if (!(sa[0] > 0.0 && sb[0] > 0.0))
  {
    return 0.0;
  }
  cv::Mat da = a - ma[0], db = b - mb[0];
  return cv::mean(da.mul(db))[0] / (sa[0] * sb[0]);
}

/// The fixation mass inside the map's top 25 % of pixels.
double TopQuarterShare(const cv::Mat& map, const cv::Mat& fixations)
{
  std::vector<float> values(map.begin<float>(), map.end<float>());
  auto q = values.begin() + static_cast<long>(values.size() * 3 / 4);
  std::nth_element(values.begin(), q, values.end());
  cv::Mat top;
  cv::Mat(map >= *q).convertTo(top, CV_32F, 1.0 / 255.0);
  const double total = cv::sum(fixations)[0];
  return total > 0.0 ? cv::sum(fixations.mul(top))[0] / total : 0.0;
}

cv::Mat SpectralResidual(const cv::Mat& photo)
{
  cv::Ptr<cv::saliency::StaticSaliencySpectralResidual> sr =
    cv::saliency::StaticSaliencySpectralResidual::create();
  cv::Mat bytes, map;
  photo.convertTo(bytes, CV_8U, 255.0);
  sr->computeSaliency(bytes, map);
  map.convertTo(map, CV_32F);
  cv::resize(map, map, photo.size(), 0, 0, cv::INTER_LINEAR);
  double hi = 0.0;
  cv::minMaxLoc(map, nullptr, &hi);
  return hi > 0.0 ? cv::Mat(map / hi) : map;
}

vtkSmartPointer<vtkImageData> ToVTK(const cv::Mat& photo)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(photo.cols, photo.rows, 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetName("Photo");
  pixels->SetNumberOfComponents(photo.channels());
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(photo.total()));
  cv::Mat bytes;
  photo.convertTo(bytes, CV_8U, 255.0);
  for (int j = 0; j < photo.rows; ++j) // VTK's row 0 is the bottom
  {
    std::memcpy(pixels->GetPointer(static_cast<vtkIdType>(j) * photo.cols * photo.channels()),
      bytes.ptr(photo.rows - 1 - j), static_cast<size_t>(photo.cols) * photo.channels());
  }
  image->GetPointData()->SetScalars(pixels);
  return image;
}

namespace
{
void AddMask(vtkImageData* image, const cv::Mat& map)
{
  vtkNew<vtkFloatArray> mask;
  mask->SetName("AttentionMask");
  mask->SetNumberOfTuples(static_cast<vtkIdType>(map.total()));
  for (int j = 0; j < map.rows; ++j)
  {
    std::memcpy(mask->GetPointer(static_cast<vtkIdType>(j) * map.cols),
      map.ptr<float>(map.rows - 1 - j), sizeof(float) * map.cols);
  }
  image->GetPointData()->AddArray(mask);
}

} // namespace

vtkSmartPointer<vtkImageData> Draw(const cv::Mat& photo, int attentionModel,
  const cv::Mat& saliency, bool uniform, const DrawOptions& options)
{
  vtkSmartPointer<vtkImageData> image = ToVTK(photo);
  vtkNew<vtkAccentedPencilDrawing> drawing;
  if (attentionModel >= 0)
  {
    drawing->SetAttentionModel(attentionModel);
  }
  else
  {
    AddMask(image, saliency);
    drawing->SetFocusMode(2); // REPLACE: the map is the saliency
    drawing->SetFocusMaskArrayName("AttentionMask");
  }
  drawing->SetUniform(uniform);
  drawing->SetSeed(1);
  if (options.DetailMapping >= 0)
    drawing->SetDetailMapping(options.DetailMapping);
  if (options.FullDetailShare >= 0)
    drawing->SetFullDetailShare(options.FullDetailShare);
  if (options.OmittedShare >= 0)
    drawing->SetOmittedShare(options.OmittedShare);
  if (options.ContrastTop >= 0)
    drawing->SetContrastTop(options.ContrastTop);
  if (options.ContrastBottom >= 0)
    drawing->SetContrastBottom(options.ContrastBottom);
  drawing->SetInputData(image);
  drawing->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(drawing->GetOutput());
  return out;
}

cv::Mat MapOf(vtkImageData* image, const char* name)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* array = image->GetPointData()->GetArray(name);
  cv::Mat map;
  if (!array)
  {
    return map;
  }
  map.create(dims[1], dims[0], CV_32F);
  for (int j = 0; j < dims[1]; ++j)
  {
    float* row = map.ptr<float>(j);
    for (int i = 0; i < dims[0]; ++i)
    {
      row[i] = static_cast<float>(
        array->GetComponent(static_cast<vtkIdType>(dims[1] - 1 - j) * dims[0] + i, 0));
    }
  }
  return map;
}

} // namespace measures
} // namespace accentpencil
