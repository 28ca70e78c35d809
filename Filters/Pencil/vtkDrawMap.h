// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDrawMap
 * @brief   The Draw Map of Hata, Toyoura & Mao (2012): how much detail to draw where.
 *
 * Adds a float point array "DrawMap" in [0, 1]:
 * DM = G_sigma * S^Exponent, rescaled to [0, 1], where S is the saliency array chosen
 * with SetInputArrayToProcess(0, ...) (default: the point array "Saliency") and
 * sigma = SigmaFraction x the image's larger side (the paper's 1/12: +-3 sigma spans
 * half the image). Exponent 0.5 undoes the saliency map's winner-take-all sharpening so
 * the periphery keeps context. A constant result (nothing stands out) becomes 1: draw
 * everything at full detail.
 *
 * The array drives the level of detail of every later stage (layer r = DrawMap x N).
 * DetailMapping LINEAR is the paper's: DrawMap = DM. PLATEAU (default) draws like an
 * artist (the paper's Fig. 5): the most-attended FullDetailShare of the picture (default
 * 0.4) is 1, full detail; the least-attended OmittedShare (default 0.3) is 0, left as
 * paper; between them a smoothstep of DM. Filters/Pencil/Core/DrawMap.h says why.
 *
 * Beyond the paper, for users who know better than the model (the paper's Fig. 14
 * failure: the horse's flank instead of its head): a user focus F in [0, 1], made of a
 * Gaussian spot exp(-d^2 / (2 r^2)) around FocusPoint with r = FocusRadius (world
 * coordinates, used when FocusRadius > 0) and/or a mask array FocusMaskArrayName (values
 * in [0, 1]); with both, F is their maximum. FocusMode BLEND gives
 * S' = (1 - FocusWeight) S + FocusWeight F, REPLACE gives S' = F; the Draw Map is then
 * formed from S'.
 *
 * The blur and the rescaling are global: the whole extent is requested and each piece
 * gets its part of the one map.
 */
#ifndef vtkDrawMap_h
#define vtkDrawMap_h

#include "AccentPencilFiltersModule.h" // for export macro
#include "vtkPencilStageAlgorithm.h"

class ACCENTPENCILFILTERS_EXPORT vtkDrawMap : public vtkPencilStageAlgorithm
{
public:
  static vtkDrawMap* New();
  vtkTypeMacro(vtkDrawMap, vtkPencilStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FocusModes
  {
    NO_FOCUS = 0,
    BLEND = 1,
    REPLACE = 2
  };

  enum DetailMappings
  {
    LINEAR = 0, ///< the paper's r = DM N
    PLATEAU = 1 ///< full-detail focus, omitted surround, smooth band between
  };

  ///@{
  /// LINEAR (the paper) or PLATEAU (default): how DM becomes the level of detail.
  vtkSetClampMacro(DetailMapping, int, LINEAR, PLATEAU);
  vtkGetMacro(DetailMapping, int);
  void SetDetailMappingToLinear() { this->SetDetailMapping(LINEAR); }
  void SetDetailMappingToPlateau() { this->SetDetailMapping(PLATEAU); }
  ///@}

  ///@{
  /// PLATEAU: the share of the picture drawn in full detail (the most-attended pixels).
  /// Default 0.4.
  virtual void SetFullDetailShare(double value); // refuses NaN, clamps to [0.0, 1.0]
  vtkGetMacro(FullDetailShare, double);
  ///@}

  ///@{
  /// PLATEAU: the share of the picture left as paper (the least-attended pixels).
  /// Default 0.3; 0 omits nothing.
  virtual void SetOmittedShare(double value); // refuses NaN, clamps to [0.0, 1.0]
  vtkGetMacro(OmittedShare, double);
  ///@}

  ///@{
  /// Exponent applied to the saliency before blurring. Default 0.5 (the square root).
  virtual void SetExponent(double value); // refuses NaN, clamps to [0.05, 4.0]
  vtkGetMacro(Exponent, double);
  ///@}

  ///@{
  /// Gaussian sigma as a fraction of the image's larger side. Default 1/12.
  virtual void SetSigmaFraction(double value); // refuses NaN, clamps to [0.0, 1.0]
  vtkGetMacro(SigmaFraction, double);
  ///@}

  ///@{
  /// NO_FOCUS (default), BLEND or REPLACE: how the user focus enters.
  vtkSetClampMacro(FocusMode, int, NO_FOCUS, REPLACE);
  void SetFocusModeToNone() { this->SetFocusMode(NO_FOCUS); }
  void SetFocusModeToBlend() { this->SetFocusMode(BLEND); }
  void SetFocusModeToReplace() { this->SetFocusMode(REPLACE); }
  vtkGetMacro(FocusMode, int);
  ///@}

  ///@{
  /// Centre of the focus spot, world coordinates. Default (0, 0, 0).
  virtual void SetFocusPoint(double x, double y, double z); // refuses non-finite
  virtual void SetFocusPoint(const double value[3]);
  vtkGetVector3Macro(FocusPoint, double);
  ///@}

  ///@{
  /// Radius (Gaussian sigma) of the focus spot, world units; 0 (default) = no spot.
  virtual void SetFocusRadius(double value); // refuses NaN, clamps to [0.0, VTK_DOUBLE_MAX]
  vtkGetMacro(FocusRadius, double);
  ///@}

  ///@{
  /// Optional point array with a user focus mask in [0, 1]. Default none.
  vtkSetStringMacro(FocusMaskArrayName);
  vtkGetStringMacro(FocusMaskArrayName);
  ///@}

  ///@{
  /// Weight of the focus in BLEND mode. Default 0.5.
  virtual void SetFocusWeight(double value); // refuses NaN, clamps to [0.0, 1.0]
  vtkGetMacro(FocusWeight, double);
  ///@}

  ///@{
  /// On: the Draw Map is 1 everywhere, every pixel drawn at the top layer: the uniform
  /// (unaccentuated) drawing of Mao et al. 2001 that the paper compares against.
  /// Default off.
  vtkSetMacro(Uniform, vtkTypeBool);
  vtkGetMacro(Uniform, vtkTypeBool);
  vtkBooleanMacro(Uniform, vtkTypeBool);
  ///@}

  ///@{
  /// Name of the output array. Default "DrawMap".
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

protected:
  vtkDrawMap();
  ~vtkDrawMap() override;

  bool ExecuteStage(
    vtkInformationVector**, vtkImageData*, vtkImageData*, const int[6], const int[6]) override;
  const char* GetStageName() override { return "a Draw Map"; }

  // Defaults from the core's parameter structs, set in the constructor.
  double Exponent;
  double SigmaFraction;
  int DetailMapping; // defaults from core::DetailParameters, set in the constructor
  double FullDetailShare;
  double OmittedShare;
  int FocusMode = NO_FOCUS;
  double FocusPoint[3] = { 0.0, 0.0, 0.0 };
  double FocusRadius = 0.0;
  char* FocusMaskArrayName = nullptr;
  double FocusWeight;
  vtkTypeBool Uniform = 0;
  char* OutputArrayName = nullptr;

private:
  vtkDrawMap(const vtkDrawMap&) = delete;
  void operator=(const vtkDrawMap&) = delete;
};

#endif
