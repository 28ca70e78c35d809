// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMultiResolutionImage
 * @brief   Steps 2-3 of Hata et al. (2012): the multi-contrast pyramid and the
 *          Multi-Resolution Image MI.
 *
 * The grey image's Gaussian pyramid of depth N (layer N = full resolution, layer 0 =
 * 1 / 2^N), each layer's contrast scaled about the image mean by
 * c(n) = ContrastBottom + (ContrastTop - ContrastBottom) n / N (enhanced at the top,
 * flattened at the bottom: our schedule, the paper gives none), then blended by the
 * Draw Map: r = DM N, layers floor(r) and floor(r) + 1 with weight r - floor(r). So
 * MI = layer N where DM = 1 and layer 0 (up-sampled) where DM = 0. Adds the float
 * point array "MultiResolution" in [0, 1].
 *
 * Input arrays: 0 = the image (active scalars by default), 1 = the Draw Map ("DrawMap").
 */
#ifndef vtkMultiResolutionImage_h
#define vtkMultiResolutionImage_h

#include "AccentPencilFiltersModule.h" // for export macro
#include "vtkPencilStageAlgorithm.h"

class ACCENTPENCILFILTERS_EXPORT vtkMultiResolutionImage : public vtkPencilStageAlgorithm
{
public:
  static vtkMultiResolutionImage* New();
  vtkTypeMacro(vtkMultiResolutionImage, vtkPencilStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Pyramid depth N. Default 3.
  vtkSetClampMacro(Depth, int, 0, 8);
  vtkGetMacro(Depth, int);
  ///@}

  ///@{
  /// Contrast gain at layer N (full resolution) and layer 0. Defaults 1.5 and 0.5.
  virtual void SetContrastTop(double value); // refuses NaN, clamps to [0.0, 4.0]
  vtkGetMacro(ContrastTop, double);
  virtual void SetContrastBottom(double value); // refuses NaN, clamps to [0.0, 4.0]
  vtkGetMacro(ContrastBottom, double);
  ///@}

protected:
  vtkMultiResolutionImage();
  ~vtkMultiResolutionImage() override;
  bool ExecuteStage(
    vtkInformationVector**, vtkImageData*, vtkImageData*, const int[6], const int[6]) override;
  const char* GetStageName() override { return "a multi-resolution image"; }

  // Defaults from the core's parameter structs, set in the constructor.
  int Depth;
  double ContrastTop;
  double ContrastBottom;

private:
  vtkMultiResolutionImage(const vtkMultiResolutionImage&) = delete;
  void operator=(const vtkMultiResolutionImage&) = delete;
};

#endif
