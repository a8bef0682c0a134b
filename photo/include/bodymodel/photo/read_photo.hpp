#pragma once
// Reads a reference photo: PNG, JPEG or TIFF, 8 or 16 bit, grey or colour, with OpenCV's
// imgcodecs, which is not linked but opened on the first read (its ~140 libraries would
// otherwise be loaded at every start of a program that links this library).
#include <filesystem>
#include <string_view>

#include "bodymodel/photo/image.hpp"

namespace bodymodel::photo {

// Throws an Input error naming the file when it is missing or unreadable, is no PNG, JPEG or
// TIFF, or is truncated (a PNG without its IEND chunk, a JPEG without its end marker, a TIFF
// its decoder cannot finish); an Internal error when imgcodecs cannot be opened.
Image readPhoto(const std::filesystem::path& path);

// The same from the file's bytes; `name` is used in messages.
Image decodePhoto(std::string_view bytes, const std::string& name);

}  // namespace bodymodel::photo
