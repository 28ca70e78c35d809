// SPDX-License-Identifier: BSD-3-Clause
#include "ColorPencil.h"

#include "MultiResolution.h"
#include "Noise.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace accentpencil
{
namespace core
{

namespace
{
/// No pencil reflects less at full pressure (a deep black pencil on white paper is about
/// 3 %); it keeps the absorbances finite.
constexpr float MinReflectance = 0.02f;
/// The photo's colours are matched through a table of 32^3 cells of the blurred photo.
constexpr int CellLevels = 32;
/// The pixel's pencils are chosen among the pairs and triples of its best single pencils.
constexpr int Shortlist = 6;
/// A pencil more must gain this much (CIELAB ΔE) to be used: fewer, purer layers.
constexpr float ExtraPencilCost = 2.0f;
/// A pencil far from the colour it helps to build costs this much per ΔE at full
/// pressure: an artist reaches for the nearby colours, and the choice is stable.
constexpr float FarPencilCost = 0.05f;
/// A photo's box: the weight of lightness against hue and chroma in its clusters, and the
/// pressure at which a pencil gives its cluster's mean colour.
constexpr float LightnessWeight = 0.3f;
constexpr float CentrePressure = 0.8f;

inline float Clamp01(float v)
{
  return std::min(1.f, std::max(0.f, v));
}

/// Down and up the pyramid (cv::pyrDown, cv::pyrUp): a blur of about 2 pixels at a
/// third of the cost of a Gaussian blur that wide.
cv::Mat BlurredByTwoPixels(const cv::Mat& image)
{
  cv::Mat blurred;
  cv::pyrDown(image, blurred);
  cv::pyrUp(blurred, blurred, image.size());
  return blurred;
}

/// A function on [lo, hi] tabulated at 4096 points and interpolated linearly: the
/// per-pixel transfer curves (their error is far below an 8-bit step).
class Table
{
public:
  template <typename F>
  Table(float lo, float hi, F f)
    : Lo(lo)
    , Scale((Size - 1) / (hi - lo))
  {
    for (int k = 0; k < Size; ++k)
    {
      this->Values[k] = f(lo + (hi - lo) * k / (Size - 1));
    }
    this->Values[Size] = this->Values[Size - 1];
  }
  float operator()(float v) const
  {
    const float x =
      std::min(static_cast<float>(Size - 1), std::max(0.f, (v - this->Lo) * this->Scale));
    const int k = static_cast<int>(x);
    return this->Values[k] + (x - k) * (this->Values[k + 1] - this->Values[k]);
  }

private:
  static constexpr int Size = 4096;
  float Lo, Scale;
  std::array<float, Size + 1> Values;
};

const Table& DecodeTable()
{
  static const Table table(0.f, 1.f, SRGBToLinear);
  return table;
}
const Table& EncodeTable()
{
  static const Table table(0.f, 1.f, LinearToSRGB);
  return table;
}
/// e^-a for an absorbance a: beyond 16 the layers are black to a millionth.
const Table& TransmittanceTable()
{
  static const Table table(0.f, 16.f, [](float a) { return std::exp(-a); });
  return table;
}

const Table& AbsorbanceTable()
{
  static const Table table(MinReflectance, 1.f, [](float v) { return -std::log(v); });
  return table;
}

cv::Vec3f LinearToLab(const cv::Vec3f& c)
{
  // sRGB primaries, D65 white.
  const float X = (0.4124564f * c[0] + 0.3575761f * c[1] + 0.1804375f * c[2]) / 0.95047f;
  const float Y = 0.2126729f * c[0] + 0.7151522f * c[1] + 0.0721750f * c[2];
  const float Z = (0.0193339f * c[0] + 0.1191920f * c[1] + 0.9503041f * c[2]) / 1.08883f;
  auto f = [](float t)
  {
    constexpr float d = 6.f / 29.f;
    return t > d * d * d ? std::cbrt(t) : t / (3.f * d * d) + 4.f / 29.f;
  };
  const float fx = f(X), fy = f(Y), fz = f(Z);
  return { 116.f * fy - 16.f, 500.f * (fx - fy), 200.f * (fy - fz) };
}

cv::Vec3f LabToLinear(const cv::Vec3f& lab)
{
  const float fy = (lab[0] + 16.f) / 116.f, fx = fy + lab[1] / 500.f, fz = fy - lab[2] / 200.f;
  auto inverse = [](float f)
  {
    constexpr float d = 6.f / 29.f;
    return f > d ? f * f * f : 3.f * d * d * (f - 4.f / 29.f);
  };
  const float X = 0.95047f * inverse(fx), Y = inverse(fy), Z = 1.08883f * inverse(fz);
  return { Clamp01(3.2404542f * X - 1.5371385f * Y - 0.4985314f * Z),
    Clamp01(-0.9692660f * X + 1.8760108f * Y + 0.0415560f * Z),
    Clamp01(0.0556434f * X - 0.2040259f * Y + 1.0572252f * Z) };
}

cv::Vec3f LinearOf(const cv::Vec3f& srgb)
{
  return { SRGBToLinear(srgb[0]), SRGBToLinear(srgb[1]), SRGBToLinear(srgb[2]) };
}

/// Absorbance (-ln reflectance) of a linear colour: what a transparent layer adds.
cv::Vec3f AbsorbanceOf(const cv::Vec3f& linear)
{
  cv::Vec3f a;
  for (int c = 0; c < 3; ++c)
  {
    a[c] = -std::log(std::max(linear[c], MinReflectance));
  }
  return a;
}

inline float Dot(const cv::Vec3f& a, const cv::Vec3f& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// The unconstrained least-squares pressures x of sum_k x_k A_k against `target` (m <= 3,
/// normal equations by Cramer's rule); false if the layers are (nearly) dependent.
bool SolveNormalEquations(const cv::Vec3f* const A[], int m, const cv::Vec3f& target, float* x)
{
  float G[3][3], g[3];
  for (int i = 0; i < m; ++i)
  {
    g[i] = Dot(*A[i], target);
    for (int j = 0; j < m; ++j)
    {
      G[i][j] = Dot(*A[i], *A[j]);
    }
  }
  if (m == 1)
  {
    x[0] = g[0] / G[0][0];
    return G[0][0] > 1e-12f;
  }
  if (m == 2)
  {
    const float det = G[0][0] * G[1][1] - G[0][1] * G[1][0];
    x[0] = (g[0] * G[1][1] - G[0][1] * g[1]) / det;
    x[1] = (G[0][0] * g[1] - g[0] * G[1][0]) / det;
    return std::abs(det) > 1e-9f;
  }
  auto det3 = [](const float M[3][3])
  {
    return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
      M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
      M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  };
  const float det = det3(G);
  if (std::abs(det) <= 1e-9f)
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    float M[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        M[i][j] = j == c ? g[i] : G[i][j];
      }
    }
    x[c] = det3(M) / det;
  }
  return true;
}

/// The pressures c in [0, 1]^m (m <= 3) whose layers' absorbance sum_k c_k A_k comes
/// nearest to `target` in least squares; returns the squared residual. The problem is
/// convex: the unconstrained minimum is the answer when it is inside the box, otherwise
/// the answer lies on a face (one pressure at 0 or 1), each solved the same way.
float FitPressures(const cv::Vec3f* const A[], int m, const cv::Vec3f& target, float* c)
{
  if (m == 0)
  {
    return Dot(target, target);
  }
  float x[MaxPencilsPerPixel];
  if (SolveNormalEquations(A, m, target, x) &&
    std::all_of(x, x + m, [](float v) { return v >= 0.f && v <= 1.f; }))
  {
    cv::Vec3f residual = -target;
    for (int k = 0; k < m; ++k)
    {
      c[k] = x[k];
      residual += x[k] * *A[k];
    }
    return Dot(residual, residual);
  }
  float best = std::numeric_limits<float>::max();
  for (int k = 0; k < m; ++k)
  {
    const cv::Vec3f* rest[MaxPencilsPerPixel];
    int index[MaxPencilsPerPixel], n = 0;
    for (int l = 0; l < m; ++l)
    {
      if (l != k)
      {
        index[n] = l;
        rest[n++] = A[l];
      }
    }
    for (float bound : { 0.f, 1.f })
    {
      float sub[MaxPencilsPerPixel];
      const float r = FitPressures(rest, n, target - bound * *A[k], sub);
      if (r < best)
      {
        best = r;
        c[k] = bound;
        for (int i = 0; i < n; ++i)
        {
          c[index[i]] = sub[i];
        }
      }
    }
  }
  return best;
}

/// The pencils of one table cell: indices (NoPencil beyond the count), lighter first, and
/// the inverse of their layers' Gram matrix, for the pixels' unconstrained pressures.
struct CellChoice
{
  std::array<unsigned char, MaxPencilsPerPixel> Ids;
  int Count = 0;
  float Inverse[MaxPencilsPerPixel][MaxPencilsPerPixel] = {};
  bool Invertible = false;
};

struct BoxOptics
{
  std::vector<cv::Vec3f> Absorbance;
  std::vector<float> Lightness; ///< L* at full pressure, for the layer order
  std::vector<cv::Vec3f> Lab;   ///< at full pressure
};

BoxOptics OpticsOf(const PencilBox& box)
{
  BoxOptics o;
  for (const Pencil& pencil : box)
  {
    const cv::Vec3f linear = LinearOf(pencil.Color);
    o.Absorbance.push_back(AbsorbanceOf(linear));
    o.Lab.push_back(LinearToLab(linear));
    o.Lightness.push_back(o.Lab.back()[0]);
  }
  return o;
}

/// CIELAB difference between a target and the layers `ids` at their best pressures.
float LayersError(const BoxOptics& o, const int* ids, int m, const cv::Vec3f& targetAbsorbance,
  const cv::Vec3f& targetLab)
{
  const cv::Vec3f* A[MaxPencilsPerPixel];
  for (int k = 0; k < m; ++k)
  {
    A[k] = &o.Absorbance[ids[k]];
  }
  float pressure[MaxPencilsPerPixel];
  FitPressures(A, m, targetAbsorbance, pressure);
  cv::Vec3f absorbance(0.f, 0.f, 0.f);
  for (int k = 0; k < m; ++k)
  {
    absorbance += pressure[k] * *A[k];
  }
  const cv::Vec3f linear(
    std::exp(-absorbance[0]), std::exp(-absorbance[1]), std::exp(-absorbance[2]));
  float far = 0.f;
  for (int k = 0; k < m; ++k)
  {
    far += pressure[k] * static_cast<float>(cv::norm(o.Lab[ids[k]] - targetLab));
  }
  return static_cast<float>(cv::norm(LinearToLab(linear) - targetLab)) +
    ExtraPencilCost * static_cast<float>(m - 1) + FarPencilCost * far;
}

CellChoice ChooseCellPencils(const BoxOptics& o, int maxPencils, const cv::Vec3f& srgb)
{
  const cv::Vec3f linear = LinearOf(srgb);
  const cv::Vec3f absorbance = AbsorbanceOf(linear), lab = LinearToLab(linear);
  const int n = static_cast<int>(o.Absorbance.size());
  std::vector<std::pair<float, int>> singles(n);
  for (int k = 0; k < n; ++k)
  {
    singles[k] = { LayersError(o, &k, 1, absorbance, lab), k };
  }
  const int shortlist = std::min(Shortlist, n);
  std::partial_sort(singles.begin(), singles.begin() + shortlist, singles.end());
  float bestError = singles[0].first;
  int best[MaxPencilsPerPixel] = { singles[0].second, 0, 0 }, bestCount = 1;
  for (int a = 0; a < shortlist && maxPencils >= 2; ++a)
  {
    for (int b = a + 1; b < shortlist; ++b)
    {
      int ids[3] = { singles[a].second, singles[b].second, 0 };
      const float e2 = LayersError(o, ids, 2, absorbance, lab);
      if (e2 < bestError)
      {
        bestError = e2;
        std::copy(ids, ids + 2, best);
        bestCount = 2;
      }
      for (int c = b + 1; c < shortlist && maxPencils >= 3; ++c)
      {
        ids[2] = singles[c].second;
        const float e3 = LayersError(o, ids, 3, absorbance, lab);
        if (e3 < bestError)
        {
          bestError = e3;
          std::copy(ids, ids + 3, best);
          bestCount = 3;
        }
      }
    }
  }
  // Lighter pencils first: the layer order stays the same wherever a pair is used.
  std::sort(best, best + bestCount,
    [&](int x, int y)
    { return o.Lightness[x] != o.Lightness[y] ? o.Lightness[x] > o.Lightness[y] : x < y; });
  CellChoice choice;
  choice.Ids.fill(NoPencil);
  choice.Count = bestCount;
  cv::Matx33d G = cv::Matx33d::eye();
  for (int k = 0; k < bestCount; ++k)
  {
    choice.Ids[k] = static_cast<unsigned char>(best[k]);
    for (int l = 0; l < bestCount; ++l)
    {
      G(k, l) = Dot(o.Absorbance[best[k]], o.Absorbance[best[l]]);
    }
  }
  choice.Invertible = cv::determinant(G) > 1e-9;
  const cv::Matx33d inverse = choice.Invertible ? G.inv() : cv::Matx33d::eye();
  for (int k = 0; k < bestCount; ++k)
  {
    for (int l = 0; l < bestCount; ++l)
    {
      choice.Inverse[k][l] = static_cast<float>(inverse(k, l));
    }
  }
  return choice;
}

/// The cell of a linear colour: its sRGB levels from one table look-up per channel.
class CellTable
{
public:
  CellTable()
  {
    for (int k = 0; k <= Size; ++k)
    {
      this->Level[k] = static_cast<std::uint8_t>(std::min(
        CellLevels - 1, static_cast<int>(LinearToSRGB(static_cast<float>(k) / Size) * CellLevels)));
    }
  }
  int operator()(const cv::Vec3f& linear) const
  {
    auto q = [this](float v) { return this->Level[static_cast<int>(Clamp01(v) * Size + 0.5f)]; };
    return (q(linear[0]) * CellLevels + q(linear[1])) * CellLevels + q(linear[2]);
  }

private:
  static constexpr int Size = 4096;
  std::array<std::uint8_t, Size + 1> Level;
};

cv::Vec3f CellCentre(int cell)
{
  const int b = cell % CellLevels, g = (cell / CellLevels) % CellLevels,
            r = cell / (CellLevels * CellLevels);
  return cv::Vec3f(r + 0.5f, g + 0.5f, b + 0.5f) / static_cast<float>(CellLevels);
}

/// The photo in linear light with its saturation scaled by PeripherySaturation +
/// (1 - it) DM about its luminance, so the focus keeps its colours and the periphery
/// fades towards grey of the same lightness.
cv::Mat DesaturatedByDrawMap(const cv::Mat& photo, const cv::Mat& drawMap, double periphery)
{
  const float floor = static_cast<float>(std::min(1.0, std::max(0.0, periphery)));
  const Table& decode = DecodeTable();
  cv::Mat linear(photo.size(), CV_32FC3);
  cv::parallel_for_(cv::Range(0, photo.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const auto* in = photo.ptr<cv::Vec3f>(j);
        auto* out = linear.ptr<cv::Vec3f>(j);
        const float* dm = drawMap.ptr<float>(j);
        for (int i = 0; i < photo.cols; ++i)
        {
          const cv::Vec3f c(decode(in[i][0]), decode(in[i][1]), decode(in[i][2]));
          const float Y = 0.2126729f * c[0] + 0.7151522f * c[1] + 0.0721750f * c[2];
          const float s = floor + (1.f - floor) * Clamp01(dm[i]);
          for (int k = 0; k < 3; ++k)
          {
            out[i][k] = Clamp01(Y + s * (c[k] - Y));
          }
        }
      }
    });
  return linear;
}

/// `text` with every control character as '?' (a binary or hostile file must not put
/// control codes on the user's terminal or in a name ParaView shows); UTF-8 stays.
std::string Printable(std::string text)
{
  for (char& c : text)
  {
    const auto u = static_cast<unsigned char>(c);
    c = u < 0x20 || u == 0x7f ? '?' : c;
  }
  return text;
}

/// At most 60 characters of a line, quoted, for a message.
std::string Quoted(const std::string& line)
{
  return "\"" + Printable(line.substr(0, 60)) + "\"";
}

std::string Trim(const std::string& s)
{
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos)
  {
    return std::string();
  }
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}
} // namespace

float SRGBToLinear(float v)
{
  v = Clamp01(v);
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float LinearToSRGB(float v)
{
  v = Clamp01(v);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
}

cv::Vec3f SRGBToLab(const cv::Vec3f& srgb)
{
  return LinearToLab(LinearOf(srgb));
}

PencilBox BuiltInPencilBox(int count)
{
  // Our own choice of the colours of a student box, light to dark within each family.
  static const std::vector<std::pair<const char*, unsigned>> box24 = { { "lemon yellow", 0xF5E130 },
    { "orange", 0xF08A24 }, { "vermilion", 0xD9362B }, { "crimson", 0xB0203F },
    { "pink", 0xE98AAE }, { "violet", 0x7A4A9E }, { "ultramarine", 0x2F4FA8 },
    { "sky blue", 0x4FA6DE }, { "leaf green", 0x3C9A48 }, { "yellow green", 0x9CC43E },
    { "brown", 0x7A4A2A }, { "black", 0x2A2624 }, { "ochre", 0xC8962E }, { "peach", 0xF2B894 },
    { "rose", 0xD45B7A }, { "magenta", 0xB8357E }, { "lavender", 0xA68FCB },
    { "prussian blue", 0x1F3A5A }, { "turquoise", 0x2FA3A0 }, { "dark green", 0x1F5C3A },
    { "olive", 0x7A7A2E }, { "burnt sienna", 0xA0522D }, { "warm grey", 0x8A8580 },
    { "sepia", 0x4A3426 } };
  if (count != 12 && count != 24)
  {
    return PencilBox();
  }
  PencilBox box;
  for (int k = 0; k < count; ++k)
  {
    const unsigned rgb = box24[k].second;
    box.push_back({ box24[k].first,
      cv::Vec3f(((rgb >> 16) & 255) / 255.f, ((rgb >> 8) & 255) / 255.f, (rgb & 255) / 255.f) });
  }
  return box;
}

PencilBox PhotoPencilBox(const cv::Mat& photo, int count, std::uint64_t seed, const cv::Mat& weight)
{
  CV_Assert(photo.type() == CV_32FC3 &&
    (weight.empty() || (weight.type() == CV_32FC1 && weight.size() == photo.size())));
  count = std::min(MaxPencilBoxSize, std::max(1, count));
  // About 2^13 pixels, each sampled 1 + 3 w times (w the weight in [0, 1]): the focus's
  // colours get their pencils even where they cover little of the photo. Lightness counts
  // LightnessWeight as much as hue and chroma: a pencil's pressure gives it every lighter
  // shade, so the clusters go to the hues (a cat's olive eyes in its brown fur).
  cv::Mat small = photo, smallWeight = weight;
  const double scale =
    std::sqrt(8192.0 / std::max<double>(1.0, static_cast<double>(photo.total())));
  if (scale < 1.0)
  {
    const cv::Size size(
      std::max(1, cvRound(photo.cols * scale)), std::max(1, cvRound(photo.rows * scale)));
    cv::resize(photo, small, size, 0, 0, cv::INTER_AREA);
    if (!weight.empty())
    {
      cv::resize(weight, smallWeight, size, 0, 0, cv::INTER_AREA);
    }
  }
  std::vector<cv::Vec3f> lab;
  lab.reserve(4 * small.total());
  for (int j = 0; j < small.rows; ++j)
  {
    for (int i = 0; i < small.cols; ++i)
    {
      const float w = smallWeight.empty() ? 0.f : Clamp01(smallWeight.at<float>(j, i));
      const cv::Vec3f c = SRGBToLab(small.at<cv::Vec3f>(j, i));
      lab.insert(lab.end(), 1 + static_cast<int>(3.f * w + 0.5f),
        cv::Vec3f(LightnessWeight * c[0], c[1], c[2]));
    }
  }
  cv::Mat samples = cv::Mat(lab).reshape(1, static_cast<int>(lab.size()));
  count = std::min(count, samples.rows);
  cv::Mat labels, centres;
  cv::RNG& rng = cv::theRNG();
  const cv::RNG saved = rng;
  rng = cv::RNG(seed * 0x9E3779B97F4A7C15ull + 0x6b6d65616e73ull);
  cv::kmeans(samples, count, labels,
    cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 20, 0.1), 2,
    cv::KMEANS_PP_CENTERS, centres);
  rng = saved;
  PencilBox box;
  for (int k = 0; k < count; ++k)
  {
    // Deepened: a pencil at pressure CentrePressure gives the centre.
    const float* c = centres.ptr<float>(k);
    const cv::Vec3f absorbance =
      AbsorbanceOf(LabToLinear(cv::Vec3f(c[0] / LightnessWeight, c[1], c[2])));
    cv::Vec3f srgb;
    for (int c = 0; c < 3; ++c)
    {
      srgb[c] = LinearToSRGB(std::exp(-absorbance[c] / CentrePressure));
    }
    // To 8 bits a channel, as every other box: the box a drawing reports (PencilBox) is
    // then exactly the one it drew with.
    for (int c = 0; c < 3; ++c)
    {
      srgb[c] = std::round(srgb[c] * 255.f) / 255.f;
    }
    box.push_back({ "photo " + std::to_string(k + 1), srgb });
  }
  std::stable_sort(box.begin(), box.end(),
    [](const Pencil& a, const Pencil& b) { return SRGBToLab(a.Color)[0] > SRGBToLab(b.Color)[0]; });
  for (int k = 0; k < count; ++k)
  {
    box[k].Name = "photo " + std::to_string(k + 1);
  }
  return box;
}

PencilBox ParsePencilBox(const std::string& text, std::string& error)
{
  PencilBox box;
  std::istringstream lines(text);
  std::string raw;
  int number = 0;
  auto fail = [&](const std::string& why)
  {
    error = "line " + std::to_string(number) + ": " + why;
    return PencilBox();
  };
  while (std::getline(lines, raw))
  {
    ++number;
    const std::string line = Trim(raw);
    if (line.empty() || line == "GIMP Palette" || line.rfind("Name:", 0) == 0 ||
      line.rfind("Columns:", 0) == 0)
    {
      continue;
    }
    cv::Vec3f color;
    std::string name;
    if (line[0] == '#')
    {
      const bool hex = line.size() >= 7 &&
        std::all_of(line.begin() + 1, line.begin() + 7,
          [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }) &&
        (line.size() == 7 || std::isspace(static_cast<unsigned char>(line[7])));
      if (!hex)
      {
        continue; // a comment
      }
      const unsigned long rgb = std::stoul(line.substr(1, 6), nullptr, 16);
      color =
        cv::Vec3f(((rgb >> 16) & 255) / 255.f, ((rgb >> 8) & 255) / 255.f, (rgb & 255) / 255.f);
      name = Trim(line.substr(7));
    }
    else
    {
      std::istringstream fields(line);
      long r = -1, g = -1, b = -1;
      if (!(fields >> r >> g >> b))
      {
        return fail(
          "not a colour (\"R G B [name]\" in 0..255, or \"#RRGGBB [name]\"): " + Quoted(line));
      }
      const int next = fields.peek();
      if (next != EOF && !std::isspace(next))
      {
        return fail("not a colour: " + Quoted(line));
      }
      if (r < 0 || r > 255 || g < 0 || g > 255 || b < 0 || b > 255)
      {
        return fail("a component is outside 0..255");
      }
      color = cv::Vec3f(r / 255.f, g / 255.f, b / 255.f);
      std::getline(fields, name);
      name = Trim(name);
    }
    if (static_cast<int>(box.size()) == MaxPencilBoxSize)
    {
      return fail("more than " + std::to_string(MaxPencilBoxSize) + " pencils");
    }
    box.push_back(
      { name.empty() ? "pencil " + std::to_string(box.size() + 1) : Printable(name.substr(0, 80)),
        color });
  }
  if (box.empty())
  {
    error = "no colours in it";
  }
  return box;
}

PencilBox ChoosePencilBox(const ColorParameters& p, const cv::Mat& photo, const cv::Mat& weight,
  std::uint64_t seed, std::string& error)
{
  switch (p.Box)
  {
    case PencilBoxKind::Box12:
      return BuiltInPencilBox(12);
    case PencilBoxKind::Box24:
      return BuiltInPencilBox(24);
    case PencilBoxKind::FromPhoto:
      return PhotoPencilBox(photo, p.PhotoPencilCount, seed, weight);
    case PencilBoxKind::FromFile:
      if (p.Custom.empty() || static_cast<int>(p.Custom.size()) > MaxPencilBoxSize)
      {
        error = p.Custom.empty() ? "the pencil box from a file has no pencils"
                                 : "the pencil box from a file has more than 64 pencils";
        return PencilBox();
      }
      return p.Custom;
  }
  error = "unknown pencil box";
  return PencilBox();
}

PencilLayers DecomposeIntoPencils(
  const cv::Mat& photo, const cv::Mat& drawMap, const PencilBox& box, const ColorParameters& p)
{
  CV_Assert(photo.type() == CV_32FC3 && drawMap.type() == CV_32FC1 &&
    photo.size() == drawMap.size() && !box.empty() &&
    static_cast<int>(box.size()) <= MaxPencilBoxSize);
  const int m = std::min(MaxPencilsPerPixel, std::max(1, p.PencilsPerPixel));
  const BoxOptics optics = OpticsOf(box);
  const cv::Mat target = DesaturatedByDrawMap(photo, drawMap, p.PeripherySaturation);

  // The pencils of a region come from the blurred photo, through a table of the cells it
  // uses: neighbours keep their pencils (a change of pencils follows the contours of the
  // blurred colours, not the pixels' noise), and each colour is solved once.
  cv::Mat blurred = BlurredByTwoPixels(target);
  cv::Mat cells(blurred.size(), CV_16U);
  static const CellTable cellOf;
  cv::parallel_for_(cv::Range(0, blurred.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const auto* b = blurred.ptr<cv::Vec3f>(j);
        auto* c = cells.ptr<std::uint16_t>(j);
        for (int i = 0; i < blurred.cols; ++i)
        {
          c[i] = static_cast<std::uint16_t>(cellOf(b[i]));
        }
      }
    });
  blurred.release();
  std::vector<unsigned char> used(CellLevels * CellLevels * CellLevels, 0);
  for (int j = 0; j < cells.rows; ++j)
  {
    const auto* c = cells.ptr<std::uint16_t>(j);
    for (int i = 0; i < cells.cols; ++i)
    {
      used[c[i]] = 1;
    }
  }
  std::vector<int> list;
  for (int cell = 0; cell < static_cast<int>(used.size()); ++cell)
  {
    if (used[cell])
    {
      list.push_back(cell);
    }
  }
  std::vector<CellChoice> table(used.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(list.size())),
    [&](const cv::Range& r)
    {
      for (int k = r.start; k < r.end; ++k)
      {
        table[list[k]] = ChooseCellPencils(optics, m, CellCentre(list[k]));
      }
    });

  const Table& absorb = AbsorbanceTable();
  PencilLayers layers;
  for (int k = 0; k < m; ++k)
  {
    layers.Pencil.emplace_back(target.size(), CV_8U, cv::Scalar(NoPencil));
    layers.Amount.emplace_back(target.size(), CV_32F, cv::Scalar(0));
  }
  cv::parallel_for_(cv::Range(0, target.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const auto* t = target.ptr<cv::Vec3f>(j);
        const auto* c = cells.ptr<std::uint16_t>(j);
        unsigned char* pencilOut[MaxPencilsPerPixel];
        float* amountOut[MaxPencilsPerPixel];
        for (int k = 0; k < m; ++k)
        {
          pencilOut[k] = layers.Pencil[k].ptr<unsigned char>(j);
          amountOut[k] = layers.Amount[k].ptr<float>(j);
        }
        for (int i = 0; i < target.cols; ++i)
        {
          const CellChoice& choice = table[c[i]];
          const int count = choice.Count;
          const cv::Vec3f* A[MaxPencilsPerPixel];
          for (int k = 0; k < count; ++k)
          {
            A[k] = &optics.Absorbance[choice.Ids[k]];
          }
          const cv::Vec3f absorbance(absorb(t[i][0]), absorb(t[i][1]), absorb(t[i][2]));
          // Most pixels' best pressures are inside [0, 1]: the cell's inverse gives them.
          float pressure[MaxPencilsPerPixel] = { 0.f, 0.f, 0.f };
          float g[MaxPencilsPerPixel];
          bool inside = choice.Invertible;
          for (int k = 0; k < count; ++k)
          {
            g[k] = Dot(*A[k], absorbance);
          }
          for (int k = 0; k < count && inside; ++k)
          {
            float x = 0.f;
            for (int l = 0; l < count; ++l)
            {
              x += choice.Inverse[k][l] * g[l];
            }
            pressure[k] = x;
            inside = x >= 0.f && x <= 1.f;
          }
          if (!inside)
          {
            FitPressures(A, count, absorbance, pressure);
          }
          for (int k = 0; k < count; ++k)
          {
            pencilOut[k][i] = choice.Ids[k];
            amountOut[k][i] = pressure[k];
          }
        }
      }
    });
  return layers;
}

cv::Mat PressureDetail(const cv::Mat& pressure, const cv::Mat& drawMap)
{
  CV_Assert(
    pressure.type() == CV_32FC1 && drawMap.type() == CV_32FC1 && pressure.size() == drawMap.size());
  const cv::Mat local = BlurredByTwoPixels(pressure);
  cv::Mat gain(pressure.size(), CV_32F);
  cv::parallel_for_(cv::Range(0, gain.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        const float* p = pressure.ptr<float>(j);
        const float* l = local.ptr<float>(j);
        const float* dm = drawMap.ptr<float>(j);
        float* g = gain.ptr<float>(j);
        for (int i = 0; i < gain.cols; ++i)
        {
          const float own = std::min(4.f, p[i] / std::max(l[i], 0.02f));
          g[i] = 1.f + Clamp01(dm[i]) * (own - 1.f);
        }
      }
    });
  return gain;
}

void ApplyPressureDetail(cv::Mat& strokes, const cv::Mat& detail)
{
  CV_Assert(
    strokes.type() == CV_32FC1 && detail.type() == CV_32FC1 && strokes.size() == detail.size());
  cv::parallel_for_(cv::Range(0, strokes.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        float* s = strokes.ptr<float>(j);
        const float* g = detail.ptr<float>(j);
        for (int i = 0; i < strokes.cols; ++i)
        {
          s[i] = 1.f - std::min(1.f, (1.f - Clamp01(s[i])) * g[i]);
        }
      }
    });
}

std::vector<cv::Mat> ColorPencilStrokes(PencilLayers& layers, cv::Mat field, const cv::Mat& drawMap,
  const StrokeParameters& p, bool releasePressures, const LICProgress& progress)
{
  const int count = static_cast<int>(layers.Amount.size());
  MultiResolutionParameters flat; // the pressures as they are: the colours stay true
  flat.Depth = p.Depth;
  flat.ContrastTop = flat.ContrastBottom = 1.0;
  std::vector<std::vector<cv::Mat>> pressures;
  std::vector<std::uint64_t> seeds;
  std::vector<cv::Mat> details;
  for (int k = 0; k < count; ++k)
  {
    pressures.push_back(MultiContrastPyramid(1.0 - layers.Amount[k], flat));
    details.push_back(PressureDetail(layers.Amount[k], drawMap));
    if (releasePressures)
    {
      layers.Amount[k].release();
    }
    seeds.push_back(HashMix64(p.Seed ^ (0x636f6c6f72ull + static_cast<std::uint64_t>(k))));
  }
  // All layers along the same streamlines, traced once.
  static_assert(MaxPencilsPerPixel <= LICMaxTextures, "one LIC takes every layer");
  std::vector<cv::Mat> strokes =
    PencilStrokes(std::move(pressures), seeds, std::move(field), drawMap, p, progress);
  for (size_t k = 0; k < strokes.size(); ++k)
  {
    ApplyPressureDetail(strokes[k], details[k]);
  }
  return strokes;
}

cv::Mat ColorPencilComposite(const std::vector<cv::Mat>& strokes, const PencilLayers& layers,
  const PencilBox& box, const cv::Mat& edges, const cv::Mat& paper, double paperStrength)
{
  CV_Assert(!box.empty() && strokes.size() == layers.Pencil.size() &&
    layers.Pencil.size() == layers.Amount.size() && !edges.empty());
  const BoxOptics optics = OpticsOf(box);
  // The outline pencil: the box's darkest.
  const int darkest = static_cast<int>(
    std::min_element(optics.Lightness.begin(), optics.Lightness.end()) - optics.Lightness.begin());
  const cv::Vec3f outline = LinearOf(box[darkest].Color);
  const float strength = static_cast<float>(std::min(1.0, std::max(0.0, paperStrength)));
  const bool grain = !paper.empty() && strength > 0.f;
  const int m = static_cast<int>(strokes.size());
  const Table& encode = EncodeTable();
  const Table& transmittance = TransmittanceTable();
  const cv::Vec3f* absorbances = optics.Absorbance.data();
  cv::Mat out(edges.size(), CV_32FC3);
  cv::parallel_for_(cv::Range(0, out.rows),
    [&](const cv::Range& rows)
    {
      for (int j = rows.start; j < rows.end; ++j)
      {
        auto* o = out.ptr<cv::Vec3f>(j);
        const float* e = edges.ptr<float>(j);
        const float* g = grain ? paper.ptr<float>(j) : nullptr;
        const unsigned char* id[MaxPencilsPerPixel];
        const float* stroke[MaxPencilsPerPixel];
        for (int k = 0; k < m; ++k)
        {
          id[k] = layers.Pencil[k].ptr<unsigned char>(j);
          stroke[k] = strokes[k].ptr<float>(j);
        }
        for (int i = 0; i < out.cols; ++i)
        {
          cv::Vec3f absorbance(0.f, 0.f, 0.f);
          for (int k = 0; k < m; ++k)
          {
            if (id[k][i] != NoPencil)
            {
              absorbance += (1.f - Clamp01(stroke[k][i])) * absorbances[id[k][i]];
            }
          }
          const float line = 1.f - Clamp01(e[i]);
          const float tone = grain ? 1.f - strength * (1.f - Clamp01(g[i])) : 1.f;
          for (int c = 0; c < 3; ++c)
          {
            const float linear =
              transmittance(absorbance[c]) * (1.f - line + line * outline[c]) * tone;
            o[i][c] = encode(linear);
          }
        }
      }
    });
  return out;
}

} // namespace core
} // namespace accentpencil
