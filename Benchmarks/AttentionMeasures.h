// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AttentionMeasures.h
 * @brief What the attention benchmark and its test measure: labelled subject boxes, the
 * Draw Map and the ink inside them against outside, and agreement with human fixations.
 *
 * Shared by accentpencil-attention (Benchmarks/BenchmarkAttention.cxx) and the ctest
 * that holds its floor (Testing/Cxx/TestAttention.cxx), so both measure the same way.
 * Images are cv::Mat with row 0 at the top, as the photo files are.
 */
#ifndef accentpencil_AttentionMeasures_h
#define accentpencil_AttentionMeasures_h

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace accentpencil
{
namespace measures
{

struct Subject
{
  std::string File;
  cv::Rect2d Box; ///< fractions of the width and height, from the top left
};

/// The entries of a subjects.json (Data/Photographs/subjects.json's shape).
std::vector<Subject> ReadSubjects(const std::string& path);

/// RGB (3 channels) or grey (1 channel) CV_32F in [0, 1]; empty if unreadable.
cv::Mat ReadPhoto(const std::string& path);

/// 255 inside the box, 0 outside.
cv::Mat BoxMask(const cv::Size& size, const cv::Rect2d& box);

/// The core of a subject box: its central half in each direction (a box also holds some
/// background, which should fade).
cv::Rect2d CoreOfBox(const cv::Rect2d& box);

/**
 * How faithfully a drawing renders the photo's tone inside `mask`: the Pearson
 * correlation of the drawing (Pencil) and the photo's grey, both blurred by a Gaussian of
 * 1 % of the larger side (so strokes count by their tone, not their texture).
 */
double ToneCorrelation(const cv::Mat& pencil, const cv::Mat& photo, const cv::Mat& mask);

/// The share of the pixels inside `mask` that are near-blank paper (Pencil >= 0.8).
double BlankShare(const cv::Mat& pencil, const cv::Mat& mask);

/// mean(map inside the mask) / mean(map outside).
double InsideOverOutside(const cv::Mat& map, const cv::Mat& mask);

/// Pearson correlation of two CV_32F maps of one size.
double Correlation(const cv::Mat& a, const cv::Mat& b);

/// The share of the fixation map's mass inside the map's top 25 % of pixels.
double TopQuarterShare(const cv::Mat& map, const cv::Mat& fixations);

/// OpenCV's spectral-residual saliency (Hou & Zhang 2007, opencv_contrib), at the photo's
/// size, scaled to [0, 1].
cv::Mat SpectralResidual(const cv::Mat& photo);

/// The photo as a vtkImageData with unsigned char scalars "Photo" (VTK's row 0 at the bottom).
vtkSmartPointer<vtkImageData> ToVTK(const cv::Mat& photo);

/// Settings of the drawing that a benchmark varies; a negative value keeps the default.
struct DrawOptions
{
  int DetailMapping = -1;
  double FullDetailShare = -1.0, OmittedShare = -1.0;
  double ContrastTop = -1.0, ContrastBottom = -1.0;
};

/**
 * The whole drawing (vtkAccentedPencilDrawing, seed 1) of a photo: with attention model
 * `attentionModel` (vtkSaliencyMap's values), or, when it is negative, with `saliency`
 * as the saliency (the user-focus mask in REPLACE mode: the same Draw Map and drawing
 * for any map). `uniform`: the drawing of Mao et al. 2001.
 */
vtkSmartPointer<vtkImageData> Draw(const cv::Mat& photo, int attentionModel,
  const cv::Mat& saliency, bool uniform, const DrawOptions& options = DrawOptions());

/// A one-component point array of a drawing's output as a map, row 0 at the top.
cv::Mat MapOf(vtkImageData* image, const char* name);

} // namespace measures
} // namespace accentpencil

#endif
