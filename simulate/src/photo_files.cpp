// The simulated photo as PNG (libpng) or JPEG (libjpeg), not through OpenCV's imgcodecs:
// imgcodecs brings some 140 shared libraries (GDAL among them) that would cost every start of
// the program 60 ms or more, and the simulator is linked into it.
#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <jpeglib.h>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/simulate/photo_render.hpp"
#include "bodymodel/text_file.hpp"

namespace bodymodel {
namespace {
void requirePixels(const LateralPhoto& photo) {
  if (photo.width <= 0 || photo.height <= 0 || (photo.channels != 1 && photo.channels != 3) ||
      photo.samples.size() != static_cast<std::size_t>(photo.width) * photo.height * photo.channels)
    throwGeometryError("photo has no pixels");
}

struct JpegFailure {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
};
void jpegErrorExit(j_common_ptr info) { std::longjmp(reinterpret_cast<JpegFailure*>(info->err)->jump, 1); }
}  // namespace

// Level 9 with the RLE strategy: small files of these smooth images, quickly.
void writePng(const LateralPhoto& photo, const std::filesystem::path& path) {
  requirePixels(photo);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw Error(ErrorKind::Internal, "libpng: cannot create a PNG writer");
  }
  std::string bytes;
  const auto append = [](png_structp p, png_bytep data, png_size_t size) {
    static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(data), size);
  };
  const std::size_t rowSamples = static_cast<std::size_t>(photo.width) * photo.channels;
  std::vector<png_byte> row(rowSamples * (photo.bitDepth == 16 ? 2 : 1));
  if (setjmp(png_jmpbuf(png))) {  // libpng reports its errors by longjmp
    png_destroy_write_struct(&png, &info);
    throw Error(ErrorKind::Internal, "libpng: cannot encode the photo");
  }
  png_set_write_fn(png, &bytes, append, nullptr);
  png_set_compression_level(png, 9);
  png_set_compression_strategy(png, Z_RLE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(photo.width), static_cast<png_uint_32>(photo.height), photo.bitDepth,
               photo.channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int r = 0; r < photo.height; ++r) {
    const std::uint16_t* in = photo.samples.data() + static_cast<std::size_t>(r) * rowSamples;
    for (std::size_t i = 0; i < rowSamples; ++i) {
      if (photo.bitDepth == 16) {  // PNG stores 16-bit samples big-endian
        row[2 * i] = static_cast<png_byte>(in[i] >> 8);
        row[2 * i + 1] = static_cast<png_byte>(in[i] & 0xff);
      } else {
        row[i] = static_cast<png_byte>(in[i]);
      }
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  writeTextFile(path, bytes);
}

void writeJpeg(const LateralPhoto& photo, const std::filesystem::path& path, int quality) {
  requirePixels(photo);
  if (photo.bitDepth != 8) throwInputError({path.string(), 0, 0}, "JPEG holds 8-bit samples only: write a 16-bit photo as PNG");
  if (quality < 1 || quality > 100) throwInputError({path.string(), 0, 0}, "JPEG quality must be 1..100");
  jpeg_compress_struct jpeg{};
  JpegFailure failure{};
  jpeg.err = jpeg_std_error(&failure.manager);
  failure.manager.error_exit = jpegErrorExit;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  if (setjmp(failure.jump)) {
    jpeg_destroy_compress(&jpeg);
    std::free(buffer);
    throw Error(ErrorKind::Internal, "libjpeg: cannot encode the photo");
  }
  jpeg_create_compress(&jpeg);
  jpeg_mem_dest(&jpeg, &buffer, &size);
  jpeg.image_width = static_cast<JDIMENSION>(photo.width);
  jpeg.image_height = static_cast<JDIMENSION>(photo.height);
  jpeg.input_components = photo.channels;
  jpeg.in_color_space = photo.channels == 3 ? JCS_RGB : JCS_GRAYSCALE;
  jpeg_set_defaults(&jpeg);
  jpeg_set_quality(&jpeg, quality, TRUE);
  jpeg_start_compress(&jpeg, TRUE);
  const std::size_t rowSamples = static_cast<std::size_t>(photo.width) * photo.channels;
  std::vector<JSAMPLE> row(rowSamples);
  while (jpeg.next_scanline < jpeg.image_height) {
    const std::uint16_t* in = photo.samples.data() + jpeg.next_scanline * rowSamples;
    for (std::size_t i = 0; i < rowSamples; ++i) row[i] = static_cast<JSAMPLE>(in[i]);
    JSAMPROW rows[1] = {row.data()};
    jpeg_write_scanlines(&jpeg, rows, 1);
  }
  jpeg_finish_compress(&jpeg);
  jpeg_destroy_compress(&jpeg);
  const std::string bytes(reinterpret_cast<const char*>(buffer), size);
  std::free(buffer);
  writeTextFile(path, bytes);
}

}  // namespace bodymodel
