#pragma once
// The photo file formats, decoded and encoded with their reference libraries (libpng,
// libjpeg-turbo, libtiff) rather than OpenCV's imgcodecs: imgcodecs brings some 140 shared
// libraries (GDAL among them) whose loading cost a build with a photo 60–110 ms, more than
// decoding the photo itself (docs/dependencies.md). The simulator writes its photos with them too.
//
// Each decoder returns the file's samples as they are stored (8 or 16 bit integers, or 32-bit
// float for TIFF), 1 to 4 channels in the file's order (grey, grey+alpha, RGB, RGBA), or
// throws a DecodeFailure saying what is wrong with the bytes.
#include <stdexcept>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

namespace bodymodel::photo {

struct DecodeFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DecodeLimits {
  long long maxPixels = 100'000'000;  // a larger photo is refused before its memory is taken (10000 × 10000)
};

cv::Mat decodePng(std::string_view bytes, const DecodeLimits& limits = {});
cv::Mat decodeJpeg(std::string_view bytes, const DecodeLimits& limits = {});
cv::Mat decodeTiff(std::string_view bytes, const DecodeLimits& limits = {});

struct PngOptions {
  int level = 6;              // zlib's compression level, 0..9
  bool runLengthOnly = false; // zlib's Z_RLE strategy: as small on smooth images, and faster
  bool paethOnly = false;     // every row Paeth-filtered, rather than libpng trying each filter per row
                              // (on a photo a fifth of the time at level 1, 1.3 times the bytes of level 6)
};

// PNG bytes of an 8- or 16-bit grey (CV_8UC1, CV_16UC1) or RGB (CV_8UC3, CV_16UC3, in R, G, B
// order) image.
std::string encodePng(const cv::Mat& image, const PngOptions& options = {});

// JPEG bytes of an 8-bit grey or RGB image at `quality` (1..100).
std::string encodeJpeg(const cv::Mat& image, int quality);

}  // namespace bodymodel::photo
