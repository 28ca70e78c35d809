// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGaborOrientationField
 * @brief   Step 5 of Hata et al. (2012): the stroke direction field from Gabor energy.
 *
 * At each layer n = 0..Depth of the grey image's Gaussian pyramid: Gabor energy
 * G_theta at 0/45/90/135 degrees (the same filters as vtkSaliencyMap, one
 * implementation), m = min G_theta, V = sum (G_theta - m) e_theta with 180 degrees for 0
 * where G_135 > max(G_45, G_90), turned by 90 degrees so it runs along the texture
 * (along stripes, along hair), not across. The layers are blended by the Draw Map
 * (r = DM x Depth) into one 3-component point array "Orientation" (world units, the
 * component along the image normal 0). The field is sign-free: give it to a LIC in
 * ORIENTATION mode.
 *
 * Input arrays: 0 = the image (default: active scalars; RGB(A) or grey), 1 = the Draw
 * Map (default "DrawMap"). The whole extent is requested.
 */
#ifndef vtkGaborOrientationField_h
#define vtkGaborOrientationField_h

#include "AccentPencilFiltersModule.h" // for export macro
#include "vtkPencilStageAlgorithm.h"

class ACCENTPENCILFILTERS_EXPORT vtkGaborOrientationField : public vtkPencilStageAlgorithm
{
public:
  static vtkGaborOrientationField* New();
  vtkTypeMacro(vtkGaborOrientationField, vtkPencilStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Pyramid depth N (layers 0..N). Default 3, as in the paper.
  vtkSetClampMacro(Depth, int, 0, 8);
  vtkGetMacro(Depth, int);
  ///@}

  ///@{
  /// Gabor wavelength, sigma (pixels of a layer) and aspect ratio. Defaults 6, 2.4, 0.5.
  virtual void SetGaborWavelength(double value); // refuses NaN, clamps to [1.0, 64.0]
  vtkGetMacro(GaborWavelength, double);
  virtual void SetGaborSigma(double value); // refuses NaN, clamps to [0.3, 32.0]
  vtkGetMacro(GaborSigma, double);
  virtual void SetGaborAspectRatio(double value); // refuses NaN, clamps to [0.05, 4.0]
  vtkGetMacro(GaborAspectRatio, double);
  ///@}

  ///@{
  /// Beyond the paper: Gaussian sigma (pixels of a layer) over which orientations are
  /// averaged, so strokes hatch instead of swirling on fine texture; 0 = the paper's raw
  /// field. Default 3.
  virtual void SetSmoothing(double value); // refuses NaN, clamps to [0.0, 32.0]
  vtkGetMacro(Smoothing, double);
  ///@}

  ///@{
  /// Name of the output array. Default "Orientation".
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

protected:
  vtkGaborOrientationField();
  ~vtkGaborOrientationField() override;
  bool ExecuteStage(
    vtkInformationVector**, vtkImageData*, vtkImageData*, const int[6], const int[6]) override;
  const char* GetStageName() override { return "a Gabor orientation field"; }

  // Defaults from the core's parameter structs, set in the constructor.
  int Depth;
  double GaborWavelength;
  double GaborSigma;
  double GaborAspectRatio;
  double Smoothing;
  char* OutputArrayName = nullptr;

private:
  vtkGaborOrientationField(const vtkGaborOrientationField&) = delete;
  void operator=(const vtkGaborOrientationField&) = delete;
};

#endif
