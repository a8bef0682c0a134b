// JPEG with libjpeg(-turbo). Its errors arrive through error_exit, which jumps back here; every
// object with a destructor lives outside the setjmp frames.
#include <csetjmp>
#include <cstdio>  // jpeglib.h needs FILE and size_t first
#include <cstdlib>
#include <cstring>
#include <string>

#include <jpeglib.h>

#include "bodymodel/photo/codecs.hpp"

namespace bodymodel::photo {
namespace {

struct Failure {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
};
void onError(j_common_ptr info) {
  auto* f = reinterpret_cast<Failure*>(info->err);
  (*info->err->format_message)(info, f->message);
  std::longjmp(f->jump, 1);
}
void onMessage(j_common_ptr, int) {}  // warnings (a premature end is padded, as every reader does)

bool readJpeg(jpeg_decompress_struct& jpeg, Failure& failure, std::string_view bytes, cv::Mat& image, const DecodeLimits& limits,
              std::string& problem) {
  if (setjmp(failure.jump)) return false;
  jpeg_create_decompress(&jpeg);
  jpeg_mem_src(&jpeg, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&jpeg, TRUE);
  if (static_cast<long long>(jpeg.image_width) * jpeg.image_height > limits.maxPixels) {
    problem = "the photo is " + std::to_string(jpeg.image_width) + " × " + std::to_string(jpeg.image_height) +
              " pixels, more than this reader takes";
    return true;
  }
  if (jpeg.jpeg_color_space == JCS_CMYK || jpeg.jpeg_color_space == JCS_YCCK) {
    problem = "a CMYK JPEG: expected a grey or colour (RGB) photo";
    return true;
  }
  jpeg.out_color_space = jpeg.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&jpeg);
  image.create(static_cast<int>(jpeg.output_height), static_cast<int>(jpeg.output_width), CV_8UC(jpeg.output_components));
  while (jpeg.output_scanline < jpeg.output_height) {
    JSAMPROW row = image.ptr<JSAMPLE>(static_cast<int>(jpeg.output_scanline));
    jpeg_read_scanlines(&jpeg, &row, 1);
  }
  jpeg_finish_decompress(&jpeg);
  return true;
}

bool writeJpeg(jpeg_compress_struct& jpeg, Failure& failure, const cv::Mat& image, int quality, unsigned char** buffer,
               unsigned long* size) {
  if (setjmp(failure.jump)) return false;
  jpeg_create_compress(&jpeg);
  jpeg_mem_dest(&jpeg, buffer, size);
  jpeg.image_width = static_cast<JDIMENSION>(image.cols);
  jpeg.image_height = static_cast<JDIMENSION>(image.rows);
  jpeg.input_components = image.channels();
  jpeg.in_color_space = image.channels() == 3 ? JCS_RGB : JCS_GRAYSCALE;
  jpeg_set_defaults(&jpeg);
  jpeg_set_quality(&jpeg, quality, TRUE);
  jpeg_start_compress(&jpeg, TRUE);
  while (jpeg.next_scanline < jpeg.image_height) {
    JSAMPROW row = const_cast<JSAMPLE*>(image.ptr<JSAMPLE>(static_cast<int>(jpeg.next_scanline)));
    jpeg_write_scanlines(&jpeg, &row, 1);
  }
  jpeg_finish_compress(&jpeg);
  return true;
}

}  // namespace

cv::Mat decodeJpeg(std::string_view bytes, const DecodeLimits& limits) {
  jpeg_decompress_struct jpeg{};
  Failure failure{};
  jpeg.err = jpeg_std_error(&failure.manager);
  failure.manager.error_exit = onError;
  failure.manager.emit_message = onMessage;
  cv::Mat image;
  std::string problem;
  const bool read = readJpeg(jpeg, failure, bytes, image, limits, problem);
  jpeg_destroy_decompress(&jpeg);
  if (!read) throw DecodeFailure(std::string("JPEG: ") + failure.message);
  if (!problem.empty()) throw DecodeFailure(problem);
  return image;
}

std::string encodeJpeg(const cv::Mat& image, int quality) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw std::invalid_argument("encodeJpeg: expected an 8-bit grey or RGB image");
  if (quality < 1 || quality > 100) throw std::invalid_argument("encodeJpeg: the quality must be 1..100");
  jpeg_compress_struct jpeg{};
  Failure failure{};
  jpeg.err = jpeg_std_error(&failure.manager);
  failure.manager.error_exit = onError;
  failure.manager.emit_message = onMessage;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  const bool written = writeJpeg(jpeg, failure, image, quality, &buffer, &size);
  jpeg_destroy_compress(&jpeg);
  std::string bytes = written ? std::string(reinterpret_cast<const char*>(buffer), size) : std::string();
  std::free(buffer);
  if (!written) throw std::runtime_error(std::string("libjpeg cannot encode the image: ") + failure.message);
  return bytes;
}

}  // namespace bodymodel::photo
