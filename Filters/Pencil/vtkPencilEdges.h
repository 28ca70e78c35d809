// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPencilEdges
 * @brief   Step 4 of Hata et al. (2012): edges by adaptive threshold, refined by LIC.
 *
 * ATH = 1 (white) where MI > mean_5x5(MI) - Offset, else 0 (cv::adaptiveThreshold);
 * edge pixels whose 5x5 neighbourhood has a mean edge strength below NoiseThreshold are
 * dropped; the edge image is then convolved along the orientation field (the one LIC
 * kernel, in orientation mode) so edges become coherent pencil lines. Because MI is
 * blurred where the Draw Map is low, edges grow sparser, thinner and lighter away from
 * the focus. Adds the float point array "Edges" in [0, 1] (1 = paper).
 *
 * Input arrays: 0 = MI ("MultiResolution"), 1 = the field ("Orientation").
 */
#ifndef vtkPencilEdges_h
#define vtkPencilEdges_h

#include "AccentPencilFiltersModule.h" // for export macro
#include "vtkPencilStageAlgorithm.h"

class ACCENTPENCILFILTERS_EXPORT vtkPencilEdges : public vtkPencilStageAlgorithm
{
public:
  static vtkPencilEdges* New();
  vtkTypeMacro(vtkPencilEdges, vtkPencilStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// E: the offset below the local mean; larger E, fewer and thinner edges. Default 0.03.
  virtual void SetOffset(double value); // refuses NaN, clamps to [-1.0, 1.0]
  vtkGetMacro(Offset, double);
  ///@}

  ///@{
  /// Mean 5x5 edge strength below which an edge pixel is noise. Default 0.3.
  virtual void SetNoiseThreshold(double value); // refuses NaN, clamps to [0.0, 1.0]
  vtkGetMacro(NoiseThreshold, double);
  ///@}

  ///@{
  /// LIC half length along the field, in pixels. Default 6.
  vtkSetClampMacro(KernelHalfLength, int, 0, 100);
  vtkGetMacro(KernelHalfLength, int);
  ///@}

  ///@{
  /// The LIC algorithm: vtkLineIntegralConvolution::STREAMLINE_REUSE (default: a pencil
  /// line needs no exact LIC, and it is about twice as fast) or PER_PIXEL.
  vtkSetClampMacro(Algorithm, int, 0, 1);
  vtkGetMacro(Algorithm, int);
  ///@}

protected:
  vtkPencilEdges();
  ~vtkPencilEdges() override;
  bool ExecuteStage(
    vtkInformationVector**, vtkImageData*, vtkImageData*, const int[6], const int[6]) override;
  const char* GetStageName() override { return "pencil edges"; }

  // Defaults from the core's parameter structs, set in the constructor.
  double Offset;
  double NoiseThreshold;
  int KernelHalfLength;
  int Algorithm;

private:
  vtkPencilEdges(const vtkPencilEdges&) = delete;
  void operator=(const vtkPencilEdges&) = delete;
};

#endif
