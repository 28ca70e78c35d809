// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhotographReader
 * @brief   Reads a photograph (PNG, JPEG, TIFF, BMP, WebP, PNM, ...) as a 2D image.
 *
 * Decoded by OpenCV, in the orientation a viewer expects: EXIF orientation applied for
 * JPEG, the top row of the photograph at the top of the image (VTK's y grows upwards),
 * transparency composited on white paper, 16-bit and float files brought to 8 bits.
 * The point array "Photograph" (unsigned char, 3 components R, G, B, or 1 for a grey
 * photograph) is the active scalars, so every AccentPencil filter takes it by default.
 *
 * A missing, damaged or non-image file, or one larger than MaximumPixels or
 * MaximumDecodedBytes allow (checked on the file's header, before decoding), is an error
 * with a message naming the file, and an empty output. MaximumSide reduces a large
 * photograph on reading.
 */
#ifndef vtkPhotographReader_h
#define vtkPhotographReader_h

#include "AccentPencilFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <memory> // for std::unique_ptr

class ACCENTPENCILFILTERS_EXPORT vtkPhotographReader : public vtkImageAlgorithm
{
public:
  static vtkPhotographReader* New();
  vtkTypeMacro(vtkPhotographReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The photograph's path. Default none.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /// Largest photograph accepted, in pixels. Default 2^28 (16384 x 16384).
  virtual void SetMaximumPixels(double value); // refuses NaN, clamps to [1.0, 1.0e12]
  vtkGetMacro(MaximumPixels, double);
  ///@}

  ///@{
  /// > 0: reduce the photograph on reading so that its larger side is at most this many
  /// pixels (area averaging; JPEG decodes at 1/2, 1/4 or 1/8 first). Default 0, full size.
  vtkSetClampMacro(MaximumSide, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumSide, int);
  ///@}

  ///@{
  /// > 0: refuse a file whose decoding would take more bytes (estimated from its header).
  /// Default 0, no limit.
  virtual void SetMaximumDecodedBytes(double value); // refuses NaN, clamps to [0, 1e15]
  vtkGetMacro(MaximumDecodedBytes, double);
  ///@}

  ///@{
  /// After a read: true if the file was refused as too large (the error says by which
  /// limit), and the size its header claims (0 x 0 if its format's header is not known).
  vtkGetMacro(RefusedAsTooLarge, bool);
  vtkGetVector2Macro(SizeInFile, int);
  ///@}

  /// 1 if the file starts like an image OpenCV decodes (only its header is read), else 0.
  static int CanReadFile(const char* fileName);

protected:
  vtkPhotographReader();
  ~vtkPhotographReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  double MaximumPixels = 268435456.0;
  int MaximumSide = 0;
  double MaximumDecodedBytes = 0.0;
  bool RefusedAsTooLarge = false;
  int SizeInFile[2] = { 0, 0 };

private:
  vtkPhotographReader(const vtkPhotographReader&) = delete;
  void operator=(const vtkPhotographReader&) = delete;

  struct Decoded;
  // The decoded photograph, kept from RequestInformation (which needs its size) to
  // RequestData, and reused while the file and the settings are unchanged.
  std::unique_ptr<Decoded> Photograph;
};

#endif
