// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Saliency.h
 * @brief Itti, Koch & Niebur (1998) saliency map, and the Gabor pyramid it shares.
 *
 * "A model of saliency-based visual attention for rapid scene analysis", IEEE PAMI
 * 20(11), 1998. Followed as written; where the paper leaves a choice open, or where this
 * implementation differs, it says so here:
 *
 * - Pyramids: dyadic Gaussian pyramids by cv::pyrDown (the 5-tap 1-4-6-4-1 filter of
 *   Burt & Adelson, as in the paper), level 0 the input. Images too small for 9 levels
 *   use the levels that fit (a level needs at least 2 x 2 pixels).
 * - Across-scale difference (the paper's ⊖): the surround level is up-sampled to the
 *   centre level's size by bilinear interpolation (cv::resize INTER_LINEAR) and the
 *   absolute point-by-point difference taken. The paper does not name the interpolation.
 * - Colour: r, g, b normalised by I where I > (max over the image of I) / 10, else 0;
 *   R = r - (g + b)/2, G = g - (r + b)/2, B = b - (r + g)/2, Y = (r + g)/2 - |r - g|/2 - b,
 *   negative values set to zero (the paper's definitions).
 * - Orientation: the paper uses Gabor pyramids (Greenspan et al. 1994). Here each level
 *   of the intensity pyramid is filtered with an even/odd Gabor pair and the energy
 *   sqrt(even^2 + odd^2) is taken (ComputeGaborEnergy, GaborEnergy.h): phase-free, as
 *   the pencil stage needs. Defaults: wavelength 6 px, sigma 2.4 px, aspect ratio 0.5.
 *   Orientation maps are only computed at the levels the centre-surround pairs use.
 * - Colour centre-surround: RG(c, s) = |RG(c) - RG(s)| with RG = R - G (and BY likewise),
 *   the centre-surround difference of the opponency map, as iLab's toolkit and Walther's
 *   SaliencyToolbox compute it. The paper prints |(R(c) - G(c)) ⊖ (G(s) - R(s))|, which
 *   taken literally is |RG(c) + RG(s)|: no centre-surround contrast at all, a map bright
 *   wherever a large area is red or green. On photographs that made foliage, grass and
 *   sky the most salient things (a small animal among bright leaves lost to the leaves).
 * - N(.), the paper's (Normalization GLOBAL_1998): the map is scaled to [0, M] (M = 1);
 *   the local maxima are the pixels not below any of their 8 neighbours and at least M/10
 *   (so a flat background or noise floor does not count: a threshold the paper does not
 *   give; iLab's toolkit uses the same one); m̄ is the mean of the local maxima other than
 *   the global maximum (one pixel of it); the map is multiplied by (M - m̄)^2. A map
 *   without contrast (max - min at most 1e-5 of its magnitude: float rounding, not a
 *   feature) becomes zero. With no local maximum besides the global one, m̄ = 0.
 *   Why the 1998 map is dense on photographs: with local maxima taken pixel by pixel, a
 *   photo's feature map has hundreds of them, m̄ stays low, and the weights (M - m̄)^2 of
 *   its maps barely differ (0.18-0.56 over the six intensity maps of five shipped
 *   photos). S is then close to a plain mean of all 42 maps: its median is 0.25 of its
 *   maximum on the 16 shipped photos (0.01 with the iterative normalization).
 * - N(.), iterative (Normalization ITERATIVE_2001; Itti & Koch, Vision Research 40, 2000,
 *   and J. Electronic Imaging 10(1), 2001, "A comparison of feature combination
 *   strategies"): the map is scaled to [0, 1], then `NormalizationIterations` times
 *   M <- max(0, M + M * DoG - C_inh), DoG = c_ex^2 G(sigma_ex) - c_inh^2 G(sigma_inh) with
 *   unit-sum Gaussians, sigma_ex = 2 % and sigma_inh = 25 % of the map's width,
 *   c_ex = 0.5, c_inh = 1.5, C_inh = 0.02 (the published constants). Borders reflect
 *   (the papers truncate the filter; reflection keeps a peak at the border from being
 *   favoured). Each iteration is a local competition: a peak among peaks of its size is
 *   inhibited, a lone peak grows, so the map becomes sparse and selective. Feature maps
 *   are first reduced to the output scale (area interpolation) and normalized there, as
 *   iLab's toolkit does: the DoG's reach is then the same share of the image at every
 *   centre scale, and the 42 normalizations cost a sixteenth as much. The conspicuity
 *   maps (the sums of the normalized feature maps) then take the 1998 N(.), which weighs
 *   the channels against each other: iterating them too, each rescaled to [0, 1], gave a
 *   channel whose feature maps had lost all their clutter (16 equal bars in the intensity
 *   channel) the weight of one with a clear winner, and the odd item no longer popped out.
 *   One round (default) scores as well as 2 or 3 on the fixations and subjects; more
 *   rounds let items at the border win pop-out scenes (their mirror images inhibit them).
 * - Colour pop-out, a limit found while testing: a red disk among green ones *of the same
 *   luminance* on a dark ground is not the maximum with either normalization (the
 *   opponency contrasts |RG(c) - RG(s)| of red and of green disks against dark are
 *   equal, and N(.)'s local maxima include every small one). The classic odd-colour
 *   scene pops out because its red disk is also brighter.
 * - Across-scale addition (⊕): each map is resized to the output scale (default 4) with
 *   area interpolation, then added.
 * - S = (wI N(Ī) + wC N(C̄) + wO N(Ō)) / (wI + wC + wO), weights 1 by default as in the
 *   paper; a grayscale input leaves the colour term (and its weight) out.
 * - The full-resolution map is S up-sampled from the output scale (bicubic, clamped at
 *   zero) and divided by its maximum, so it spans [0, 1] (all zero if S is all zero).
 * - Beyond the paper: a photo larger than the working size (1024 pixels by default) is
 *   reduced to it first, so the same scene gets the same map at any resolution.
 */
#ifndef accentpencil_core_Saliency_h
#define accentpencil_core_Saliency_h

#include "GaborEnergy.h"

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace accentpencil
{
namespace core
{

/// Dyadic Gaussian pyramid of a CV_32F image: level 0 is `image`; at most `levels`
/// levels, stopping before a level smaller than 2 x 2.
std::vector<cv::Mat> GaussianPyramid(const cv::Mat& image, int levels);

/// How feature and conspicuity maps are weighed before they are summed.
enum class SaliencyNormalization
{
  Global1998 = 0,   ///< N(.) of Itti, Koch & Niebur 1998
  Iterative2001 = 1 ///< iterative DoG competition of Itti & Koch 2000/2001
};

struct SaliencyParameters
{
  /// The larger side, in pixels, the map is computed at: a larger photo is first reduced
  /// to it (area averaging; never below 64 pixels on its smaller side), and the maps
  /// are up-sampled back to the photo's size. The
  /// model's scales are pyramid levels, so without this a 16-megapixel photo would be
  /// judged by other features (five times smaller in the scene) than the same photo at
  /// 1000 pixels, where the model was measured, at many times the memory (about 1 GB
  /// of colour maps at 16 Mpixel). 0: always at the photo's size.
  int WorkingSize = 1024;
  int PyramidLevels = 9; ///< sigma 0 .. sigma 8
  int CenterMin = 2, CenterMax = 4;
  int DeltaMin = 3, DeltaMax = 4;
  int OutputScale = 4;
  double IntensityWeight = 1.0, ColorWeight = 1.0, OrientationWeight = 1.0;
  SaliencyNormalization Normalization = SaliencyNormalization::Global1998;
  int NormalizationIterations = 1; ///< ITERATIVE_2001 only (see the README's figures)
  GaborParameters Gabor;
};

struct SaliencyResult
{
  cv::Mat Saliency;                      ///< CV_32F, full resolution, [0, 1]
  cv::Mat Intensity, Color, Orientation; ///< conspicuity maps N(.), full resolution, [0, 1]
  int LevelsUsed = 0;
  int FeatureMaps = 0; ///< 42 for a colour image with 9 levels
  bool UsedColor = false;
  std::vector<std::string> Warnings;
};

/**
 * The saliency map of a CV_32FC3 (RGB, any range) or CV_32FC1 (grey) image.
 * `conspicuity` also returns the three conspicuity maps at full resolution.
 */
SaliencyResult ComputeSaliency(
  const cv::Mat& image, const SaliencyParameters& parameters, bool conspicuity = false);

/// The N(.) operator on a CV_32F map (see the file comment), returned as a new map.
cv::Mat NormalizeMap(const cv::Mat& map);

/// The iterative normalization of Itti & Koch 2001 (see the file comment): `iterations`
/// rounds of DoG competition on the map scaled to [0, 1].
cv::Mat NormalizeMapIteratively(const cv::Mat& map, int iterations);

} // namespace core
} // namespace accentpencil

#endif
