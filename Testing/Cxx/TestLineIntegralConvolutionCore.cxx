// SPDX-License-Identifier: BSD-3-Clause
// Properties of the VTK-free LIC kernel (Filters/LIC/Core/LineIntegralConvolution).
#include "ContrastEnhancement.h"
#include "LineIntegralConvolution.h"
#include "LineIntegralConvolutionTracer.h"
#include "Noise.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <vector>

using namespace accentpencil::core;

namespace
{

struct Field
{
  int W, H;
  std::vector<float> V, T;
  Field(int w, int h, const std::function<void(float, float, float&, float&)>& f)
    : W(w)
    , H(h)
    , V(2 * w * h)
    , T(w * h)
  {
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        f(static_cast<float>(i), static_cast<float>(j), V[2 * (j * w + i)], V[2 * (j * w + i) + 1]);
      }
    }
    FillWhiteNoise(T.data(), w, h, 0, 0, 0, 7);
  }
  std::vector<float> LIC(const LICParameters& p) const
  {
    std::vector<float> out(W * H, -1.f);
    EXPECT_TRUE(ComputeLineIntegralConvolution(
      LICWindow{ W, H, 0, 0 }, V.data(), T.data(), p, LICRegion{ 0, W, 0, H }, out.data()));
    return out;
  }
};

Field Circular(int n)
{
  return Field(n, n,
    [n](float x, float y, float& vx, float& vy)
    {
      vx = -(y - 0.5f * n);
      vy = x - 0.5f * n;
    });
}

double MeanSquaredStep(const std::vector<float>& img, int n, bool tangent)
{
  // Differences two pixels apart, along the circle (tangent) or across it (radius).
  double sum = 0.0;
  int count = 0;
  for (int j = 8; j < n - 8; ++j)
  {
    for (int i = 8; i < n - 8; ++i)
    {
      const double x = i - 0.5 * n, y = j - 0.5 * n, r = std::hypot(x, y);
      if (r < 20 || r > 0.45 * n)
      {
        continue;
      }
      const double ux = tangent ? -y / r : x / r, uy = tangent ? x / r : y / r;
      const int i2 = static_cast<int>(std::lround(i + 2 * ux));
      const int j2 = static_cast<int>(std::lround(j + 2 * uy));
      const double d = img[j * n + i] - img[j2 * n + i2];
      sum += d * d;
      ++count;
    }
  }
  return sum / count;
}

} // namespace

TEST(LICCore, UniformFieldIsTheKernelWeightedAverageAlongTheField)
{
  Field f(64, 32, [](float, float, float& vx, float& vy) { vx = 3.f, vy = 0.f; });
  for (LICKernelShape shape : { LICKernelShape::Box, LICKernelShape::Triangle, LICKernelShape::Hann,
         LICKernelShape::Gaussian })
  {
    for (LICIntegrator integrator :
      { LICIntegrator::Euler, LICIntegrator::RungeKutta2, LICIntegrator::RungeKutta4 })
    {
      LICParameters p;
      p.KernelHalfLength = 7;
      p.KernelShape = shape;
      p.Integrator = integrator;
      const std::vector<float> out = f.LIC(p);
      const std::vector<float> w = LICKernelWeights(shape, 7);
      for (int j : { 3, 16, 28 })
      {
        for (int i = 7; i < 64 - 7; ++i)
        {
          double sum = w[0] * f.T[j * 64 + i], wsum = w[0];
          for (int k = 1; k <= 7; ++k)
          {
            sum += w[k] * (f.T[j * 64 + i + k] + f.T[j * 64 + i - k]);
            wsum += 2 * w[k];
          }
          ASSERT_NEAR(out[j * 64 + i], sum / wsum, 1e-5)
            << "shape " << int(shape) << " integrator " << int(integrator) << " at " << i;
        }
      }
    }
  }
}

TEST(LICCore, StreamlineStoppedByTheEdgeIsNotDarkened)
{
  // At the left edge only the forward half is traced: the mean of the samples taken.
  Field f(32, 4, [](float, float, float& vx, float& vy) { vx = 1.f, vy = 0.f; });
  LICParameters p;
  p.KernelHalfLength = 5;
  const std::vector<float> out = f.LIC(p);
  double sum = 0;
  for (int k = 0; k <= 5; ++k)
  {
    sum += f.T[64 + k];
  }
  EXPECT_NEAR(out[64], sum / 6, 1e-5);
}

TEST(LICCore, NonFiniteTextureSamplesCarryNoWeight)
{
  // Along a uniform field every sample is a pixel centre, so each pixel is the mean of
  // the finite texture values in its window on its row (cut at the ends of the row), in
  // both algorithms (streamline reuse keeps sums and counts of the finite samples per
  // half: the rows cross tiles).
  // A corner of weight 0 takes no part in a sample: the NaN rows and pixels next to a
  // row or pixel do not spoil it (before that fix, row 1 here was 0.006 off at i = 10).
  const int w = 150, h = 6, L = 10;
  Field f(w, h, [](float, float, float& vx, float& vy) { vx = 1.f, vy = 0.f; });
  for (int i = 0; i < w; ++i)
  {
    if (i % 5 == 0)
    {
      f.T[2 * w + i] = std::numeric_limits<float>::quiet_NaN();
    }
    if (i % 7 == 3)
    {
      f.T[2 * w + i] = -std::numeric_limits<float>::infinity();
    }
    f.T[5 * w + i] = std::numeric_limits<float>::quiet_NaN(); // its pixels get 0
  }
  for (LICAlgorithm algorithm : { LICAlgorithm::PerPixel, LICAlgorithm::StreamlineReuse })
  {
    LICParameters p;
    p.KernelHalfLength = L;
    p.Algorithm = algorithm;
    const std::vector<float> out = f.LIC(p);
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        // Near the left and right edges the streamline stops there: its box is cut.
        double sum = 0.0;
        int n = 0;
        for (int k = std::max(-L, -i); k <= std::min(L, w - 1 - i); ++k)
        {
          const float t = f.T[j * w + i + k];
          if (std::isfinite(t))
          {
            sum += t;
            ++n;
          }
        }
        ASSERT_NEAR(out[j * w + i], n > 0 ? sum / n : 0.0, 1e-5)
          << "algorithm " << int(algorithm) << " at " << i << ", " << j;
      }
    }
  }
}

TEST(LICCore, CircularFieldGivesStreaksAlongCircles)
{
  const int n = 160;
  Field f = Circular(n);
  LICParameters p;
  p.KernelHalfLength = 10;
  const std::vector<float> out = f.LIC(p);
  const double along = MeanSquaredStep(out, n, true), across = MeanSquaredStep(out, n, false);
  std::cout << "mean squared difference 2 px along circles " << along << ", across " << across
            << "\n";
  EXPECT_LT(along, 0.2 * across);
  // The texture itself has no such structure.
  EXPECT_GT(MeanSquaredStep(f.T, n, true), 0.8 * MeanSquaredStep(f.T, n, false));
}

TEST(LICCore, OrientationModeIgnoresTheSignOfTheField)
{
  const int n = 96;
  Field consistent(n, n,
    [](float x, float y, float& vx, float& vy)
    {
      // No critical point: near one a direction field legitimately differs.
      vx = std::cos(0.03f * y) + 1.5f;
      vy = std::sin(0.05f * x);
    });
  Field flipped = consistent;
  for (int id = 0; id < n * n; ++id)
  {
    if ((id * 7919) % 3 == 0 || (id % n + id / n) % 2)
    {
      flipped.V[2 * id] = -flipped.V[2 * id];
      flipped.V[2 * id + 1] = -flipped.V[2 * id + 1];
    }
  }
  for (LICAlgorithm algorithm : { LICAlgorithm::PerPixel, LICAlgorithm::StreamlineReuse })
  {
    LICParameters velocity;
    velocity.Algorithm = algorithm;
    LICParameters orientation = velocity;
    orientation.VectorMode = LICVectorMode::Orientation;
    const std::vector<float> a = consistent.LIC(velocity), b = flipped.LIC(orientation);
    double maxDiff = 0;
    for (int id = 0; id < n * n; ++id)
    {
      maxDiff = std::max(maxDiff, static_cast<double>(std::abs(a[id] - b[id])));
    }
    EXPECT_LT(maxDiff, 1e-4) << "algorithm " << int(algorithm);
    // Velocity mode on the flipped field is a different (broken) picture.
    const std::vector<float> c = flipped.LIC(velocity);
    double diff = 0;
    for (int id = 0; id < n * n; ++id)
    {
      diff += std::abs(a[id] - c[id]);
    }
    EXPECT_GT(diff / (n * n), 0.01);
  }
}

TEST(LICCore, ThreadCountDoesNotChangeTheResult)
{
  Field f = Circular(200);
  for (LICAlgorithm algorithm : { LICAlgorithm::PerPixel, LICAlgorithm::StreamlineReuse })
  {
    LICParameters p;
    p.Algorithm = algorithm;
    p.Iterations = 2;
    const int previous = cv::getNumThreads();
    cv::setNumThreads(1);
    const std::vector<float> one = f.LIC(p);
    cv::setNumThreads(2);
    const std::vector<float> two = f.LIC(p);
    cv::setNumThreads(previous);
    EXPECT_EQ(one, two) << "algorithm " << int(algorithm);
  }
}

// The pixel whose corner a diagonal step cuts, which streamline reuse serves too (the
// vector tracers compute the same, see the test below).
TEST(LICCore, CrossedPixelIsTheCornerADiagonalStepCuts)
{
  const std::vector<float> none(2 * 9 * 9, 0.f);
  detail::FieldStepper<LICVectorMode::Velocity, LICBoundary::Stop> f(
    8, 8, none.data(), none.data(), 1.f, true, 0, 0);
  detail::LICTraceBatch b;
  b.PixelX0[0] = b.PixelY0[0] = 0;
  b.PixelW[0] = b.PixelH[0] = 8;
  const int sink = 64;
  float d = -1.f;
  // From the centre of (2, 2) to (3, 3) meeting x = 2.5 first: through (3, 2); the end
  // is the nearer sample (squared distance 0.1^2 + 0.6^2 against 1).
  EXPECT_EQ(detail::CrossedPixel(f, b, 0, 2.f, 2.f, 2.9f, 2.6f, d), 2 * 8 + 3);
  EXPECT_NEAR(d, 0.37f, 1e-6f);
  // Meeting y = 2.5 first: through (2, 3).
  EXPECT_EQ(detail::CrossedPixel(f, b, 0, 2.f, 2.f, 2.6f, 2.9f, d), 3 * 8 + 2);
  // Backwards (to (2, 2) from (3, 3)), meeting x = 2.5 first: through (2, 3).
  EXPECT_EQ(detail::CrossedPixel(f, b, 0, 3.f, 3.f, 2.1f, 2.4f, d), 3 * 8 + 2);
  EXPECT_NEAR(d, 0.37f, 1e-6f);
  // The step's start nearer (0.4625 against 1.6925): the index complemented.
  EXPECT_EQ(detail::CrossedPixel(f, b, 0, 2.4f, 2.45f, 3.3f, 2.95f, d), ~(3 * 8 + 2));
  EXPECT_NEAR(d, 0.4625f, 1e-6f);
  // Exactly through the corner, a step within a row, a step within a pixel: none.
  EXPECT_EQ(detail::CrossedPixel(f, b, 0, 2.f, 2.f, 2.75f, 2.75f, d), sink);
  EXPECT_EQ(detail::CrossedPixel(f, b, 0, 2.f, 2.f, 2.9f, 2.2f, d), sink);
  EXPECT_EQ(detail::CrossedPixel(f, b, 0, 2.f, 2.f, 2.3f, 2.3f, d), sink);
  // A crossed pixel outside the lane's block goes to the sink.
  b.PixelX0[0] = 3;
  b.PixelW[0] = 5;
  EXPECT_EQ(detail::CrossedPixel(f, b, 0, 2.f, 2.f, 2.6f, 2.9f, d), 5 * 8);
  // Periodic: the crossed pixel wraps into the window like a sample's pixel.
  detail::FieldStepper<LICVectorMode::Velocity, LICBoundary::Periodic> periodic(
    8, 8, none.data(), none.data(), 1.f, true, 0, 0);
  b.PixelX0[0] = 0;
  b.PixelW[0] = 8;
  EXPECT_EQ(detail::CrossedPixel(periodic, b, 0, 7.f, 2.f, 7.9f, 2.6f, d), 2 * 8 + 0);
}

// A sample's nearest and crossed pixels share one int of the tracer's ring: every value
// either can take (a block's pixels and sink, complemented crossed pixels) comes back.
TEST(LICCore, PackedPixelsComeBack)
{
  const int most = detail::LICMaxBlockPixels;
  for (const int nearest : { 0, 1, 4095, 4096, most })
  {
    for (const int crossed : { 0, 5, 4096, most, ~0, ~4096, ~most })
    {
      const int packed = detail::PackPixels(nearest, crossed);
      EXPECT_EQ(detail::NearestOf(packed), nearest) << nearest << " " << crossed;
      EXPECT_EQ(detail::CrossedOf(packed), crossed) << nearest << " " << crossed;
    }
  }
}

TEST(LICCore, VectorTracersGiveTheSameBitsAsThePortableOne)
{
  // The SSE4.1, AVX2 and AVX-512 tracers (where the CPU has them) must round exactly like the
  // portable one, in every mode, integrator, algorithm and boundary, with stops inside the
  // field (a NaN patch, a zero patch, a sink) and a window whose origin is not 0, on a
  // texture with and without NaN texels. Bands of flow along x and along y keep samples on rows
  // and columns of pixels, where some corners weigh 0 (see FieldStepper::Texture).
  Field f(150, 110,
    [](float x, float y, float& vx, float& vy)
    {
      vx = -(y - 50.f) - 0.3f * (x - 70.f);
      vy = (x - 70.f) - 0.3f * (y - 50.f);
      if (y < 12 || x > 135)
      {
        vx = y < 12 ? 1.f : 0.f;
        vy = y < 12 ? 0.f : -1.f;
      }
      if (x > 20 && x < 26 && y > 30 && y < 37)
      {
        vx = std::numeric_limits<float>::quiet_NaN();
      }
      if (x > 100 && x < 110 && y > 70 && y < 75)
      {
        vx = vy = 0.f;
      }
      if (static_cast<int>(x + y) % 7 == 0)
      {
        vx = -vx, vy = -vy; // sign flips: only orientation mode may ignore them
      }
    });
  // Each vector tracer this CPU has, against the portable one.
  std::vector<LICTracer> vectorTracers;
  for (LICTracer t : { LICTracer::SSE41, LICTracer::AVX2, LICTracer::AVX512 })
  {
    if (LICHasTracer(t))
    {
      vectorTracers.push_back(t);
    }
  }
  std::vector<float> holes = f.T;
  for (size_t i = 0; i < holes.size(); i += 9)
  {
    holes[i] = std::numeric_limits<float>::quiet_NaN();
  }
  // Every combination of texture, boundary, mode, integrator, algorithm and normalisation.
  struct Case
  {
    LICParameters P;
    const std::vector<float>* Texture;
  };
  std::vector<Case> cases;
  for (const std::vector<float>* texture : { &f.T, &holes })
  {
    for (LICBoundary boundary : { LICBoundary::Stop, LICBoundary::Periodic })
    {
      for (LICVectorMode mode : { LICVectorMode::Velocity, LICVectorMode::Orientation })
      {
        for (LICIntegrator integrator :
          { LICIntegrator::Euler, LICIntegrator::RungeKutta2, LICIntegrator::RungeKutta4 })
        {
          for (LICAlgorithm algorithm : { LICAlgorithm::PerPixel, LICAlgorithm::StreamlineReuse })
          {
            for (bool normalize : { true, false })
            {
              Case c{ LICParameters(), texture };
              c.P.Boundary = boundary;
              c.P.VectorMode = mode;
              c.P.Integrator = integrator;
              c.P.Algorithm = algorithm;
              c.P.NormalizeVectors = normalize;
              c.P.KernelHalfLength = 12;
              c.P.StepSize = 0.7;
              cases.push_back(c);
            }
          }
        }
      }
    }
  }
  int compared = 0;
  const LICWindow window{ f.W, f.H, 37, -21 };
  const LICRegion region{ 3, f.W - 5, 2, f.H - 1 };
  for (Case& c : cases)
  {
    std::vector<float> portable(f.W * f.H, -1.f);
    c.P.Tracer = LICTracer::Portable;
    ASSERT_TRUE(ComputeLineIntegralConvolution(
      window, f.V.data(), c.Texture->data(), c.P, region, portable.data()));
    for (LICTracer tracer : vectorTracers)
    {
      std::vector<float> simd(f.W * f.H, -1.f);
      c.P.Tracer = tracer;
      ASSERT_TRUE(ComputeLineIntegralConvolution(
        window, f.V.data(), c.Texture->data(), c.P, region, simd.data()));
      for (size_t i = 0; i < simd.size(); ++i)
      {
        ASSERT_EQ(simd[i], portable[i])
          << "pixel " << i << ", tracer " << int(tracer) << ", holes " << (c.Texture == &holes)
          << ", boundary " << int(c.P.Boundary) << ", mode " << int(c.P.VectorMode)
          << ", integrator " << int(c.P.Integrator) << ", algorithm " << int(c.P.Algorithm)
          << ", normalize " << c.P.NormalizeVectors;
        ASSERT_FALSE(std::isnan(simd[i]));
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 96 * static_cast<int>(vectorTracers.size()));
  const char* names[] = { "fastest", "portable", "AVX2", "AVX-512", "SSE4.1" };
  std::cout << "tracers on this CPU compared with the portable one:";
  for (LICTracer t : vectorTracers)
  {
    std::cout << " " << names[static_cast<int>(t)];
  }
  std::cout << "; fastest: " << names[static_cast<int>(LICFastestTracer())] << "\n";
#if defined(__x86_64__) && defined(__GNUC__)
  // An x86-64 build carries the three vector tracers: a CPU that has the instructions
  // must use one of them. Which one is a timing (a busy host may find AVX2 faster than
  // AVX-512), so only a forced choice is checked exactly.
  const bool avx512 =
    __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512dq") != 0;
  EXPECT_EQ(LICHasTracer(LICTracer::SSE41), __builtin_cpu_supports("sse4.1") != 0);
  EXPECT_EQ(LICHasTracer(LICTracer::AVX2), __builtin_cpu_supports("avx2") != 0);
  EXPECT_EQ(LICHasTracer(LICTracer::AVX512), avx512);
  const char* forced = std::getenv("ACCENTPENCIL_LIC_TRACER");
  if (!forced && !vectorTracers.empty())
  {
    EXPECT_NE(LICFastestTracer(), LICTracer::Portable);
    EXPECT_TRUE(LICHasTracer(LICFastestTracer()));
  }
  if (vectorTracers.size() > 1 && !forced)
  {
    EXPECT_EQ(std::string(LICTracerChoice()).rfind("calibrated (", 0), 0u) << LICTracerChoice();
  }
#endif
}

TEST(LICCore, EveryModeOnSmallWindowsWritesEveryPixelFinite)
{
  // Windows narrower than a cell, a batch or a tile, in every mode and with every
  // tracer: each output pixel is written, and finite, with NaN vectors in the field.
  int runs = 0;
  for (int W : { 1, 2, 7, 65 })
  {
    for (int H : { 1, 3, 66 })
    {
      std::vector<float> v(2 * W * H), t(W * H);
      for (int j = 0; j < H; ++j)
      {
        for (int i = 0; i < W; ++i)
        {
          const bool hole = (i + j) % 5 == 0;
          v[2 * (j * W + i)] =
            hole ? std::numeric_limits<float>::quiet_NaN() : std::sin(0.3f * i + 0.1f * j);
          v[2 * (j * W + i) + 1] = std::cos(0.2f * i - 0.4f * j);
          t[j * W + i] = static_cast<float>((i * 7 + j * 13) % 11) / 11.f;
        }
      }
      for (int algorithm : { 0, 1 })
      {
        for (int integrator : { 0, 1, 2 })
        {
          for (int mode : { 0, 1 })
          {
            for (int boundary : { 0, 1 })
            {
              for (LICTracer tracer :
                { LICTracer::Portable, LICTracer::SSE41, LICTracer::AVX2, LICTracer::AVX512 })
              {
                LICParameters p;
                p.Algorithm = static_cast<LICAlgorithm>(algorithm);
                p.Integrator = static_cast<LICIntegrator>(integrator);
                p.VectorMode = static_cast<LICVectorMode>(mode);
                p.Boundary = static_cast<LICBoundary>(boundary);
                p.Tracer = tracer;
                p.Iterations = 2;
                std::vector<float> out(W * H, -7.f);
                ASSERT_TRUE(ComputeLineIntegralConvolution(LICWindow{ W, H, -3, 5 }, v.data(),
                  t.data(), p, LICRegion{ 0, W, 0, H }, out.data()));
                for (float x : out)
                {
                  ASSERT_TRUE(std::isfinite(x) && x != -7.f)
                    << W << "x" << H << " algorithm " << algorithm << " integrator " << integrator
                    << " mode " << mode << " boundary " << boundary << " tracer " << int(tracer);
                }
                ++runs;
              }
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(runs, 12 * 96);
}

TEST(LICCore, StreamlineReuseApproximatesPerPixel)
{
  Field f = Circular(256);
  LICParameters exact;
  exact.KernelHalfLength = 15;
  LICParameters fast = exact;
  fast.Algorithm = LICAlgorithm::StreamlineReuse;
  const std::vector<float> a = f.LIC(exact), b = f.LIC(fast);
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, mad = 0;
  const int n = 256 * 256;
  for (int i = 0; i < n; ++i)
  {
    sa += a[i], sb += b[i], saa += a[i] * a[i], sbb += b[i] * b[i], sab += a[i] * b[i];
    mad += std::abs(a[i] - b[i]);
  }
  const double corr = (sab - sa * sb / n) / std::sqrt((saa - sa * sa / n) * (sbb - sb * sb / n));
  std::cout << "streamline reuse vs per pixel: correlation " << corr << ", mean |diff| " << mad / n
            << "\n";
  // The stated bound (README): correlation > 0.9, mean absolute difference < 0.02.
  EXPECT_GT(corr, 0.9);
  EXPECT_LT(mad / n, 0.02);
  // And the streaks still run along the circles (per pixel: below 0.2, see above).
  const double along = MeanSquaredStep(b, 256, true), across = MeanSquaredStep(b, 256, false);
  std::cout << "streamline reuse: along / across " << along / across << "\n";
  EXPECT_LT(along, 0.3 * across);
}

TEST(LICCore, StreamlineReuseRegionEqualsTheWhole)
{
  // Tiles aligned to the global grid: a region computed alone equals the same
  // region of the whole image, bit for bit.
  Field f = Circular(192);
  LICParameters p;
  p.Algorithm = LICAlgorithm::StreamlineReuse;
  const std::vector<float> whole = f.LIC(p);
  std::vector<float> part(192 * 192, -1.f);
  ASSERT_TRUE(ComputeLineIntegralConvolution(LICWindow{ 192, 192, 0, 0 }, f.V.data(), f.T.data(), p,
    LICRegion{ 64, 128, 64, 128 }, part.data()));
  for (int j = 64; j < 128; ++j)
  {
    for (int i = 64; i < 128; ++i)
    {
      ASSERT_EQ(part[j * 192 + i], whole[j * 192 + i]);
    }
  }
  EXPECT_EQ(part[0], -1.f) << "pixels outside the region must not be written";
}

TEST(LICCore, StreamlineReuseSkipsOnlyTheTilesItIsToldNeedNothing)
{
  // A checkerboard of 64-pixel tiles refused, in a window whose origin is off the tile
  // grid: the refused tiles keep the output's values, every other pixel is the whole
  // LIC's, bit for bit. The per-pixel LIC computes everything.
  Field f = Circular(200);
  const LICWindow window{ 200, 200, 37, -5 };
  // Whether window pixel (x, y) lies in a needed tile (global tile indices, floored).
  const auto floorDiv = [](int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
  const auto inNeededTile = [&](int x, int y)
  { return ((floorDiv(x + 37, 64) + floorDiv(y - 5, 64)) & 1) == 0; };
  for (const LICAlgorithm algorithm : { LICAlgorithm::StreamlineReuse, LICAlgorithm::PerPixel })
  {
    LICParameters p;
    p.Algorithm = algorithm;
    std::vector<float> whole(200 * 200, -1.f), part(200 * 200, -1.f);
    ASSERT_TRUE(ComputeLineIntegralConvolution(
      window, f.V.data(), f.T.data(), p, LICRegion{ 0, 200, 0, 200 }, whole.data()));
    LICRegion region{ 0, 200, 0, 200 };
    std::atomic<int> asked{ 0 };
    region.Needed = [&](int x0, int x1, int y0, int y1)
    {
      ++asked;
      EXPECT_TRUE(x0 >= 0 && x1 <= 200 && y0 >= 0 && y1 <= 200 && x0 < x1 && y0 < y1);
      return inNeededTile(x0, y0);
    };
    ASSERT_TRUE(
      ComputeLineIntegralConvolution(window, f.V.data(), f.T.data(), p, region, part.data()));
    int kept = 0;
    for (int j = 0; j < 200; ++j)
    {
      for (int i = 0; i < 200; ++i)
      {
        const bool needed = algorithm == LICAlgorithm::PerPixel || inNeededTile(i, j);
        if (needed)
        {
          ASSERT_EQ(part[j * 200 + i], whole[j * 200 + i]) << i << ", " << j;
        }
        else
        {
          ASSERT_EQ(part[j * 200 + i], -1.f) << i << ", " << j;
          ++kept;
        }
      }
    }
    if (algorithm == LICAlgorithm::StreamlineReuse)
    {
      EXPECT_GT(kept, 10000) << "about half the tiles are refused";
      EXPECT_GE(asked.load(), 16);
    }
  }
}

TEST(LICCore, NaNAndZeroVectorsNeverGiveNaN)
{
  Field f = Circular(64);
  for (int id = 0; id < 64 * 64; id += 5)
  {
    f.V[2 * id] = id % 2 ? NAN : 0.f;
    f.V[2 * id + 1] = id % 3 ? INFINITY : 0.f;
  }
  f.T[100] = NAN;
  for (LICAlgorithm algorithm : { LICAlgorithm::PerPixel, LICAlgorithm::StreamlineReuse })
  {
    LICParameters p;
    p.Algorithm = algorithm;
    const std::vector<float> out = f.LIC(p);
    for (float v : out)
    {
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_GE(v, 0.f);
      ASSERT_LE(v, 1.f);
    }
    // A zero vector stops the streamline at once: the pixel keeps its texture value.
    EXPECT_FLOAT_EQ(out[0], f.T[0]);
  }
}

TEST(LICCore, NormalizedVectorsMayHaveAnyMagnitude)
{
  // With NormalizeVectors only the direction counts: a circular field in units where
  // |v|^2 underflows or overflows a float must give the streaks of the unit-scale one
  // (before the fix, 1e-15 and 1e25 gave no streaks at all: a difference of 0.59).
  const Field unit = Circular(96);
  LICParameters p;
  const std::vector<float> reference = unit.LIC(p);
  for (float scale : { 1e-15f, 1e-12f, 1e20f, 1e25f })
  {
    Field scaled = unit;
    for (float& c : scaled.V)
    {
      c *= scale;
    }
    const std::vector<float> out = scaled.LIC(p);
    double worst = 0.0;
    for (size_t i = 0; i < out.size(); ++i)
    {
      worst = std::max(worst, static_cast<double>(std::fabs(out[i] - reference[i])));
    }
    EXPECT_LT(worst, 1e-4) << "scale " << scale;
  }
}

TEST(LICCore, PeriodicBoundaryWrapsStreamlines)
{
  Field f(40, 8, [](float, float, float& vx, float& vy) { vx = 1.f, vy = 0.f; });
  LICParameters p;
  p.KernelHalfLength = 4;
  p.Boundary = LICBoundary::Periodic;
  const std::vector<float> out = f.LIC(p);
  double sum = 0;
  for (int k = -4; k <= 4; ++k)
  {
    sum += f.T[2 * 40 + (k + 40) % 40];
  }
  EXPECT_NEAR(out[2 * 40 + 0], sum / 9, 1e-5);
}

TEST(LICCore, UnnormalizedVectorsGiveShorterStreaksInSlowFlow)
{
  Field f(64, 16, [](float, float, float& vx, float& vy) { vx = 0.25f, vy = 0.f; });
  LICParameters p;
  p.KernelHalfLength = 4;
  p.NormalizeVectors = false;
  const std::vector<float> out = f.LIC(p);
  // Steps of 0.25 px: samples at i +- 0.25 k, bilinear in the texture.
  const int j = 8, i = 30;
  double sum = 0;
  for (int k = -4; k <= 4; ++k)
  {
    const double x = i + 0.25 * k;
    const int x0 = static_cast<int>(std::floor(x));
    const double fx = x - x0;
    sum += (1 - fx) * f.T[j * 64 + x0] + fx * f.T[j * 64 + x0 + 1];
  }
  EXPECT_NEAR(out[j * 64 + i], sum / 9, 1e-5);
}

TEST(LICCore, InputReachCoversTheKernel)
{
  LICParameters p;
  p.KernelHalfLength = 10;
  p.StepSize = 1.5;
  EXPECT_GE(LICInputReach(p), 16);
  p.Iterations = 3;
  EXPECT_GE(LICInputReach(p), 3 * 16);
  p.Algorithm = LICAlgorithm::StreamlineReuse;
  EXPECT_GE(LICInputReach(p),
    3 * (static_cast<int>((10 + p.StreamlineExtension) * 1.5) + LICReuseTileSize));
}

TEST(LICCore, ContrastEnhancementSpansTheUnitInterval)
{
  std::vector<float> v(1000);
  for (int i = 0; i < 1000; ++i)
  {
    v[i] = 0.4f + 0.1f * std::sin(0.1f * i) * std::sin(0.1f * i);
  }
  std::vector<float> m = v, h = v;
  EnhanceContrast(m.data(), 1000, ContrastEnhancement::MinMaxStretch);
  EnhanceContrast(h.data(), 1000, ContrastEnhancement::HistogramEqualization);
  EXPECT_FLOAT_EQ(*std::min_element(m.begin(), m.end()), 0.f);
  EXPECT_FLOAT_EQ(*std::max_element(m.begin(), m.end()), 1.f);
  EXPECT_FLOAT_EQ(*std::min_element(h.begin(), h.end()), 0.f);
  EXPECT_FLOAT_EQ(*std::max_element(h.begin(), h.end()), 1.f);
  // Equalized: the median lands near 0.5 and order is kept.
  std::vector<float> sorted = h;
  std::nth_element(sorted.begin(), sorted.begin() + 500, sorted.end());
  EXPECT_NEAR(sorted[500], 0.5, 0.02);
  for (int i = 1; i < 1000; ++i)
  {
    if (v[i] < v[i - 1])
    {
      ASSERT_LE(h[i], h[i - 1]) << i;
    }
    else if (v[i] > v[i - 1])
    {
      ASSERT_GE(h[i], h[i - 1]) << i;
    }
  }
  std::vector<float> flat(10, 0.3f);
  EnhanceContrast(flat.data(), 10, ContrastEnhancement::HistogramEqualization);
  EXPECT_FLOAT_EQ(flat[3], 0.5f);
}

TEST(LICCore, NoiseIsAFunctionOfGlobalIndexAndSeed)
{
  std::vector<float> whole(32 * 32), part(8 * 8);
  FillWhiteNoise(whole.data(), 32, 32, 0, 0, 0, 3);
  FillWhiteNoise(part.data(), 8, 8, 10, 20, 0, 3);
  for (int j = 0; j < 8; ++j)
  {
    for (int i = 0; i < 8; ++i)
    {
      ASSERT_EQ(part[j * 8 + i], whole[(20 + j) * 32 + 10 + i]);
    }
  }
  EXPECT_NE(WhiteNoise(3, 1, 2), WhiteNoise(4, 1, 2));
  // Rows at a stride: the same values, the gaps untouched.
  std::vector<float> strided(8 * 11, -1.f);
  FillWhiteNoise(strided.data(), 8, 8, 10, 20, 0, 3, 11);
  for (int j = 0; j < 8; ++j)
  {
    for (int i = 0; i < 11; ++i)
    {
      ASSERT_EQ(strided[j * 11 + i], i < 8 ? part[j * 8 + i] : -1.f);
    }
  }
  double mean = 0;
  for (float v : whole)
  {
    mean += v;
  }
  EXPECT_NEAR(mean / whole.size(), 0.5, 0.03);
}

TEST(LICCore, AnInputFilledInPlaceGivesTheSameBitsAsPlainArrays)
{
  // LICInput is what the VTK filter fills: every mode must give what the plain arrays
  // give, bit for bit, since the filter's pieces and the tests of the plain API rely on it.
  Field f = Circular(83);
  f.V[2 * (40 * 83 + 17)] = std::numeric_limits<float>::quiet_NaN(); // prepared in place too
  f.T[3] = std::numeric_limits<float>::infinity();
  auto fillVectors = [&f](LICInput& input)
  {
    for (int j = 0; j < f.H; ++j)
    {
      std::copy_n(f.V.data() + 2 * j * f.W, 2 * f.W, input.VectorRow(j));
    }
  };
  for (LICAlgorithm algorithm : { LICAlgorithm::PerPixel, LICAlgorithm::StreamlineReuse })
  {
    for (LICBoundary boundary : { LICBoundary::Stop, LICBoundary::Periodic })
    {
      for (int iterations : { 1, 2 })
      {
        for (LICVectorMode mode : { LICVectorMode::Velocity, LICVectorMode::Orientation })
        {
          LICParameters p;
          p.Algorithm = algorithm;
          p.Boundary = boundary;
          p.Iterations = iterations;
          p.VectorMode = mode;
          const std::vector<float> plain = f.LIC(p);
          LICInput input(f.W, f.H);
          fillVectors(input);
          for (int j = 0; j < f.H; ++j)
          {
            std::copy_n(f.T.data() + j * f.W, f.W, input.TextureRow(j));
          }
          std::vector<float> inPlace(f.W * f.H, -1.f);
          const LICWindow window{ f.W, f.H, 0, 0 };
          const LICRegion all{ 0, f.W, 0, f.H };
          ASSERT_TRUE(ComputeLineIntegralConvolution(window, input, p, all, inPlace.data()));
          for (int i = 0; i < f.W * f.H; ++i)
          {
            ASSERT_EQ(std::memcmp(&plain[i], &inPlace[i], sizeof(float)), 0)
              << "algorithm " << int(algorithm) << " boundary " << int(boundary) << " iterations "
              << iterations << " mode " << int(mode) << " pixel " << i;
          }
          // The input is spent (its vectors were prepared in place): a second run is
          // refused rather than convolving prepared data.
          EXPECT_FALSE(ComputeLineIntegralConvolution(window, input, p, all, inPlace.data()));
        }
      }
    }
  }
  // The noise written into the input is the noise FillWhiteNoise makes for the same
  // window (here at global origin (5, -7)), and needs no finiteness check.
  std::vector<float> noise(f.W * f.H), plain(f.W * f.H), inPlace(f.W * f.H);
  FillWhiteNoise(noise.data(), f.W, f.H, 5, -7, 2, 11);
  const LICWindow shifted{ f.W, f.H, 5, -7 };
  const LICRegion all{ 0, f.W, 0, f.H };
  for (LICAlgorithm algorithm : { LICAlgorithm::PerPixel, LICAlgorithm::StreamlineReuse })
  {
    LICParameters p;
    p.Algorithm = algorithm;
    ASSERT_TRUE(
      ComputeLineIntegralConvolution(shifted, f.V.data(), noise.data(), p, all, plain.data()));
    LICInput input(f.W, f.H);
    fillVectors(input);
    input.FillTextureWithWhiteNoise(5, -7, 2, 11);
    ASSERT_TRUE(ComputeLineIntegralConvolution(shifted, input, p, all, inPlace.data()));
    EXPECT_EQ(std::memcmp(plain.data(), inPlace.data(), plain.size() * sizeof(float)), 0)
      << "algorithm " << int(algorithm);
  }
  LICInput other(10, 10);
  std::vector<float> out(f.W * f.H);
  EXPECT_FALSE(ComputeLineIntegralConvolution(
    LICWindow{ f.W, f.H, 0, 0 }, other, LICParameters(), LICRegion{ 0, f.W, 0, f.H }, out.data()));
}

TEST(LICCore, SeveralTexturesGiveEachTheBitsItGivesAlone)
{
  // Up to LICMaxTextures textures traced along the same streamlines: each output is what
  // that texture alone gives, bit for bit, with every tracer and algorithm, both
  // boundaries, iterated or not, in a piece of a larger image. The first texture is
  // constant on its left half (where StreamlineReuse may skip a tile only if every
  // texture is constant there), one has NaN holes, one is a smooth ramp.
  Field f(140, 100,
    [](float x, float y, float& vx, float& vy)
    {
      vx = -(y - 45.f) + 8.f * std::sin(0.2f * x);
      vy = x - 66.f;
    });
  std::vector<std::vector<float>> textures(LICMaxTextures, f.T);
  FillWhiteNoise(textures[1].data(), f.W, f.H, 37, -21, 0, 99);
  for (int j = 0; j < f.H; ++j)
  {
    for (int i = 0; i < f.W; ++i)
    {
      const int at = j * f.W + i;
      textures[0][at] = i < f.W / 2 ? 1.f : textures[0][at];
      textures[2][at] = at % 11 == 0 ? std::numeric_limits<float>::quiet_NaN() : textures[2][at];
      textures[3][at] = static_cast<float>(i + 2 * j) / (f.W + 2 * f.H);
    }
  }
  std::vector<LICTracer> tracers{ LICTracer::Portable };
  for (LICTracer t : { LICTracer::SSE41, LICTracer::AVX2, LICTracer::AVX512 })
  {
    if (LICHasTracer(t))
    {
      tracers.push_back(t);
    }
  }
  const LICWindow window{ f.W, f.H, 37, -21 };
  const LICRegion region{ 3, f.W - 5, 2, f.H - 1 };
  int compared = 0;
  for (LICTracer tracer : tracers)
  {
    for (LICAlgorithm algorithm : { LICAlgorithm::PerPixel, LICAlgorithm::StreamlineReuse })
    {
      for (LICBoundary boundary : { LICBoundary::Stop, LICBoundary::Periodic })
      {
        for (int iterations : { 1, 2 })
        {
          LICParameters p;
          p.Tracer = tracer;
          p.Algorithm = algorithm;
          p.Boundary = boundary;
          p.Iterations = iterations;
          p.VectorMode = LICVectorMode::Orientation;
          std::vector<std::vector<float>> alone(
            LICMaxTextures, std::vector<float>(f.W * f.H, -1.f));
          for (int k = 0; k < LICMaxTextures; ++k)
          {
            ASSERT_TRUE(ComputeLineIntegralConvolution(
              window, f.V.data(), textures[k].data(), p, region, alone[k].data()));
          }
          for (int count : { 2, LICMaxTextures })
          {
            std::vector<std::vector<float>> together(count, std::vector<float>(f.W * f.H, -1.f));
            std::vector<const float*> in;
            std::vector<float*> out;
            for (int k = 0; k < count; ++k)
            {
              in.push_back(textures[k].data());
              out.push_back(together[k].data());
            }
            ASSERT_TRUE(ComputeLineIntegralConvolution(window, f.V.data(), in, p, region, out));
            for (int k = 0; k < count; ++k)
            {
              ASSERT_EQ(
                std::memcmp(alone[k].data(), together[k].data(), alone[k].size() * sizeof(float)),
                0)
                << "texture " << k << " of " << count << ", tracer " << int(tracer)
                << ", algorithm " << int(algorithm) << ", boundary " << int(boundary)
                << ", iterations " << iterations;
            }
            ++compared;
          }
          // An LICInput of two textures, filled in place, gives the same.
          LICInput input(f.W, f.H, 2);
          ASSERT_EQ(input.Textures(), 2);
          for (int j = 0; j < f.H; ++j)
          {
            std::copy_n(f.V.data() + 2 * j * f.W, 2 * f.W, input.VectorRow(j));
            for (int k = 0; k < 2; ++k)
            {
              std::copy_n(textures[k].data() + j * f.W, f.W, input.TextureRow(j, k));
            }
          }
          std::vector<float> first(f.W * f.H, -1.f), second(f.W * f.H, -1.f);
          ASSERT_TRUE(ComputeLineIntegralConvolution(
            window, input, p, region, std::vector<float*>{ first.data(), second.data() }));
          EXPECT_EQ(std::memcmp(alone[0].data(), first.data(), first.size() * sizeof(float)), 0);
          EXPECT_EQ(std::memcmp(alone[1].data(), second.data(), second.size() * sizeof(float)), 0);
        }
      }
    }
  }
  EXPECT_EQ(compared, 16 * static_cast<int>(tracers.size()));
  // Refused: no texture, too many, outputs that do not match, a missing buffer.
  std::vector<float> out(f.W * f.H);
  const std::vector<const float*> one{ f.T.data() }, none;
  const std::vector<const float*> tooMany(LICMaxTextures + 1, f.T.data());
  const LICParameters p;
  EXPECT_FALSE(
    ComputeLineIntegralConvolution(window, f.V.data(), none, p, region, std::vector<float*>{}));
  EXPECT_FALSE(ComputeLineIntegralConvolution(
    window, f.V.data(), tooMany, p, region, std::vector<float*>(LICMaxTextures + 1, out.data())));
  EXPECT_FALSE(ComputeLineIntegralConvolution(
    window, f.V.data(), one, p, region, std::vector<float*>{ out.data(), out.data() }));
  EXPECT_FALSE(ComputeLineIntegralConvolution(
    window, f.V.data(), one, p, region, std::vector<float*>{ nullptr }));
  EXPECT_FALSE(ComputeLineIntegralConvolution(window, f.V.data(),
    std::vector<const float*>{ nullptr }, p, region, std::vector<float*>{ out.data() }));
  LICInput two(f.W, f.H, 2);
  EXPECT_FALSE(ComputeLineIntegralConvolution(window, two, p, region, out.data()));
}
