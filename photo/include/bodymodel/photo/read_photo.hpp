#pragma once
// Reads a reference photo: PNG, JPEG or TIFF, 8 or 16 bit (or 32-bit float TIFF), grey or
// colour, with libpng, libjpeg-turbo and libtiff (bodymodel/photo/codecs.hpp).
#include <filesystem>
#include <string_view>

#include "bodymodel/photo/image.hpp"

namespace bodymodel::photo {

// Throws an Input error naming the file when it is missing or unreadable, is no PNG, JPEG or
// TIFF, or is truncated (a PNG without its IEND chunk, a JPEG without its end marker, a TIFF
// its decoder cannot finish), or is larger than 100 megapixels.
Image readPhoto(const std::filesystem::path& path);

// The same from the file's bytes; `name` is used in messages.
Image decodePhoto(std::string_view bytes, const std::string& name);

}  // namespace bodymodel::photo
