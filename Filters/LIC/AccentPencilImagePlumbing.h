// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AccentPencilImagePlumbing.h
 * @brief The array plumbing every AccentPencil filter shares (private, not wrapped).
 *
 * Between vtkImageData and the VTK-free Core: which plane a 2D image lies in, how
 * far to pad a requested extent, arrays of any scalar type to float windows and back,
 * and passing the input's arrays on to an output of a smaller extent.
 */
#ifndef AccentPencilImagePlumbing_h
#define AccentPencilImagePlumbing_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDataObject;
class vtkDataSet;
class vtkFloatArray;
class vtkImageData;
class vtkInformation;
class vtkInformationVector;

namespace accentpencil
{
namespace plumbing
{

/// The two in-plane axes of a 2D image and the collapsed one.
struct ImagePlane
{
  int Axes[2] = { 0, 1 };
  int Normal = 2;
};

/**
 * The plane of an image with extent `extent`: XY if z is collapsed, else XZ if y is,
 * else YZ if x is. A 3D volume has no plane: false, with a message for the user.
 */
bool FindImagePlane(const int extent[6], ImagePlane& plane, std::string& error);

/// Width and height of `extent` in `plane`.
void PlaneSize(const int extent[6], const ImagePlane& plane, int& width, int& height);

/// Width and height, in its plane, of an image's extent (0 x 0 for a 3D volume).
void ImageSize(vtkImageData* image, int& width, int& height);

/// Grow `extent` by `pad` pixels along the in-plane axes, clamped to `whole`.
void PadExtent(int extent[6], const ImagePlane& plane, int pad, const int whole[6]);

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
 * Give `output` (whose extent is already set) the input's point, cell and field
 * data: shallow copies if the extents agree, else the arrays cropped to the output.
 */
void PassImageData(vtkImageData* input, vtkImageData* output);

/**
 * End a RequestData the user aborted (AbortExecute): no half result is left in
 * `output` (no arrays; an image keeps its extent), and the flag is cleared, since it
 * stops one run, not the filter (VTK 9.2's executive does not clear it). As for any VTK
 * 9.2 filter, the aborted output counts as up to date: the filter runs again once it
 * is modified (ParaView's Apply, a changed parameter, Modified()). Returns 1: an abort
 * is not a failure.
 */
int EndAborted(vtkAlgorithm* algorithm, vtkDataObject* output);

/**
 * Call first in RequestData: an abort asked while the algorithm was idle (ParaView's
 * Abort reaches every filter of the plugin) must not stop its next run, and VTK 9.2's
 * executive does not clear the flag when a run starts.
 */
void ClearStaleAbort(vtkAlgorithm* algorithm);

/**
 * A float array named `name` holding the part of a window buffer (laid out on
 * `windowExtent`) that lies in `outputExtent`.
 */
vtkSmartPointer<vtkFloatArray> CropToFloatArray(
  const char* name, const float* window, const int windowExtent[6], const int outputExtent[6]);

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

/// The plane of an image's extent (XY for a 3D volume, which BeginImageRequest rejects).
ImagePlane PlaneOf(vtkImageData* image);

/// Any array as a CV_32FC1 W x H map of its component `component` (non-finite -> 0).
cv::Mat ArrayToMap(vtkDataArray* array, int width, int height, int component = 0);

/**
 * The output extent a request asks for. A piece request (UpdatePiece, or ParaView under
 * MPI) arrives as UPDATE_PIECE_NUMBER / UPDATE_NUMBER_OF_PIECES with the whole extent as
 * UPDATE_EXTENT; it is translated here into that piece's block of the whole extent (the
 * split vtkExtentTranslator gives readers), so every filter computes only its piece.
 */
void RequestedOutputExtent(vtkInformation* outInfo, const int whole[6], int extent[6]);

/**
 * Ask `portInputs` for `extent` (per connection: clamped to its whole extent) as one
 * piece: upstream readers then deliver the padded extent itself rather than their own
 * split of the image.
 */
void RequestInputExtent(vtkInformationVector* portInputs, const int extent[6]);

/**
 * For filters that need the whole image (global normalisation, large blurs): ask
 * every connection of input port `port` for its whole extent.
 */
void RequestWholeExtent(vtkInformationVector* portInputs);

/// What every image filter's RequestData starts from.
struct ImageRequest
{
  vtkImageData* Input = nullptr;
  vtkImageData* Output = nullptr;
  int InputExtent[6];
  int OutputExtent[6];
  ImagePlane Plane;
  int Width = 0, Height = 0; ///< of the input extent, in the plane
};

/**
 * Start RequestData: fetch input and output, give the output the requested extent and
 * the input's arrays (cropped), find the plane. Returns 1 to go on, 0 for an empty
 * request (the output is left empty: not an error, e.g. an MPI rank without data), and
 * -1 for an error, with `error` set (a 3D volume, a missing input).
 */
int BeginImageRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  ImageRequest& request, std::string& error);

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

/// A 2- or 3-component vector array as a CV_32FC2 field in index units of the plane.
cv::Mat ArrayToField(vtkDataArray* array, vtkImageData* image);

/// The drawing as "Pencil" (float, [0, 1]) and "PencilRGB" (3 x unsigned char, grey, the
/// active scalars: what a PNG writer and ParaView's Map Scalars off show), as AddMap.
void AddPencil(
  vtkImageData* output, const cv::Mat& pencil, const int inputExtent[6], const int outputExtent[6]);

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
