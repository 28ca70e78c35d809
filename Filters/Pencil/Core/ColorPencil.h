// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ColorPencil.h
 * @brief Colour pencils: the colour extension of LIC pencil drawing (after Yamamoto, Mao
 * et al. 2004, "Colored pencil filter with custom colors"), accentuated by the Draw Map.
 *
 * The photo's colours are laid down with a small box of pencils, as a colour-pencil
 * artist does: each pixel mixes at most PencilsPerPixel pencils in layers, each layer is
 * the paper's dithered noise convolved along the field (the grey drawing's strokes, one
 * run per layer), and the layers are composited subtractively on paper. Where Yamamoto
 * et al. use Kubelka-Munk, the layers here are transparent (Beer-Lambert: the
 * absorbances of the layers add), the limit of Kubelka-Munk for glazes without
 * scattering; it keeps the choice of pencils a small linear least-squares problem.
 *
 * The accentuation carries over: the noise of the coarse layers is sparser (the paper's
 * dithering rule), so the periphery gets coarser, fewer strokes and more paper, fading to
 * paper where the Draw Map is 0; and the colours are desaturated towards the periphery.
 * The outlines (the grey drawing's edges) are drawn with the box's darkest pencil.
 *
 * Colours are RGB; "pencil colour" is its sRGB colour at full pressure on white paper.
 */
#ifndef accentpencil_core_ColorPencil_h
#define accentpencil_core_ColorPencil_h

#include "Strokes.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace accentpencil
{
namespace core
{

enum class ColorMode
{
  Grey = 0,        ///< the grey pencil drawing of Hata et al. (2012)
  ColorPencils = 1 ///< colour pencils from a box
};

enum class PencilBoxKind
{
  Box12 = 0,     ///< a built-in box of 12 pencils
  Box24 = 1,     ///< a built-in box of 24 pencils
  FromPhoto = 2, ///< PhotoPencilCount pencils from k-means of the photo in CIELAB
  FromFile = 3   ///< the pencils of ColorParameters::Custom (see ParsePencilBox)
};

struct Pencil
{
  std::string Name;
  cv::Vec3f Color; ///< sRGB in [0, 1], at full pressure on white paper
};
using PencilBox = std::vector<Pencil>;

struct ColorParameters
{
  ColorMode Mode = ColorMode::Grey;
  PencilBoxKind Box = PencilBoxKind::Box24;
  int PhotoPencilCount = 12; ///< FromPhoto: the box's size, 2..64
  PencilBox Custom;          ///< FromFile: the pencils read from the file
  int PencilsPerPixel = 2;   ///< 1..3: how many pencils one pixel mixes (outline aside)
  /// The saturation kept where the Draw Map is 0 (it rises linearly to 1 where it is 1).
  double PeripherySaturation = 0.35;
};

/// The most pencils one pixel mixes, and the largest box.
constexpr int MaxPencilsPerPixel = 3;
constexpr int MaxPencilBoxSize = 64;

/// A built-in box: 12 or 24 pencils (any other count: empty).
PencilBox BuiltInPencilBox(int count);

/**
 * A box of `count` pencils derived from the photo (CV_32FC3 sRGB in [0, 1]): k-means of
 * its colours in CIELAB with lightness weighted 0.3 (pressure makes a pencil's lighter
 * shades, so the clusters are the hues), seeded (the same photo and seed give the same
 * box); each pixel counts 1 + 3 w times for its `weight` w in [0, 1] (optional, CV_32FC1:
 * the drawing passes its Draw Map, so the focus's colours get pencils); each centre is
 * deepened so that the pencil reaches it at 80 % pressure; sorted light to dark.
 */
PencilBox PhotoPencilBox(
  const cv::Mat& photo, int count, std::uint64_t seed, const cv::Mat& weight = cv::Mat());

/**
 * Pencils from a text: a GIMP palette (.gpl: "R G B [name]" lines, 0..255, after its
 * header) or lines of "#RRGGBB [name]". Blank lines and comments (a '#' not followed by
 * six hex digits) are skipped. An empty box and a message naming the line on error.
 */
PencilBox ParsePencilBox(const std::string& text, std::string& error);

/// The box the parameters ask for (FromPhoto: from the photo, weighted as PhotoPencilBox);
/// empty, with `error`, if there is none.
PencilBox ChoosePencilBox(const ColorParameters& p, const cv::Mat& photo, const cv::Mat& weight,
  std::uint64_t seed, std::string& error);

/// Which pencils each pixel uses and how hard they press.
struct PencilLayers
{
  /// Per layer: CV_8UC1 pencil index into the box (NoPencil: paper), and CV_32FC1
  /// coverage in [0, 1]. Layer 0 holds the lighter pencil of a pixel (laid down first).
  std::vector<cv::Mat> Pencil, Amount;
};
constexpr unsigned char NoPencil = 255;

/**
 * The pencils and pressures that rebuild the photo (CV_32FC3 sRGB), desaturated by the
 * Draw Map: each pixel takes the at most PencilsPerPixel pencils whose transparent layers
 * come nearest to its colour in CIELAB (chosen on a lightly blurred photo, so that a
 * region keeps its pencils), then the pressures that fit the pixel's own colour best.
 */
PencilLayers DecomposeIntoPencils(
  const cv::Mat& photo, const cv::Mat& drawMap, const PencilBox& box, const ColorParameters& p);

/**
 * What a pencil layer's strokes leave out of its pixels' own pressures: a layer's
 * strokes are its noise convolved along the field, so their darkness follows the
 * pressure averaged along the strokes, and where neighbouring pixels take other pencils
 * of the layer (two browns of a cat's fur) each gets the other's pressure. Returns the
 * gain p / p_local (p_local: the pressure blurred by about 2 pixels) blended from 1 where
 * the Draw Map is 0 to all of it where it is 1, so the focus gets its own pressures back
 * and the periphery keeps its coarse strokes. CV_32FC1, in [0, 4].
 */
cv::Mat PressureDetail(const cv::Mat& pressure, const cv::Mat& drawMap);

/// A layer's strokes with their coverage (1 - strokes) scaled by PressureDetail's gain,
/// at most full coverage.
void ApplyPressureDetail(cv::Mat& strokes, const cv::Mat& detail);

/**
 * Step 7 in colour: each layer's strokes, its pressures dithered and convolved along the
 * field as the grey tone is (PencilStrokes on their pyramid, contrast 1, the seed mixed
 * with the layer's number; all layers in one LIC of several textures, so the streamlines
 * are traced once), then given PressureDetail. `p.Depth` and `p.Seed` are used as given.
 * With `releasePressures` each layer's Amount goes once used. The field is taken as
 * PencilStrokes takes it. `progress` is told the fraction of all the layers done; empty
 * if it stopped the run or the LIC failed.
 */
std::vector<cv::Mat> ColorPencilStrokes(PencilLayers& layers, cv::Mat field, const cv::Mat& drawMap,
  const StrokeParameters& p, bool releasePressures, const LICProgress& progress = LICProgress());

/**
 * The colour drawing (CV_32FC3 sRGB in [0, 1]): paper x the pencil layers (the coverage
 * of layer k is 1 - strokes[k], in the colour of layers.Pencil[k]) x the outlines
 * (1 - edges, drawn with the box's darkest pencil). `paper` may be empty (no grain).
 */
cv::Mat ColorPencilComposite(const std::vector<cv::Mat>& strokes, const PencilLayers& layers,
  const PencilBox& box, const cv::Mat& edges, const cv::Mat& paper, double paperStrength);

/// The sRGB transfer curve: an sRGB value in [0, 1] to linear light, and back.
float SRGBToLinear(float v);
float LinearToSRGB(float v);

/// CIELAB (D65, L in 0..100) of an sRGB colour in [0, 1].
cv::Vec3f SRGBToLab(const cv::Vec3f& srgb);

} // namespace core
} // namespace accentpencil

#endif
