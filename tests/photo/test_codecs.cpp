// The photo codecs (libpng, libjpeg-turbo, libtiff) against files written by other writers:
// OpenCV's imgcodecs and libtiff itself, for the layouts a camera or a scanner produces.
#include <gtest/gtest.h>
#include <tiffio.h>
#include <zlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/codecs.hpp"
#include "bodymodel/photo/read_photo.hpp"

using namespace bodymodel;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bodymodel-codecs-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A 24 × 16 ramp: value = (3·column + 5·row) mod 256, scaled to the depth's full range.
cv::Mat ramp(int type) {
  cv::Mat m(16, 24, type);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) {
      const double v = ((3 * c + 5 * r) % 256) / 255.0;
      if (m.depth() == CV_8U) m.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(std::lround(v * 255));
      if (m.depth() == CV_16U) m.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(std::lround(v * 65535));
      if (m.depth() == CV_32F) m.at<float>(r, c) = static_cast<float>(v);
    }
  return m;
}

// Writes `m` (grey) as a TIFF with libtiff: in strips, or in 16 × 16 tiles.
void writeTiff(const fs::path& path, const cv::Mat& m, bool tiled, std::uint16_t photometric = PHOTOMETRIC_MINISBLACK) {
  TIFF* t = TIFFOpen(path.c_str(), "w");
  ASSERT_NE(t, nullptr);
  const int bits = static_cast<int>(m.elemSize1() * 8);
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, m.cols);
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, m.rows);
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, bits);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 1);
  TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, m.depth() == CV_32F ? SAMPLEFORMAT_IEEEFP : SAMPLEFORMAT_UINT);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, photometric);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  if (tiled) {
    TIFFSetField(t, TIFFTAG_TILEWIDTH, 16);
    TIFFSetField(t, TIFFTAG_TILELENGTH, 16);
    std::vector<unsigned char> tile(static_cast<std::size_t>(TIFFTileSize(t)), 0);
    const std::size_t px = m.elemSize();
    for (int y = 0; y < m.rows; y += 16)
      for (int x = 0; x < m.cols; x += 16) {
        std::fill(tile.begin(), tile.end(), 0);
        for (int r = 0; r < 16 && y + r < m.rows; ++r)
          std::memcpy(tile.data() + r * 16 * px, m.ptr(y + r) + x * px, std::min(16, m.cols - x) * px);
        TIFFWriteTile(t, tile.data(), x, y, 0, 0);
      }
  } else {
    TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, 5);
    for (int r = 0; r < m.rows; ++r) TIFFWriteScanline(t, const_cast<unsigned char*>(m.ptr(r)), r, 0);
  }
  TIFFClose(t);
}

// The grey levels the reader should give for a ramp of this type.
void expectRamp(const photo::Image& image, double tolerance, bool inverted = false) {
  ASSERT_EQ(image.width, 24);
  ASSERT_EQ(image.height, 16);
  for (int r = 0; r < 16; ++r)
    for (int c = 0; c < 24; ++c) {
      const double v = ((3 * c + 5 * r) % 256) / 255.0;
      ASSERT_NEAR(image.at(c, r), inverted ? 1.0 - v : v, tolerance) << "pixel " << c << ", " << r;
    }
}

}  // namespace

TEST(PhotoCodecs, TiffGreyInStripsAndTilesOfEightSixteenAndFloatSamples) {
  for (int type : {CV_8UC1, CV_16UC1, CV_32FC1})
    for (bool tiled : {false, true}) {
      const fs::path p = scratch("ramp.tif");
      writeTiff(p, ramp(type), tiled);
      const photo::Image image = photo::readPhoto(p);
      EXPECT_EQ(image.bitDepth, type == CV_8UC1 ? 8 : type == CV_16UC1 ? 16 : 32);
      expectRamp(image, 1e-6);
    }
}

TEST(PhotoCodecs, AMinIsWhiteTiffIsReadAsGreyLevels) {
  const fs::path p = scratch("white.tif");
  writeTiff(p, ramp(CV_8UC1), false, PHOTOMETRIC_MINISWHITE);
  expectRamp(photo::readPhoto(p), 1e-6, true);
}

TEST(PhotoCodecs, ColourPhotosAreReducedToLuminanceWithOpenCvsWeights) {
  // An RGB pixel (R 200, G 100, B 50) written by OpenCV (B, G, R order in memory).
  cv::Mat bgr(4, 4, CV_8UC3, cv::Scalar(50, 100, 200));
  const double luminance = (0.299 * 200 + 0.587 * 100 + 0.114 * 50) / 255.0;
  for (const char* ext : {".png", ".tif"}) {
    const fs::path p = scratch(std::string("colour") + ext);
    ASSERT_TRUE(cv::imwrite(p.string(), bgr));
    const photo::Image image = photo::readPhoto(p);
    EXPECT_EQ(image.channels, 3) << ext;
    EXPECT_NEAR(image.at(2, 2), luminance, 1e-3) << ext;
  }
  // With an alpha channel, which is dropped.
  cv::Mat bgra(4, 4, CV_8UC4, cv::Scalar(50, 100, 200, 128));
  const fs::path p = scratch("alpha.png");
  ASSERT_TRUE(cv::imwrite(p.string(), bgra));
  EXPECT_NEAR(photo::readPhoto(p).at(1, 1), luminance, 1e-3);
}

TEST(PhotoCodecs, PngAndJpegEncodersRoundTripThroughAnIndependentReader) {
  const cv::Mat grey8 = ramp(CV_8UC1), grey16 = ramp(CV_16UC1);
  for (const cv::Mat* m : {&grey8, &grey16})
    for (bool paeth : {false, true}) {
      photo::PngOptions o;
      o.paethOnly = paeth;
      const std::string png = photo::encodePng(*m, o);
      const cv::Mat back = cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data())),
                                        cv::IMREAD_UNCHANGED);
      ASSERT_EQ(back.type(), m->type());
      EXPECT_EQ(cv::countNonZero(back != *m), 0);
    }
  cv::Mat rgb(16, 24, CV_8UC3, cv::Scalar(200, 100, 50));  // R, G, B
  const std::string jpeg = photo::encodeJpeg(rgb, 95);
  const cv::Mat back = cv::imdecode(cv::Mat(1, static_cast<int>(jpeg.size()), CV_8UC1, const_cast<char*>(jpeg.data())), cv::IMREAD_COLOR);
  ASSERT_EQ(back.type(), CV_8UC3);
  const cv::Vec3b px = back.at<cv::Vec3b>(8, 12);  // B, G, R
  EXPECT_NEAR(px[2], 200, 3);
  EXPECT_NEAR(px[1], 100, 3);
  EXPECT_NEAR(px[0], 50, 3);
  // Deterministic: the same image gives the same bytes.
  EXPECT_EQ(photo::encodePng(grey8), photo::encodePng(grey8));
}

TEST(PhotoCodecs, APhotoLargerThanTheLimitIsRefusedBeforeItsPixelsAreRead) {
  // A PNG whose header claims 20000 × 20000 pixels (400 megapixels), with nothing after it.
  std::string png = photo::encodePng(ramp(CV_8UC1));
  auto be32 = [&](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) png[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
  };
  be32(16, 20000);
  be32(20, 20000);  // width and height in IHDR, and the chunk's CRC over its type and data
  be32(29, static_cast<std::uint32_t>(::crc32(0L, reinterpret_cast<const Bytef*>(png.data() + 12), 17)));
  // (the image data that follows is the small image's: the limit is checked before it is read)
  try {
    photo::decodePhoto(png, "huge.png");
    FAIL() << "a 400-megapixel header was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("huge.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("20000 × 20000 pixels"), std::string::npos) << e.what();
  }
  photo::DecodeLimits small;
  small.maxPixels = 100;
  EXPECT_THROW(photo::decodePng(photo::encodePng(ramp(CV_8UC1)), small), photo::DecodeFailure);
  EXPECT_THROW(photo::decodeJpeg(photo::encodeJpeg(ramp(CV_8UC1), 90), small), photo::DecodeFailure);
}
