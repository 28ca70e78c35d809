// SPDX-License-Identifier: BSD-3-Clause
#include "LineIntegralConvolution.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace accentpencil
{
namespace core
{
namespace
{

inline int FloorDiv(int a, int b)
{
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

inline int Wrap(int i, int n)
{
  const int r = i % n;
  return r < 0 ? r + n : r;
}

inline float WrapCoordinate(float x, int n)
{
  x = std::fmod(x, static_cast<float>(n));
  return x < 0.f ? x + static_cast<float>(n) : x;
}

/// Bilinear sampling of the window, and one integration step along the field.
/// Templated on what changes the inner loop, so the hot path has no mode branches.
template <LICVectorMode Mode, LICBoundary Bound>
struct FieldStepper
{
  int W, H;
  const float* V;
  const float* T;
  float Step;
  bool Normalize;
  /// Global index of window pixel (0, 0). Positions are kept in global coordinates so
  /// that every piece of an image does exactly the same float arithmetic as the whole.
  int OX, OY;

  /// Corner indices and weights of a bilinear lookup; false if outside (Stop).
  inline bool Corners(
    float& x, float& y, int& i0, int& i1, int& j0, int& j1, float& fx, float& fy) const
  {
    if (Bound == LICBoundary::Periodic)
    {
      x = WrapCoordinate(x - OX, W); // the window is the whole domain here
      y = WrapCoordinate(y - OY, H);
      i0 = std::min(static_cast<int>(x), W - 1);
      j0 = std::min(static_cast<int>(y), H - 1);
      fx = x - i0;
      fy = y - j0;
      i1 = i0 + 1 == W ? 0 : i0 + 1;
      j1 = j0 + 1 == H ? 0 : j0 + 1;
      return true;
    }
    // The negated comparisons also reject NaN positions.
    if (!(x >= OX && y >= OY && x <= OX + W - 1 && y <= OY + H - 1))
    {
      return false;
    }
    i0 = std::min(static_cast<int>(std::floor(x)) - OX, std::max(W - 2, 0));
    j0 = std::min(static_cast<int>(std::floor(y)) - OY, std::max(H - 2, 0));
    fx = x - static_cast<float>(i0 + OX);
    fy = y - static_cast<float>(j0 + OY);
    i1 = std::min(i0 + 1, W - 1);
    j1 = std::min(j0 + 1, H - 1);
    return true;
  }

  inline float Texture(float x, float y) const
  {
    int i0, i1, j0, j1;
    float fx, fy;
    Corners(x, y, i0, i1, j0, j1, fx, fy);
    const float* r0 = T + static_cast<std::int64_t>(j0) * W;
    const float* r1 = T + static_cast<std::int64_t>(j1) * W;
    const float a = r0[i0] + fx * (r0[i1] - r0[i0]);
    const float b = r1[i0] + fx * (r1[i1] - r1[i0]);
    return a + fy * (b - a);
  }

  /// The step vector at (x, y): `sign` orients a velocity field (+1 forward, -1
  /// backward); an orientation field is flipped to agree with (rx, ry) instead.
  inline bool Direction(
    float x, float y, float sign, float rx, float ry, float& dx, float& dy) const
  {
    int i0, i1, j0, j1;
    float fx, fy;
    if (!Corners(x, y, i0, i1, j0, j1, fx, fy))
    {
      return false;
    }
    const float* c00 = V + 2 * (static_cast<std::int64_t>(j0) * W + i0);
    const float* c10 = V + 2 * (static_cast<std::int64_t>(j0) * W + i1);
    const float* c01 = V + 2 * (static_cast<std::int64_t>(j1) * W + i0);
    const float* c11 = V + 2 * (static_cast<std::int64_t>(j1) * W + i1);
    const float w00 = (1.f - fx) * (1.f - fy), w10 = fx * (1.f - fy);
    const float w01 = (1.f - fx) * fy, w11 = fx * fy;
    float vx, vy;
    if (Mode == LICVectorMode::Orientation)
    {
      // A line field has no sign: align every corner with the reference direction
      // before interpolating, or opposite corners would cancel.
      auto s = [rx, ry](const float* c) { return c[0] * rx + c[1] * ry < 0.f ? -1.f : 1.f; };
      const float s00 = w00 * s(c00), s10 = w10 * s(c10), s01 = w01 * s(c01), s11 = w11 * s(c11);
      vx = s00 * c00[0] + s10 * c10[0] + s01 * c01[0] + s11 * c11[0];
      vy = s00 * c00[1] + s10 * c10[1] + s01 * c01[1] + s11 * c11[1];
    }
    else
    {
      vx = sign * (w00 * c00[0] + w10 * c10[0] + w01 * c01[0] + w11 * c11[0]);
      vy = sign * (w00 * c00[1] + w10 * c10[1] + w01 * c01[1] + w11 * c11[1]);
    }
    const float len2 = vx * vx + vy * vy;
    if (!(len2 > 1e-20f))
    {
      return false;
    }
    float scale = Step;
    if (this->Normalize || len2 > 1.f)
    {
      scale /= std::sqrt(len2);
    }
    dx = vx * scale;
    dy = vy * scale;
    return true;
  }

  /// Advance (x, y) by one step; (rx, ry) is the last step's direction.
  template <LICIntegrator Integrator>
  inline bool Advance(float& x, float& y, float sign, float& rx, float& ry) const
  {
    float k1x, k1y;
    if (!Direction(x, y, sign, rx, ry, k1x, k1y))
    {
      return false;
    }
    float dx = k1x, dy = k1y;
    if (Integrator == LICIntegrator::RungeKutta2)
    {
      if (!Direction(x + 0.5f * k1x, y + 0.5f * k1y, sign, k1x, k1y, dx, dy))
      {
        return false;
      }
    }
    else if (Integrator == LICIntegrator::RungeKutta4)
    {
      float k2x, k2y, k3x, k3y, k4x, k4y;
      if (!Direction(x + 0.5f * k1x, y + 0.5f * k1y, sign, k1x, k1y, k2x, k2y) ||
        !Direction(x + 0.5f * k2x, y + 0.5f * k2y, sign, k2x, k2y, k3x, k3y) ||
        !Direction(x + k3x, y + k3y, sign, k3x, k3y, k4x, k4y))
      {
        return false;
      }
      dx = (k1x + 2.f * (k2x + k3x) + k4x) / 6.f;
      dy = (k1y + 2.f * (k2y + k3y) + k4y) / 6.f;
    }
    const float nx = x + dx, ny = y + dy;
    if (Bound == LICBoundary::Stop &&
      !(nx >= OX && ny >= OY && nx <= OX + W - 1 && ny <= OY + H - 1))
    {
      return false;
    }
    x = nx;
    y = ny;
    rx = dx;
    ry = dy;
    return true;
  }

  /// The first direction at a pixel centre, or false for a zero vector. An
  /// orientation is made canonical (x > 0, or x == 0 and y > 0) so the result does
  /// not depend on the sign stored at the seed.
  inline bool Seed(int i, int j, float& rx, float& ry) const
  {
    const float* c = V + 2 * (static_cast<std::int64_t>(j) * W + i);
    rx = c[0];
    ry = c[1];
    if (!(rx * rx + ry * ry > 1e-20f))
    {
      return false;
    }
    if (Mode == LICVectorMode::Orientation && (rx < 0.f || (rx == 0.f && ry < 0.f)))
    {
      rx = -rx;
      ry = -ry;
    }
    return true;
  }
};

/// Runs body(begin, end) over [0, count) in blocks, calling progress in between.
template <typename Body>
bool ForBlocks(
  int count, double doneBefore, double share, const LICProgress& progress, const Body& body)
{
  if (count <= 0)
  {
    return true;
  }
  const int blocks = std::min(count, 16);
  for (int b = 0; b < blocks; ++b)
  {
    const int begin = static_cast<int>(static_cast<std::int64_t>(count) * b / blocks);
    const int end = static_cast<int>(static_cast<std::int64_t>(count) * (b + 1) / blocks);
    cv::parallel_for_(cv::Range(begin, end), [&](const cv::Range& r) { body(r.start, r.end); });
    if (progress && !progress(doneBefore + share * (b + 1) / blocks))
    {
      return false;
    }
  }
  return true;
}

template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
struct LICPass
{
  using Stepper = FieldStepper<Mode, Bound>;

  /// Pixels traced together. One streamline is a chain of dependent lookups (latency
  /// bound); interleaving independent ones lets the CPU overlap them.
  static constexpr int Lanes = 8;

  /// PerPixel: every pixel of `region` integrates its own streamline.
  static bool PerPixel(const Stepper& f, const std::vector<float>& w, const LICRegion& region,
    float* out, double doneBefore, double share, const LICProgress& progress)
  {
    const int L = static_cast<int>(w.size()) - 1;
    return ForBlocks(region.Y1 - region.Y0, doneBefore, share, progress,
      [&](int begin, int end)
      {
        for (int j = region.Y0 + begin; j < region.Y0 + end; ++j)
        {
          for (int i0 = region.X0; i0 < region.X1; i0 += Lanes)
          {
            const int n = std::min(Lanes, region.X1 - i0);
            float sum[Lanes], wsum[Lanes], sx[Lanes], sy[Lanes];
            bool seeded[Lanes];
            for (int l = 0; l < n; ++l)
            {
              const float tc = f.T[static_cast<std::int64_t>(j) * f.W + i0 + l];
              const bool ok = std::isfinite(tc);
              sum[l] = ok ? w[0] * tc : 0.f;
              wsum[l] = ok ? w[0] : 0.f;
              seeded[l] = f.Seed(i0 + l, j, sx[l], sy[l]);
            }
            for (int sign = 1; sign >= -1; sign -= 2)
            {
              float x[Lanes], y[Lanes], rx[Lanes], ry[Lanes];
              bool alive[Lanes];
              int live = 0;
              for (int l = 0; l < n; ++l)
              {
                x[l] = static_cast<float>(f.OX + i0 + l);
                y[l] = static_cast<float>(f.OY + j);
                rx[l] = sign * sx[l];
                ry[l] = sign * sy[l];
                alive[l] = seeded[l];
                live += alive[l] ? 1 : 0;
              }
              for (int k = 1; k <= L && live > 0; ++k)
              {
                for (int l = 0; l < n; ++l)
                {
                  if (!alive[l])
                  {
                    continue;
                  }
                  if (!f.template Advance<Integrator>(
                        x[l], y[l], static_cast<float>(sign), rx[l], ry[l]))
                  {
                    alive[l] = false;
                    --live;
                    continue;
                  }
                  const float t = f.Texture(x[l], y[l]);
                  if (std::isfinite(t))
                  {
                    sum[l] += w[k] * t;
                    wsum[l] += w[k];
                  }
                }
              }
            }
            for (int l = 0; l < n; ++l)
            {
              out[static_cast<std::int64_t>(j) * f.W + i0 + l] =
                wsum[l] > 0.f ? sum[l] / wsum[l] : 0.f;
            }
          }
        }
      });
  }

  /// StreamlineReuse (FastLIC) over the global tiles that meet `region`.
  static bool Reuse(const Stepper& f, const LICWindow& win, int L, int M, const LICRegion& region,
    float* out, double doneBefore, double share, const LICProgress& progress)
  {
    const int T = LICReuseTileSize;
    const int tx0 = FloorDiv(win.OriginX + region.X0, T);
    const int tx1 = FloorDiv(win.OriginX + region.X1 - 1, T) + 1;
    const int ty0 = FloorDiv(win.OriginY + region.Y0, T);
    const int ty1 = FloorDiv(win.OriginY + region.Y1 - 1, T) + 1;
    const int ntx = tx1 - tx0;
    const int ntiles = ntx * (ty1 - ty0);
    const int maxSamples = L + M;
    const float margin = static_cast<float>(L * f.Step + 1.0);
    return ForBlocks(ntiles, doneBefore, share, progress,
      [&](int begin, int end)
      {
        const int n = 2 * maxSamples + 1;
        std::vector<float> px(n), py(n), tex(n);
        std::vector<double> prefix(n + 1);
        std::vector<int> count(n + 1);
        // Per tile pixel: the value of the streamline sample nearest its centre so far.
        // Keeping the nearest (rather than averaging every hit) keeps the variance of
        // a noise LIC uniform, so tile seams and seed rows do not show.
        std::vector<float> best;
        std::vector<float> bestDistance;
        for (int t = begin; t < end; ++t)
        {
          // The tile in window coordinates, clipped to the window.
          const int gx = (tx0 + t % ntx) * T - win.OriginX;
          const int gy = (ty0 + t / ntx) * T - win.OriginY;
          const int x0 = std::max(gx, 0), x1 = std::min(gx + T, win.Width);
          const int y0 = std::max(gy, 0), y1 = std::min(gy + T, win.Height);
          const int tw = x1 - x0, th = y1 - y0;
          const float gx0 = static_cast<float>(x0 + win.OriginX),
                      gx1 = static_cast<float>(x1 + win.OriginX);
          const float gy0 = static_cast<float>(y0 + win.OriginY),
                      gy1 = static_cast<float>(y1 + win.OriginY);
          if (tw <= 0 || th <= 0)
          {
            continue;
          }
          best.assign(static_cast<size_t>(tw) * th, 0.f);
          bestDistance.assign(static_cast<size_t>(tw) * th, std::numeric_limits<float>::infinity());
          for (int j = y0; j < y1; ++j)
          {
            for (int i = x0; i < x1; ++i)
            {
              if (bestDistance[(j - y0) * tw + (i - x0)] <= 0.5f)
              {
                continue;
              }
              // Trace the long streamline; sample 0 is the seed, at index maxSamples.
              const int c = maxSamples;
              px[c] = static_cast<float>(f.OX + i);
              py[c] = static_cast<float>(f.OY + j);
              tex[c] = f.T[static_cast<std::int64_t>(j) * f.W + i];
              int reach[2] = { 0, 0 };
              bool stopped[2] = { true, true };
              float sx, sy;
              if (f.Seed(i, j, sx, sy))
              {
                for (int side = 0; side < 2; ++side)
                {
                  const int sign = side == 0 ? 1 : -1;
                  float x = px[c], y = py[c], rx = sign * sx, ry = sign * sy;
                  int traced = 0;
                  bool physical = false;
                  for (int k = 1; k <= maxSamples; ++k)
                  {
                    if (!f.template Advance<Integrator>(x, y, static_cast<float>(sign), rx, ry))
                    {
                      physical = true;
                      break;
                    }
                    if (x < gx0 - margin || x > gx1 + margin || y < gy0 - margin ||
                      y > gy1 + margin)
                    {
                      // Samples this far out can no longer serve a pixel of the tile, and
                      // those in the tile are at least L steps back: end the trace as if
                      // the reuse length had run out.
                      break;
                    }
                    const int s = c + sign * k;
                    px[s] = x;
                    py[s] = y;
                    tex[s] = f.Texture(x, y);
                    traced = k;
                  }
                  reach[side] = traced;
                  stopped[side] = physical;
                }
              }
              const int first = c - reach[1], last = c + reach[0];
              prefix[first] = 0.0;
              count[first] = 0;
              for (int s = first; s <= last; ++s)
              {
                const bool ok = std::isfinite(tex[s]);
                prefix[s + 1] = prefix[s] + (ok ? tex[s] : 0.f);
                count[s + 1] = count[s] + (ok ? 1 : 0);
              }
              // Samples whose full kernel was traced (or cut by a real stop) serve.
              const int lo = stopped[1] ? first : first + L;
              const int hi = stopped[0] ? last : last - L;
              for (int s = lo; s <= hi; ++s)
              {
                int qi = static_cast<int>(std::lround(px[s])) - f.OX;
                int qj = static_cast<int>(std::lround(py[s])) - f.OY;
                if (Bound == LICBoundary::Periodic)
                {
                  qi = Wrap(qi, f.W);
                  qj = Wrap(qj, f.H);
                }
                if (qi < x0 || qi >= x1 || qj < y0 || qj >= y1)
                {
                  continue;
                }
                const int q = (qj - y0) * tw + (qi - x0);
                const float ex = px[s] - std::round(px[s]);
                const float ey = py[s] - std::round(py[s]);
                const float d = ex * ex + ey * ey;
                if (d >= bestDistance[q])
                {
                  continue;
                }
                const int a = std::max(first, s - L), b = std::min(last, s + L) + 1;
                const int nv = count[b] - count[a];
                bestDistance[q] = d;
                best[q] = nv > 0 ? static_cast<float>((prefix[b] - prefix[a]) / nv) : 0.f;
              }
            }
          }
          const int rx0 = std::max(x0, region.X0), rx1 = std::min(x1, region.X1);
          const int ry0 = std::max(y0, region.Y0), ry1 = std::min(y1, region.Y1);
          for (int j = ry0; j < ry1; ++j)
          {
            for (int i = rx0; i < rx1; ++i)
            {
              const int q = (j - y0) * tw + (i - x0);
              out[static_cast<std::int64_t>(j) * win.Width + i] = best[q];
            }
          }
        }
      });
  }
};

template <LICVectorMode Mode, LICBoundary Bound, LICIntegrator Integrator>
bool RunPass(const LICWindow& win, const float* vectors, const float* texture,
  const LICParameters& p, const std::vector<float>& w, bool reuse, const LICRegion& region,
  float* out, double doneBefore, double share, const LICProgress& progress)
{
  FieldStepper<Mode, Bound> f{ win.Width, win.Height, vectors, texture,
    static_cast<float>(p.StepSize), p.NormalizeVectors, win.OriginX, win.OriginY };
  using Pass = LICPass<Mode, Bound, Integrator>;
  return reuse ? Pass::Reuse(f, win, p.KernelHalfLength, p.StreamlineExtension, region, out,
                   doneBefore, share, progress)
               : Pass::PerPixel(f, w, region, out, doneBefore, share, progress);
}

template <LICVectorMode Mode, LICBoundary Bound>
bool DispatchIntegrator(LICIntegrator integrator, const LICWindow& win, const float* vectors,
  const float* texture, const LICParameters& p, const std::vector<float>& w, bool reuse,
  const LICRegion& region, float* out, double done, double share, const LICProgress& progress)
{
  switch (integrator)
  {
    case LICIntegrator::Euler:
      return RunPass<Mode, Bound, LICIntegrator::Euler>(
        win, vectors, texture, p, w, reuse, region, out, done, share, progress);
    case LICIntegrator::RungeKutta4:
      return RunPass<Mode, Bound, LICIntegrator::RungeKutta4>(
        win, vectors, texture, p, w, reuse, region, out, done, share, progress);
    default:
      return RunPass<Mode, Bound, LICIntegrator::RungeKutta2>(
        win, vectors, texture, p, w, reuse, region, out, done, share, progress);
  }
}

bool Dispatch(const LICWindow& win, const float* vectors, const float* texture,
  const LICParameters& p, const std::vector<float>& w, bool reuse, const LICRegion& region,
  float* out, double done, double share, const LICProgress& progress)
{
  const bool orientation = p.VectorMode == LICVectorMode::Orientation;
  const bool periodic = p.Boundary == LICBoundary::Periodic;
  if (orientation)
  {
    return periodic
      ? DispatchIntegrator<LICVectorMode::Orientation, LICBoundary::Periodic>(
          p.Integrator, win, vectors, texture, p, w, reuse, region, out, done, share, progress)
      : DispatchIntegrator<LICVectorMode::Orientation, LICBoundary::Stop>(
          p.Integrator, win, vectors, texture, p, w, reuse, region, out, done, share, progress);
  }
  return periodic ? DispatchIntegrator<LICVectorMode::Velocity, LICBoundary::Periodic>(p.Integrator,
                      win, vectors, texture, p, w, reuse, region, out, done, share, progress)
                  : DispatchIntegrator<LICVectorMode::Velocity, LICBoundary::Stop>(p.Integrator,
                      win, vectors, texture, p, w, reuse, region, out, done, share, progress);
}

bool UsesReuse(const LICParameters& p)
{
  return p.Algorithm == LICAlgorithm::StreamlineReuse && p.KernelShape == LICKernelShape::Box &&
    p.KernelHalfLength > 0;
}

} // namespace

int LICInputReach(const LICParameters& p)
{
  const int samples = p.KernelHalfLength + (UsesReuse(p) ? p.StreamlineExtension : 0);
  // +2: the last position is within samples * step, bilinear lookups need one more.
  int reach = static_cast<int>(std::ceil(samples * p.StepSize)) + 2;
  if (UsesReuse(p))
  {
    reach += LICReuseTileSize; // intermediate iterations are computed tile by tile
  }
  return std::max(1, p.Iterations) * reach;
}

void LICAlignRegionToTiles(int& x0, int& x1, int& y0, int& y1)
{
  const int T = LICReuseTileSize;
  x0 = FloorDiv(x0, T) * T;
  y0 = FloorDiv(y0, T) * T;
  x1 = (FloorDiv(x1 - 1, T) + 1) * T;
  y1 = (FloorDiv(y1 - 1, T) + 1) * T;
}

std::vector<float> LICKernelWeights(LICKernelShape shape, int halfLength)
{
  const int L = std::max(0, halfLength);
  std::vector<float> w(L + 1, 1.f);
  const double pi = 3.14159265358979323846;
  for (int k = 0; k <= L; ++k)
  {
    const double u = static_cast<double>(k) / (L + 1); // in [0, 1): never a zero weight
    switch (shape)
    {
      case LICKernelShape::Triangle:
        w[k] = static_cast<float>(1.0 - u);
        break;
      case LICKernelShape::Hann:
        w[k] = static_cast<float>(0.5 * (1.0 + std::cos(pi * u)));
        break;
      case LICKernelShape::Gaussian:
      {
        const double sigma = std::max(L, 1) / 2.5;
        w[k] = static_cast<float>(std::exp(-0.5 * (k / sigma) * (k / sigma)));
        break;
      }
      default:
        break;
    }
  }
  return w;
}

void PrepareLICVectors(float* vectors, std::int64_t count, bool normalize)
{
  cv::parallel_for_(cv::Range(0, static_cast<int>((count + 4095) / 4096)),
    [&](const cv::Range& r)
    {
      const std::int64_t end = std::min<std::int64_t>(count, std::int64_t(r.end) * 4096);
      for (std::int64_t i = std::int64_t(r.start) * 4096; i < end; ++i)
      {
        float& vx = vectors[2 * i];
        float& vy = vectors[2 * i + 1];
        if (!std::isfinite(vx) || !std::isfinite(vy))
        {
          vx = vy = 0.f;
          continue;
        }
        const float len2 = vx * vx + vy * vy;
        if (normalize && len2 > 1e-20f)
        {
          const float inv = 1.f / std::sqrt(len2);
          vx *= inv;
          vy *= inv;
        }
      }
    });
}

bool ComputeLineIntegralConvolution(const LICWindow& win, const float* vectors,
  const float* texture, const LICParameters& p, const LICRegion& region, float* output,
  const LICProgress& progress)
{
  if (win.Width <= 0 || win.Height <= 0 || !vectors || !texture || !output || region.X0 < 0 ||
    region.Y0 < 0 || region.X1 > win.Width || region.Y1 > win.Height || !(p.StepSize > 0.0) ||
    p.KernelHalfLength < 0 || p.StreamlineExtension < 0)
  {
    return false;
  }
  if (region.X1 <= region.X0 || region.Y1 <= region.Y0)
  {
    return true;
  }
  const std::vector<float> w = LICKernelWeights(p.KernelShape, p.KernelHalfLength);
  const bool reuse = UsesReuse(p);
  const int iterations = std::max(1, p.Iterations);
  const LICRegion all{ 0, win.Width, 0, win.Height };
  std::vector<float> current, next;
  const float* src = texture;
  for (int it = 0; it < iterations; ++it)
  {
    const bool lastPass = it + 1 == iterations;
    float* dst = output;
    if (!lastPass)
    {
      next.resize(static_cast<size_t>(win.Width) * win.Height);
      dst = next.data();
    }
    if (!Dispatch(win, vectors, src, p, w, reuse, lastPass ? region : all, dst,
          static_cast<double>(it) / iterations, 1.0 / iterations, progress))
    {
      return false;
    }
    if (!lastPass)
    {
      current.swap(next);
      src = current.data();
    }
  }
  return true;
}

} // namespace core
} // namespace accentpencil
