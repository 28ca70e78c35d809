// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSaliencyMap
 * @brief   Itti, Koch & Niebur (1998) saliency map of a 2D photograph.
 *
 * Adds a float point array (default "Saliency", in [0, 1]) to a copy of the input's
 * arrays: where a viewer's attention goes first. Optionally also the three conspicuity
 * maps "IntensityConspicuity", "ColorConspicuity" and "OrientationConspicuity".
 *
 * Input: a 2D vtkImageData (XY, XZ or YZ plane) whose array chosen with
 * SetInputArrayToProcess(0, ...) (default: the active scalars) has 3 (RGB) or 4 (RGBA)
 * components, or 1 (grey) or 2 (grey + alpha); any scalar type (integer types are
 * scaled by their type's maximum). A grey image leaves the colour channel out; the
 * output's field data then says so ("SaliencyChannels" = "intensity orientation").
 *
 * The model is the 1998 paper's in full (9-level dyadic Gaussian pyramids, intensity,
 * broadly tuned colour with double opponency, Gabor orientation at 0/45/90/135 degrees,
 * centre c in {2,3,4} and surround c + delta, delta in {3,4}: 42 feature maps; the N(.)
 * operator; across-scale sums at scale 4). Every deviation and open choice is written
 * in Filters/Core/Saliency.h. Images too small for 9 levels use as many as fit, with a
 * warning; an image too small for any centre-surround pair gets an all-zero map and a
 * warning.
 *
 * N(.) needs the whole image, so the filter asks for the whole extent and hands any
 * requested piece its part of the one global map: a split run equals a whole run.
 */
#ifndef vtkSaliencyMap_h
#define vtkSaliencyMap_h

#include "AccentPencilFiltersModule.h" // for export macro
#include "vtkPencilStageAlgorithm.h"

class ACCENTPENCILFILTERS_EXPORT vtkSaliencyMap : public vtkPencilStageAlgorithm
{
public:
  static vtkSaliencyMap* New();
  vtkTypeMacro(vtkSaliencyMap, vtkPencilStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Number of pyramid levels (sigma 0 .. sigma N-1). Default 9, as in the paper.
  vtkSetClampMacro(PyramidLevels, int, 1, 16);
  vtkGetMacro(PyramidLevels, int);
  ///@}

  ///@{
  /// Centre levels c in [CenterMin, CenterMax]. Default [2, 4].
  vtkSetClampMacro(CenterMin, int, 0, 15);
  vtkGetMacro(CenterMin, int);
  vtkSetClampMacro(CenterMax, int, 0, 15);
  vtkGetMacro(CenterMax, int);
  ///@}

  ///@{
  /// Surround offsets delta in [DeltaMin, DeltaMax] (s = c + delta). Default [3, 4].
  vtkSetClampMacro(DeltaMin, int, 1, 15);
  vtkGetMacro(DeltaMin, int);
  vtkSetClampMacro(DeltaMax, int, 1, 15);
  vtkGetMacro(DeltaMax, int);
  ///@}

  ///@{
  /// Pyramid level at which the maps are summed and S formed. Default 4.
  vtkSetClampMacro(OutputScale, int, 0, 15);
  vtkGetMacro(OutputScale, int);
  ///@}

  ///@{
  /// Weights of the intensity, colour and orientation conspicuity maps in S. Default 1.
  vtkSetClampMacro(IntensityWeight, double, 0.0, 100.0);
  vtkGetMacro(IntensityWeight, double);
  vtkSetClampMacro(ColorWeight, double, 0.0, 100.0);
  vtkGetMacro(ColorWeight, double);
  vtkSetClampMacro(OrientationWeight, double, 0.0, 100.0);
  vtkGetMacro(OrientationWeight, double);
  ///@}

  ///@{
  /// Gabor wavelength, sigma (pixels of a pyramid level) and aspect ratio.
  /// Defaults 6, 2.4 and 0.5.
  vtkSetClampMacro(GaborWavelength, double, 1.0, 64.0);
  vtkGetMacro(GaborWavelength, double);
  vtkSetClampMacro(GaborSigma, double, 0.3, 32.0);
  vtkGetMacro(GaborSigma, double);
  vtkSetClampMacro(GaborAspectRatio, double, 0.05, 4.0);
  vtkGetMacro(GaborAspectRatio, double);
  ///@}

  ///@{
  /// Also output the conspicuity maps. Default off.
  vtkSetMacro(ConspicuityMaps, vtkTypeBool);
  vtkGetMacro(ConspicuityMaps, vtkTypeBool);
  vtkBooleanMacro(ConspicuityMaps, vtkTypeBool);
  ///@}

  ///@{
  /// Name of the output array. Default "Saliency".
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

protected:
  vtkSaliencyMap();
  ~vtkSaliencyMap() override;

  bool ExecuteStage(
    vtkInformationVector**, vtkImageData*, vtkImageData*, const int[6], const int[6]) override;
  const char* GetStageName() override { return "a saliency map"; }

  int PyramidLevels = 9;
  int CenterMin = 2;
  int CenterMax = 4;
  int DeltaMin = 3;
  int DeltaMax = 4;
  int OutputScale = 4;
  double IntensityWeight = 1.0;
  double ColorWeight = 1.0;
  double OrientationWeight = 1.0;
  double GaborWavelength = 6.0;
  double GaborSigma = 2.4;
  double GaborAspectRatio = 0.5;
  vtkTypeBool ConspicuityMaps = 0;
  char* OutputArrayName = nullptr;

private:
  vtkSaliencyMap(const vtkSaliencyMap&) = delete;
  void operator=(const vtkSaliencyMap&) = delete;
};

#endif
