// SPDX-License-Identifier: BSD-3-Clause
#include "LineIntegralConvolution.h"

#include <opencv2/core.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

/// floor() for finite floats that fit an int. Without SSE4.1 std::floor is a long
/// software sequence, and it sits in the innermost loop.
inline int FastFloor(float x)
{
  const int i = static_cast<int>(x);
  return x < static_cast<float>(i) ? i - 1 : i;
}

/// A bilinear lookup: the padded index of the lower-left corner and the fractions.
struct Cell
{
  std::int64_t Id;
  float Fx, Fy;
};

/**
 * Copy a W x H window of `components`-vectors into a (W + 1) x (H + 1) buffer whose
 * extra column and row repeat the last ones (Stop) or the first ones (Periodic), so
 * that the four corners of every bilinear cell are at Id, Id + 1, Id + S, Id + S + 1
 * (S = W + 1): no edge cases, and each row pair is one contiguous load.
 */
void PadWindow(
  const float* src, int W, int H, int components, bool periodic, std::vector<float>& dst)
{
  const std::int64_t S = W + 1;
  dst.resize(static_cast<size_t>(S) * (H + 1) * components);
  cv::parallel_for_(cv::Range(0, H + 1),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const int sj = j < H ? j : (periodic ? 0 : H - 1);
        const float* in = src + static_cast<std::int64_t>(sj) * W * components;
        float* out = dst.data() + j * S * components;
        std::copy(in, in + static_cast<std::int64_t>(W) * components, out);
        const float* extra = in + (periodic ? 0 : static_cast<std::int64_t>(W - 1) * components);
        std::copy(extra, extra + components, out + static_cast<std::int64_t>(W) * components);
      }
    });
}

/// Bilinear sampling of the window, and one integration step along the field.
/// Templated on what changes the inner loop, so the hot path has no mode branches.
template <LICVectorMode Mode, LICBoundary Bound>
struct FieldStepper
{
  FieldStepper(
    int w, int h, const float* v, const float* t, float step, bool normalize, int ox, int oy)
    : W(w)
    , H(h)
    , S(w + 1)
    , V(v)
    , T(t)
    , Step(step)
    , Normalize(normalize)
    , OX(ox)
    , OY(oy)
    , XMin(static_cast<float>(ox))
    , YMin(static_cast<float>(oy))
    , XMax(static_cast<float>(ox + w - 1))
    , YMax(static_cast<float>(oy + h - 1))
    , IMax(std::max(w - 2, 0))
    , JMax(std::max(h - 2, 0))
  {
  }

  int W, H;
  std::int64_t S; ///< row stride of the padded buffers (see PadWindow)
  const float* V; ///< padded vectors, interleaved
  const float* T; ///< padded texture
  float Step;
  bool Normalize;
  /// Global index of window pixel (0, 0). Positions are kept in global coordinates so
  /// that every piece of an image does exactly the same float arithmetic as the whole.
  int OX, OY;
  float XMin, YMin, XMax, YMax; ///< the window in global coordinates
  int IMax, JMax;               ///< the last lower-left corner of a bilinear cell

  /// True if (x, y) may be sampled: inside the window (Stop), always (Periodic).
  /// Comparisons with NaN are false, so NaN positions are outside.
  inline bool Inside(float x, float y) const
  {
    return Bound == LICBoundary::Periodic || (x >= XMin && y >= YMin && x <= XMax && y <= YMax);
  }

  /// The bilinear cell of (x, y), which must be Inside.
  inline Cell Locate(float x, float y) const
  {
    Cell c;
    if (Bound == LICBoundary::Periodic)
    {
      x = WrapCoordinate(x - OX, W); // the window is the whole domain here
      y = WrapCoordinate(y - OY, H);
      const int i0 = std::min(static_cast<int>(x), W - 1);
      const int j0 = std::min(static_cast<int>(y), H - 1);
      c.Fx = x - i0;
      c.Fy = y - j0;
      c.Id = j0 * S + i0;
      return c;
    }
    const int i0 = std::min(FastFloor(x) - OX, IMax);
    const int j0 = std::min(FastFloor(y) - OY, JMax);
    c.Fx = x - static_cast<float>(i0 + OX);
    c.Fy = y - static_cast<float>(j0 + OY);
    c.Id = j0 * S + i0;
    return c;
  }

  inline float Texture(const Cell& c) const
  {
    const float* r0 = T + c.Id;
    const float* r1 = r0 + S;
    const float a = r0[0] + c.Fx * (r0[1] - r0[0]);
    const float b = r1[0] + c.Fx * (r1[1] - r1[0]);
    return a + c.Fy * (b - a);
  }

  /// The texture at window pixel (i, j).
  inline float TextureAt(int i, int j) const { return T[j * S + i]; }

  /// The step vector in cell `c`: `sign` orients a velocity field (+1 forward, -1
  /// backward); an orientation field is flipped to agree with (rx, ry) instead.
  /// False at a zero vector.
  inline bool Direction(const Cell& c, float sign, float rx, float ry, float& dx, float& dy) const
  {
    // Rows of the cell: (x00 y00 x10 y10) and (x01 y01 x11 y11), interpolated
    // vertically, then horizontally.
    float vx, vy;
#if defined(__SSE2__)
    __m128 lo = _mm_loadu_ps(V + 2 * c.Id);
    __m128 hi = _mm_loadu_ps(V + 2 * (c.Id + S));
    if (Mode == LICVectorMode::Orientation)
    {
      // A line field has no sign: align every corner with the reference direction
      // before interpolating, or opposite corners would cancel.
      const __m128 r = _mm_setr_ps(rx, ry, rx, ry);
      const __m128 signBit = _mm_set1_ps(-0.f);
      auto align = [&](__m128 row)
      {
        const __m128 p = _mm_mul_ps(row, r);
        const __m128 dot = _mm_add_ps(p, _mm_shuffle_ps(p, p, _MM_SHUFFLE(2, 3, 0, 1)));
        return _mm_xor_ps(row, _mm_and_ps(_mm_cmplt_ps(dot, _mm_setzero_ps()), signBit));
      };
      lo = align(lo);
      hi = align(hi);
    }
    const __m128 col = _mm_add_ps(lo, _mm_mul_ps(_mm_set1_ps(c.Fy), _mm_sub_ps(hi, lo)));
    const __m128 right = _mm_movehl_ps(col, col);
    const __m128 v = _mm_add_ps(col, _mm_mul_ps(_mm_set1_ps(c.Fx), _mm_sub_ps(right, col)));
    vx = _mm_cvtss_f32(v);
    vy = _mm_cvtss_f32(_mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 1, 1, 1)));
#else
    float lo[4], hi[4];
    std::copy(V + 2 * c.Id, V + 2 * c.Id + 4, lo);
    std::copy(V + 2 * (c.Id + S), V + 2 * (c.Id + S) + 4, hi);
    if (Mode == LICVectorMode::Orientation)
    {
      for (float* row : { lo, hi })
      {
        for (int k = 0; k < 4; k += 2)
        {
          if (row[k] * rx + row[k + 1] * ry < 0.f)
          {
            row[k] = -row[k];
            row[k + 1] = -row[k + 1];
          }
        }
      }
    }
    float col[4];
    for (int k = 0; k < 4; ++k)
    {
      col[k] = lo[k] + c.Fy * (hi[k] - lo[k]);
    }
    vx = col[0] + c.Fx * (col[2] - col[0]);
    vy = col[1] + c.Fx * (col[3] - col[1]);
#endif
    if (Mode == LICVectorMode::Velocity)
    {
      vx *= sign;
      vy *= sign;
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

  /// The step vector at (x, y); false outside the domain or at a zero vector.
  inline bool DirectionAt(
    float x, float y, float sign, float rx, float ry, float& dx, float& dy) const
  {
    return Inside(x, y) && Direction(Locate(x, y), sign, rx, ry, dx, dy);
  }

  /// Advance (x, y), whose cell is `cell`, by one step; (rx, ry) is the last step's
  /// direction. On success `cell` is the new position's, ready for its texture sample
  /// and the next step, so each position is located once.
  template <LICIntegrator Integrator>
  inline bool Advance(float& x, float& y, Cell& cell, float sign, float& rx, float& ry) const
  {
    float k1x, k1y;
    if (!Direction(cell, sign, rx, ry, k1x, k1y))
    {
      return false;
    }
    float dx = k1x, dy = k1y;
    if (Integrator == LICIntegrator::RungeKutta2)
    {
      if (!DirectionAt(x + 0.5f * k1x, y + 0.5f * k1y, sign, k1x, k1y, dx, dy))
      {
        return false;
      }
    }
    else if (Integrator == LICIntegrator::RungeKutta4)
    {
      float k2x, k2y, k3x, k3y, k4x, k4y;
      if (!DirectionAt(x + 0.5f * k1x, y + 0.5f * k1y, sign, k1x, k1y, k2x, k2y) ||
        !DirectionAt(x + 0.5f * k2x, y + 0.5f * k2y, sign, k2x, k2y, k3x, k3y) ||
        !DirectionAt(x + k3x, y + k3y, sign, k3x, k3y, k4x, k4y))
      {
        return false;
      }
      dx = (k1x + 2.f * (k2x + k3x) + k4x) / 6.f;
      dy = (k1y + 2.f * (k2y + k3y) + k4y) / 6.f;
    }
    const float nx = x + dx, ny = y + dy;
    if (!Inside(nx, ny))
    {
      return false;
    }
    x = nx;
    y = ny;
    rx = dx;
    ry = dy;
    cell = Locate(nx, ny);
    return true;
  }

  /// The first direction at a pixel centre, or false for a zero vector. An
  /// orientation is made canonical (x > 0, or x == 0 and y > 0) so the result does
  /// not depend on the sign stored at the seed.
  inline bool Seed(int i, int j, float& rx, float& ry) const
  {
    const float* c = V + 2 * (j * S + i);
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
              const float tc = f.TextureAt(i0 + l, j);
              const bool ok = std::isfinite(tc);
              sum[l] = ok ? w[0] * tc : 0.f;
              wsum[l] = ok ? w[0] : 0.f;
              seeded[l] = f.Seed(i0 + l, j, sx[l], sy[l]);
            }
            for (int sign = 1; sign >= -1; sign -= 2)
            {
              float x[Lanes], y[Lanes], rx[Lanes], ry[Lanes];
              Cell cell[Lanes];
              bool alive[Lanes];
              int live = 0;
              for (int l = 0; l < n; ++l)
              {
                x[l] = static_cast<float>(f.OX + i0 + l);
                y[l] = static_cast<float>(f.OY + j);
                cell[l] = f.Locate(x[l], y[l]);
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
                        x[l], y[l], cell[l], static_cast<float>(sign), rx[l], ry[l]))
                  {
                    alive[l] = false;
                    --live;
                    continue;
                  }
                  const float t = f.Texture(cell[l]);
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

  /// True (and the value) if the texture is one finite constant over [x0, x1) x [y0, y1)
  /// clipped to the window.
  static bool ConstantTexture(const Stepper& f, int x0, int x1, int y0, int y1, float& value)
  {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, f.W);
    y1 = std::min(y1, f.H);
    value = f.TextureAt(x0, y0);
    if (!std::isfinite(value))
    {
      return false;
    }
    for (int j = y0; j < y1; ++j)
    {
      for (int i = x0; i < x1; ++i)
      {
        if (f.TextureAt(i, j) != value)
        {
          return false;
        }
      }
    }
    return true;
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
          // Streamlines serving this tile read the texture only within `margin` (+ the
          // bilinear neighbour) of it. If it is constant there, so is the LIC: fill the
          // tile without tracing (blank paper, flat regions). Periodic windows wrap, so
          // only Stop boundaries take the shortcut.
          float constant = 0.f;
          if (Bound == LICBoundary::Stop &&
            ConstantTexture(f, x0 - static_cast<int>(margin) - 2, x1 + static_cast<int>(margin) + 2,
              y0 - static_cast<int>(margin) - 2, y1 + static_cast<int>(margin) + 2, constant))
          {
            const int rx0 = std::max(x0, region.X0), rx1 = std::min(x1, region.X1);
            const int ry0 = std::max(y0, region.Y0), ry1 = std::min(y1, region.Y1);
            for (int j = ry0; j < ry1; ++j)
            {
              std::fill(out + static_cast<std::int64_t>(j) * win.Width + rx0,
                out + static_cast<std::int64_t>(j) * win.Width + std::max(rx0, rx1), constant);
            }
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
              tex[c] = f.TextureAt(i, j);
              int reach[2] = { 0, 0 };
              bool stopped[2] = { true, true };
              float sx, sy;
              if (f.Seed(i, j, sx, sy))
              {
                for (int side = 0; side < 2; ++side)
                {
                  const int sign = side == 0 ? 1 : -1;
                  float x = px[c], y = py[c], rx = sign * sx, ry = sign * sy;
                  Cell cell = f.Locate(x, y);
                  int traced = 0;
                  bool physical = false;
                  for (int k = 1; k <= maxSamples; ++k)
                  {
                    if (!f.template Advance<Integrator>(
                          x, y, cell, static_cast<float>(sign), rx, ry))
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
                    tex[s] = f.Texture(cell);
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
              // Samples whose full kernel was traced (or cut by a real stop) serve the
              // pixel they fall in; each pixel keeps the sample nearest its centre.
              auto boxValue = [&](int s)
              {
                const int a = std::max(first, s - L), b = std::min(last, s + L) + 1;
                const int nv = count[b] - count[a];
                return nv > 0 ? static_cast<float>((prefix[b] - prefix[a]) / nv) : 0.f;
              };
              auto serve = [&](int s)
              {
                const float x = px[s], y = py[s];
                const int gi = FastFloor(x + 0.5f), gj = FastFloor(y + 0.5f);
                int qi = gi - f.OX;
                int qj = gj - f.OY;
                if (Bound == LICBoundary::Periodic)
                {
                  qi = Wrap(qi, f.W);
                  qj = Wrap(qj, f.H);
                }
                if (qi < x0 || qi >= x1 || qj < y0 || qj >= y1)
                {
                  return;
                }
                const int q = (qj - y0) * tw + (qi - x0);
                const float ex = x - static_cast<float>(gi), ey = y - static_cast<float>(gj);
                const float d = ex * ex + ey * ey;
                if (d < bestDistance[q])
                {
                  bestDistance[q] = d;
                  best[q] = boxValue(s);
                }
              };
              const int lo = stopped[1] ? first : first + L;
              const int hi = stopped[0] ? last : last - L;
              for (int s = lo; s <= hi; ++s)
              {
                serve(s);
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
  const bool periodic = p.Boundary == LICBoundary::Periodic;
  std::vector<float> paddedVectors, paddedTexture;
  PadWindow(vectors, win.Width, win.Height, 2, periodic, paddedVectors);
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
    PadWindow(src, win.Width, win.Height, 1, periodic, paddedTexture);
    if (!Dispatch(win, paddedVectors.data(), paddedTexture.data(), p, w, reuse,
          lastPass ? region : all, dst, static_cast<double>(it) / iterations, 1.0 / iterations,
          progress))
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
