// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Attention.h
 * @brief Where a viewer looks: the Itti saliency map, and the cues Hata et al. name as
 * their future work (§5.4): faces and a learned-style combination with a centre prior.
 *
 * The paper's failure case (its Fig. 14) is a bottom-up map that misses what people look
 * at. Two cues are known to predict gaze far better than low-level contrast alone:
 *
 * - Faces (Cerf, Harel, Einhäuser & Koch 2008; Judd, Ehinger, Durand & Torralba 2009):
 *   OpenCV's LBP cascade detectors as Debian's `opencv-data` ships them, frontal and
 *   profile human faces (both directions; frontal cat faces optional), run on an upright,
 *   histogram-equalized grey copy whose larger side is `DetectionSize` pixels (256: faces
 *   down to about a tenth of that side), on a thread of their own beside the Itti map.
 *   Each detection becomes a Gaussian blob the size of the face (sigma = half its width
 *   and height, peak 1); the cue is their maximum.
 * - A centre prior (Tatler 2007; Judd et al. 2009: the strongest single predictor of
 *   fixations in photographs): exp(-(dx^2 / (2 (s W)^2) + dy^2 / (2 (s H)^2))) about the
 *   frame's centre, s = `CenterSigma` of each side.
 *
 * The model `IttiWithCues` combines them as Judd et al. do, linearly:
 * A = wS S + wF F + wC C, with S the Itti map (in [0, 1]), F the faces and C the centre
 * prior, divided by its maximum (so only the weights' ratios matter). A cue whose weight
 * is 0 is not computed. The weights (1 : 1 : 1), the centre prior's sigma (0.2) and the
 * normalization of S (iterative, one round) were chosen by grid search on the 50 training
 * photographs with eye fixations (MIT1003) and checked on the labelled subjects; the
 * README gives the figures, and `accentpencil-attention --tune` reproduces them.
 */
#ifndef accentpencil_core_Attention_h
#define accentpencil_core_Attention_h

#include "Saliency.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace accentpencil
{
namespace core
{

enum class AttentionModel
{
  Itti1998 = 0,    ///< the paper's model: the Itti, Koch & Niebur 1998 map alone
  IttiWithCues = 1 ///< the Itti map with faces and a centre prior
};

struct FaceParameters
{
  /// The folder holding `haarcascades/` and `lbpcascades/` (Debian: /usr/share/opencv4);
  /// empty: the folder found when the library was built.
  std::string CascadeDirectory;
  bool HumanFaces = true;   ///< frontal and profile human faces
  bool CatFaces = false;    ///< frontal cat faces (67 ms, and it finds none of our cats)
  int DetectionSize = 256;  ///< larger side of the copy the detectors run on, pixels
  double ScaleFactor = 1.2; ///< between the detectors' window sizes
  /// The image's row 0 is its bottom (VTK's order): the detectors, trained on upright
  /// faces, then look at it flipped, and the boxes are flipped back.
  bool RowsFromBottom = false;
};

/// SaliencyParameters with the iterative normalization (Itti & Koch 2001).
inline SaliencyParameters IterativeSaliency()
{
  SaliencyParameters p;
  p.Normalization = SaliencyNormalization::Iterative2001;
  return p;
}

struct AttentionParameters
{
  AttentionModel Model = AttentionModel::IttiWithCues;
  /// The bottom-up map; the iterative normalization by default (see the README's figures).
  SaliencyParameters Saliency = IterativeSaliency();
  double SaliencyWeight = 1.0;
  double FaceWeight = 1.0;
  double CenterWeight = 1.0;
  double CenterSigma = 0.2; ///< of the width and of the height
  FaceParameters Faces;
};

struct FaceDetection
{
  cv::Rect Box;     ///< pixels of the photo
  std::string Kind; ///< "frontal", "profile" or "cat"
};

struct AttentionResult
{
  cv::Mat Attention;   ///< CV_32F, [0, 1]: the map the Draw Map is made from
  SaliencyResult Itti; ///< the bottom-up map and its conspicuity maps
  cv::Mat Faces;       ///< the face cue, [0, 1]; empty if not computed
  cv::Mat CenterPrior; ///< the centre prior, [0, 1]; empty if not computed
  std::vector<FaceDetection> Detections;
  std::vector<std::string> Warnings;
};

/// The Gaussian centre prior of a map of `size` (see the file comment).
cv::Mat CenterPrior(const cv::Size& size, double sigmaFraction);

/**
 * Faces found in a CV_32FC3 (RGB, [0, 1]) or CV_32FC1 photo. A cascade file that is
 * missing adds a warning (naming the file and the package that ships it) and is skipped.
 */
std::vector<FaceDetection> DetectFaces(
  const cv::Mat& image, const FaceParameters& parameters, std::vector<std::string>& warnings);

/// The face cue: a blob per detection (see the file comment), their maximum.
cv::Mat FaceMap(const cv::Size& size, const std::vector<FaceDetection>& faces);

/**
 * The attention map of a CV_32FC3 (RGB, [0, 1]) or CV_32FC1 photo by `parameters.Model`.
 * `conspicuity` also returns the Itti conspicuity maps.
 */
AttentionResult ComputeAttention(
  const cv::Mat& image, const AttentionParameters& parameters, bool conspicuity = false);

/// The folder with OpenCV's cascade files that the library was built to look in.
std::string DefaultCascadeDirectory();

} // namespace core
} // namespace accentpencil

#endif
