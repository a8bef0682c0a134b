// Fuzz target of the photo reader (PNG, JPEG, TIFF through libpng, libjpeg-turbo, libtiff): any
// bytes give an image or a bodymodel::Error, never a crash, and never more memory than the
// reader's pixel limit allows.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/read_photo.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    bodymodel::photo::decodePhoto(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const bodymodel::Error&) {
    // bad input is expected; anything else escapes and counts as a crash
  }
  return 0;
}
