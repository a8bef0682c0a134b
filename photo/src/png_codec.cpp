// PNG with libpng. libpng reports errors by longjmp: every object with a destructor lives
// outside the setjmp frames below, and the failure is turned into an exception after the jump.
#include <png.h>
#include <zlib.h>

#include <cstring>
#include <string>
#include <vector>

#include "bodymodel/photo/codecs.hpp"

namespace bodymodel::photo {
namespace {

struct MemoryReader {
  std::string_view bytes;
  std::size_t at = 0;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t size) {
  auto* r = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (size > r->bytes.size() - r->at) png_error(png, "the file ends inside its image data");
  std::memcpy(out, r->bytes.data() + r->at, size);
  r->at += size;
}

// libpng's messages: the first error is kept for the exception, warnings are dropped.
struct Messages {
  char error[200] = {};
};
void onError(png_structp png, png_const_charp message) {
  auto* m = static_cast<Messages*>(png_get_error_ptr(png));
  std::strncpy(m->error, message, sizeof(m->error) - 1);
  png_longjmp(png, 1);
}
void onWarning(png_structp, png_const_charp) {}

// Reads the header and the rows into `image`; false (with the message set) when libpng failed.
bool readPng(png_structp png, png_infop info, cv::Mat& image, std::vector<png_bytep>& rows, const DecodeLimits& limits,
             std::string& problem) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  if (static_cast<long long>(width) * height > limits.maxPixels) {
    problem = "the photo is " + std::to_string(width) + " × " + std::to_string(height) + " pixels, more than this reader takes";
    return true;
  }
  const int colour = png_get_color_type(png, info);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // to the machine's byte order (little-endian here)
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int channels = png_get_channels(png, info), depth = png_get_bit_depth(png, info);
  image.create(static_cast<int>(height), static_cast<int>(width), CV_MAKETYPE(depth == 16 ? CV_16U : CV_8U, channels));
  rows.resize(height);
  for (png_uint_32 r = 0; r < height; ++r) rows[r] = image.ptr<png_byte>(static_cast<int>(r));
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);  // reads to IEND: a damaged chunk after the image shows here
  return true;
}

void appendToString(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}
void flushNothing(png_structp) {}

bool writePng(png_structp png, png_infop info, const cv::Mat& image, const PngOptions& o, std::string& bytes,
              std::vector<png_byte>& row) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &bytes, appendToString, flushNothing);
  png_set_compression_level(png, o.level);
  if (o.runLengthOnly) png_set_compression_strategy(png, Z_RLE);
  if (o.paethOnly) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
  const bool wide = image.depth() == CV_16U;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows), wide ? 16 : 8,
               image.channels() == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t samples = static_cast<std::size_t>(image.cols) * static_cast<std::size_t>(image.channels());
  row.resize(samples * (wide ? 2 : 1));
  for (int r = 0; r < image.rows; ++r) {
    if (wide) {  // PNG stores 16-bit samples big-endian
      const auto* in = image.ptr<std::uint16_t>(r);
      for (std::size_t i = 0; i < samples; ++i) {
        row[2 * i] = static_cast<png_byte>(in[i] >> 8);
        row[2 * i + 1] = static_cast<png_byte>(in[i] & 0xff);
      }
    } else {
      std::memcpy(row.data(), image.ptr<png_byte>(r), samples);
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, info);
  return true;
}

}  // namespace

cv::Mat decodePng(std::string_view bytes, const DecodeLimits& limits) {
  Messages messages;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &messages, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::bad_alloc();
  }
  png_set_user_limits(png, 100000, 100000);
  MemoryReader reader;
  reader.bytes = bytes;
  png_set_read_fn(png, &reader, readFromMemory);
  cv::Mat image;
  std::vector<png_bytep> rows;
  std::string problem;
  const bool read = readPng(png, info, image, rows, limits, problem);
  png_destroy_read_struct(&png, &info, nullptr);
  if (!read) throw DecodeFailure(std::string("PNG: ") + messages.error);
  if (!problem.empty()) throw DecodeFailure(problem);
  return image;
}

std::string encodePng(const cv::Mat& image, const PngOptions& options) {
  if (image.empty() || (image.depth() != CV_8U && image.depth() != CV_16U) || (image.channels() != 1 && image.channels() != 3))
    throw std::invalid_argument("encodePng: expected an 8- or 16-bit grey or RGB image");
  Messages messages;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &messages, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::bad_alloc();
  }
  std::string bytes;
  std::vector<png_byte> row;
  const bool written = writePng(png, info, image, options, bytes, row);
  png_destroy_write_struct(&png, &info);
  if (!written) throw std::runtime_error(std::string("libpng cannot encode the image: ") + messages.error);
  return bytes;
}

}  // namespace bodymodel::photo
