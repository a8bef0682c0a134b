// writeTextFile and writeFileWith: the bytes land as given, and every failure is an Io error
// naming the path.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/text_file.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

class TextFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bodymodel_text_file_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  // The Io error `write` throws; fails the test when it throws nothing or something else.
  template <class Write>
  static Error ioErrorOf(Write write) {
    try {
      write();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Io) << e.what();
      return e;
    }
    ADD_FAILURE() << "no error";
    return Error(ErrorKind::Internal, "no error");
  }

  fs::path dir_;
};

TEST_F(TextFile, WritesTheBytesAsGivenAndReplacesAnOldFile) {
  const fs::path path = dir_ / "a.txt";
  std::ofstream(path) << "an older and much longer content that must not survive\n";
  const char raw[] = "line 1\r\nline 2\n\0binary\xff tail";  // CR, NUL, a high byte, no final newline
  const std::string contents(raw, sizeof raw - 1);
  writeTextFile(path, contents);
  EXPECT_EQ(bytesOf(path), contents);
  writeTextFile(path, "");
  EXPECT_EQ(fs::file_size(path), 0u);
}

TEST_F(TextFile, StreamsWhatTheWriterWrites) {
  const fs::path path = dir_ / "b.txt";
  writeFileWith(path, [](std::ostream& out) { out << "x = " << 42 << '\n'; });
  EXPECT_EQ(bytesOf(path), "x = 42\n");
}

TEST_F(TextFile, AFolderThatDoesNotExistIsAnIoErrorNamingThePath) {
  const fs::path path = dir_ / "missing" / "c.txt";
  const Error e = ioErrorOf([&] { writeTextFile(path, "text"); });
  EXPECT_EQ(e.where().file, path.string());
  EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": cannot open", 0), 0u) << e.what();
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(TextFile, AFullDiskIsAnIoErrorNamingThePath) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const Error e = ioErrorOf([] { writeTextFile("/dev/full", std::string(1 << 16, 'x')); });
  EXPECT_EQ(e.where().file, "/dev/full");
  EXPECT_NE(std::string(e.what()).find("writing the file failed"), std::string::npos) << e.what();
}

TEST_F(TextFile, AnIoErrorOfTheWriterIsRenamedAfterThePathOtherErrorsPassUnchanged) {
  const fs::path path = dir_ / "d.txt";
  const Error io = ioErrorOf([&] {
    writeFileWith(path, [](std::ostream&) { throw Error(ErrorKind::Io, "the stream writer failed"); });
  });
  EXPECT_EQ(std::string(io.what()), path.string() + ": the stream writer failed");
  try {
    writeFileWith(path, [](std::ostream&) { throwGeometryError("not a closed mesh"); });
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Geometry);
    EXPECT_EQ(std::string(e.what()), "not a closed mesh");
  }
}

}  // namespace
}  // namespace bodymodel
