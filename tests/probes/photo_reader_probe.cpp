// Checks that a program linking bodymodel::photo never loads OpenCV's imgcodecs (and its ~140
// libraries), at start or when it reads and writes photos: the codecs are libpng, libjpeg and
// libtiff. Prints what it saw and exits 0 only when that holds.
// Usage: photo_reader_probe PHOTO
#include <cstdio>
#include <fstream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/codecs.hpp"
#include "bodymodel/photo/read_photo.hpp"

namespace {
bool imgcodecsLoaded() {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (line.find("libopencv_imgcodecs") != std::string::npos) return true;
  return false;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: photo_reader_probe PHOTO\n");
    return 2;
  }
  const bool atStart = imgcodecsLoaded();
  try {
    const bodymodel::photo::Image image = bodymodel::photo::readPhoto(argv[1]);
    std::printf("read %d x %d\n", image.width, image.height);
    const cv::Mat grey(image.height, image.width, CV_32F, const_cast<float*>(image.grey.data()));
    cv::Mat bytes;
    grey.convertTo(bytes, CV_8U, 255.0);
    std::printf("wrote %zu PNG bytes, %zu JPEG bytes\n", bodymodel::photo::encodePng(bytes).size(),
                bodymodel::photo::encodeJpeg(bytes, 85).size());
  } catch (const bodymodel::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  const bool afterReading = imgcodecsLoaded();
  std::printf("imgcodecs loaded at start: %s; after reading and writing: %s\n", atStart ? "yes" : "no", afterReading ? "yes" : "no");
  return !atStart && !afterReading ? 0 : 1;
}
