// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSaliencyMap
 * @brief   Where a viewer looks in a 2D photograph: the Itti, Koch & Niebur (1998)
 *          saliency map, alone or with faces and a centre prior.
 *
 * Adds a float point array (default "Saliency", in [0, 1]) to a copy of the input's
 * arrays: where a viewer's attention goes first. Optionally also the three conspicuity
 * maps "IntensityConspicuity", "ColorConspicuity" and "OrientationConspicuity".
 *
 * Model (see Filters/Pencil/Core/Attention.h):
 * - ITTI_1998: the paper's attention model, the Itti map alone. With Normalization
 *   GLOBAL_1998 this is Hata et al.'s model exactly (with the colour fix written in
 *   Filters/Pencil/Core/Saliency.h).
 * - ITTI_WITH_CUES (default): the cues Hata et al. name as their future work (§5.4),
 *   combined as Judd et al. (2009) do: S = SaliencyWeight x Itti + FaceWeight x faces +
 *   CenterPriorWeight x centre prior, divided by its maximum. Each cue is also an output
 *   array, so a user sees what drove the map: "IttiSaliency", "FaceAttention" (a blob the
 *   size of each face OpenCV's cascades find: frontal and profile human faces, cat faces)
 *   and "CenterPrior"; the field data "FaceCount" gives the number of faces found. The
 *   cascades are read from FaceCascadeDirectory (default: the folder found at build
 *   time, Debian's /usr/share/opencv4 from `opencv-data`); when they are missing the face
 *   cue is left out with a warning.
 * The defaults were chosen on human eye fixations and labelled subjects; the README
 * gives the figures and `accentpencil-attention` reproduces them.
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
 * in Filters/Pencil/Core/Saliency.h. Images too small for 9 levels use as many as fit, with a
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

  enum Models
  {
    ITTI_1998 = 0,
    ITTI_WITH_CUES = 1
  };
  enum Normalizations
  {
    GLOBAL_1998 = 0,   ///< N(.) of Itti, Koch & Niebur 1998
    ITERATIVE_2001 = 1 ///< iterative DoG competition, Itti & Koch 2000/2001
  };

  ///@{
  /// The attention model: ITTI_1998 or ITTI_WITH_CUES (default).
  vtkSetClampMacro(Model, int, ITTI_1998, ITTI_WITH_CUES);
  vtkGetMacro(Model, int);
  void SetModelToItti1998() { this->SetModel(ITTI_1998); }
  void SetModelToIttiWithCues() { this->SetModel(ITTI_WITH_CUES); }
  ///@}

  ///@{
  /// How the feature and conspicuity maps are normalized before they are summed:
  /// GLOBAL_1998 (the paper's N(.)) or ITERATIVE_2001 (default; sparser, more selective).
  vtkSetClampMacro(Normalization, int, GLOBAL_1998, ITERATIVE_2001);
  vtkGetMacro(Normalization, int);
  void SetNormalizationToGlobal1998() { this->SetNormalization(GLOBAL_1998); }
  void SetNormalizationToIterative2001() { this->SetNormalization(ITERATIVE_2001); }
  ///@}

  ///@{
  /// Rounds of the iterative normalization. Default 1: on the fixation and subject
  /// benchmark 1, 2 and 3 score alike, and more rounds let items at the border win
  /// pop-out scenes.
  vtkSetClampMacro(NormalizationIterations, int, 1, 20);
  vtkGetMacro(NormalizationIterations, int);
  ///@}

  ///@{
  /// The larger side, in pixels, the map is computed at (core::SaliencyParameters::
  /// WorkingSize): a larger photo is reduced to it first and the maps are up-sampled
  /// back, so the model judges every photo at the scale it was measured on, with far
  /// less memory. Default 1024; 0 computes at the photo's own size.
  vtkSetClampMacro(WorkingSize, int, 0, 65536);
  vtkGetMacro(WorkingSize, int);
  ///@}

  ///@{
  /// ITTI_WITH_CUES: the weights of the Itti map, the faces and the centre prior.
  /// Defaults 1, 1 and 1 (only their ratios matter); a cue of weight 0 is not computed.
  virtual void SetSaliencyWeight(double value); // refuses NaN, clamps to [0.0, 10.0]
  vtkGetMacro(SaliencyWeight, double);
  virtual void SetFaceWeight(double value); // refuses NaN, clamps to [0.0, 10.0]
  vtkGetMacro(FaceWeight, double);
  virtual void SetCenterPriorWeight(double value); // refuses NaN, clamps to [0.0, 10.0]
  vtkGetMacro(CenterPriorWeight, double);
  ///@}

  ///@{
  /// ITTI_WITH_CUES: the centre prior's sigma, a fraction of the width and of the
  /// height. Default 0.2.
  virtual void SetCenterPriorSigma(double value); // refuses NaN, clamps to [0.01, 10.0]
  vtkGetMacro(CenterPriorSigma, double);
  ///@}

  ///@{
  /// ITTI_WITH_CUES: look for human faces (frontal and profile; default on) and cat
  /// faces (default off: it costs more than the rest of the map and found none of the
  /// cats of the subject benchmark).
  vtkSetMacro(DetectHumanFaces, vtkTypeBool);
  vtkGetMacro(DetectHumanFaces, vtkTypeBool);
  vtkBooleanMacro(DetectHumanFaces, vtkTypeBool);
  vtkSetMacro(DetectCatFaces, vtkTypeBool);
  vtkGetMacro(DetectCatFaces, vtkTypeBool);
  vtkBooleanMacro(DetectCatFaces, vtkTypeBool);
  ///@}

  ///@{
  /// The folder with OpenCV's haarcascades/ and lbpcascades/. Default empty: the folder
  /// found at build time (Debian: /usr/share/opencv4).
  vtkSetStringMacro(FaceCascadeDirectory);
  vtkGetStringMacro(FaceCascadeDirectory);
  ///@}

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
  virtual void SetIntensityWeight(double value); // refuses NaN, clamps to [0.0, 10.0]
  vtkGetMacro(IntensityWeight, double);
  virtual void SetColorWeight(double value); // refuses NaN, clamps to [0.0, 10.0]
  vtkGetMacro(ColorWeight, double);
  virtual void SetOrientationWeight(double value); // refuses NaN, clamps to [0.0, 10.0]
  vtkGetMacro(OrientationWeight, double);
  ///@}

  ///@{
  /// Gabor wavelength, sigma (pixels of a pyramid level) and aspect ratio.
  /// Defaults 6, 2.4 and 0.5.
  virtual void SetGaborWavelength(double value); // refuses NaN, clamps to [1.0, 64.0]
  vtkGetMacro(GaborWavelength, double);
  virtual void SetGaborSigma(double value); // refuses NaN, clamps to [0.3, 32.0]
  vtkGetMacro(GaborSigma, double);
  virtual void SetGaborAspectRatio(double value); // refuses NaN, clamps to [0.05, 4.0]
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

  // Defaults from core::AttentionParameters, set in the constructor.
  int Model;
  int Normalization;
  int NormalizationIterations;
  int WorkingSize;
  double SaliencyWeight;
  double FaceWeight;
  double CenterPriorWeight;
  double CenterPriorSigma;
  vtkTypeBool DetectHumanFaces;
  vtkTypeBool DetectCatFaces;
  char* FaceCascadeDirectory = nullptr;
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
