// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPencilStrokes
 * @brief   Steps 6-7 of Hata et al. (2012): noise pyramid, LIC pyramid, blend.
 *
 * The multi-contrast pyramid PI(0..N) of the grey image (as vtkMultiResolutionImage
 * makes it), the noise pyramid by the paper's dithering rule (NP(n) = 0 where
 * 1 + (n / N)(PI(n) - 1) < T, T seeded uniform noise: no black at layer 0, the full tone
 * at layer N), each noise layer convolved along the orientation field resampled to that
 * layer (KernelHalfLength layer pixels: wide, rough strokes once low layers are
 * up-sampled), then blended by the Draw Map. Adds the float point array "Strokes".
 * The same Seed gives the same drawing.
 *
 * Input arrays: 0 = the image (active scalars), 1 = "DrawMap", 2 = "Orientation".
 */
#ifndef vtkPencilStrokes_h
#define vtkPencilStrokes_h

#include "AccentPencilFiltersModule.h" // for export macro
#include "vtkPencilStageAlgorithm.h"

class ACCENTPENCILFILTERS_EXPORT vtkPencilStrokes : public vtkPencilStageAlgorithm
{
public:
  static vtkPencilStrokes* New();
  vtkTypeMacro(vtkPencilStrokes, vtkPencilStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Pyramid depth N. Default 3.
  vtkSetClampMacro(Depth, int, 0, 8);
  vtkGetMacro(Depth, int);
  ///@}

  ///@{
  /// Contrast gains of the pyramid (see vtkMultiResolutionImage). Defaults 1.5, 0.5.
  virtual void SetContrastTop(double value); // refuses NaN, clamps to [0.0, 4.0]
  vtkGetMacro(ContrastTop, double);
  virtual void SetContrastBottom(double value); // refuses NaN, clamps to [0.0, 4.0]
  vtkGetMacro(ContrastBottom, double);
  ///@}

  ///@{
  /// LIC half length at every layer, in that layer's pixels. Default 10 (the paper).
  vtkSetClampMacro(KernelHalfLength, int, 0, 100);
  vtkGetMacro(KernelHalfLength, int);
  ///@}

  ///@{
  /// Seed of the dithering threshold. Default 1.
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// The LIC algorithm: vtkLineIntegralConvolution::STREAMLINE_REUSE (default: strokes
  /// need no exact LIC, and it is about twice as fast) or PER_PIXEL.
  vtkSetClampMacro(Algorithm, int, 0, 1);
  vtkGetMacro(Algorithm, int);
  ///@}

protected:
  vtkPencilStrokes();
  ~vtkPencilStrokes() override;
  bool ExecuteStage(
    vtkInformationVector**, vtkImageData*, vtkImageData*, const int[6], const int[6]) override;
  const char* GetStageName() override { return "pencil strokes"; }

  // Defaults from the core's parameter structs, set in the constructor.
  int Depth;
  double ContrastTop;
  double ContrastBottom;
  int KernelHalfLength;
  int Seed;
  int Algorithm;

private:
  vtkPencilStrokes(const vtkPencilStrokes&) = delete;
  void operator=(const vtkPencilStrokes&) = delete;
};

#endif
