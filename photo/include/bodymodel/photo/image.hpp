#pragma once
// A reference photo as the photo stages use it: grey levels 0..1 (colour photos are reduced
// to luminance), with what the file held.
#include <cstddef>
#include <string>
#include <vector>

namespace bodymodel::photo {

struct Image {
  std::string source;        // the file (or name) it came from, for messages
  int width = 0, height = 0;
  int channels = 1;          // in the file: 1 grey, 3 colour (an alpha channel is dropped)
  int bitDepth = 8;          // in the file: 8 or 16 (32: floating point TIFF)
  std::vector<float> grey;   // row-major, width × height, 0 black .. 1 full scale

  float at(int column, int row) const { return grey[static_cast<std::size_t>(row) * width + column]; }
};

}  // namespace bodymodel::photo
