// SPDX-License-Identifier: BSD-3-Clause
#include "Photograph.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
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

namespace
{
std::uint32_t BigEndian(const std::vector<unsigned char>& b, std::size_t at, int n)
{
  std::uint32_t v = 0;
  for (int k = 0; k < n; ++k)
  {
    v = (v << 8) | b[at + k];
  }
  return v;
}

std::uint32_t LittleEndian(const std::vector<unsigned char>& b, std::size_t at, int n)
{
  std::uint32_t v = 0;
  for (int k = n - 1; k >= 0; --k)
  {
    v = (v << 8) | b[at + k];
  }
  return v;
}

/// A header's claimed size as ints, or 0 x 0 when it does not fit one.
void SetSize(PhotographHeader& h, double width, double height)
{
  const bool fits = width >= 1 && height >= 1 && width < 2147483647.0 && height < 2147483647.0;
  h.Width = fits ? static_cast<int>(width) : 0;
  h.Height = fits ? static_cast<int>(height) : 0;
}

void ReadJpegSize(const std::vector<unsigned char>& b, PhotographHeader& h)
{
  // Markers from after SOI: each FF xx with a 2-byte length, up to the frame header
  // (SOF0..SOF15, but not DHT C4, JPG C8 or DAC CC), which holds height, then width.
  std::size_t at = 2;
  while (at + 9 < b.size())
  {
    if (b[at] != 0xFF)
    {
      return;
    }
    const unsigned char marker = b[at + 1];
    if (marker == 0xFF)
    {
      ++at; // fill byte
      continue;
    }
    const std::size_t length = BigEndian(b, at + 2, 2);
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC)
    {
      SetSize(h, BigEndian(b, at + 7, 2), BigEndian(b, at + 5, 2));
      h.BytesPerPixel = 3;
      return;
    }
    if (length < 2)
    {
      return;
    }
    at += 2 + length;
  }
}

void ReadTiffSize(const std::vector<unsigned char>& b, PhotographHeader& h)
{
  const bool little = b[0] == 'I';
  auto read = [&](std::size_t at, int n)
  { return little ? LittleEndian(b, at, n) : BigEndian(b, at, n); };
  const std::size_t ifd = read(4, 4);
  if (ifd + 2 > b.size())
  {
    return;
  }
  const std::size_t entries = read(ifd, 2);
  double width = 0, height = 0, samples = 3, bits = 8;
  for (std::size_t e = 0; e < entries && ifd + 2 + 12 * (e + 1) <= b.size(); ++e)
  {
    const std::size_t at = ifd + 2 + 12 * e;
    const std::uint32_t tag = read(at, 2), type = read(at + 2, 2);
    const double value = type == 3 ? read(at + 8, 2) : read(at + 8, 4); // SHORT or LONG
    if (tag == 256)
      width = value;
    else if (tag == 257)
      height = value;
    else if (tag == 258 && read(at + 4, 4) == 1)
      bits = value;
    else if (tag == 277)
      samples = value;
  }
  SetSize(h, width, height);
  h.BytesPerPixel = static_cast<int>(std::min(16.0, std::max(samples, 3.0)) * (bits > 8 ? 4 : 1));
}

void ReadPnmSize(const std::vector<unsigned char>& b, PhotographHeader& h)
{
  // "P6 <width> <height> ...", with # comments to the end of a line.
  double numbers[2] = { 0, 0 };
  std::size_t at = 2;
  for (double& n : numbers)
  {
    while (at < b.size() && (std::isspace(b[at]) || b[at] == '#'))
    {
      if (b[at] == '#')
        while (at < b.size() && b[at] != '\n')
          ++at;
      else
        ++at;
    }
    int digits = 0;
    while (at < b.size() && std::isdigit(b[at]) && digits++ < 12)
    {
      n = 10 * n + (b[at++] - '0');
    }
  }
  SetSize(h, numbers[0], numbers[1]);
  h.BytesPerPixel = 6;
}
}

PhotographHeader ReadPhotographHeader(const std::vector<unsigned char>& b)
{
  PhotographHeader h;
  if (b.size() < 32)
  {
    return h;
  }
  if (b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G')
  {
    SetSize(h, BigEndian(b, 16, 4), BigEndian(b, 20, 4));
    h.BytesPerPixel = b[24] == 16 ? 8 : 4; // RGBA at 16 or 8 bits, the most it can be
  }
  else if (b[0] == 0xFF && b[1] == 0xD8)
  {
    h.Jpeg = true;
    ReadJpegSize(b, h);
  }
  else if (b[0] == 'B' && b[1] == 'M')
  {
    const double height = static_cast<std::int32_t>(LittleEndian(b, 22, 4));
    SetSize(h, static_cast<std::int32_t>(LittleEndian(b, 18, 4)), std::fabs(height));
    h.BytesPerPixel = 4;
  }
  else if ((b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) ||
    (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42))
  {
    ReadTiffSize(b, h);
  }
  else if (b[0] == 'P' && b[1] >= '1' && b[1] <= '6')
  {
    ReadPnmSize(b, h);
  }
  else if (std::equal(b.begin(), b.begin() + 4, "RIFF") &&
    std::equal(b.begin() + 8, b.begin() + 12, "WEBP"))
  {
    const std::string chunk(b.begin() + 12, b.begin() + 16);
    if (chunk == "VP8 ")
      SetSize(h, LittleEndian(b, 26, 2) & 0x3FFF, LittleEndian(b, 28, 2) & 0x3FFF);
    else if (chunk == "VP8L")
    {
      const std::uint32_t bits = LittleEndian(b, 21, 4);
      SetSize(h, (bits & 0x3FFF) + 1, ((bits >> 14) & 0x3FFF) + 1);
    }
    else if (chunk == "VP8X")
      SetSize(h, LittleEndian(b, 24, 3) + 1.0, LittleEndian(b, 27, 3) + 1.0);
    h.BytesPerPixel = 4;
  }
  return h;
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

namespace
{
std::string Megapixels(double pixels)
{
  char text[32];
  if (pixels >= 1e6)
    std::snprintf(text, sizeof(text), "%.1f megapixels", pixels / 1e6);
  else
    std::snprintf(text, sizeof(text), "%.0f pixels", pixels);
  return text;
}
}

cv::Mat DecodePhotograph(
  const std::string& path, std::string& error, PhotographInfo* info, const DecodeLimits& limits)
{
  PhotographInfo ignored;
  PhotographInfo& about = info ? *info : ignored;
  about = PhotographInfo();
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
  // The budget, on the header's claim: nothing of that size is allocated before it.
  const PhotographHeader header = ReadPhotographHeader(bytes);
  about.StoredWidth = header.Width;
  about.StoredHeight = header.Height;
  double reduction = 1.0;
  if (header.Width > 0 && limits.MaxSide > 0)
  {
    reduction =
      std::min(1.0, limits.MaxSide / static_cast<double>(std::max(header.Width, header.Height)));
  }
  const double claimed = static_cast<double>(header.Width) * header.Height;
  const std::string size = std::to_string(header.Width) + " x " + std::to_string(header.Height);
  if (claimed * reduction * reduction > limits.MaxPixels)
  {
    about.TooLarge = true;
    error = "'" + path + "' is " + size + " pixels (" + Megapixels(claimed) + ")" +
      (reduction < 1.0 ? ", " + Megapixels(claimed * reduction * reduction) + " reduced" : "") +
      ", more than the " + Megapixels(limits.MaxPixels) + " allowed";
    return {};
  }
  // JPEG decodes reduced by 1/2, 1/4 or 1/8 (libjpeg's DCT scaling), the rest at full size.
  int jpegScale = 1;
  while (header.Jpeg && jpegScale < 8 && reduction * jpegScale * 2 <= 1.0)
  {
    jpegScale *= 2;
  }
  const double decodedBytes = claimed / (jpegScale * jpegScale) * header.BytesPerPixel;
  if (limits.MaxDecodedBytes > 0 && decodedBytes > limits.MaxDecodedBytes)
  {
    about.TooLarge = true;
    char text[160];
    std::snprintf(text, sizeof(text),
      "' is %s pixels: decoding it takes about %.1f GB, more than the %.1f GB available",
      size.c_str(), decodedBytes / 1e9, limits.MaxDecodedBytes / 1e9);
    error = "'" + path + text;
    return {};
  }
  // JPEG has no alpha but may carry an EXIF orientation, which only the colour modes
  // apply; every other format is read as stored so alpha and 16 bits survive.
  const bool jpeg = bytes.size() > 2 && bytes[0] == 0xFF && bytes[1] == 0xD8;
  const int reduced[] = { 0, 0, cv::IMREAD_REDUCED_COLOR_2, 0, cv::IMREAD_REDUCED_COLOR_4, 0, 0, 0,
    cv::IMREAD_REDUCED_COLOR_8 };
  const int flags = jpeg
    ? (jpegScale > 1 ? reduced[jpegScale] : (cv::IMREAD_COLOR | cv::IMREAD_ANYDEPTH))
    : cv::IMREAD_UNCHANGED;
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
    // OpenCV refuses more than OPENCV_IO_MAX_IMAGE_PIXELS (2^30) with an assertion.
    const bool tooMany = e.err.find("CV_IO_MAX_IMAGE_PIXELS") != std::string::npos;
    error = "cannot decode '" + path + "': " +
      (tooMany ? size +
            " pixels is more than OpenCV decodes (2^30 pixels; the environment "
            "variable OPENCV_IO_MAX_IMAGE_PIXELS raises it)"
               : e.err);
    return {};
  }
  if (decoded.empty())
  {
    error = "cannot decode '" + path + "': not an image format OpenCV reads, or a damaged file";
    return {};
  }
  if (limits.MaxSide > 0 && std::max(decoded.cols, decoded.rows) > limits.MaxSide)
  {
    const double f = limits.MaxSide / static_cast<double>(std::max(decoded.cols, decoded.rows));
    const cv::Size to(std::max(1, static_cast<int>(std::lround(decoded.cols * f))),
      std::max(1, static_cast<int>(std::lround(decoded.rows * f))));
    cv::resize(decoded, decoded, to, 0, 0, cv::INTER_AREA);
  }
  if (static_cast<double>(decoded.total()) > limits.MaxPixels)
  {
    about.TooLarge = true;
    error = "'" + path + "' is " + std::to_string(decoded.cols) + " x " +
      std::to_string(decoded.rows) + " pixels (" + Megapixels(decoded.total()) +
      "), more than the " + Megapixels(limits.MaxPixels) + " allowed";
    return {};
  }
  about.SourceChannels = decoded.channels();
  about.SourceBitDepth = decoded.depth() <= CV_8S ? 8 : (decoded.depth() <= CV_16S ? 16 : 32);
  about.HadAlpha = decoded.channels() == 2 || decoded.channels() == 4;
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
