// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Edges.h
 * @brief Step 4 of Hata et al. (2012): edges by adaptive thresholding, refined by LIC along the
 * field (vtkPencilEdges).
 *
 * Conventions (all of the pencil steps): grey images CV_32FC1 in [0, 1] (1 = white
 * paper); orientation fields CV_32FC2 (vx, vy) in index units of their own image,
 * sign-free; Draw Maps CV_32FC1 in [0, 1]; layers numbered as in Pyramid.h (N = full
 * resolution).
 */
#ifndef accentpencil_core_Edges_h
#define accentpencil_core_Edges_h

#include "LineIntegralConvolution.h"

#include <opencv2/core.hpp>

namespace accentpencil
{
namespace core
{

// --- Step 4: edges --------------------------------------------------------------------

struct EdgeParameters
{
  double Offset = 0.03;        ///< E: ATH = 1 where MI > mean_5x5(MI) - E
  double NoiseThreshold = 0.3; ///< edge pixels with a 5x5 mean edge strength below go
  int KernelHalfLength = 6;    ///< LIC of the edge image along the field
  LICAlgorithm Algorithm = LICAlgorithm::StreamlineReuse; ///< the drawing's default
};

/// ATH (1 = no edge, 0 = edge) by cv::adaptiveThreshold, with the edge noise removed.
cv::Mat AdaptiveThresholdEdges(const cv::Mat& multiResolution, const EdgeParameters& p);

/// The pencil edges: ATH convolved along the (orientation) field: grey lines on white.
/// The multi-resolution image is taken by value: moved in, it goes before the LIC.
/// `progress` as for the LIC; an aborted run returns an empty Mat.
cv::Mat PencilEdges(cv::Mat multiResolution, const cv::Mat& field, const EdgeParameters& p,
  const LICProgress& progress = LICProgress());

} // namespace core
} // namespace accentpencil

#endif
