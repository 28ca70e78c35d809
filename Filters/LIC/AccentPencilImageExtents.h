// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AccentPencilImageExtents.h
 * @brief Extent negotiation every AccentPencil filter shares (private, not wrapped).
 *
 * Which plane a 2D image lies in, the extent a piece request stands for, how far to pad
 * a requested extent (and asking the inputs for it), the start of every RequestData, and
 * what an aborted run leaves.
 */
#ifndef AccentPencilImageExtents_h
#define AccentPencilImageExtents_h

#include <string>

class vtkAlgorithm;
class vtkDataObject;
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

/// The plane of an image's extent (XY for a 3D volume, which BeginImageRequest rejects).
ImagePlane PlaneOf(vtkImageData* image);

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

} // namespace plumbing
} // namespace accentpencil

#endif
