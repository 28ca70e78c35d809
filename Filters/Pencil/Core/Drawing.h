// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Drawing.h
 * @brief The whole accentuated pencil drawing (Hata, Toyoura & Mao 2012) as one core
 * call, every intermediate computed once, and the two steps the stage adapters share
 * with it: the focus-blended Draw Map and the tiled paper.
 *
 * The steps, each in the core function named (the VTK stage in brackets):
 *  1. attention: ComputeAttention (vtkSaliencyMap);
 *  2. Draw Map and level of detail, with a user focus: FocusedDrawMap (vtkDrawMap);
 *  3. the multi-contrast pyramid: MultiContrastPyramid, once, for steps 4 and 7;
 *  4. the multi-resolution image: MultiResolutionImage (vtkMultiResolutionImage);
 *  5. the orientation field: AccentedOrientationField (vtkGaborOrientationField);
 *  6. edges: PencilEdges (vtkPencilEdges);
 *  7. strokes: PencilStrokes (vtkPencilStrokes);
 *  8. paper and composite: TiledPaper or ProceduralPaper, PencilComposite
 *     (vtkPencilComposite).
 * In colour (Color.Mode = ColorPencils, ColorPencil.h) step 7 runs once per pencil
 * layer of DecomposeIntoPencils, on its pressures, and step 8 is ColorPencilComposite.
 * The grey image and its Gaussian pyramid are made once, for steps 3 and 5. Images are in the
 * caller's row order (the VTK adapters pass row 0 = the bottom of the picture; see FaceParameters).
 */
#ifndef accentpencil_core_Drawing_h
#define accentpencil_core_Drawing_h

#include "Attention.h"
#include "ColorPencil.h"
#include "DrawMap.h"
#include "Pencil.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace accentpencil
{
namespace core
{

/// Every parameter of the drawing, with the paper's values (and ours where stated).
struct DrawingParameters
{
  AttentionParameters Attention;
  FocusParameters Focus;
  DrawMapParameters DrawMap;
  DetailParameters Detail;
  /// Mao et al. 2001 as published, the baseline accentuation is judged against: every
  /// pixel at full detail, the paper's raw field (no smoothing) and the photo's contrast.
  bool Uniform = false;
  int Depth = 3; ///< N, the pyramid depth of every step
  GaborParameters Gabor;
  double FieldSmoothing = 3.0; ///< see GaborOrientationField
  MultiResolutionParameters Contrast;
  EdgeParameters Edges;
  StrokeParameters Strokes;
  ColorParameters Color;
  double PaperStrength = 0.15;
  std::uint64_t Seed = 1; ///< the dithering and the procedural paper
  /// Off: each intermediate is let go once the steps after it have it (the result then
  /// holds the drawing alone), which lowers the peak memory.
  bool KeepIntermediates = true;
};

/// The drawing and every intermediate (CV_32F, [0, 1] unless stated; only Pencil without
/// KeepIntermediates).
struct DrawingResult
{
  AttentionResult Attention;
  cv::Mat DrawMap;         ///< the level of detail that blends the layers
  cv::Mat Field;           ///< CV_32FC2, the stroke orientation
  cv::Mat MultiResolution; ///< MI
  cv::Mat Edges, Strokes, Pencil;
  /// In colour: the drawing (CV_32FC3 sRGB; Pencil is then its luma), the box it was
  /// drawn with, and each pencil layer's pencils, pressures and strokes.
  cv::Mat ColorPencil;
  PencilBox Box;
  PencilLayers Layers;
  std::vector<cv::Mat> LayerStrokes;
  bool Stopped = false; ///< the progress callback asked to stop; the rest is empty
  std::string Error;    ///< why the drawing is empty when it was not stopped
};

/// Told the step's name and the fraction of the whole drawing done; false stops it.
using DrawingProgress = std::function<bool(const char* step, double fraction)>;

/**
 * The accentuated pencil drawing of a CV_32FC3 (RGB) or CV_32FC1 photo in [0, 1], on the
 * procedural paper or on `paperTile` tiled (if not empty). Every setting comes from
 * `parameters`; Depth, Seed and Uniform override the sub-structs' own copies.
 * The photo is let go once its grey image and its attention map are made: passed with
 * std::move, its memory is free for the later steps (at 16 Mpixel, 192 MB).
 */
DrawingResult DrawPencil(cv::Mat photo, const cv::Mat& paperTile,
  const DrawingParameters& parameters, const DrawingProgress& progress = DrawingProgress());

} // namespace core
} // namespace accentpencil

#endif
