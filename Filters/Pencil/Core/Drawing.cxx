// SPDX-License-Identifier: BSD-3-Clause
#include "Drawing.h"

#include <opencv2/imgproc.hpp>

namespace accentpencil
{
namespace core
{

DrawingResult DrawPencil(cv::Mat photo, const cv::Mat& paperTile,
  const DrawingParameters& parameters, const DrawingProgress& progress)
{
  // Each step's share of the whole (measured at 962 x 642), for the progress bar.
  struct Step
  {
    const char* Name;
    double Start, Share;
  };
  const Step attentionStep{ "saliency map", 0.0, 0.1 }, drawMapStep{ "Draw Map", 0.1, 0.02 },
    fieldStep{ "orientation field", 0.12, 0.2 },
    multiResolutionStep{ "multi-resolution image", 0.32, 0.03 }, edgesStep{ "edges", 0.35, 0.2 },
    strokesStep{ "strokes", 0.55, 0.4 }, compositeStep{ "composite", 0.95, 0.05 };
  DrawingResult result;
  auto report = [&](const Step& step, double fraction)
  {
    if (result.Stopped || !progress)
    {
      return !result.Stopped;
    }
    result.Stopped = !progress(step.Name, step.Start + step.Share * fraction);
    return !result.Stopped;
  };
  auto within = [&](const Step& step) { return [&](double f) { return report(step, f); }; };

  const DrawingParameters& p = parameters;
  const bool published = p.Uniform;
  // An intermediate at its last use: without KeepIntermediates the step takes the last
  // reference, so that it goes as soon as the step is done with it.
  auto lastUse = [&p](cv::Mat& kept)
  {
    cv::Mat taken = kept;
    if (!p.KeepIntermediates)
    {
      kept.release();
    }
    return taken;
  };
  if (!report(attentionStep, 0.0))
    return result;
  AttentionParameters attention = p.Attention;
  if (attention.Model == AttentionModel::Itti1998)
  {
    attention.Saliency.Normalization = SaliencyNormalization::Global1998; // the paper's
  }
  result.Attention = ComputeAttention(photo, attention);
  if (!report(attentionStep, 1.0) || !report(drawMapStep, 0.0))
    return result;
  if (!p.KeepIntermediates)
  {
    // The Draw Map is all that is needed of the maps (the detections and warnings stay):
    // the others go before it is made, so that its temporaries can take their memory.
    AttentionResult& a = result.Attention;
    for (cv::Mat* map : { &a.Faces, &a.CenterPrior, &a.Itti.Saliency, &a.Itti.Intensity,
           &a.Itti.Color, &a.Itti.Orientation })
    {
      map->release();
    }
  }
  result.DrawMap =
    FocusedDrawMap(result.Attention.Attention, p.Focus, p.DrawMap, p.Detail, p.Uniform);
  if (!p.KeepIntermediates)
  {
    result.Attention.Attention.release();
  }
  if (!report(drawMapStep, 1.0) || !report(fieldStep, 0.0))
    return result;

  const bool color = p.Color.Mode == ColorMode::ColorPencils;
  if (color)
  {
    // The pencils and their pressures, from the photo's colours and the Draw Map.
    cv::Mat rgb = photo;
    if (photo.channels() == 1)
    {
      cv::cvtColor(photo, rgb, cv::COLOR_GRAY2RGB);
    }
    result.Box = ChoosePencilBox(p.Color, rgb, result.DrawMap, p.Seed, result.Error);
    if (result.Box.empty())
    {
      return result;
    }
    result.Layers = DecomposeIntoPencils(rgb, result.DrawMap, result.Box, p.Color);
  }
  // The grey image and its Gaussian pyramid once, for the field and the multi-contrast
  // pyramid.
  const cv::Size size = photo.size();
  std::vector<cv::Mat> levels = GaussianPyramid(Grey(photo), std::max(0, p.Depth) + 1);
  photo.release(); // the caller's copy, if it moved it in, goes now
  result.Field = AccentedOrientationField(
    levels, result.DrawMap, p.Depth, p.Gabor, published ? 0.0 : p.FieldSmoothing);
  if (!report(fieldStep, 1.0) || !report(multiResolutionStep, 0.0))
    return result;
  MultiResolutionParameters contrast = p.Contrast;
  contrast.Depth = p.Depth;
  if (published)
  {
    contrast.ContrastTop = contrast.ContrastBottom = 1.0;
  }
  std::vector<cv::Mat> pyramid = MultiContrastPyramid(levels, contrast); // once
  levels.clear(); // the pyramid holds all that is needed of them
  result.MultiResolution = MultiResolutionImage(pyramid, result.DrawMap);
  if (!report(multiResolutionStep, 1.0))
    return result;

  result.Edges =
    PencilEdges(lastUse(result.MultiResolution), result.Field, p.Edges, within(edgesStep));
  if (result.Edges.empty())
  {
    result.Error = result.Stopped ? "" : "the edges' LIC rejected its arguments";
    return result;
  }
  if (!report(edgesStep, 1.0))
    return result;
  StrokeParameters strokes = p.Strokes;
  strokes.Depth = p.Depth;
  strokes.Seed = p.Seed;
  // The strokes are the field's last use: it goes once their last LIC has its own copy
  // (at 16 Mpixel 128 MB, not held through it).
  cv::Mat field = lastUse(result.Field);
  if (!color)
  {
    result.Strokes = PencilStrokes(
      pyramid, std::move(field), result.DrawMap, strokes, nullptr, within(strokesStep));
    if (result.Strokes.empty())
    {
      result.Error = result.Stopped ? "" : "the strokes' LIC rejected its arguments";
      return result;
    }
  }
  pyramid.clear(); // not needed any more: its memory goes back before the composite
  if (color)
  {
    // Each pencil layer's strokes, as the grey tone's (ColorPencilStrokes).
    result.LayerStrokes = ColorPencilStrokes(result.Layers, std::move(field), result.DrawMap,
      strokes, !p.KeepIntermediates, within(strokesStep));
    if (result.LayerStrokes.empty())
    {
      result.Error = result.Stopped ? "" : "the strokes' LIC rejected its arguments";
      return result;
    }
  }
  if (!p.KeepIntermediates)
  {
    result.DrawMap.release();
    result.Field.release();
  }
  if (!report(strokesStep, 1.0) || !report(compositeStep, 0.0))
    return result;
  const cv::Mat paper =
    paperTile.empty() ? ProceduralPaper(size, p.Seed) : TiledPaper(paperTile, size);
  if (color)
  {
    result.ColorPencil = ColorPencilComposite(
      result.LayerStrokes, result.Layers, result.Box, result.Edges, paper, p.PaperStrength);
    result.Pencil = Grey(result.ColorPencil);
  }
  else
  {
    result.Pencil = PencilComposite(result.Edges, result.Strokes, paper, p.PaperStrength);
  }
  if (!p.KeepIntermediates)
  {
    result.Edges.release();
    result.Strokes.release();
    result.LayerStrokes.clear();
    result.Layers = PencilLayers();
  }
  report(compositeStep, 1.0);
  return result;
}

} // namespace core
} // namespace accentpencil
