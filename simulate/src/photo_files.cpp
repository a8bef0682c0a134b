// The simulated photo as PNG or JPEG, with bodymodel::photo's encoders (libpng, libjpeg), not
// through OpenCV's imgcodecs: imgcodecs brings some 140 shared libraries (GDAL among them) that
// would cost every start of the program 60 ms or more, and the simulator is linked into it.
#include <opencv2/core.hpp>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/codecs.hpp"
#include "bodymodel/simulate/photo_render.hpp"
#include "bodymodel/text_file.hpp"

namespace bodymodel {
namespace {
// The photo's samples as an image of its depth (8 or 16 bit) and channels (grey or R, G, B).
cv::Mat pixels(const LateralPhoto& photo) {
  if (photo.width <= 0 || photo.height <= 0 || (photo.channels != 1 && photo.channels != 3) ||
      photo.samples.size() != static_cast<std::size_t>(photo.width) * photo.height * photo.channels)
    throwGeometryError("photo has no pixels");
  const cv::Mat wide(photo.height, photo.width, CV_16UC(photo.channels), const_cast<std::uint16_t*>(photo.samples.data()));
  if (photo.bitDepth == 16) return wide.clone();
  cv::Mat narrow;
  wide.convertTo(narrow, CV_8U);  // the samples are 0..255 already
  return narrow;
}
}  // namespace

// Level 9 with the RLE strategy: small files of these smooth images, quickly.
void writePng(const LateralPhoto& photo, const std::filesystem::path& path) {
  photo::PngOptions options;
  options.level = 9;
  options.runLengthOnly = true;
  writeTextFile(path, photo::encodePng(pixels(photo), options));
}

void writeJpeg(const LateralPhoto& photo, const std::filesystem::path& path, int quality) {
  if (photo.bitDepth != 8) throwInputError({path.string(), 0, 0}, "JPEG holds 8-bit samples only: write a 16-bit photo as PNG");
  if (quality < 1 || quality > 100) throwInputError({path.string(), 0, 0}, "JPEG quality must be 1..100");
  writeTextFile(path, photo::encodeJpeg(pixels(photo), quality));
}

}  // namespace bodymodel
