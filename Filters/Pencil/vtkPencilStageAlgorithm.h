// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPencilStageAlgorithm
 * @brief   Superclass of the pencil stages: whole-image requests and named input arrays.
 *
 * Every stage of the accentuated drawing reads arrays an earlier stage added (by name,
 * through SetInputArrayToProcess, with the DESIGN's names as defaults) and adds its own.
 * Pyramids and adaptive thresholds need the whole image, so a stage asks for the whole
 * extent and hands each requested piece its part of the result. This class does that
 * once: RequestInformation, RequestUpdateExtent, and the array look-up with a clear
 * error. Subclasses implement ExecuteStage.
 *
 * A stage that reads the photograph reads its values as vtkAccentedPencilDrawing
 * documents (white by scalar type; wider integers by their range; float as 0..1), and
 * its floating-point setters refuse NaN.
 */
#ifndef vtkPencilStageAlgorithm_h
#define vtkPencilStageAlgorithm_h

#include "AccentPencilFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string> // for Warn

class vtkDataArray;
class vtkImageData;
class vtkInformationIntegerKey;

class ACCENTPENCILFILTERS_EXPORT vtkPencilStageAlgorithm : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkPencilStageAlgorithm, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Set (to 1) in the information of every array a stage adds. The plugin's image-array
   * selectors reject arrays that carry it, so in ParaView a stage's photograph selector
   * defaults to the photograph, not to an earlier stage's output (which each stage makes
   * the active scalars, so that it shows on Apply).
   */
  static vtkInformationIntegerKey* STAGE_OUTPUT();

  /// Set STAGE_OUTPUT on every point array of `output` whose name `input` has not.
  static void MarkStageOutputs(vtkImageData* input, vtkImageData* output);

protected:
  vtkPencilStageAlgorithm();
  ~vtkPencilStageAlgorithm() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Compute the stage on the whole `input` and add the result arrays to `output`
   * (already given the requested extent and the input's arrays). Return false after
   * reporting an error with vtkErrorMacro.
   */
  virtual bool ExecuteStage(vtkInformationVector** inputVector, vtkImageData* input,
    vtkImageData* output, const int inputExtent[6], const int outputExtent[6]) = 0;

  /**
   * The array SetInputArrayToProcess(idx, ...) selects (falling back to `defaultName`
   * when ParaView left the name empty), checked to be point data with one of
   * `components` components (0 = any). nullptr, with an error naming `role` and the
   * stage that makes it, otherwise.
   */
  vtkDataArray* GetStageArray(int idx, vtkInformationVector** inputVector, vtkImageData* input,
    const char* defaultName, const char* role, int components1, int components2 = 0,
    int components3 = 0, int components4 = 0);

  /**
   * Report `fraction` of the stage done; false once the user asked to abort
   * (AbortExecute). Long loops pass it to the core as their progress callback.
   */
  bool ReportProgress(double fraction);

  /**
   * What ExecuteStage returns when a core kernel gave no result: false, with an error
   * unless the run was aborted (then RequestData leaves the output empty, no error).
   */
  bool StageStopped();

  /// Report `text` as a warning, unless it is empty.
  void Warn(const std::string& text);

  /// The name used in error messages ("Cannot compute <StageName>: ...").
  virtual const char* GetStageName() = 0;

private:
  vtkPencilStageAlgorithm(const vtkPencilStageAlgorithm&) = delete;
  void operator=(const vtkPencilStageAlgorithm&) = delete;
};

#endif
