// SPDX-License-Identifier: BSD-3-Clause
#include "Pyramid.h"

#include "TargetClones.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <mutex>

namespace accentpencil
{
namespace core
{

cv::Size LayerSize(const cv::Size& full, int depth, int n)
{
  cv::Size size = full;
  for (int k = n; k < depth; ++k)
  {
    size = cv::Size(std::max(1, (size.width + 1) / 2), std::max(1, (size.height + 1) / 2));
  }
  return size;
}

namespace
{

/// Where cv::resize (INTER_LINEAR) reads output coordinate d of `dst` pixels from a
/// source of `src` pixels: the left sample and the right one's weight.
struct LinearTap
{
  int Index;
  float Weight;
};

std::vector<LinearTap> LinearTaps(int src, int dst)
{
  std::vector<LinearTap> taps(dst);
  const double scale = static_cast<double>(src) / dst;
  for (int d = 0; d < dst; ++d)
  {
    const double f = (d + 0.5) * scale - 0.5;
    int i = static_cast<int>(std::floor(f));
    float w = static_cast<float>(f - i);
    if (i < 0)
    {
      i = 0;
      w = 0.f;
    }
    if (i >= src - 1)
    {
      i = src - 1;
      w = 0.f;
    }
    taps[d] = { i, w };
  }
  return taps;
}

/// The blend's rule for one Draw Map value: layers lo (weight 1 - a) and lo + 1 (a); a
/// NaN counts as 0 (the lowest layer, not an index out of range). Written with plain
/// values and conditional expressions (no std::min or std::max, which return
/// references), so that loops calling it vectorise (LayerBitsRow).
inline void BlendWeights(float dm, int N, int& lo, float& a)
{
  const float r = (dm > 0.f ? (1.f < dm ? 1.f : dm) : 0.f) * static_cast<float>(N);
  const int whole = static_cast<int>(r), top = N > 1 ? N - 1 : 0;
  lo = top < whole ? top : whole;
  a = r - static_cast<float>(lo);
}

} // namespace

namespace
{
// The blend a row at a time, in loops that vectorise (with -fno-trapping-math, see
// CMakeLists.txt): the Draw Map's weights, then one layer after another, lowest
// first, added where its weight is not 0. Each pixel thus takes the same operations in
// the same order as the rule of one pixel (0 + (1 - a) lower + a upper, a zero weight
// skipped), so the bits are that rule's.

/// The blend's rule (BlendWeights) for a row of the Draw Map; the lowest and the highest
/// lower layer of the row.
ACCENTPENCIL_AVX2_CLONE
void BlendWeightsRow(
  const float* dm, int width, int N, int* lo, float* a, int& lowest, int& highest)
{
  int least = N, most = 0;
  for (int i = 0; i < width; ++i)
  {
    BlendWeights(dm[i], N, lo[i], a[i]);
    least = lo[i] < least ? lo[i] : least;
    most = lo[i] > most ? lo[i] : most;
  }
  lowest = least;
  highest = most;
}

/// Layer n's weight at a pixel whose lower layer is lo: 1 - a as the lower layer, a as
/// the upper, 0 otherwise.
inline float LayerWeight(int lo, float a, int n)
{
  return lo == n ? 1.f - a : (lo + 1 == n ? a : 0.f);
}

/// LayerWeight at each pixel of the row, once per channel.
ACCENTPENCIL_AVX2_CLONE
void LayerWeightsRow(const int* lo, const float* a, int width, int n, int channels, float* w)
{
  if (channels == 1)
  {
    for (int i = 0; i < width; ++i)
    {
      w[i] = LayerWeight(lo[i], a[i], n);
    }
    return;
  }
  if (channels == 2)
  {
    for (int i = 0; i < width; ++i)
    {
      const float wi = LayerWeight(lo[i], a[i], n);
      w[2 * i] = wi;
      w[2 * i + 1] = wi;
    }
    return;
  }
  for (int i = 0; i < width; ++i)
  {
    const float wi = LayerWeight(lo[i], a[i], n);
    for (int c = 0; c < channels; ++c)
    {
      w[i * channels + c] = wi;
    }
  }
}

/// A layer's row up-sampled along x as cv::resize does: h = r[x0] (1 - wx) + r[x1] wx,
/// x0 and x1 in floats (column times channels).
void HorizontalRow(
  const float* r, const int* x0, const int* x1, const float* wx, int width, int channels, float* h)
{
  if (channels == 1)
  {
    for (int i = 0; i < width; ++i)
    {
      h[i] = r[x0[i]] * (1.f - wx[i]) + r[x1[i]] * wx[i];
    }
    return;
  }
  if (channels == 2)
  {
    for (int i = 0; i < width; ++i)
    {
      h[2 * i] = r[x0[i]] * (1.f - wx[i]) + r[x1[i]] * wx[i];
      h[2 * i + 1] = r[x0[i] + 1] * (1.f - wx[i]) + r[x1[i] + 1] * wx[i];
    }
    return;
  }
  for (int i = 0; i < width; ++i)
  {
    for (int c = 0; c < channels; ++c)
    {
      h[i * channels + c] = r[x0[i] + c] * (1.f - wx[i]) + r[x1[i] + c] * wx[i];
    }
  }
}

/// o += w s where w is not 0, s = top (1 - wy) + bottom wy, or s = top for a layer of
/// the Draw Map's size (bottom null); `count` floats, w one per float.
ACCENTPENCIL_AVX2_CLONE
void AddLayerRow(
  float* o, const float* w, const float* top, const float* bottom, float wy, int count)
{
  if (!bottom)
  {
    for (int k = 0; k < count; ++k)
    {
      o[k] = w[k] == 0.f ? o[k] : o[k] + w[k] * top[k];
    }
    return;
  }
  for (int k = 0; k < count; ++k)
  {
    o[k] = w[k] == 0.f ? o[k] : o[k] + w[k] * (top[k] * (1.f - wy) + bottom[k] * wy);
  }
}

/// Where a layer smaller than the Draw Map is read along x: per output column the two
/// source columns (times the channel count) and the right one's weight.
struct ColumnTaps
{
  std::vector<int> X0, X1;
  std::vector<float> Weight;
};

/// Rows [range) of BlendLayersByDrawMap.
void BlendRows(const std::vector<cv::Mat>& layers, const cv::Mat& drawMap,
  const std::vector<ColumnTaps>& columns, const std::vector<std::vector<LinearTap>>& rows,
  const cv::Range& range, cv::Mat& out)
{
  const int C = layers[0].channels(), W = drawMap.cols;
  const int N = static_cast<int>(layers.size()) - 1;
  std::vector<int> lo(W);
  std::vector<float> a(W), w(static_cast<size_t>(W) * C);
  // Per layer smaller than the Draw Map, its last two source rows up-sampled along x:
  // a layer 2^k times smaller serves about 2^k output rows with each.
  struct Upsampled
  {
    int Row = -1;
    std::vector<float> Values;
  };
  std::vector<std::array<Upsampled, 2>> cache(layers.size());
  auto upsampled = [&](int n, int row, int keep) -> const float*
  {
    std::array<Upsampled, 2>& slots = cache[n];
    for (Upsampled& slot : slots)
    {
      if (slot.Row == row)
      {
        return slot.Values.data();
      }
    }
    Upsampled& slot = slots[0].Row == keep ? slots[1] : slots[0];
    slot.Row = row;
    slot.Values.resize(static_cast<size_t>(W) * C);
    const ColumnTaps& x = columns[n];
    HorizontalRow(layers[n].ptr<float>(row), x.X0.data(), x.X1.data(), x.Weight.data(), W, C,
      slot.Values.data());
    return slot.Values.data();
  };
  for (int j = range.start; j < range.end; ++j)
  {
    int lowest = 0, highest = 0;
    BlendWeightsRow(drawMap.ptr<float>(j), W, N, lo.data(), a.data(), lowest, highest);
    float* o = out.ptr<float>(j);
    std::fill(o, o + static_cast<size_t>(W) * C, 0.f);
    for (int n = lowest; n <= std::min(highest + 1, N); ++n)
    {
      LayerWeightsRow(lo.data(), a.data(), W, n, C, w.data());
      if (layers[n].size() == drawMap.size())
      {
        // Sampled at the pixel itself (bilinear weights 0): the pixel's value.
        AddLayerRow(o, w.data(), layers[n].ptr<float>(j), nullptr, 0.f, W * C);
        continue;
      }
      const LinearTap y = rows[n][j];
      const int below = std::min(y.Index + 1, layers[n].rows - 1);
      const float* top = upsampled(n, y.Index, below);
      const float* bottom = upsampled(n, below, y.Index);
      AddLayerRow(o, w.data(), top, bottom, y.Weight, W * C);
    }
  }
}
} // namespace

cv::Mat BlendLayersByDrawMap(const std::vector<cv::Mat>& layers, const cv::Mat& drawMap)
{
  CV_Assert(!layers.empty() && drawMap.type() == CV_32FC1);
  const int channels = layers[0].channels();
  // Each layer is up-sampled bilinearly as cv::resize would, but only in the rows that
  // use it: no full-size copy of a layer is made (at 16 Mpixel that was up to 384 MB).
  std::vector<ColumnTaps> columns(layers.size());
  std::vector<std::vector<LinearTap>> rows(layers.size());
  for (size_t n = 0; n < layers.size(); ++n)
  {
    CV_Assert(layers[n].depth() == CV_32F && layers[n].channels() == channels);
    rows[n] = LinearTaps(layers[n].rows, drawMap.rows);
    const int last = layers[n].cols - 1;
    for (const LinearTap& x : LinearTaps(layers[n].cols, drawMap.cols))
    {
      columns[n].X0.push_back(x.Index * channels);
      columns[n].X1.push_back(std::min(x.Index + 1, last) * channels);
      columns[n].Weight.push_back(x.Weight);
    }
  }
  cv::Mat out(drawMap.size(), CV_32FC(channels));
  // Bands of 16 rows or more, not single rows, so that each band's up-sampled rows serve
  // the rows after it (the rows' bits do not depend on the split).
  cv::parallel_for_(
    cv::Range(0, drawMap.rows),
    [&](const cv::Range& range) { BlendRows(layers, drawMap, columns, rows, range, out); },
    std::max(1, drawMap.rows / 16));
  return out;
}

std::vector<cv::Rect> LayerUse(const cv::Mat& drawMap, int depth)
{
  return LayerBlocks(drawMap, depth).Boxes();
}

namespace
{
/// Bit n of bits[i] set if Draw Map pixel i gives layer n a weight above 0, by the
/// blend's own weights; vectorised (with -fno-trapping-math, see CMakeLists.txt).
ACCENTPENCIL_AVX2_CLONE
void LayerBitsRow(const float* dm, int width, int N, int* bits)
{
  for (int i = 0; i < width; ++i)
  {
    int lo = 0;
    float a = 0.f;
    BlendWeights(dm[i], N, lo, a);
    bits[i] = ((a < 1.f ? 1 : 0) | (a > 0.f ? 2 : 0)) << lo;
  }
}
} // namespace

LayerBlocks::LayerBlocks(const cv::Mat& drawMap, int depth)
  : DrawMapSize(drawMap.size())
{
  CV_Assert(drawMap.type() == CV_32FC1 && depth < 30);
  const int N = std::max(depth, 0);
  const int B = BlockSize;
  const int blockRows = (drawMap.rows + B - 1) / B, blockCols = (drawMap.cols + B - 1) / B;
  this->Bits = cv::Mat(blockRows, blockCols, CV_32S, cv::Scalar(0));
  // Per band of block rows: the blocks' bits, and per layer the rows and the first and
  // last column that use it (merged into the boxes under a lock; min and max do not
  // depend on the order).
  struct Box
  {
    int X0 = INT_MAX, Y0 = INT_MAX, X1 = -1, Y1 = -1;
  };
  std::vector<Box> boxes(N + 1);
  std::mutex merging;
  cv::parallel_for_(cv::Range(0, blockRows),
    [&](const cv::Range& bands)
    {
      std::vector<Box> local(N + 1);
      std::vector<int> bits(drawMap.cols), rowBlocks(blockCols);
      for (int j = bands.start * B; j < std::min(drawMap.rows, bands.end * B); ++j)
      {
        LayerBitsRow(drawMap.ptr<float>(j), drawMap.cols, N, bits.data());
        int* blockBits = this->Bits.ptr<int>(j / B);
        int rowBits = 0;
        for (int b = 0; b < blockCols; ++b)
        {
          int any = 0;
          for (int i = b * B; i < std::min(drawMap.cols, (b + 1) * B); ++i)
          {
            any |= bits[i];
          }
          rowBlocks[b] = any;
          blockBits[b] |= any;
          rowBits |= any;
        }
        // A layer's first and last pixel in the row: in its first and last block.
        for (int n = 0; n <= N; ++n)
        {
          if (!(rowBits >> n & 1))
          {
            continue;
          }
          int b0 = 0, b1 = blockCols - 1;
          while (!(rowBlocks[b0] >> n & 1))
          {
            ++b0;
          }
          while (!(rowBlocks[b1] >> n & 1))
          {
            --b1;
          }
          int first = b0 * B, last = std::min(drawMap.cols, (b1 + 1) * B) - 1;
          while (!(bits[first] >> n & 1))
          {
            ++first;
          }
          while (!(bits[last] >> n & 1))
          {
            --last;
          }
          Box& box = local[n];
          box.X0 = std::min(box.X0, first);
          box.X1 = std::max(box.X1, last);
          box.Y0 = std::min(box.Y0, j);
          box.Y1 = std::max(box.Y1, j);
        }
      }
      std::lock_guard<std::mutex> guard(merging);
      for (int n = 0; n <= N; ++n)
      {
        if (local[n].X1 >= 0)
        {
          boxes[n].X0 = std::min(boxes[n].X0, local[n].X0);
          boxes[n].X1 = std::max(boxes[n].X1, local[n].X1);
          boxes[n].Y0 = std::min(boxes[n].Y0, local[n].Y0);
          boxes[n].Y1 = std::max(boxes[n].Y1, local[n].Y1);
        }
      }
    });
  this->Used.resize(N + 1);
  for (int n = 0; n <= N; ++n)
  {
    if (boxes[n].X1 >= 0)
    {
      this->Used[n] =
        cv::Rect(cv::Point(boxes[n].X0, boxes[n].Y0), cv::Point(boxes[n].X1 + 1, boxes[n].Y1 + 1));
    }
  }
}

bool LayerBlocks::Uses(int n, const cv::Rect& rect, const cv::Size& layerSize, int margin) const
{
  if (n < 0 || n >= static_cast<int>(this->Used.size()) || this->Used[n].empty() || rect.empty())
  {
    return false;
  }
  // Draw Map pixel i reads layer pixels floor((i + 0.5) s - 0.5) and the next (s the
  // layer's pixels per Draw Map pixel): those reading [x0, x1) lie within one layer
  // pixel more each way, taken here as two.
  const double sx = static_cast<double>(this->DrawMapSize.width) / layerSize.width;
  const double sy = static_cast<double>(this->DrawMapSize.height) / layerSize.height;
  const int reach = margin + 2;
  const int x0 = std::max(0, static_cast<int>(std::floor((rect.x - reach) * sx)));
  const int y0 = std::max(0, static_cast<int>(std::floor((rect.y - reach) * sy)));
  const int x1 = std::min(
    this->DrawMapSize.width, static_cast<int>(std::ceil((rect.x + rect.width + reach) * sx)));
  const int y1 = std::min(
    this->DrawMapSize.height, static_cast<int>(std::ceil((rect.y + rect.height + reach) * sy)));
  const int B = BlockSize, bit = 1 << n;
  for (int by = y0 / B; by <= (y1 - 1) / B && y0 < y1; ++by)
  {
    const int* row = this->Bits.ptr<int>(by);
    for (int bx = x0 / B; bx <= (x1 - 1) / B && x0 < x1; ++bx)
    {
      if (row[bx] & bit)
      {
        return true;
      }
    }
  }
  return false;
}

cv::Rect LayerSupport(
  const cv::Rect& used, const cv::Size& drawMapSize, const cv::Size& layerSize, int margin)
{
  if (used.empty())
  {
    return cv::Rect();
  }
  const double sx = static_cast<double>(layerSize.width) / drawMapSize.width;
  const double sy = static_cast<double>(layerSize.height) / drawMapSize.height;
  const int x0 = static_cast<int>(std::floor(used.x * sx)) - margin;
  const int y0 = static_cast<int>(std::floor(used.y * sy)) - margin;
  const int x1 = static_cast<int>(std::ceil((used.x + used.width) * sx)) + margin;
  const int y1 = static_cast<int>(std::ceil((used.y + used.height) * sy)) + margin;
  return cv::Rect(cv::Point(x0, y0), cv::Point(x1, y1)) & cv::Rect(cv::Point(0, 0), layerSize);
}

cv::Mat Grey(const cv::Mat& image)
{
  if (image.channels() == 1)
  {
    return image;
  }
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

} // namespace core
} // namespace accentpencil
