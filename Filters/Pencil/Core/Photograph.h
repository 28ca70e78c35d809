// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Photograph.h
 * @brief Decoding a photograph file into the 8-bit image the drawing starts from.
 *
 * OpenCV decodes (PNG, JPEG, TIFF, BMP, WebP, PNM, ...); this adds what a drawing tool
 * needs on top: EXIF orientation applied for JPEG, 16-bit and float images brought to
 * 8 bits, transparency composited on white paper, and a clear message for a file that
 * is not an image rather than an empty result.
 */
#ifndef accentpencil_core_Photograph_h
#define accentpencil_core_Photograph_h

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace accentpencil
{
namespace core
{

/// What a decoded photograph is made of, before it is brought to 8 bits.
struct PhotographInfo
{
  int StoredWidth = 0;    ///< the file's size as its header gives it (0 if not known),
  int StoredHeight = 0;   ///< before EXIF orientation or a reduction on reading
  int SourceChannels = 0; ///< 1, 2 (grey + alpha), 3 or 4 (with alpha)
  int SourceBitDepth = 0; ///< 8, 16 or 32 (float)
  bool HadAlpha = false;  ///< transparency was composited on white
  bool TooLarge = false;  ///< refused because of DecodeLimits (the error says which)
};

/// How large a photograph may be, checked on the file's header before decoding.
struct DecodeLimits
{
  /// Refuse a picture of more pixels (after MaxSide's reduction).
  double MaxPixels = 1 << 28;
  /// Refuse a file whose decoding would take more bytes than this (0: no limit). The
  /// decoding of a non-JPEG file is always at full size, even when it is then reduced.
  double MaxDecodedBytes = 0;
  /// > 0: reduce on reading so that the larger side is at most this many pixels (area
  /// averaging; JPEG decodes at 1/2, 1/4 or 1/8 first, which also saves its memory).
  int MaxSide = 0;
};

/// The size a file's header claims, read without decoding.
struct PhotographHeader
{
  int Width = 0, Height = 0; ///< 0 when the format or the header is not recognised
  int BytesPerPixel = 0;     ///< of the decoded picture, an upper bound
  bool Jpeg = false;
};

/**
 * The width and height the header of an encoded PNG, JPEG, BMP, TIFF, PNM or WebP file
 * claims, from its first bytes (nothing is decoded or allocated by the claimed size). A
 * hostile header can claim anything: this is what a memory budget is checked on.
 */
PhotographHeader ReadPhotographHeader(const std::vector<unsigned char>& bytes);

/// True if the file's first bytes are those of a format OpenCV decodes.
bool IsPhotographFile(const std::string& path);

/**
 * Decode the image file at `path` into an 8-bit top-down image: CV_8UC1 for a grey
 * photograph, CV_8UC3 in R, G, B order otherwise. A file larger than `limits` allow is
 * refused from its header, before decoding (OpenCV itself refuses headers claiming more
 * than 2^30 pixels), and again on the decoded size for formats whose header is unknown.
 * An empty Mat and a message in `error` for a missing, unreadable, undecodable or too
 * large file.
 */
cv::Mat DecodePhotograph(const std::string& path, std::string& error,
  PhotographInfo* info = nullptr, const DecodeLimits& limits = DecodeLimits());

}
}

#endif
