// SPDX-License-Identifier: BSD-3-Clause
#include "Photograph.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <vector>

namespace accentpencil
{
namespace core
{

namespace
{
// Bring any depth to 8 bits: 16-bit by its full range, float as [0, 1] (clamped).
cv::Mat To8Bit(const cv::Mat& image)
{
  cv::Mat out;
  switch (image.depth())
  {
    case CV_8U:
      return image;
    case CV_8S:
      image.convertTo(out, CV_8U, 1.0, 128.0);
      return out;
    case CV_16U:
      image.convertTo(out, CV_8U, 255.0 / 65535.0);
      return out;
    case CV_16S:
      image.convertTo(out, CV_8U, 255.0 / 65535.0, 128.0);
      return out;
    default:
    {
      cv::Mat f;
      image.convertTo(f, CV_32F);
      cv::patchNaNs(f, 0.0);
      f.convertTo(out, CV_8U, 255.0); // saturates outside [0, 1]
      return out;
    }
  }
}
}

bool IsPhotographFile(const std::string& path)
{
  try
  {
    return cv::haveImageReader(path);
  }
  catch (const cv::Exception&)
  {
    return false;
  }
}

cv::Mat DecodePhotograph(
  const std::string& path, std::string& error, PhotographInfo* info, double maxPixels)
{
  std::ifstream file(path, std::ios::binary);
  if (!file)
  {
    error = "cannot open '" + path + "' for reading";
    return {};
  }
  const std::vector<uchar> bytes(
    (std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (bytes.empty())
  {
    error = "'" + path + "' is empty";
    return {};
  }
  // JPEG has no alpha but may carry an EXIF orientation, which only the colour modes
  // apply; every other format is read as stored so alpha and 16 bits survive.
  const bool jpeg = bytes.size() > 2 && bytes[0] == 0xFF && bytes[1] == 0xD8;
  const int flags = jpeg ? (cv::IMREAD_COLOR | cv::IMREAD_ANYDEPTH) : cv::IMREAD_UNCHANGED;
  if (jpeg)
  {
    // libjpeg only warns about a file that ends early, and the decoder then fills the
    // missing rows with grey: a truncated JPEG lacks its end-of-image marker (FF D9),
    // which ends the file, give or take trailing padding.
    const std::size_t tail = std::min<std::size_t>(bytes.size(), 4096);
    bool ended = false;
    for (std::size_t i = bytes.size() - tail; i + 1 < bytes.size() && !ended; ++i)
    {
      ended = bytes[i] == 0xFF && bytes[i + 1] == 0xD9;
    }
    if (!ended)
    {
      error = "'" + path +
        "' is a truncated JPEG (it has no end-of-image marker): the file is "
        "damaged or was not copied in full";
      return {};
    }
  }
  cv::Mat decoded;
  try
  {
    // OpenCV refuses headers above OPENCV_IO_MAX_IMAGE_PIXELS (2^30) itself; the
    // caller's tighter limit is checked on the decoded size below.
    decoded = cv::imdecode(bytes, flags);
  }
  catch (const cv::Exception& e)
  {
    error = "cannot decode '" + path + "': " + e.err;
    return {};
  }
  if (decoded.empty())
  {
    error = "cannot decode '" + path + "': not an image format OpenCV reads, or a damaged file";
    return {};
  }
  if (static_cast<double>(decoded.total()) > maxPixels)
  {
    error = "'" + path + "' is " + std::to_string(decoded.cols) + " x " +
      std::to_string(decoded.rows) + " pixels, more than the " +
      std::to_string(static_cast<long long>(maxPixels)) + " allowed";
    return {};
  }
  if (info)
  {
    info->SourceChannels = decoded.channels();
    info->SourceBitDepth = decoded.depth() <= CV_8S ? 8 : (decoded.depth() <= CV_16S ? 16 : 32);
    info->HadAlpha = decoded.channels() == 2 || decoded.channels() == 4;
  }
  cv::Mat image = To8Bit(decoded);
  if (image.channels() == 2 || image.channels() == 4)
  {
    // Transparent means paper: composite on white, by alpha.
    std::vector<cv::Mat> planes;
    cv::split(image, planes);
    cv::Mat alpha;
    planes.back().convertTo(alpha, CV_32F, 1.0 / 255.0);
    planes.pop_back();
    for (cv::Mat& p : planes)
    {
      cv::Mat f;
      p.convertTo(f, CV_32F);
      f = f.mul(alpha) + 255.0f * (1.0f - alpha);
      f.convertTo(p, CV_8U);
    }
    cv::merge(planes, image);
  }
  if (image.channels() == 3)
  {
    cv::cvtColor(image, image, cv::COLOR_BGR2RGB);
  }
  return image.isContinuous() ? image : image.clone();
}

}
}
