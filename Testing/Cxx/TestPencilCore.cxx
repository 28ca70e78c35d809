// SPDX-License-Identifier: BSD-3-Clause
// Properties of the pencil stages (Filters/Pencil/Core: the step files, Pyramid), without VTK.
#include "Drawing.h"
#include "Noise.h"
#include "Pencil.h"
#include "Pyramid.h"
#include "RowBands.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

using namespace accentpencil::core;

namespace
{

/// Stripes whose crests run along the direction `degrees` (counter-clockwise from +x).
cv::Mat Stripes(cv::Size size, double degrees, double wavelength)
{
  const double a = degrees * CV_PI / 180.0;
  const double nx = -std::sin(a), ny = std::cos(a); // the wave runs across the stripes
  cv::Mat m(size, CV_32F);
  for (int j = 0; j < size.height; ++j)
    for (int i = 0; i < size.width; ++i)
      m.at<float>(j, i) =
        static_cast<float>(0.5 + 0.4 * std::cos(2 * CV_PI * (i * nx + j * ny) / wavelength));
  return m;
}

/// Mean angle (degrees, sign-free) between the field and `degrees` over the inner region.
double MeanAngleError(const cv::Mat& field, double degrees)
{
  const double a = degrees * CV_PI / 180.0;
  double sum = 0;
  int n = 0;
  for (int j = field.rows / 4; j < 3 * field.rows / 4; ++j)
    for (int i = field.cols / 4; i < 3 * field.cols / 4; ++i)
    {
      const cv::Vec2f v = field.at<cv::Vec2f>(j, i);
      const double len = std::hypot(v[0], v[1]);
      if (len <= 0)
        continue;
      const double c = std::abs(v[0] * std::cos(a) + v[1] * std::sin(a)) / len;
      sum += std::acos(std::min(1.0, c)) * 180.0 / CV_PI;
      ++n;
    }
  return n ? sum / n : 90.0;
}

} // namespace

TEST(PencilCore, TheFieldRunsAlongStripes)
{
  for (double degrees : { 0.0, 30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 160.0 })
  {
    const cv::Mat stripes = Stripes(cv::Size(96, 96), degrees, 6.0);
    const cv::Mat field = GaborOrientationField(stripes, GaborParameters(), 3.0);
    const double error = MeanAngleError(field, degrees);
    // The paper's estimator (a linear sum over 4 orientations) is biased towards the
    // filter axes between them: measured 15.4 degrees at 30, 60, 120; exact at 0, 45, 90.
    std::cout << "stripes at " << degrees << " degrees: mean error " << error << "\n";
    EXPECT_LT(error, 18.0) << "stripes at " << degrees << " degrees";
    // And it is not the direction across them.
    EXPECT_GT(MeanAngleError(field, degrees + 90.0), 60.0) << degrees;
  }
}

TEST(PencilCore, TheAccentedFieldIsTheFineFieldAtTheFocus)
{
  const cv::Mat stripes = Stripes(cv::Size(128, 128), 30.0, 6.0);
  const cv::Mat ones(stripes.size(), CV_32F, cv::Scalar(1.0));
  EXPECT_LT(
    MeanAngleError(AccentedOrientationField(stripes, ones, 3, GaborParameters(), 3.0), 30.0), 18.0);
  // Resampling keeps the orientation (v and -v must not cancel).
  cv::Mat flipping = GaborOrientationField(stripes, GaborParameters(), 3.0);
  for (int j = 0; j < flipping.rows; ++j)
    for (int i = (j % 2); i < flipping.cols; i += 2)
      flipping.at<cv::Vec2f>(j, i) *= -1.f;
  EXPECT_LT(MeanAngleError(ResampleOrientationField(flipping, cv::Size(32, 32)), 30.0), 18.0);
}

TEST(PencilCore, MultiResolutionImageIsLayerNAtDrawMapOneAndLayerZeroAtZero)
{
  cv::Mat grey(120, 160, CV_32F);
  cv::randu(grey, 0.0, 1.0);
  MultiResolutionParameters p;
  const std::vector<cv::Mat> pyramid = MultiContrastPyramid(grey, p);
  ASSERT_EQ(pyramid.size(), 4u);
  EXPECT_EQ(pyramid[3].size(), grey.size());
  EXPECT_EQ(pyramid[0].size(), cv::Size(20, 15));
  cv::Mat dm(grey.size(), CV_32F, cv::Scalar(0));
  dm.colRange(0, 80) = 1.0;
  const cv::Mat mi = MultiResolutionImage(pyramid, dm);
  cv::Mat low;
  cv::resize(pyramid[0], low, grey.size(), 0, 0, cv::INTER_LINEAR);
  for (int j = 0; j < 120; j += 7)
  {
    EXPECT_FLOAT_EQ(mi.at<float>(j, 10), pyramid[3].at<float>(j, 10));
    EXPECT_FLOAT_EQ(mi.at<float>(j, 150), low.at<float>(j, 150));
  }
  // Contrast falls with resolution.
  cv::Scalar m3, s3, m0, s0;
  cv::meanStdDev(pyramid[3], m3, s3);
  cv::meanStdDev(low, m0, s0);
  EXPECT_GT(s3[0], 3 * s0[0]);
}

TEST(PencilCore, BlendSamplesEachLayerAsCvResizeWould)
{
  // The blend interpolates the layers in place; it must equal up-sampling each one with
  // cv::resize (bilinear) and mixing them, for odd sizes and two and three channels too.
  cv::RNG rng(7);
  for (const cv::Size size : { cv::Size(97, 61), cv::Size(64, 48) })
  {
    for (int channels : { 1, 2, 3 })
    {
      std::vector<cv::Mat> layers;
      for (int n = 0; n <= 3; ++n)
      {
        layers.emplace_back(LayerSize(size, 3, n), CV_32FC(channels));
        rng.fill(layers.back(), cv::RNG::UNIFORM, -1.0, 1.0);
      }
      cv::Mat dm(size, CV_32F);
      rng.fill(dm, cv::RNG::UNIFORM, -0.2, 1.2); // clamped to [0, 1] by the blend
      const cv::Mat blended = BlendLayersByDrawMap(layers, dm);
      std::vector<cv::Mat> full(layers.size());
      for (size_t n = 0; n < layers.size(); ++n)
        cv::resize(layers[n], full[n], size, 0, 0, cv::INTER_LINEAR);
      double worst = 0;
      for (int j = 0; j < size.height; ++j)
        for (int i = 0; i < size.width; ++i)
        {
          const float r = std::min(std::max(dm.at<float>(j, i), 0.f), 1.f) * 3;
          const int lo = std::min(static_cast<int>(r), 2);
          const float a = r - lo;
          for (int c = 0; c < channels; ++c)
          {
            const float expected = (1 - a) * full[lo].ptr<float>(j)[i * channels + c] +
              a * full[lo + 1].ptr<float>(j)[i * channels + c];
            worst = std::max(worst,
              static_cast<double>(std::abs(blended.ptr<float>(j)[i * channels + c] - expected)));
          }
        }
      EXPECT_LT(worst, 1e-5) << size << ", " << channels << " channel(s)";
    }
  }
}

TEST(PencilCore, BlendIsLinearBetweenAdjacentLayers)
{
  std::vector<cv::Mat> layers;
  for (int n = 0; n <= 3; ++n)
    layers.push_back(cv::Mat(LayerSize(cv::Size(16, 16), 3, n), CV_32F, cv::Scalar(n * 10.0)));
  cv::Mat dm(16, 16, CV_32F);
  for (int i = 0; i < 16; ++i)
    dm.col(i) = i / 15.0;
  const cv::Mat out = BlendLayersByDrawMap(layers, dm);
  for (int i = 0; i < 16; ++i)
    EXPECT_NEAR(out.at<float>(5, i), 30.0 * i / 15.0, 1e-4) << i; // r = 3 DM, value 10 r
}

TEST(PencilCore, BlendTakesANaNDrawMapValueAsZero)
{
  // A Draw Map handed to the core by a C++ caller may hold NaN: the blend and the layer
  // record must take it as 0 (the lowest layer), not index a layer out of range.
  std::vector<cv::Mat> layers;
  for (int n = 0; n <= 3; ++n)
    layers.push_back(cv::Mat(LayerSize(cv::Size(32, 24), 3, n), CV_32F, cv::Scalar(n * 10.0)));
  cv::Mat dm(24, 32, CV_32F, cv::Scalar(1.0));
  dm.at<float>(5, 7) = std::numeric_limits<float>::quiet_NaN();
  const cv::Mat out = BlendLayersByDrawMap(layers, dm);
  EXPECT_FLOAT_EQ(out.at<float>(5, 7), 0.f);
  EXPECT_FLOAT_EQ(out.at<float>(5, 8), 30.f);
  const std::vector<cv::Rect> used = LayerUse(dm, 3);
  EXPECT_TRUE(used[0].contains(cv::Point(7, 5)));
}

TEST(PencilCore, NoiseDensityFollowsTheDitheringRule)
{
  std::vector<cv::Mat> pyramid;
  for (int n = 0; n <= 3; ++n)
    pyramid.push_back(cv::Mat(256, 256, CV_32F, cv::Scalar(0.3)));
  const std::vector<cv::Mat> noise = NoisePyramid(pyramid, 7);
  for (int n = 0; n <= 3; ++n)
  {
    const double black = 1.0 - cv::mean(noise[n])[0];
    EXPECT_NEAR(black, n / 3.0 * 0.7, 0.01) << "layer " << n;
  }
  EXPECT_EQ(cv::countNonZero(noise[0] == 0.f), 0) << "no strokes at the lowest layer";
  // Seeded: the same seed, the same dots; another seed, others.
  const std::vector<cv::Mat> again = NoisePyramid(pyramid, 7), other = NoisePyramid(pyramid, 8);
  EXPECT_EQ(cv::norm(noise[3], again[3], cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(noise[3], other[3], cv::NORM_L1), 1000.0);
}

TEST(PencilCore, NoiseThresholdRoundsAsPlainFloatArithmetic)
{
  // The dithering threshold 1 + ratio (PI - 1) < T must round each operation, on every
  // CPU: a clone built with FMA that fused it (AVX-512 hosts) would dot other pixels
  // than the rest. Each pixel's tone is picked so that the fused and the unfused result
  // fall on either side of its T.
  const int N = 3, size = 64;
  const std::uint64_t seed = 11;
  std::vector<cv::Mat> pyramid, expected;
  int split = 0;
  for (int n = 0; n <= N; ++n)
  {
    const float ratio = static_cast<float>(n) / N;
    cv::Mat PI(size, size, CV_32F, cv::Scalar(1.0)), dots(size, size, CV_32F);
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i)
      {
        const float T = WhiteNoise(seed, i, j, n);
        float pi = ratio > 0.f ? 1.f + (T - 1.f) / ratio : 0.5f;
        for (int step = 0; step < 64 && ratio > 0.f; ++step)
        {
          const float candidate = std::nextafter(pi, step % 2 ? 2.f : -1.f);
          const volatile float product = ratio * (candidate - 1.f);
          const bool plain = 1.f + product < T;
          const bool fused = std::fma(ratio, candidate - 1.f, 1.f) < T;
          pi = plain != fused ? candidate : pi;
          if (plain != fused)
            break;
        }
        PI.at<float>(j, i) = std::min(1.f, std::max(0.f, pi));
        const volatile float product = ratio * (PI.at<float>(j, i) - 1.f);
        dots.at<float>(j, i) = 1.f + product < T ? 0.f : 1.f;
        split += (1.f + product < T) != (std::fma(ratio, PI.at<float>(j, i) - 1.f, 1.f) < T);
      }
    pyramid.push_back(PI);
    expected.push_back(dots);
  }
  ASSERT_GT(split, 100) << "the test needs pixels where fusing changes the dot";
  const std::vector<cv::Mat> noise = NoisePyramid(pyramid, seed);
  for (int n = 0; n <= N; ++n)
  {
    EXPECT_EQ(cv::countNonZero(noise[n] != expected[n]), 0) << "layer " << n;
  }
}

TEST(PencilCore, TonesDrawnTogetherAreEachTheStrokesDrawnAlone)
{
  // The colour layers' strokes come from one LIC of all their noise pyramids: each must
  // be, bit for bit, the strokes of its tone drawn alone, with its own seed. One tone is
  // white on a third of the picture (tiles the LIC of that tone alone skips).
  const cv::Size size(200, 150);
  const cv::Mat stripes = Stripes(size, 30.0, 7.0);
  cv::Mat patchy = Stripes(size, 100.0, 5.0);
  patchy(cv::Rect(0, 0, size.width / 3, size.height)).setTo(1.0);
  cv::Mat drawMap(size, CV_32F);
  for (int j = 0; j < size.height; ++j)
    for (int i = 0; i < size.width; ++i)
      drawMap.at<float>(j, i) = static_cast<float>(i) / (size.width - 1);
  const cv::Mat field = GaborOrientationField(stripes, GaborParameters(), 3.0);
  MultiResolutionParameters mp;
  StrokeParameters sp;
  const std::vector<std::vector<cv::Mat>> pyramids{ MultiContrastPyramid(stripes, mp),
    MultiContrastPyramid(patchy, mp), MultiContrastPyramid(1.0 - stripes, mp) };
  const std::vector<std::uint64_t> seeds{ 5, 6, 1234567 };
  for (LICAlgorithm algorithm : { LICAlgorithm::PerPixel, LICAlgorithm::StreamlineReuse })
  {
    sp.Algorithm = algorithm;
    const std::vector<cv::Mat> together = PencilStrokes(pyramids, seeds, field, drawMap, sp);
    ASSERT_EQ(together.size(), pyramids.size());
    for (size_t k = 0; k < pyramids.size(); ++k)
    {
      StrokeParameters alone = sp;
      alone.Seed = seeds[k];
      const cv::Mat strokes = PencilStrokes(pyramids[k], field, drawMap, alone);
      ASSERT_EQ(together[k].size(), strokes.size());
      EXPECT_EQ(cv::norm(together[k], strokes, cv::NORM_INF), 0.0)
        << "tone " << k << ", algorithm " << int(algorithm);
    }
    // And the tones differ, so the comparison could fail.
    EXPECT_GT(cv::norm(together[0], together[1], cv::NORM_L1), 100.0);
  }
}

TEST(PencilCore, FewerEdgesWhereTheDrawMapIsLow)
{
  cv::Mat grey(128, 256, CV_32F);
  cv::randu(grey, 0.0, 1.0);
  cv::GaussianBlur(grey, grey, cv::Size(), 1.5);
  cv::normalize(grey, grey, 0, 1, cv::NORM_MINMAX);
  cv::Mat dm(grey.size(), CV_32F, cv::Scalar(0));
  dm.colRange(0, 128) = 1.0;
  const cv::Mat mi =
    MultiResolutionImage(MultiContrastPyramid(grey, MultiResolutionParameters()), dm);
  const cv::Mat ath = AdaptiveThresholdEdges(mi, EdgeParameters());
  const int left = cv::countNonZero(ath.colRange(8, 120) == 0.f);
  const int right = cv::countNonZero(ath.colRange(136, 248) == 0.f);
  std::cout << "edge pixels: focus " << left << ", periphery " << right << "\n";
  EXPECT_GT(left, 3 * right + 10);
  // The LIC keeps edges as lines: values stay in [0, 1], white where there was no edge.
  const cv::Mat field(grey.size(), CV_32FC2, cv::Scalar(1, 0));
  const cv::Mat edges = PencilEdges(mi, field, EdgeParameters());
  double lo, hi;
  cv::minMaxLoc(edges, &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0 + 1e-6);
}

TEST(PencilCore, RowBandsGiveTheWholeImagesBits)
{
  // The banded blur and edges are the whole-image OpenCV calls, bit for bit, on sizes
  // that fill their bands and sizes that do not (3 rows; 200 rows of 5 pixels).
  cv::RNG rng(7);
  const struct
  {
    cv::Size Size;
    int Type;
    double SigmaX, SigmaY;
  } cases[] = { { { 962, 642 }, CV_32FC2, 3.0, 3.0 }, { { 130, 65 }, CV_32FC1, 1.2, 0.6 },
    { { 777, 3 }, CV_32FC2, 3.0, 3.0 }, { { 5, 200 }, CV_32FC1, 1.2, 0.6 } };
  for (const auto& c : cases)
  {
    cv::Mat image(c.Size, c.Type), whole, banded;
    rng.fill(image, cv::RNG::UNIFORM, -1.0, 1.0);
    cv::GaussianBlur(image, whole, cv::Size(), c.SigmaX, c.SigmaY, cv::BORDER_REFLECT101);
    GaussianBlurInRowBands(image, banded, c.SigmaX, c.SigmaY);
    EXPECT_EQ(cv::norm(whole, banded, cv::NORM_INF), 0.0) << c.Size;
  }
  // The edges of a photograph, against the whole-image chain they are made of.
  cv::Mat bytes = cv::imread(
    std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/chelsea.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(bytes.empty());
  cv::Mat grey;
  bytes.convertTo(grey, CV_32F, 1.0 / 255);
  const EdgeParameters p;
  cv::Mat ath, edge, strength, expected;
  cv::adaptiveThreshold(
    bytes, ath, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY, 5, p.Offset * 255.0);
  ath.convertTo(edge, CV_32F, -1.0 / 255.0, 1.0);
  cv::blur(edge, strength, cv::Size(5, 5), cv::Point(-1, -1), cv::BORDER_REFLECT101);
  edge.setTo(0.f, strength < p.NoiseThreshold);
  edge.convertTo(expected, CV_32F, -1.0, 1.0);
  const cv::Mat edges = AdaptiveThresholdEdges(grey, p);
  ASSERT_EQ(edges.size(), grey.size());
  EXPECT_EQ(cv::norm(edges, expected, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::countNonZero(expected == 0.f), 1000) << "a photo with edges to compare";
}

namespace
{
/// A photograph's Draw Map and field, as the drawing makes them, at 962 x 642.
DrawingResult DrawnPhoto(const char* name)
{
  cv::Mat bytes = cv::imread(
    std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/" + name, cv::IMREAD_COLOR);
  cv::Mat photo;
  cv::resize(bytes, bytes, cv::Size(962, 642), 0, 0, cv::INTER_AREA);
  cv::cvtColor(bytes, photo, cv::COLOR_BGR2RGB);
  photo.convertTo(photo, CV_32FC3, 1.0 / 255);
  return DrawPencil(photo, cv::Mat(), DrawingParameters());
}
} // namespace

TEST(PencilCore, LayerBlocksRecordTheBlendsOwnWeights)
{
  // Against the blend's rule pixel by pixel: the boxes are exact, and every layer pixel
  // a used Draw Map pixel reads is reported used; on a photograph some are not.
  const DrawingResult drawn = DrawnPhoto("kite.jpg");
  const cv::Mat& dm = drawn.DrawMap;
  ASSERT_EQ(dm.size(), cv::Size(962, 642));
  const int N = 3;
  const LayerBlocks blocks(dm, N);
  std::vector<cv::Rect> boxes(N + 1);
  std::vector<cv::Mat> read(N + 1);
  for (int n = 0; n <= N; ++n)
  {
    read[n] = cv::Mat(LayerSize(dm.size(), N, n), CV_8U, cv::Scalar(0));
  }
  for (int j = 0; j < dm.rows; ++j)
  {
    for (int i = 0; i < dm.cols; ++i)
    {
      const float r = std::min(std::max(dm.at<float>(j, i), 0.f), 1.f) * N;
      const int lo = std::min(static_cast<int>(r), N - 1);
      const float a = r - lo;
      for (const int n : { lo, lo + 1 })
      {
        if ((n == lo && a < 1.f) || (n == lo + 1 && a > 0.f))
        {
          boxes[n] |= cv::Rect(i, j, 1, 1);
          // The bilinear taps cv::resize takes for this pixel in layer n.
          const cv::Size size = read[n].size();
          const double fx = (i + 0.5) * size.width / dm.cols - 0.5;
          const double fy = (j + 0.5) * size.height / dm.rows - 0.5;
          const int x = std::min(std::max(static_cast<int>(std::floor(fx)), 0), size.width - 1);
          const int y = std::min(std::max(static_cast<int>(std::floor(fy)), 0), size.height - 1);
          read[n](cv::Rect(x, y, 2, 2) & cv::Rect(cv::Point(), size)) = 1;
        }
      }
    }
  }
  int unused = 0;
  for (int n = 0; n <= N; ++n)
  {
    EXPECT_EQ(blocks.Boxes()[n], boxes[n]) << "layer " << n;
    EXPECT_EQ(LayerUse(dm, N)[n], boxes[n]) << "layer " << n;
    for (int y = 0; y < read[n].rows; ++y)
    {
      for (int x = 0; x < read[n].cols; ++x)
      {
        const bool uses = blocks.Uses(n, cv::Rect(x, y, 1, 1), read[n].size(), 0);
        if (read[n].at<uchar>(y, x))
        {
          ASSERT_TRUE(uses) << "layer " << n << " pixel " << x << ", " << y;
        }
        unused += uses ? 0 : 1;
      }
    }
  }
  EXPECT_GT(unused, 962 * 642 / 4) << "a photo's layers are not used everywhere";
}

TEST(PencilCore, StrokesSkipOnlyTilesNoPixelReads)
{
  // The strokes leave out the LIC tiles of a layer that no pixel with weight in that
  // layer reads; the picture is, bit for bit, the blend of every layer convolved whole.
  for (const char* name : { "kite.jpg", "astronaut.png" })
  {
    const DrawingResult drawn = DrawnPhoto(name);
    const std::vector<cv::Mat> pyramid =
      MultiContrastPyramid(Grey(drawn.MultiResolution), MultiResolutionParameters());
    const StrokeParameters p;
    std::vector<cv::Mat> noise;
    const cv::Mat strokes = PencilStrokes(pyramid, drawn.Field, drawn.DrawMap, p, &noise);
    ASSERT_EQ(noise.size(), pyramid.size());
    LICParameters lic;
    lic.KernelHalfLength = p.KernelHalfLength;
    lic.Algorithm = p.Algorithm;
    std::vector<cv::Mat> layers;
    for (const cv::Mat& level : noise)
    {
      layers.push_back(
        ConvolveAlongField(level, ResampleOrientationField(drawn.Field, level.size()), lic));
    }
    const cv::Mat whole = BlendLayersByDrawMap(layers, drawn.DrawMap);
    EXPECT_EQ(cv::norm(strokes, whole, cv::NORM_INF), 0.0) << name;
    // And tiles were left out: within the full-size layer's box, some are not read.
    const LayerBlocks blocks(drawn.DrawMap, p.Depth);
    const cv::Rect box = blocks.Boxes()[p.Depth];
    int refused = 0;
    for (int y = box.y / LICReuseTileSize * LICReuseTileSize; y < box.br().y; y += LICReuseTileSize)
    {
      for (int x = box.x / LICReuseTileSize * LICReuseTileSize; x < box.br().x;
           x += LICReuseTileSize)
      {
        refused += blocks.Uses(p.Depth,
                     cv::Rect(x, y, LICReuseTileSize, LICReuseTileSize) &
                       cv::Rect(cv::Point(), drawn.DrawMap.size()),
                     drawn.DrawMap.size(), 2)
          ? 0
          : 1;
      }
    }
    EXPECT_GT(refused, 5) << name;
  }
}

TEST(PencilCore, CompositeMultipliesGraphiteAndPaper)
{
  const cv::Mat e(4, 4, CV_32F, cv::Scalar(0.5)), s(4, 4, CV_32F, cv::Scalar(0.8));
  const cv::Mat paper(4, 4, CV_32F, cv::Scalar(0.0));
  EXPECT_FLOAT_EQ(PencilComposite(e, s, cv::Mat(), 0.2).at<float>(1, 1), 0.4f);
  EXPECT_FLOAT_EQ(PencilComposite(e, s, paper, 0.25).at<float>(1, 1), 0.3f);
  const cv::Mat grain = ProceduralPaper(cv::Size(64, 64), 3);
  double lo, hi;
  cv::minMaxLoc(grain, &lo, &hi);
  EXPECT_FLOAT_EQ(static_cast<float>(lo), 0.f);
  EXPECT_FLOAT_EQ(static_cast<float>(hi), 1.f);
  EXPECT_EQ(cv::norm(grain, ProceduralPaper(cv::Size(64, 64), 3), cv::NORM_L1), 0.0);
}
