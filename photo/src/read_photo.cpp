#include "bodymodel/photo/read_photo.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/codecs.hpp"

namespace bodymodel::photo {
namespace {
enum class Format { Png, Jpeg, Tiff, Unknown };

Format formatOf(std::string_view b) {
  if (b.size() >= 8 && b.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8)) return Format::Png;
  if (b.size() >= 3 && b.substr(0, 3) == std::string_view("\xff\xd8\xff", 3)) return Format::Jpeg;
  if (b.size() >= 4 && (b.substr(0, 4) == std::string_view("II*\0", 4) || b.substr(0, 4) == std::string_view("MM\0*", 4)))
    return Format::Tiff;
  return Format::Unknown;
}

// A PNG ends with its IEND chunk; a JPEG with the EOI marker (some cameras pad a few bytes).
bool looksComplete(Format format, std::string_view b) {
  if (format == Format::Png) return b.size() >= 20 && b.substr(b.size() - 8, 4) == "IEND";
  if (format == Format::Jpeg) {
    const std::size_t tail = b.size() > 64 ? b.size() - 64 : 0;
    return b.find("\xff\xd9", tail) != std::string_view::npos;
  }
  return true;
}

[[noreturn]] void fail(const std::string& name, const std::string& what) { throwInputError({name, 0, 0}, what); }
}  // namespace

Image decodePhoto(std::string_view bytes, const std::string& name) {
  const Format format = formatOf(bytes);
  if (format == Format::Unknown) fail(name, "not a PNG, JPEG or TIFF photo (unknown file signature)");
  if (!looksComplete(format, bytes))
    fail(name, fmt::format("the {} photo is truncated (its end is missing; {} bytes): expected the whole file, copy it again", format == Format::Png ? "PNG" : "JPEG",
                           bytes.size()));
  cv::Mat decoded;
  try {
    decoded = format == Format::Png ? decodePng(bytes) : format == Format::Jpeg ? decodeJpeg(bytes) : decodeTiff(bytes);
  } catch (const DecodeFailure& e) {
    fail(name, fmt::format("the photo cannot be decoded (damaged or truncated file: {}): expected a readable PNG, JPEG or TIFF",
                           e.what()));
  }
  if (decoded.empty()) fail(name, "the photo cannot be decoded (damaged or truncated file): expected a readable PNG, JPEG or TIFF");

  Image image;
  image.source = name;
  image.width = decoded.cols;
  image.height = decoded.rows;
  image.channels = decoded.channels() >= 3 ? 3 : 1;
  double scale = 1.0;
  switch (decoded.depth()) {
    case CV_8U: image.bitDepth = 8, scale = 1.0 / 255.0; break;
    case CV_16U: image.bitDepth = 16, scale = 1.0 / 65535.0; break;
    case CV_32F: image.bitDepth = 32, scale = 1.0; break;
    default: fail(name, "unsupported sample type: expected 8 or 16 bit integers or 32-bit floating point");
  }
  // The grey levels are written straight into the image's buffer (a copy element by element
  // took three times as long as decoding the sample's photo).
  image.grey.resize(static_cast<std::size_t>(decoded.cols) * static_cast<std::size_t>(decoded.rows));
  cv::Mat grey(decoded.rows, decoded.cols, CV_32F, image.grey.data());
  if (decoded.channels() == 1) {
    decoded.convertTo(grey, CV_32F, scale);
  } else {
    cv::Mat values;
    decoded.convertTo(values, CV_32F, scale);
    if (values.channels() == 4) cv::cvtColor(values, values, cv::COLOR_RGBA2RGB);
    if (values.channels() == 2) cv::extractChannel(values, grey, 0);  // grey + alpha
    else cv::cvtColor(values, grey, cv::COLOR_RGB2GRAY);
  }
  CV_Assert(grey.data == reinterpret_cast<uchar*>(image.grey.data()));  // written in place, not reallocated
  return image;
}

Image readPhoto(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path.string(), "cannot open the photo (missing or unreadable): expected a PNG, JPEG or TIFF file at this path");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) fail(path.string(), "cannot read the photo");
  const std::string data = bytes.str();
  if (data.empty()) fail(path.string(), "the photo is empty (0 bytes)");
  return decodePhoto(data, path.string());
}

}  // namespace bodymodel::photo
