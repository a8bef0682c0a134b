// TIFF with libtiff, read from memory. Grey and RGB(A) images of 8- or 16-bit integers or
// 32-bit floats, in strips or tiles, are read as stored; anything else libtiff can render
// (palette, YCbCr, bilevel, separate planes ...) is read as 8-bit RGBA.
#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bodymodel/photo/codecs.hpp"

namespace bodymodel::photo {
namespace {

struct Memory {
  std::string_view bytes;
  toff_t at = 0;
  std::string error;  // libtiff's first error
};

tmsize_t readMemory(thandle_t h, void* out, tmsize_t size) {
  auto* m = static_cast<Memory*>(h);
  if (size < 0 || m->at >= m->bytes.size()) return 0;
  const auto n = static_cast<tmsize_t>(std::min<toff_t>(static_cast<toff_t>(size), m->bytes.size() - m->at));
  std::memcpy(out, m->bytes.data() + m->at, static_cast<std::size_t>(n));
  m->at += static_cast<toff_t>(n);
  return n;
}
tmsize_t writeNothing(thandle_t, void*, tmsize_t) { return 0; }
toff_t seekMemory(thandle_t h, toff_t offset, int whence) {
  auto* m = static_cast<Memory*>(h);
  const toff_t base = whence == SEEK_CUR ? m->at : whence == SEEK_END ? m->bytes.size() : 0;
  m->at = base + offset;
  return m->at;
}
int closeNothing(thandle_t) { return 0; }
toff_t sizeOfMemory(thandle_t h) { return static_cast<Memory*>(h)->bytes.size(); }
int mapNothing(thandle_t, void**, toff_t*) { return 0; }
void unmapNothing(thandle_t, void*, toff_t) {}

int onError(TIFF*, void* user, const char*, const char* format, va_list args) {
  auto* m = static_cast<Memory*>(user);
  if (m->error.empty()) {
    char text[256];
    std::vsnprintf(text, sizeof(text), format, args);
    m->error = text;
  }
  return 1;  // handled: not passed on to libtiff's global handler (stderr)
}
int onWarning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

struct Closer {
  void operator()(TIFF* t) const { TIFFClose(t); }
};

[[noreturn]] void fail(const Memory& m, const std::string& what) {
  throw DecodeFailure("TIFF: " + what + (m.error.empty() ? std::string() : " (" + m.error + ")"));
}

// The samples as stored, for the layouts read directly; an empty Mat when the layout is another.
cv::Mat readAsStored(TIFF* tiff, const Memory& memory, std::uint32_t width, std::uint32_t height) {
  std::uint16_t bits = 8, samples = 1, format = SAMPLEFORMAT_UINT, photometric = PHOTOMETRIC_MINISBLACK, planar = PLANARCONFIG_CONTIG;
  TIFFGetFieldDefaulted(tiff, TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLESPERPIXEL, &samples);
  TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLEFORMAT, &format);
  TIFFGetFieldDefaulted(tiff, TIFFTAG_PLANARCONFIG, &planar);
  if (!TIFFGetField(tiff, TIFFTAG_PHOTOMETRIC, &photometric)) photometric = samples >= 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK;
  const bool grey = photometric == PHOTOMETRIC_MINISBLACK || photometric == PHOTOMETRIC_MINISWHITE;
  const bool layout = planar == PLANARCONFIG_CONTIG && samples >= 1 && samples <= 4 && ((grey && samples <= 2) || (photometric == PHOTOMETRIC_RGB && samples >= 3));
  int depth = -1;
  if (format == SAMPLEFORMAT_UINT && bits == 8) depth = CV_8U;
  if (format == SAMPLEFORMAT_UINT && bits == 16) depth = CV_16U;
  if (format == SAMPLEFORMAT_IEEEFP && bits == 32) depth = CV_32F;
  if (!layout || depth < 0) return {};
  cv::Mat image(static_cast<int>(height), static_cast<int>(width), CV_MAKETYPE(depth, samples));
  const std::size_t pixelBytes = image.elemSize();
  if (TIFFIsTiled(tiff)) {
    std::uint32_t tw = 0, th = 0;
    TIFFGetField(tiff, TIFFTAG_TILEWIDTH, &tw);
    TIFFGetField(tiff, TIFFTAG_TILELENGTH, &th);
    if (tw == 0 || th == 0) fail(memory, "a tiled image without its tile size");
    std::vector<unsigned char> tile(static_cast<std::size_t>(TIFFTileSize(tiff)));
    for (std::uint32_t y = 0; y < height; y += th)
      for (std::uint32_t x = 0; x < width; x += tw) {
        if (TIFFReadTile(tiff, tile.data(), x, y, 0, 0) < 0) fail(memory, "a tile cannot be read: the file is damaged or truncated");
        const std::uint32_t rows = std::min(th, height - y), columns = std::min(tw, width - x);
        for (std::uint32_t r = 0; r < rows; ++r)
          std::memcpy(image.ptr(static_cast<int>(y + r)) + x * pixelBytes, tile.data() + r * tw * pixelBytes, columns * pixelBytes);
      }
  } else {
    if (static_cast<std::size_t>(TIFFScanlineSize(tiff)) != width * pixelBytes) return {};
    for (std::uint32_t r = 0; r < height; ++r)
      if (TIFFReadScanline(tiff, image.ptr(static_cast<int>(r)), r, 0) < 0)
        fail(memory, "row " + std::to_string(r) + " cannot be read: the file is damaged or truncated");
  }
  if (photometric == PHOTOMETRIC_MINISWHITE) {  // 0 is white: turned to grey levels
    const double full = depth == CV_32F ? 1.0 : depth == CV_16U ? 65535.0 : 255.0;
    std::vector<cv::Mat> planes;
    cv::split(image, planes);
    planes[0].convertTo(planes[0], -1, -1.0, full);
    cv::merge(planes, image);
  }
  return image;
}

}  // namespace

cv::Mat decodeTiff(std::string_view bytes, const DecodeLimits& limits) {
  Memory memory;
  memory.bytes = bytes;
  std::unique_ptr<TIFFOpenOptions, void (*)(TIFFOpenOptions*)> options(TIFFOpenOptionsAlloc(), TIFFOpenOptionsFree);
  TIFFOpenOptionsSetErrorHandlerExtR(options.get(), onError, &memory);
  TIFFOpenOptionsSetWarningHandlerExtR(options.get(), onWarning, &memory);
  TIFFOpenOptionsSetMaxSingleMemAlloc(options.get(), static_cast<tmsize_t>(std::min<long long>(limits.maxPixels * 16, 1LL << 33)));
  const std::unique_ptr<TIFF, Closer> tiff(TIFFClientOpenExt("photo", "rm", &memory, readMemory, writeNothing, seekMemory,
                                                             closeNothing, sizeOfMemory, mapNothing, unmapNothing, options.get()));
  if (!tiff) fail(memory, "not a readable TIFF file");
  std::uint32_t width = 0, height = 0;
  TIFFGetField(tiff.get(), TIFFTAG_IMAGEWIDTH, &width);
  TIFFGetField(tiff.get(), TIFFTAG_IMAGELENGTH, &height);
  if (width == 0 || height == 0) fail(memory, "the image has no pixels");
  if (static_cast<long long>(width) * height > limits.maxPixels)
    throw DecodeFailure("the photo is " + std::to_string(width) + " × " + std::to_string(height) + " pixels, more than this reader takes");
  cv::Mat image = readAsStored(tiff.get(), memory, width, height);
  if (!image.empty()) return image;
  cv::Mat rgba(static_cast<int>(height), static_cast<int>(width), CV_8UC4);
  if (!TIFFReadRGBAImageOriented(tiff.get(), width, height, rgba.ptr<std::uint32_t>(), ORIENTATION_TOPLEFT, 0))
    fail(memory, "the image cannot be decoded");
  return rgba;  // TIFFGetR/G/B/A order in memory on a little-endian machine: R, G, B, A
}

}  // namespace bodymodel::photo
