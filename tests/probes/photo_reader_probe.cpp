// Checks that a program linking bodymodel::photo does not load OpenCV's imgcodecs at start,
// and loads it when it reads a photo: prints both and exits 0 only when that holds.
// Usage: photo_reader_probe PHOTO
#include <cstdio>
#include <fstream>
#include <string>

#include "bodymodel/error.hpp"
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
  } catch (const bodymodel::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  const bool afterReading = imgcodecsLoaded();
  std::printf("imgcodecs loaded at start: %s; after reading: %s\n", atStart ? "yes" : "no", afterReading ? "yes" : "no");
  return !atStart && afterReading ? 0 : 1;
}
