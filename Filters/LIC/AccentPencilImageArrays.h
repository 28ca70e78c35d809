// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AccentPencilImageArrays.h
 * @brief Array conversion every AccentPencil filter shares (private, not wrapped).
 *
 * Between vtkImageData's arrays and the VTK-free cores' cv::Mat and float windows: any
 * scalar type and component count in (with what white is for each type, NaN counted),
 * the input arrays checked with a clear error, and the results out, cropped to the
 * requested extent.
 */
#ifndef AccentPencilImageArrays_h
#define AccentPencilImageArrays_h

#include "AccentPencilImageExtents.h" // ImagePlane

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkFloatArray;
class vtkImageData;
class vtkInformation;

namespace accentpencil
{
namespace plumbing
{

/// What ExtractPlaneVectors found, for the LIC's warnings.
struct VectorReading
{
  double Longest = 0.0;      ///< the longest finite vector, in pixels per unit length
  vtkIdType BeyondFloat = 0; ///< vectors too long for a float, lost (unless directionOnly)
};

/**
 * Copy the in-plane components of a 2- or 3-component vector array covering a width x
 * height image into interleaved floats in index units (each component divided by the
 * spacing along its axis), row j at out + j * rowStride (rowStride >= 2 * width).
 * 2-component arrays are taken as (in-plane axis 0, in-plane axis 1). With
 * `directionOnly` (the LIC normalizes), vectors beyond float's range are scaled in double
 * so they keep their direction; otherwise they become infinite (no flow) and are counted
 * in `reading`. False (nothing written) if the array does not have width x height tuples.
 */
bool ExtractPlaneVectors(vtkDataArray* array, const ImagePlane& plane, const double spacing[3],
  int width, int height, float* out, std::int64_t rowStride, bool directionOnly = false,
  VectorReading* reading = nullptr);

/// Copy component `component` of an array covering a width x height image into floats
/// (scalar type converted), row j at out + j * rowStride; false (nothing written) if the
/// array does not have width x height tuples.
bool ExtractComponent(
  vtkDataArray* array, int component, int width, int height, float* out, std::int64_t rowStride);

/**
 * A float array named `name` of `components` components holding the part of a window
 * buffer (laid out on `windowExtent`, `components` values a pixel) that lies in
 * `outputExtent`.
 */
vtkSmartPointer<vtkFloatArray> CropToFloatArray(const char* name, const float* window,
  const int windowExtent[6], const int outputExtent[6], int components = 1);

/// What ArrayToImage made of an array's values, for the stage's warning.
struct PixelReading
{
  vtkIdType NonFinite = 0;   ///< NaN or infinite values, taken as 0
  double White = 1.0;        ///< the value read as white (1 for floating point)
  bool WideIntegers = false; ///< an integer type wider than 16 bits, scaled by its range
  double Largest = 0.0;      ///< the largest value after scaling (> 1 is beyond white)
  /// Sentences for vtkWarningMacro, or "" when the values were read as documented.
  std::string Warning() const;
};

/**
 * An image array as a cv::Mat for the Core: 1 (grey) or 2 (grey + alpha) components give
 * CV_32FC1, 3 (RGB) or 4 (RGBA) give CV_32FC3; alpha is dropped. Values land in [0, 1]
 * by what white is for the type:
 * - unsigned char 255 and unsigned short 65535 (8- and 16-bit photographs), the type's
 *   maximum for the signed 8- and 16-bit types;
 * - wider integers (int, long long: numpy's default) the smallest of 255, 65535 and the
 *   type's maximum that holds every value, as they nearly always carry an 8-bit photo;
 * - floating point 1 (kept as is); values far above 1 get a warning in `reading`.
 * Non-finite values become 0 and are counted. Rows follow VTK's order (row 0 at the
 * image origin). Returns an empty Mat and sets `error` for other component counts.
 */
cv::Mat ArrayToImage(
  vtkDataArray* array, int width, int height, PixelReading& reading, std::string& error);

/// ArrayToImage over `image`'s own plane size (see ArrayToImage).
cv::Mat ImageOf(
  vtkDataArray* array, vtkImageData* image, PixelReading& reading, std::string& error);

/// The luminance (CV_32FC1) of ImageOf: empty, with `error`, for a component count that
/// is not an image's.
cv::Mat GreyOf(vtkDataArray* array, vtkImageData* image, PixelReading& reading, std::string& error);

/// Any array as a CV_32FC1 W x H map of its component `component` (non-finite -> 0).
cv::Mat ArrayToMap(vtkDataArray* array, int width, int height, int component = 0);

/**
 * Check an array chosen by SetInputArrayToProcess: present, point data, and (if
 * `components` is not empty) a number of components in the list. `role` names it in
 * the message, e.g. "vector", "image", "saliency".
 */
bool CheckInputArray(vtkDataArray* array, int association, const char* role,
  const std::vector<int>& components, std::string& error);

/**
 * When no array was found and none was named (ParaView sends an empty name, or the
 * array index as the name, when the input had not been updated yet as the filter was
 * made), fall back to `fallbackName`
 * if given, else to the input's active `attribute` (vtkDataSetAttributes::SCALARS,
 * VECTORS): so a script that makes the whole pipeline at once still works.
 */
vtkDataArray* FallBackToDefaultArray(vtkDataArray* found, vtkInformation* arrayInfo,
  vtkDataSet* input, int attribute, const char* fallbackName, int& association);

/// Add a W x H CV_32F map laid out on `inputExtent` to `output` as float array `name`,
/// cropped to `outputExtent`.
void AddMap(vtkImageData* output, const char* name, const cv::Mat& map, const int inputExtent[6],
  const int outputExtent[6]);

/// A CV_8UC1 map as unsigned char array `name`, laid out and cropped as AddMap.
void AddByteMap(vtkImageData* output, const char* name, const cv::Mat& map,
  const int inputExtent[6], const int outputExtent[6]);

/// A 2- or 3-component vector array as a CV_32FC2 field in index units of the plane.
cv::Mat ArrayToField(vtkDataArray* array, vtkImageData* image);

/// The drawing as "Pencil" (float, [0, 1]) and "PencilRGB" (3 x unsigned char, grey, the
/// active scalars: what a PNG writer and ParaView's Map Scalars off show), as AddMap.
void AddPencil(
  vtkImageData* output, const cv::Mat& pencil, const int inputExtent[6], const int outputExtent[6]);

/// A colour drawing (CV_32FC3 sRGB in [0, 1]) as "PencilColor" (3 x unsigned char, the
/// active scalars), cropped as AddMap.
void AddColorPencil(
  vtkImageData* output, const cv::Mat& color, const int inputExtent[6], const int outputExtent[6]);

/// The attention's field data: "FaceCount" (faces found; left out if < 0, no face cue)
/// and "SaliencyChannels".
void AddAttentionFieldData(vtkImageData* output, int faceCount, bool usedColor);

/// Add a CV_32FC2 index-unit field as a 3-component world vector array `name` (the
/// in-plane components scaled by the spacing, the normal one 0), cropped.
void AddField(vtkImageData* output, const char* name, const cv::Mat& field, vtkImageData* input,
  const int outputExtent[6]);

/// Sets OpenCV's thread count for a scope (n <= 0 leaves it alone).
class ScopedThreadCount
{
public:
  explicit ScopedThreadCount(int n);
  ~ScopedThreadCount();
  ScopedThreadCount(const ScopedThreadCount&) = delete;
  ScopedThreadCount& operator=(const ScopedThreadCount&) = delete;

private:
  int Previous;
  bool Changed;
};

} // namespace plumbing
} // namespace accentpencil

#endif
