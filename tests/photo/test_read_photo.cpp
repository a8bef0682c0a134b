// Reading photos: PNG, JPEG and TIFF, 8 and 16 bit, grey and colour, against the rendered
// samples; a JPEG-compressed photo still meets the calibration and silhouette targets;
// missing, unknown, truncated and damaged files are input errors naming the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/grid_calibration.hpp"
#include "bodymodel/photo/read_photo.hpp"
#include "bodymodel/photo/silhouette.hpp"
#include "photo_test_support.hpp"

using namespace bodymodel;
using namespace bodymodel::phototest;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bodymodel_read_photo_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

// A small rendered photo (the grid area cut down, so that the tests stay quick).
LateralPhoto small(bool colour, int bitDepth) {
  PhotoRenderOptions o;
  o.gridWidthMm = 60.0;
  o.gridHeightMm = 20.0;
  o.colour = colour;
  o.bitDepth = bitDepth;
  static const ParametricBody tiny = [] {
    BodyParameters b = albifronsParameters();
    b.lengthMm = 40.0;
    b.maxHeightMm = 8.0;
    return ParametricBody(b);
  }();
  return renderLateralPhoto(tiny, o);
}

// Largest difference between the read grey levels and the rendered ones (channel mean for
// colour; the reader uses luminance weights, so colour gets a wider tolerance).
double worstDifference(const photo::Image& read, const LateralPhoto& rendered) {
  double worst = 0.0;
  for (int r = 0; r < rendered.height; ++r)
    for (int c = 0; c < rendered.width; ++c) worst = std::max(worst, std::abs(read.at(c, r) - rendered.grey(c, r)));
  return worst;
}

void expectInputErrorNaming(const fs::path& file, const std::string& words) {
  try {
    photo::readPhoto(file);
    FAIL() << "no error for " << file;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(ReadPhoto, PngEightAndSixteenBitGreyAndColour) {
  for (bool colour : {false, true}) {
    for (int depth : {8, 16}) {
      const LateralPhoto p = small(colour, depth);
      const fs::path file = scratch(fmt::format("p{}{}.png", colour ? "c" : "g", depth));
      writePng(p, file);
      const photo::Image read = photo::readPhoto(file);
      EXPECT_EQ(read.source, file.string());
      EXPECT_EQ(read.width, p.width);
      EXPECT_EQ(read.height, p.height);
      EXPECT_EQ(read.channels, colour ? 3 : 1);
      EXPECT_EQ(read.bitDepth, depth);
      EXPECT_LT(worstDifference(read, p), colour ? 0.08 : 1e-6) << file;
    }
  }
}

TEST(ReadPhoto, JpegAndTiff) {
  const LateralPhoto grey = small(false, 8), colour = small(true, 8), deep = small(true, 16);
  const fs::path jpeg = scratch("p.jpg"), jpegColour = scratch("pc.jpeg");
  writeJpeg(grey, jpeg, 90);
  writeJpeg(colour, jpegColour, 90);
  const photo::Image j = photo::readPhoto(jpeg), jc = photo::readPhoto(jpegColour);
  EXPECT_EQ(j.channels, 1);
  EXPECT_EQ(jc.channels, 3);
  EXPECT_EQ(j.bitDepth, 8);
  EXPECT_LT(worstDifference(j, grey), 0.1);  // lossy
  EXPECT_LT(worstDifference(jc, colour), 0.15);
  EXPECT_THROW(writeJpeg(deep, scratch("deep.jpg")), Error);  // JPEG has no 16 bit

  // TIFF, 16-bit colour (written with OpenCV here: the simulator writes PNG and JPEG only).
  cv::Mat rgb(deep.height, deep.width, CV_16UC3, const_cast<std::uint16_t*>(deep.samples.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  const fs::path tiff = scratch("p.tif");
  ASSERT_TRUE(cv::imwrite(tiff.string(), bgr));
  const photo::Image t = photo::readPhoto(tiff);
  EXPECT_EQ(t.bitDepth, 16);
  EXPECT_EQ(t.channels, 3);
  EXPECT_LT(worstDifference(t, deep), 0.08);
}

TEST(ReadPhoto, AJpegCompressedPhotoStillMeetsTheCalibrationAndSilhouetteTargets) {
  PhotoRenderOptions o;
  o.seed = 41;
  const LateralPhoto p = renderLateralPhoto(truthBody(), o);
  const fs::path file = scratch("full.jpg");
  writeJpeg(p, file, 85);
  const photo::Image image = photo::readPhoto(file);
  const photo::GridCalibration c = photo::calibrateGrid(image);
  const photo::Silhouette s = photo::findSilhouette(image, c);
  const double boundary = meanDistance(s.outlinePx, p.outlinePx);
  const Eigen::Vector2d a = p.gridToImage({35.0, 30.0}), b = p.gridToImage({185.0, 30.0});
  const double scaleError = (c.imageToGrid(b) - c.imageToGrid(a)).norm() / 150.0 - 1.0;
  std::printf("JPEG quality 85 (%zu bytes): rms %.3f px, scale error %+.4f %%, mean boundary error %.3f px\n", slurp(file).size(),
              c.rmsPx, 100.0 * scaleError, boundary);
  EXPECT_LE(c.rmsPx, 0.3);
  EXPECT_LE(std::abs(scaleError), 0.001);
  EXPECT_LE(boundary, 1.0);
}

TEST(ReadPhoto, MissingUnknownTruncatedAndDamagedFilesAreInputErrorsNamingTheFile) {
  expectInputErrorNaming(scratch("missing.png"), "cannot open");
  const fs::path text = scratch("notes.png");
  spit(text, "these are no pixels\n");
  expectInputErrorNaming(text, "not a PNG, JPEG or TIFF");
  const fs::path empty = scratch("empty.jpg");
  spit(empty, "");
  expectInputErrorNaming(empty, "empty");

  const LateralPhoto p = small(false, 8);
  const fs::path png = scratch("whole.png"), jpeg = scratch("whole.jpg");
  writePng(p, png);
  writeJpeg(p, jpeg);
  const std::string pngBytes = slurp(png), jpegBytes = slurp(jpeg);
  const fs::path cutPng = scratch("cut.png"), cutJpeg = scratch("cut.jpg");
  spit(cutPng, pngBytes.substr(0, pngBytes.size() / 2));
  spit(cutJpeg, jpegBytes.substr(0, jpegBytes.size() / 2));
  expectInputErrorNaming(cutPng, "truncated");
  expectInputErrorNaming(cutJpeg, "truncated");
  // Damaged inside, complete at the end: the decoder fails.
  std::string damaged = pngBytes;
  for (std::size_t i = 100; i < damaged.size() - 100; i += 7) damaged[i] = static_cast<char>(damaged[i] ^ 0x5a);
  const fs::path bad = scratch("damaged.png");
  spit(bad, damaged);
  expectInputErrorNaming(bad, "cannot be decoded");
  const fs::path cutTiff = scratch("cut.tif");
  cv::Mat m(p.height, p.width, CV_16UC1, const_cast<std::uint16_t*>(p.samples.data())), m8;
  m.convertTo(m8, CV_8U);
  ASSERT_TRUE(cv::imwrite(cutTiff.string(), m8));
  const std::string tiffBytes = slurp(cutTiff);
  spit(cutTiff, tiffBytes.substr(0, tiffBytes.size() / 3));
  expectInputErrorNaming(cutTiff, "cannot be decoded");
  fs::remove_all(scratch("x").parent_path());
}
