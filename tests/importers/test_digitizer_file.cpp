// readDigitizerFile: choosing the reader by extension, and files that cannot be read.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "importers/import_test_util.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(BODYMODEL_TEST_DATA_DIR) / "importers";

Error fileError(const fs::path& path) {
  try {
    readDigitizerFile(path);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << path;
  return Error(ErrorKind::Internal, "no error");
}

TEST(DigitizerFile, TextFixtureInInches) {
  ImportOptions inches;
  inches.scaleToMm = 25.4;
  const fs::path path = kData / "session_inches.txt";
  const DigitizedSession s = readDigitizerFile(path, inches);
  ASSERT_EQ(s.curves.size(), 3u);
  EXPECT_EQ(s.curves[0].role, CurveRole::DorsalRail);
  EXPECT_EQ(s.curves[1].role, CurveRole::VentralRail);
  EXPECT_EQ(s.curves[2].role, CurveRole::Section);
  EXPECT_EQ(s.curves[2].points.size(), 4u);
  EXPECT_NEAR(s.curves[0].points[1].position.z(), 0.3 * 25.4, 1e-12);
  EXPECT_EQ(s.curves[0].points[1].source.str(), path.string() + ":4");
}

TEST(DigitizerFile, CsvAndObjFixturesAgree) {
  const DigitizedSession csv = readDigitizerFile(kData / "session.csv");
  const DigitizedSession obj = readDigitizerFile(kData / "session.obj");
  ASSERT_EQ(csv.curves.size(), 2u);
  ASSERT_EQ(obj.curves.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(csv.curves[c].name, obj.curves[c].name);
    ASSERT_EQ(csv.curves[c].points.size(), obj.curves[c].points.size());
    for (std::size_t i = 0; i < csv.curves[c].points.size(); ++i)
      EXPECT_EQ(csv.curves[c].points[i].position, obj.curves[c].points[i].position);
  }
}

TEST(DigitizerFile, ExtensionIsCaseInsensitive) {
  const fs::path path = fs::temp_directory_path() / ("bodymodel-test-" + std::to_string(::getpid()) + ".XYZ");
  std::ofstream(path) << "1 2 3\n";
  EXPECT_EQ(readDigitizerFile(path).curves.size(), 1u);
  fs::remove(path);
}

// One curve per file, unlabelled: the file's name names the curve (and so its role).
TEST(DigitizerFile, AFileOfOneUnnamedCurveIsNamedAfterTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("bodymodel-test-names-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "back.txt") << "1 2 3\n4 5 6\n";
  std::ofstream(dir / "section 7.csv") << "curve,x,y,z\n,1,2,3\n,4,5,6\n";
  std::ofstream(dir / "two.txt") << "1 2 3\n\n4 5 6\n";
  std::ofstream(dir / "labelled.txt") << "ventral\n1 2 3\n";
  const DigitizedSession back = readDigitizerFile(dir / "back.txt");
  EXPECT_EQ(back.curves[0].name, "back");
  EXPECT_EQ(back.curves[0].role, CurveRole::DorsalRail);
  const DigitizedSession section = readDigitizerFile(dir / "section 7.csv");
  ASSERT_EQ(section.curves.size(), 1u);
  EXPECT_EQ(section.curves[0].role, CurveRole::Section);
  for (const auto& c : readDigitizerFile(dir / "two.txt").curves) EXPECT_EQ(c.name, "") << "two curves: no one name for both";
  EXPECT_EQ(readDigitizerFile(dir / "labelled.txt").curves[0].name, "ventral");
  fs::remove_all(dir);
}

TEST(DigitizerFileErrors, MissingFileIsIoErrorNamingThePath) {
  const Error e = fileError("/nonexistent/dir/cast.txt");
  EXPECT_EQ(e.kind(), ErrorKind::Io);
  EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/cast.txt"), std::string::npos) << e.what();
  EXPECT_EQ(fileError("/nonexistent/cast.igs").kind(), ErrorKind::Io);
}

TEST(DigitizerFileErrors, DirectoryIsIoError) {
  const fs::path dir = fs::temp_directory_path() / ("bodymodel-test-dir-" + std::to_string(::getpid()) + ".csv");
  fs::create_directories(dir);
  const Error e = fileError(dir);
  EXPECT_EQ(e.kind(), ErrorKind::Io);
  EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  fs::remove(dir);
}

TEST(DigitizerFileErrors, UnreadableFileIsIoError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  const fs::path path = fs::temp_directory_path() / ("bodymodel-test-locked-" + std::to_string(::getpid()) + ".txt");
  std::ofstream(path) << "1 2 3\n";
  fs::permissions(path, fs::perms::none);
  const Error e = fileError(path);
  EXPECT_EQ(e.kind(), ErrorKind::Io);
  EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  fs::remove(path);
}

TEST(DigitizerFileErrors, UnknownExtension) {
  const Error e = fileError(kData / "session.docx");
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_NE(std::string(e.what()).find("session.docx"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("expected .txt"), std::string::npos) << e.what();
  EXPECT_EQ(fileError("noextension").kind(), ErrorKind::Input);
}

TEST(DigitizerFileErrors, BadContentNamesFileAndLine) {
  const fs::path path = fs::temp_directory_path() / ("bodymodel-test-bad-" + std::to_string(::getpid()) + ".dat");
  std::ofstream(path) << "# dorsal\n1 2 3\n1 2 3 4\n";
  const Error e = fileError(path);
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(std::string(e.what()).rfind(path.string() + ":3: expected 3 numbers", 0), 0u) << e.what();
  fs::remove(path);
}

}  // namespace
}  // namespace bodymodel
