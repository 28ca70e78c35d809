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

namespace accentpencil
{
namespace core
{

/// What a decoded photograph is made of, before it is brought to 8 bits.
struct PhotographInfo
{
  int SourceChannels = 0; ///< 1, 2 (grey + alpha), 3 or 4 (with alpha)
  int SourceBitDepth = 0; ///< 8, 16 or 32 (float)
  bool HadAlpha = false;  ///< transparency was composited on white
};

/// True if the file's first bytes are those of a format OpenCV decodes.
bool IsPhotographFile(const std::string& path);

/**
 * Decode the image file at `path` into an 8-bit top-down image: CV_8UC1 for a grey
 * photograph, CV_8UC3 in R, G, B order otherwise. Images larger than `maxPixels`
 * are refused (OpenCV itself refuses headers claiming more than 2^30 pixels before
 * decoding them).
 * An empty Mat and a message in `error` for a missing, unreadable or undecodable file.
 */
cv::Mat DecodePhotograph(const std::string& path, std::string& error,
  PhotographInfo* info = nullptr, double maxPixels = 1 << 28);

}
}

#endif
