// SPDX-License-Identifier: BSD-3-Clause
// Decoding photographs: what a drawing tool needs on top of OpenCV's decoders, and a
// clear message (never an empty picture) for files that are not images.
#include "Photograph.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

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
  EXPECT_TRUE(core::DecodePhotograph(path, error, nullptr, 1000.0).empty());
  EXPECT_NE(error.find("more than the 1000 allowed"), std::string::npos) << error;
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
