// SPDX-License-Identifier: BSD-3-Clause
// The Itti-Koch-Niebur saliency map and the Draw Map (Filters/Pencil/Core), without VTK.
#include "Attention.h"
#include "DrawMap.h"
#include "Saliency.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <random>

using namespace accentpencil::core;

namespace
{

struct Scene
{
  cv::Mat Image;    // CV_32FC3, RGB in [0, 1]
  cv::Point Target; // centre of the odd item
  double TargetRadius;
};

/// Positions for `n` items of radius r without overlap, and the target's index 0.
std::vector<cv::Point> Layout(std::mt19937& rng, cv::Size size, int n, int r)
{
  std::uniform_int_distribution<int> ux(2 * r, size.width - 2 * r), uy(2 * r, size.height - 2 * r);
  std::vector<cv::Point> points;
  while (static_cast<int>(points.size()) < n)
  {
    const cv::Point c(ux(rng), uy(rng));
    bool ok = true;
    for (const cv::Point& q : points)
    {
      ok = ok && cv::norm(c - q) > 4.5 * r;
    }
    if (ok)
    {
      points.push_back(c);
    }
  }
  return points;
}

Scene ColorPopOut(int seed)
{
  std::mt19937 rng(seed);
  Scene s{ cv::Mat(480, 640, CV_32FC3, cv::Scalar(0.1, 0.1, 0.1)), {}, 16 };
  const auto points = Layout(rng, s.Image.size(), 16, 16);
  for (size_t k = 0; k < points.size(); ++k)
  {
    const cv::Scalar color = k == 0 ? cv::Scalar(0.9, 0.1, 0.1) : cv::Scalar(0.1, 0.8, 0.1);
    cv::circle(s.Image, points[k], 16, color, cv::FILLED, cv::LINE_AA);
  }
  s.Target = points[0];
  return s;
}

Scene OrientationPopOut(int seed)
{
  std::mt19937 rng(seed);
  Scene s{ cv::Mat(480, 640, CV_32FC3, cv::Scalar(0, 0, 0)), {}, 24 };
  const auto points = Layout(rng, s.Image.size(), 16, 18);
  for (size_t k = 0; k < points.size(); ++k)
  {
    const double angle = k == 0 ? 90.0 : 0.0;
    const cv::RotatedRect bar(points[k], cv::Size2f(40, 8), static_cast<float>(angle));
    cv::Point2f corners[4];
    bar.points(corners);
    std::vector<cv::Point> poly(corners, corners + 4);
    cv::fillConvexPoly(s.Image, poly, cv::Scalar(1, 1, 1), cv::LINE_AA);
  }
  s.Target = points[0];
  return s;
}

Scene BrightOnTexture(int seed)
{
  std::mt19937 rng(seed);
  cv::Mat noise(480 / 4, 640 / 4, CV_32F);
  cv::randu(noise, 0.0, 0.25);
  cv::theRNG().state = seed;
  cv::randu(noise, 0.0, 0.25);
  cv::Mat texture;
  cv::resize(noise, texture, cv::Size(640, 480), 0, 0, cv::INTER_NEAREST);
  Scene s{ cv::Mat(), {}, 16 };
  cv::Mat channels[3] = { texture, texture, texture };
  cv::merge(channels, 3, s.Image);
  std::uniform_int_distribution<int> ux(48, 640 - 48), uy(48, 480 - 48);
  s.Target = cv::Point(ux(rng), uy(rng));
  cv::circle(s.Image, s.Target, 16, cv::Scalar(1, 1, 1), cv::FILLED, cv::LINE_AA);
  return s;
}

void ExpectTargetIsTheMaximum(const Scene& s, const char* what, int seed, bool iterativeToo = true)
{
  for (SaliencyNormalization normalization :
    { SaliencyNormalization::Global1998, SaliencyNormalization::Iterative2001 })
  {
    if (normalization == SaliencyNormalization::Iterative2001 && !iterativeToo)
    {
      continue;
    }
    SCOPED_TRACE(normalization == SaliencyNormalization::Global1998 ? "global N(.)" : "iterative");
    SaliencyParameters p;
    p.Normalization = normalization;
    const SaliencyResult r = ComputeSaliency(s.Image, p);
    cv::Point at;
    double maxValue = 0;
    cv::minMaxLoc(r.Saliency, nullptr, &maxValue, nullptr, &at);
    const double distance = cv::norm(at - s.Target);
    // The map lives at scale 4 (16 px cells): "within the item" up to one cell.
    EXPECT_LE(distance, s.TargetRadius + 16)
      << what << ", layout " << seed << ": maximum at " << at << ", target at " << s.Target;
    EXPECT_EQ(r.FeatureMaps, 42);
    EXPECT_FLOAT_EQ(static_cast<float>(maxValue), 1.f);
  }
}

} // namespace

TEST(SaliencyCore, AnOddColouredDiskPopsOut)
{
  // The paper's normalization only: its red disk is also 10 % brighter than the green
  // ones, and N(.) lets that win; the iterative competition does not (3 of 5 layouts),
  // nor does either at equal luminance (Saliency.h, "Colour pop-out").
  for (int seed = 1; seed <= 5; ++seed)
  {
    ExpectTargetIsTheMaximum(ColorPopOut(seed), "odd colour", seed, false);
  }
}

TEST(SaliencyCore, AnOddOrientedBarPopsOut)
{
  for (int seed = 1; seed <= 5; ++seed)
  {
    ExpectTargetIsTheMaximum(OrientationPopOut(seed), "odd orientation", seed);
  }
}

TEST(SaliencyCore, ABrightItemOnADarkTexturePopsOut)
{
  for (int seed = 1; seed <= 5; ++seed)
  {
    ExpectTargetIsTheMaximum(BrightOnTexture(seed), "bright item", seed);
  }
}

TEST(SaliencyCore, AUniformImageHasZeroSaliency)
{
  const SaliencyResult r = ComputeSaliency(
    cv::Mat(300, 400, CV_32FC3, cv::Scalar(0.3, 0.6, 0.2)), SaliencyParameters(), true);
  EXPECT_EQ(cv::countNonZero(r.Saliency), 0);
  EXPECT_TRUE(cv::checkRange(r.Saliency));
  EXPECT_EQ(cv::countNonZero(r.Color), 0);
}

TEST(SaliencyCore, GreyInputSkipsColour)
{
  Scene s = BrightOnTexture(3);
  cv::Mat grey;
  cv::cvtColor(s.Image, grey, cv::COLOR_RGB2GRAY);
  const SaliencyResult r = ComputeSaliency(grey, SaliencyParameters(), true);
  EXPECT_FALSE(r.UsedColor);
  EXPECT_EQ(r.FeatureMaps, 6 + 24);
  EXPECT_EQ(cv::countNonZero(r.Color), 0);
  cv::Point at;
  cv::minMaxLoc(r.Saliency, nullptr, nullptr, nullptr, &at);
  EXPECT_LE(cv::norm(at - s.Target), s.TargetRadius + 16);
}

TEST(SaliencyCore, NormalizationPromotesOnePeakAndSuppressesMany)
{
  // One peak of height 3 among a flat zero map: scaled to [0, 1], no other maximum,
  // so the factor is (1 - 0)^2 = 1.
  cv::Mat one(40, 40, CV_32F, cv::Scalar(0));
  one.at<float>(20, 20) = 3.f;
  cv::Mat n1 = NormalizeMap(one);
  EXPECT_FLOAT_EQ(n1.at<float>(20, 20), 1.f);
  // Four equal peaks: m̄ = 1 (the other three), factor 0.
  cv::Mat four(40, 40, CV_32F, cv::Scalar(0));
  for (cv::Point p : { cv::Point(5, 5), cv::Point(30, 5), cv::Point(5, 30), cv::Point(30, 30) })
  {
    four.at<float>(p) = 2.f;
  }
  EXPECT_FLOAT_EQ(static_cast<float>(cv::norm(NormalizeMap(four), cv::NORM_INF)), 0.f);
  // A peak of 1 and two of 0.5 (after scaling): m̄ = 0.5, factor 0.25.
  cv::Mat three(40, 40, CV_32F, cv::Scalar(0));
  three.at<float>(10, 10) = 4.f;
  three.at<float>(30, 10) = 2.f;
  three.at<float>(10, 30) = 2.f;
  cv::Mat n3 = NormalizeMap(three);
  EXPECT_NEAR(n3.at<float>(10, 10), 0.25, 1e-6);
  EXPECT_NEAR(n3.at<float>(30, 10), 0.125, 1e-6);
  // Maxima below M/10 do not count: a peak and a faint bump keep the factor 1.
  cv::Mat faint = one.clone();
  faint.at<float>(5, 5) = 0.2f;
  EXPECT_FLOAT_EQ(NormalizeMap(faint).at<float>(20, 20), 1.f);
  // A constant map has no contrast: zero.
  EXPECT_EQ(cv::countNonZero(NormalizeMap(cv::Mat(8, 8, CV_32F, cv::Scalar(5)))), 0);
}

TEST(SaliencyCore, SmallImagesUseTheLevelsThatFit)
{
  cv::Mat small(40, 60, CV_32FC3, cv::Scalar(0.2, 0.2, 0.2));
  cv::circle(small, cv::Point(30, 20), 5, cv::Scalar(1, 0, 0), cv::FILLED);
  const SaliencyResult r = ComputeSaliency(small, SaliencyParameters());
  EXPECT_EQ(r.LevelsUsed, 6); // 40 rows: 40, 20, 10, 5, 3, 2
  EXPECT_FALSE(r.Warnings.empty());
  EXPECT_TRUE(cv::checkRange(r.Saliency));
  EXPECT_EQ(r.Saliency.size(), small.size());
  for (cv::Size size : { cv::Size(1, 1), cv::Size(3, 2), cv::Size(7, 5) })
  {
    const SaliencyResult t =
      ComputeSaliency(cv::Mat(size, CV_32FC3, cv::Scalar(0.5, 0.1, 0.9)), SaliencyParameters());
    EXPECT_EQ(t.Saliency.size(), size);
    EXPECT_EQ(cv::countNonZero(t.Saliency), 0);
    EXPECT_FALSE(t.Warnings.empty());
  }
}

TEST(SaliencyCore, GaborEnergyIsPhaseFreeAndOriented)
{
  // Vertical stripes (varying along x): the 0-degree filter (wave along x) responds,
  // the 90-degree one hardly; shifting the stripes by a quarter period changes little.
  for (double phase : { 0.0, CV_PI / 2 })
  {
    cv::Mat stripes(64, 64, CV_32F);
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i)
        stripes.at<float>(j, i) =
          static_cast<float>(0.5 + 0.5 * std::cos(2 * CV_PI * i / 6.0 + phase));
    const GaborEnergy e = ComputeGaborEnergy(stripes, GaborParameters());
    const cv::Rect inner(16, 16, 32, 32);
    const double e0 = cv::mean(e[0](inner))[0], e90 = cv::mean(e[2](inner))[0];
    EXPECT_GT(e0, 10 * e90) << "phase " << phase;
    cv::Scalar mean, sd;
    cv::meanStdDev(e[0](inner), mean, sd);
    EXPECT_LT(sd[0], 0.05 * mean[0]) << "phase-free energy is flat over the stripes";
  }
}

TEST(SaliencyCore, GaborEnergyIsOneFilterTurnedFourWays)
{
  // A cosine wave of the preferred wavelength at each filter's own orientation: the
  // same response from the four (the diagonal ones are two lattices filtered
  // separately), and next to none from the filters 45 degrees off.
  std::array<double, GaborOrientations> own{};
  for (int o = 0; o < GaborOrientations; ++o)
  {
    const double theta = o * CV_PI / 4;
    cv::Mat wave(96, 96, CV_32F);
    for (int j = 0; j < wave.rows; ++j)
      for (int i = 0; i < wave.cols; ++i)
        wave.at<float>(j, i) = static_cast<float>(
          0.5 + 0.5 * std::cos(2 * CV_PI / 6.0 * (i * std::cos(theta) + j * std::sin(theta))));
    const GaborEnergy e = ComputeGaborEnergy(wave, GaborParameters());
    own[o] = e[o].at<float>(48, 48);
    for (int off : { 1, 3 })
    {
      EXPECT_LT(e[(o + off) % 4].at<float>(48, 48), 0.01 * own[o]) << o * 45 << " degrees";
    }
  }
  const auto [lo, hi] = std::minmax_element(own.begin(), own.end());
  EXPECT_LT(*hi - *lo, 0.01 * *hi);
  // Uniform: no energy (the even kernels sum to zero).
  const GaborEnergy flat = ComputeGaborEnergy(cv::Mat(40, 60, CV_32F, cv::Scalar(0.7)), {});
  for (const cv::Mat& e : flat)
  {
    double most = 0;
    cv::minMaxLoc(e, nullptr, &most);
    EXPECT_LT(most, 1e-5);
  }
}

TEST(SaliencyCore, GaborEnergyOfAPhotographTurnsWithIt)
{
  // Transposing a photograph swaps the 0 and 90 degree energies and keeps the diagonal
  // ones; mirroring it left to right swaps 45 and 135. Exact in exact arithmetic, so it
  // fails if a lattice, its offset or a weight is misplaced.
  cv::Mat photo = cv::imread(
    std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/raccoon.jpg", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(photo.empty());
  cv::Mat grey;
  photo(cv::Rect(300, 200, 320, 240)).convertTo(grey, CV_32F, 1.0 / 255);
  const GaborEnergy e = ComputeGaborEnergy(grey, GaborParameters());
  cv::Mat transposed, mirrored;
  cv::transpose(grey, transposed);
  cv::flip(grey, mirrored, 1);
  const GaborEnergy t = ComputeGaborEnergy(transposed, GaborParameters());
  const GaborEnergy m = ComputeGaborEnergy(mirrored, GaborParameters());
  double most = 0;
  cv::minMaxLoc(e[0], nullptr, &most);
  const auto expectSame = [&](const cv::Mat& a, const cv::Mat& b, const char* what)
  { EXPECT_LT(cv::norm(a, b, cv::NORM_INF), 1e-4 * most) << what; };
  const int swapUnderTranspose[4] = { 2, 1, 0, 3 }, swapUnderMirror[4] = { 0, 3, 2, 1 };
  for (int o = 0; o < GaborOrientations; ++o)
  {
    cv::Mat back;
    cv::transpose(t[swapUnderTranspose[o]], back);
    expectSame(e[o], back, "transposed");
    cv::flip(m[swapUnderMirror[o]], back, 1);
    expectSame(e[o], back, "mirrored");
  }
}

TEST(SaliencyCore, APhotographTwiceAsLargeGetsTheSameMap)
{
  // Above the working size the photo is reduced first: the raccoon at 2048 x 1536 gets
  // the map it gets at 1024 x 768 (up-sampled), where at its own size it would not.
  cv::Mat bytes = cv::imread(
    std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/raccoon.jpg", cv::IMREAD_COLOR);
  ASSERT_EQ(bytes.size(), cv::Size(1024, 768));
  cv::Mat photo, large;
  bytes.convertTo(photo, CV_32FC3, 1.0 / 255);
  cv::resize(photo, large, cv::Size(2048, 1536), 0, 0, cv::INTER_CUBIC);
  SaliencyParameters p;
  const cv::Mat own = ComputeSaliency(photo, p).Saliency;
  const auto correlation = [&](const cv::Mat& map)
  {
    cv::Mat reduced;
    cv::resize(map, reduced, own.size(), 0, 0, cv::INTER_AREA);
    cv::Mat a = own - cv::mean(own)[0], b = reduced - cv::mean(reduced)[0];
    return a.dot(b) / std::sqrt(a.dot(a) * b.dot(b));
  };
  const cv::Mat atWorkingSize = ComputeSaliency(large, p).Saliency;
  EXPECT_EQ(atWorkingSize.size(), large.size());
  EXPECT_GT(correlation(atWorkingSize), 0.99); // 0.99997
  p.WorkingSize = 0;
  EXPECT_LT(correlation(ComputeSaliency(large, p).Saliency), 0.97); // 0.92
  // A long strip keeps its smaller side: 3000 x 40 is not reduced to 1024 x 14, which
  // would cost it a pyramid level.
  const cv::Mat strip = large(cv::Rect(0, 700, 2048, 40)).clone();
  const SaliencyResult s = ComputeSaliency(strip, SaliencyParameters());
  EXPECT_EQ(s.LevelsUsed, static_cast<int>(GaussianPyramid(strip, 9).size()));
  EXPECT_EQ(s.Saliency.size(), strip.size());
}

TEST(SaliencyCore, TheThreadCountChangesNoBit)
{
  // The pyramids, the Gabor levels and the centre-surround pairs run side by side; the
  // pairs' maps are summed in a fixed order, so any thread count gives the same map.
  cv::Mat bytes = cv::imread(
    std::string(ACCENTPENCIL_SOURCE_DIR) + "/Data/Photographs/raccoon.jpg", cv::IMREAD_COLOR);
  ASSERT_FALSE(bytes.empty());
  cv::Mat photo;
  bytes.convertTo(photo, CV_32FC3, 1.0 / 255);
  const int before = cv::getNumThreads();
  for (const SaliencyNormalization n :
    { SaliencyNormalization::Global1998, SaliencyNormalization::Iterative2001 })
  {
    SaliencyParameters p;
    p.Normalization = n;
    std::vector<SaliencyResult> runs;
    for (const int threads : { 1, 2, 5 })
    {
      cv::setNumThreads(threads);
      runs.push_back(ComputeSaliency(photo, p, true));
    }
    cv::setNumThreads(before);
    for (size_t k = 1; k < runs.size(); ++k)
    {
      EXPECT_EQ(cv::norm(runs[0].Saliency, runs[k].Saliency, cv::NORM_INF), 0.0);
      EXPECT_EQ(cv::norm(runs[0].Color, runs[k].Color, cv::NORM_INF), 0.0);
      EXPECT_EQ(cv::norm(runs[0].Orientation, runs[k].Orientation, cv::NORM_INF), 0.0);
      EXPECT_EQ(runs[k].FeatureMaps, 42);
    }
  }
}

TEST(DrawMapCore, SigmaFollowsTheImageSizeAndTheRangeIsTheUnitInterval)
{
  // A single salient point: the Draw Map's half-maximum radius scales with the image.
  double previous = 0;
  for (int n : { 120, 240, 480 })
  {
    cv::Mat s(n, n, CV_32F, cv::Scalar(0));
    s.at<float>(n / 2, n / 2) = 1.f;
    const cv::Mat dm = ComputeDrawMap(s, DrawMapParameters());
    double lo, hi;
    cv::minMaxLoc(dm, &lo, &hi);
    EXPECT_FLOAT_EQ(static_cast<float>(lo), 0.f);
    EXPECT_FLOAT_EQ(static_cast<float>(hi), 1.f);
    const int halfWidth = cv::countNonZero(dm.row(n / 2) > 0.5);
    const double expected = 2 * 1.1774 * n / 12.0; // FWHM of a Gaussian of sigma n/12
    EXPECT_NEAR(halfWidth, expected, 0.15 * expected) << n;
    EXPECT_GT(halfWidth, previous);
    previous = halfWidth;
  }
  // Nothing stands out: draw everything.
  const cv::Mat flat = ComputeDrawMap(cv::Mat(50, 80, CV_32F, cv::Scalar(0)), DrawMapParameters());
  EXPECT_EQ(cv::countNonZero(flat == 1.f), 50 * 80);
}

TEST(DrawMapCore, TheSquareRootKeepsContext)
{
  cv::Mat s(200, 200, CV_32F, cv::Scalar(0.04));
  s(cv::Rect(90, 90, 20, 20)) = 1.0;
  DrawMapParameters linear;
  linear.Exponent = 1.0;
  const cv::Mat a = ComputeDrawMap(s, DrawMapParameters()), b = ComputeDrawMap(s, linear);
  // Halfway out, the square-root map keeps more of the periphery.
  EXPECT_GT(a.at<float>(100, 150), b.at<float>(100, 150));
}

TEST(SaliencyCore, IterativeNormalizationKeepsOnePeakAndErasesClutter)
{
  // One strong blob among many weaker ones: the competition keeps the strong one and
  // takes the map between the weak ones to zero, where N(.) only scales the whole map.
  cv::Mat map(64, 96, CV_32F, cv::Scalar(0));
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> ux(4, 91), uy(4, 59);
  for (int k = 0; k < 30; ++k)
  {
    cv::circle(map, cv::Point(ux(rng), uy(rng)), 2, cv::Scalar(0.3), cv::FILLED);
  }
  cv::circle(map, cv::Point(48, 32), 3, cv::Scalar(1.0), cv::FILLED);
  cv::GaussianBlur(map, map, cv::Size(), 1.0);
  const cv::Mat once = NormalizeMapIteratively(map, 1), thrice = NormalizeMapIteratively(map, 3);
  cv::Point at;
  cv::minMaxLoc(thrice, nullptr, nullptr, nullptr, &at);
  EXPECT_LE(cv::norm(at - cv::Point(48, 32)), 1.5);
  EXPECT_LT(cv::countNonZero(thrice > 0.01), cv::countNonZero(once > 0.01));
  EXPECT_LT(cv::countNonZero(thrice > 0.01), 0.1 * map.total());
  cv::Mat zero(16, 16, CV_32F, cv::Scalar(0.5));
  EXPECT_EQ(cv::countNonZero(NormalizeMapIteratively(zero, 3)), 0);
}

TEST(AttentionCore, TheCentrePriorPeaksAtTheCentreAndFollowsEachSide)
{
  const cv::Mat prior = CenterPrior(cv::Size(201, 101), 0.2);
  cv::Point at;
  double hi = 0.0;
  cv::minMaxLoc(prior, nullptr, &hi, nullptr, &at);
  EXPECT_EQ(at, cv::Point(100, 50));
  EXPECT_FLOAT_EQ(static_cast<float>(hi), 1.f);
  // Sigma is 0.2 of each side: 40.2 pixels along x, 20.2 along y.
  EXPECT_NEAR(prior.at<float>(50, 140), std::exp(-0.5 * std::pow(40 / 40.2, 2)), 1e-5);
  EXPECT_NEAR(prior.at<float>(70, 100), std::exp(-0.5 * std::pow(20 / 20.2, 2)), 1e-5);
}

TEST(AttentionCore, AFaceBecomesABlobItsSize)
{
  const cv::Mat blob = FaceMap(cv::Size(200, 100), { { cv::Rect(40, 20, 40, 30), "frontal" } });
  EXPECT_FLOAT_EQ(blob.at<float>(35, 60), 1.f);                     // the centre
  EXPECT_NEAR(blob.at<float>(35, 100), std::exp(-0.5 * 4.0), 1e-5); // two sigmas right
  EXPECT_LT(blob.at<float>(35, 180), 1e-4);
  EXPECT_EQ(cv::countNonZero(FaceMap(cv::Size(20, 20), {})), 0);
}

TEST(AttentionCore, TheCuesModelWithoutCuesIsTheIttiMap)
{
  cv::Mat image(96, 128, CV_32FC3, cv::Scalar(0.2, 0.3, 0.4));
  cv::circle(image, cv::Point(30, 40), 8, cv::Scalar(0.9, 0.1, 0.1), cv::FILLED);
  AttentionParameters p;
  p.FaceWeight = 0.0;
  p.CenterWeight = 0.0;
  const AttentionResult r = ComputeAttention(image, p);
  EXPECT_TRUE(r.Faces.empty());
  EXPECT_TRUE(r.CenterPrior.empty());
  EXPECT_EQ(cv::norm(r.Attention, r.Itti.Saliency, cv::NORM_INF), 0.0);
  // A missing cascade folder: a warning naming the package, the cue left out, no throw.
  p.FaceWeight = 1.0;
  p.Faces.CascadeDirectory = "/nonexistent";
  const AttentionResult w = ComputeAttention(image, p);
  ASSERT_FALSE(w.Warnings.empty());
  EXPECT_NE(w.Warnings.back().find("opencv-data"), std::string::npos);
  EXPECT_EQ(cv::countNonZero(w.Faces), 0);
}

TEST(DrawMapCore, ThePlateauDrawsTheFocusInFullAndLeavesTheSurroundAsPaper)
{
  // A smooth ramp of attention: shares of the picture, not values, set the plateau.
  cv::Mat ramp(50, 200, CV_32F);
  for (int i = 0; i < ramp.cols; ++i)
  {
    ramp.col(i).setTo(std::pow(i / 199.0, 2.0));
  }
  DetailParameters p; // Plateau, 0.4 in full, 0.3 omitted
  const cv::Mat level = DetailLevel(ramp, p);
  const double full = cv::countNonZero(level >= 1.f) / double(level.total());
  const double blank = cv::countNonZero(level <= 0.f) / double(level.total());
  EXPECT_NEAR(full, p.FullDetailShare, 0.02);
  EXPECT_NEAR(blank, p.OmittedShare, 0.02);
  for (int i = 1; i < level.cols; ++i) // monotone and smooth: no step between columns
  {
    EXPECT_GE(level.at<float>(0, i), level.at<float>(0, i - 1));
    EXPECT_LT(level.at<float>(0, i) - level.at<float>(0, i - 1), 0.1f);
  }
  // The paper's mapping is the Draw Map itself; a constant map (draw everything) stays.
  p.Mapping = DetailMapping::Linear;
  EXPECT_EQ(cv::norm(DetailLevel(ramp, p), ramp, cv::NORM_INF), 0.0);
  p.Mapping = DetailMapping::Plateau;
  EXPECT_EQ(cv::countNonZero(DetailLevel(cv::Mat(8, 8, CV_32F, cv::Scalar(1.0)), p) != 1.f), 0);
  EXPECT_NEAR(MapQuantile(ramp, 0.5), std::pow(99.5 / 199.0, 2.0), 0.01);
}
