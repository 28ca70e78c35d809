// SPDX-License-Identifier: BSD-3-Clause
// Decoding photographs: what a drawing tool needs on top of OpenCV's decoders, and a
// clear message (never an empty picture) for files that are not images.
#include "Photograph.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace core = accentpencil::core;

namespace
{
std::string TempPath(const std::string& name)
{
  return std::string(ACCENTPENCIL_BINARY_DIR) + "/Testing/Temporary/photograph_" + name;
}

void WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}
}

TEST(Photograph, ShippedPhotoIsRgbInRgbOrder)
{
  const std::string path = std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/astronaut.png";
  std::string error;
  const cv::Mat rgb = core::DecodePhotograph(path, error);
  ASSERT_FALSE(rgb.empty()) << error;
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_EQ(rgb.type(), CV_8UC3);
  const cv::Vec3b a = rgb.at<cv::Vec3b>(10, 20), b = bgr.at<cv::Vec3b>(10, 20);
  EXPECT_EQ(a[0], b[2]);
  EXPECT_EQ(a[2], b[0]);
}

TEST(Photograph, TransparencyIsPaper)
{
  cv::Mat rgba(8, 8, CV_8UC4, cv::Scalar(0, 0, 0, 0));        // fully transparent black
  rgba(cv::Rect(0, 0, 4, 8)).setTo(cv::Scalar(0, 0, 0, 255)); // opaque black half
  const std::string path = TempPath("alpha.png");
  ASSERT_TRUE(cv::imwrite(path, rgba));
  std::string error;
  core::PhotographInfo info;
  const cv::Mat image = core::DecodePhotograph(path, error, &info);
  ASSERT_FALSE(image.empty()) << error;
  EXPECT_TRUE(info.HadAlpha);
  EXPECT_EQ(image.at<cv::Vec3b>(2, 6), cv::Vec3b(255, 255, 255)); // transparent: white paper
  EXPECT_EQ(image.at<cv::Vec3b>(2, 1), cv::Vec3b(0, 0, 0));
}

TEST(Photograph, SixteenBitGreyKeepsItsTonesInEightBits)
{
  cv::Mat grey(4, 4, CV_16UC1, cv::Scalar(65535));
  grey.at<unsigned short>(0, 0) = 32896; // 128 * 257
  const std::string path = TempPath("grey16.png");
  ASSERT_TRUE(cv::imwrite(path, grey));
  std::string error;
  core::PhotographInfo info;
  const cv::Mat image = core::DecodePhotograph(path, error, &info);
  ASSERT_FALSE(image.empty()) << error;
  EXPECT_EQ(info.SourceBitDepth, 16);
  ASSERT_EQ(image.type(), CV_8UC1);
  EXPECT_EQ(image.at<unsigned char>(0, 0), 128);
  EXPECT_EQ(image.at<unsigned char>(3, 3), 255);
}

TEST(Photograph, BadFilesSayWhy)
{
  std::string error;
  EXPECT_TRUE(core::DecodePhotograph(TempPath("does_not_exist.png"), error).empty());
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;

  WriteBytes(TempPath("empty.png"), "");
  EXPECT_TRUE(core::DecodePhotograph(TempPath("empty.png"), error).empty());
  EXPECT_NE(error.find("empty"), std::string::npos) << error;

  WriteBytes(TempPath("text.jpg"), "this is not a photograph\n");
  EXPECT_TRUE(core::DecodePhotograph(TempPath("text.jpg"), error).empty());
  EXPECT_NE(error.find("cannot decode"), std::string::npos) << error;
  EXPECT_FALSE(core::IsPhotographFile(TempPath("text.jpg")));

  // A PNG cut off after its header: OpenCV may warn, but no picture is made of it.
  std::ifstream in(
    std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/astronaut.png", std::ios::binary);
  std::string head(200, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  WriteBytes(TempPath("truncated.png"), head);
  EXPECT_TRUE(core::DecodePhotograph(TempPath("truncated.png"), error).empty());
  EXPECT_FALSE(error.empty());
}

TEST(Photograph, TooManyPixelsIsRefused)
{
  const std::string path = std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/astronaut.png";
  std::string error;
  core::DecodeLimits limits;
  limits.MaxPixels = 1000.0;
  core::PhotographInfo info;
  EXPECT_TRUE(core::DecodePhotograph(path, error, &info, limits).empty());
  EXPECT_NE(error.find("more than the 1000 pixels allowed"), std::string::npos) << error;
  EXPECT_TRUE(info.TooLarge);
}

TEST(Photograph, AllFormatsAgreeOnOrientation)
{
  // The same photograph as PNG, TIFF, BMP, PNM and JPEG decodes to the same picture,
  // upright: lossless ones exactly, JPEG within its loss (a flipped picture is far off).
  const std::string path = std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/astronaut.png";
  std::string error;
  const cv::Mat reference = core::DecodePhotograph(path, error);
  ASSERT_FALSE(reference.empty()) << error;
  cv::Mat bgr;
  cv::cvtColor(reference, bgr, cv::COLOR_RGB2BGR);
  cv::Mat flipped;
  cv::flip(reference, flipped, 0);
  const double flipDistance = cv::norm(reference, flipped, cv::NORM_L1) / reference.total();
  for (const char* extension : { ".tif", ".bmp", ".ppm", ".jpg" })
  {
    const std::string copy = TempPath(std::string("orientation") + extension);
    ASSERT_TRUE(cv::imwrite(copy, bgr, { cv::IMWRITE_JPEG_QUALITY, 95 })) << copy;
    const cv::Mat decoded = core::DecodePhotograph(copy, error);
    ASSERT_FALSE(decoded.empty()) << copy << ": " << error;
    ASSERT_EQ(decoded.size(), reference.size()) << extension;
    const double distance = cv::norm(reference, decoded, cv::NORM_L1) / reference.total();
    if (std::string(extension) == ".jpg")
    {
      EXPECT_LT(distance, 0.05 * flipDistance) << extension;
    }
    else
    {
      EXPECT_EQ(distance, 0.0) << extension;
    }
  }
}

TEST(Photograph, TruncatedJpegIsRefusedNotHalfDrawn)
{
  // libjpeg only warns, and the missing rows would come back grey: refused instead.
  std::ifstream in(
    std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/boats.jpg", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 20000u);
  WriteBytes(TempPath("truncated.jpg"), bytes.substr(0, bytes.size() / 2));
  std::string error;
  EXPECT_TRUE(core::DecodePhotograph(TempPath("truncated.jpg"), error).empty());
  EXPECT_NE(error.find("truncated JPEG"), std::string::npos) << error;
  WriteBytes(TempPath("whole.jpg"), bytes);
  EXPECT_FALSE(core::DecodePhotograph(TempPath("whole.jpg"), error).empty()) << error;
}

namespace
{
/// Write `bytes` to a temporary file and return its path.
std::string WriteTemporary(const std::string& name, const std::vector<unsigned char>& bytes)
{
  const std::string path = TempPath(name);
  std::ofstream(path, std::ios::binary)
    .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path;
}

void PutBig(std::vector<unsigned char>& b, std::size_t at, std::uint32_t v, int n)
{
  for (int k = n - 1; k >= 0; --k, v >>= 8)
    b[at + k] = static_cast<unsigned char>(v & 0xFF);
}

void PutLittle(std::vector<unsigned char>& b, std::size_t at, std::uint32_t v, int n)
{
  for (int k = 0; k < n; ++k, v >>= 8)
    b[at + k] = static_cast<unsigned char>(v & 0xFF);
}

/// Small files whose headers claim a 60000 x 50000 picture, one per format.
std::vector<std::pair<std::string, std::vector<unsigned char>>> HugeHeaders()
{
  std::vector<std::pair<std::string, std::vector<unsigned char>>> files;
  std::vector<unsigned char> png(64, 0);
  const unsigned char signature[] = { 0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13, 'I',
    'H', 'D', 'R' };
  std::copy(std::begin(signature), std::end(signature), png.begin());
  PutBig(png, 16, 60000, 4);
  PutBig(png, 20, 50000, 4);
  png[24] = 8, png[25] = 2; // 8-bit RGB
  files.emplace_back("huge.png", png);
  // SOI, an APP0 segment, then a baseline frame header.
  std::vector<unsigned char> jpeg = { 0xFF, 0xD8, 0xFF, 0xE0, 0, 16, 'J', 'F', 'I', 'F', 0, 1, 1, 0,
    0, 1, 0, 1, 0, 0, 0xFF, 0xC0, 0, 17, 8, 0, 0, 0, 0, 3 };
  jpeg.resize(64, 0);
  PutBig(jpeg, 25, 50000, 2);
  PutBig(jpeg, 27, 60000, 2);
  files.emplace_back("huge.jpg", jpeg);
  std::vector<unsigned char> bmp(64, 0);
  bmp[0] = 'B', bmp[1] = 'M';
  PutLittle(bmp, 14, 40, 4);
  PutLittle(bmp, 18, 60000, 4);
  PutLittle(bmp, 22, 50000, 4);
  PutLittle(bmp, 26, 1, 2);
  PutLittle(bmp, 28, 24, 2);
  files.emplace_back("huge.bmp", bmp);
  std::vector<unsigned char> tiff(64, 0);
  tiff[0] = 'I', tiff[1] = 'I', tiff[2] = 42;
  PutLittle(tiff, 4, 8, 4);
  PutLittle(tiff, 8, 2, 2);
  PutLittle(tiff, 10, 256, 2), PutLittle(tiff, 12, 4, 2), PutLittle(tiff, 14, 1, 4);
  PutLittle(tiff, 18, 60000, 4);
  PutLittle(tiff, 22, 257, 2), PutLittle(tiff, 24, 4, 2), PutLittle(tiff, 26, 1, 4);
  PutLittle(tiff, 30, 50000, 4);
  files.emplace_back("huge.tif", tiff);
  const std::string pnm = "P6\n# a comment\n60000 50000\n255\n";
  std::vector<unsigned char> ppm(pnm.begin(), pnm.end());
  ppm.resize(64, 0);
  files.emplace_back("huge.ppm", ppm);
  std::vector<unsigned char> webp(64, 0);
  std::copy_n("RIFF", 4, webp.begin());
  std::copy_n("WEBPVP8X", 8, webp.begin() + 8);
  PutLittle(webp, 24, 60000 - 1, 3);
  PutLittle(webp, 27, 50000 - 1, 3);
  files.emplace_back("huge.webp", webp);
  return files;
}
} // namespace

TEST(Photograph, HeadersGiveTheSizeOfRealFilesInEveryFormat)
{
  const std::string path = std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/astronaut.png";
  std::string error;
  cv::Mat bgr;
  cv::cvtColor(core::DecodePhotograph(path, error), bgr, cv::COLOR_RGB2BGR);
  bgr = bgr(cv::Rect(0, 0, 301, 173)).clone(); // odd, unequal sides
  for (const char* extension : { ".png", ".jpg", ".tif", ".bmp", ".ppm", ".webp" })
  {
    std::vector<unsigned char> bytes;
    ASSERT_TRUE(cv::imencode(extension, bgr, bytes)) << extension;
    const core::PhotographHeader header = core::ReadPhotographHeader(bytes);
    EXPECT_EQ(header.Width, 301) << extension;
    EXPECT_EQ(header.Height, 173) << extension;
    EXPECT_GE(header.BytesPerPixel, 3) << extension;
  }
}

TEST(Photograph, AHugeHeaderIsRefusedBeforeAnythingOfItsSizeIsAllocated)
{
  // Under 100 bytes each, claiming 3 gigapixels: refused from the header with the size
  // in the message, with no decoding tried (which would allocate 9 GB or fail later).
  for (const auto& file : HugeHeaders())
  {
    const core::PhotographHeader header = core::ReadPhotographHeader(file.second);
    EXPECT_EQ(header.Width, 60000) << file.first;
    EXPECT_EQ(header.Height, 50000) << file.first;
    std::string error;
    core::PhotographInfo info;
    EXPECT_TRUE(
      core::DecodePhotograph(WriteTemporary(file.first, file.second), error, &info).empty());
    EXPECT_TRUE(info.TooLarge) << file.first << ": " << error;
    EXPECT_NE(error.find("60000 x 50000 pixels (3000.0 megapixels)"), std::string::npos) << error;
    // Reduced on reading to 1000 pixels a side it fits the pixel budget, but decoding a
    // non-JPEG file happens at full size: the decoding budget refuses it.
    core::DecodeLimits limits;
    limits.MaxSide = 1000;
    limits.MaxDecodedBytes = 1e9;
    EXPECT_TRUE(
      core::DecodePhotograph(WriteTemporary(file.first, file.second), error, &info, limits)
        .empty());
    if (file.first != "huge.jpg")
    {
      EXPECT_NE(error.find("decoding it takes about"), std::string::npos) << error;
    }
  }
}

TEST(Photograph, MaxSideReducesOnReading)
{
  const std::string path = std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/boats.jpg";
  std::string error;
  const cv::Mat full = core::DecodePhotograph(path, error);
  ASSERT_FALSE(full.empty()) << error;
  core::DecodeLimits limits;
  limits.MaxSide = 200;
  const cv::Mat small = core::DecodePhotograph(path, error, nullptr, limits);
  ASSERT_FALSE(small.empty()) << error;
  EXPECT_EQ(std::max(small.cols, small.rows), 200);
  EXPECT_NEAR(
    small.cols / static_cast<double>(small.rows), full.cols / static_cast<double>(full.rows), 0.02);
  // The same picture, smaller: close to the full one reduced.
  cv::Mat expected;
  cv::resize(full, expected, small.size(), 0, 0, cv::INTER_AREA);
  EXPECT_LT(cv::norm(small, expected, cv::NORM_L1) / small.total() / 3, 4.0);
}

TEST(Photograph, CmykJpegIsDrawnInItsColours)
{
  // A CMYK JPEG (print workflows) whose K channel carries the shadows decodes to the
  // colours of the same photo saved as RGB, not to blank paper (Testing/Data: boats.jpg
  // at 240 x 150, converted to CMYK by ImageMagick).
  const std::string data = std::string(ACCENTPENCIL_SOURCE_DIR) + "/Testing/Data/";
  std::string error;
  core::PhotographInfo info;
  const cv::Mat cmyk = core::DecodePhotograph(data + "boats_cmyk.jpg", error, &info);
  ASSERT_FALSE(cmyk.empty()) << error;
  const cv::Mat rgb = core::DecodePhotograph(data + "boats_rgb.jpg", error);
  ASSERT_FALSE(rgb.empty()) << error;
  ASSERT_EQ(cmyk.size(), rgb.size());
  ASSERT_EQ(cmyk.type(), CV_8UC3);
  const double mean = cv::norm(cmyk, rgb, cv::NORM_L1) / cmyk.total() / 3;
  EXPECT_LT(mean, 12.0) << "mean difference per channel, of 255";
  std::printf("CMYK against RGB: %.2f of 255 per channel on average\n", mean);
  cv::Scalar average = cv::mean(cmyk);
  EXPECT_LT(average[0] + average[1] + average[2], 3 * 200.0) << "a near-white picture";
}
