// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GaborEnergy.h
 * @brief The phase-free Gabor energy shared by the saliency map's orientation channel
 * (step 1) and the stroke orientation field (step 5).
 *
 * The kernel at orientation theta is the Gabor function of cv::getGaborKernel,
 *   exp(-(x'^2 + gamma^2 y'^2) / (2 sigma^2)) exp(i 2 pi x' / lambda),
 *   x' = x cos(theta) + y sin(theta), y' = -x sin(theta) + y cos(theta),
 * sampled on the pixel grid where |x'| <= ceil(3 sigma) and |y'| <= ceil(3 sigma / gamma):
 * three sigmas of its envelope each way (across the wave capped at four times the reach
 * along it), the same rectangle turned with the kernel at every orientation. Cutting
 * the envelope shorter across the wave (where it is widest) lets a filter answer waves
 * 45 degrees off its own. The even part is made zero-mean by subtracting kappa times
 * the envelope along x' (Morlet's correction), so uniform regions give no energy and
 * the kernel stays separable.
 *
 * Measured on a unit cosine wave of the preferred wavelength: 18.0 at each filter's own
 * orientation (equal to 0.3 % over the four), at most 0.013 at 45 degrees off, and
 * below 1e-6 on a uniform image.
 *
 * Separable in (x', y'), it is applied as two 1D passes: along the axes at 0 and 90
 * degrees; at 45 and 135 degrees along the diagonals, where the pixel grid is two
 * interleaved diagonal lattices, each filtered separably (each with its own kappa, so
 * the whole kernel sums to zero). About 300 multiply-adds a pixel for the four
 * orientations, done tile by tile in the cache and in parallel: at 962 x 642 about
 * 25-40 ms on two cores. Convolving through the Fourier domain (one forward and four
 * inverse transforms per 192-pixel tile) took about 225 ms for smaller kernels.
 */
#ifndef accentpencil_core_GaborEnergy_h
#define accentpencil_core_GaborEnergy_h

#include <opencv2/core.hpp>

#include <array>
#include <functional>

namespace accentpencil
{
namespace core
{

struct GaborParameters
{
  double Wavelength = 6.0; ///< pixels of the pyramid level
  double Sigma = 2.4;      ///< pixels of the pyramid level
  double AspectRatio = 0.5;
};

/// The four orientations, in order: 0, 45, 90, 135 degrees (counter-clockwise from +x).
constexpr int GaborOrientations = 4;
using GaborEnergy = std::array<cv::Mat, GaborOrientations>;

/**
 * Phase-free Gabor energy sqrt(even^2 + odd^2) of a CV_32FC1 image at the four
 * orientations, each the size of the image. Beyond its edges the image is reflected
 * (BORDER_REFLECT101); an image that is a view into a larger one is read from the larger
 * one where that has pixels (cv::copyMakeBorder), so the energy of a view equals that
 * part of the larger image's energy.
 */
GaborEnergy ComputeGaborEnergy(const cv::Mat& image, const GaborParameters& parameters);

/// Called once per tile of the image, from any thread, with the four energies of that
/// tile (each the tile's size; valid during the call only).
using GaborTileUse = std::function<void(const cv::Rect& tile, const GaborEnergy& energy)>;

/**
 * The same energies, tile by tile in parallel, handed to `use` instead of kept: for a
 * caller that turns them into something smaller at once (the orientation field), so
 * the four full-size maps are never held.
 */
void ForEachGaborEnergyTile(
  const cv::Mat& image, const GaborParameters& parameters, const GaborTileUse& use);

} // namespace core
} // namespace accentpencil

#endif
