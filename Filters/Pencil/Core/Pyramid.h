// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Pyramid.h
 * @brief The multi-resolution layers of the accentuated drawing and their blending.
 *
 * Hata et al. number the layers the other way round from a Gaussian pyramid: with depth
 * N, layer N is the full resolution and layer 0 the lowest (1 / 2^N). A pixel takes
 * r = DM(x, y) N and blends layers floor(r) and floor(r) + 1 with weight a = r - floor(r),
 * each layer up-sampled to full size bilinearly (as cv::resize does, sampled at the
 * pixel itself, so no full-size copy of a layer is made). This one blend serves the
 * multi-resolution image, the orientation field and the strokes.
 */
#ifndef accentpencil_core_Pyramid_h
#define accentpencil_core_Pyramid_h

#include <opencv2/core.hpp>

#include <vector>

namespace accentpencil
{
namespace core
{

/// The size of layer n (0 .. depth) of an image of `full` size: full / 2^(depth - n),
/// rounded up, at least 1 x 1 (the sizes cv::pyrDown makes).
cv::Size LayerSize(const cv::Size& full, int depth, int n);

/**
 * Blend layers 0 .. N (each at its own size, any channel count, CV_32F) by the Draw
 * Map `drawMap` (full size, [0, 1]) as above; the result has the Draw Map's size.
 */
cv::Mat BlendLayersByDrawMap(const std::vector<cv::Mat>& layers, const cv::Mat& drawMap);

/**
 * Where each layer 0 .. depth takes part in the blend, in one pass over the Draw Map:
 * the bounding box, in Draw Map pixels, of the pixels that give layer n a weight above
 * 0 (exactly the blend's weights); an empty Rect for a layer not used.
 */
std::vector<cv::Rect> LayerUse(const cv::Mat& drawMap, int depth);

/**
 * The finer record behind LayerUse: which layers each block of BlockSize x BlockSize
 * Draw Map pixels gives a weight above 0, for a step that can skip the parts of a layer
 * no pixel uses (the layers are used on half the picture or less, but their boxes
 * often span most of it).
 */
class LayerBlocks
{
public:
  static constexpr int BlockSize = 16;
  LayerBlocks(const cv::Mat& drawMap, int depth);
  /// LayerUse(drawMap, depth).
  const std::vector<cv::Rect>& Boxes() const { return this->Used; }
  /**
   * False only if no Draw Map pixel that gives layer n a weight above 0 reads a pixel of
   * `rect` or one within `margin` of it (in the pixels of layer n, of size `layerSize`;
   * the blend reads each layer bilinearly). Thread-safe.
   */
  bool Uses(int n, const cv::Rect& rect, const cv::Size& layerSize, int margin) const;

private:
  cv::Size DrawMapSize;
  cv::Mat Bits; ///< CV_32S, one element per block: bit n set if the block uses layer n
  std::vector<cv::Rect> Used;
};

/**
 * A layer's box from LayerUse in the pixels of that layer (of size `layerSize`, for a
 * Draw Map of size `drawMapSize`), grown by `margin` layer pixels and clipped; empty if
 * the layer is not used. Computing a layer only there gives the same blend: its weight
 * is 0 everywhere else.
 */
cv::Rect LayerSupport(
  const cv::Rect& used, const cv::Size& drawMapSize, const cv::Size& layerSize, int margin);

/// Luminance (Rec. 601 weights) of a CV_32FC3 RGB image; a CV_32FC1 image is returned as is.
cv::Mat Grey(const cv::Mat& image);

} // namespace core
} // namespace accentpencil

#endif
