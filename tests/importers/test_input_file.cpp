// Inputs must be regular files under a size limit: /dev/zero or a FIFO given as a session is
// one clear error at once, never a read until memory runs out or a wait for a writer.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/importers/input_file.hpp"
#include "bodymodel/importers/recipe_reader.hpp"

using namespace bodymodel;
namespace fs = std::filesystem;

namespace {

std::string ioError(const std::function<void()>& read) {
  try {
    read();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io) << e.what();
    return e.what();
  }
  return "no error";
}

class InputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bodymodel_input_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(InputFileTest, ADeviceOrAFifoIsRefusedBeforeReading) {
  fs::create_symlink("/dev/zero", dir_ / "zero.txt");
  ASSERT_EQ(::mkfifo((dir_ / "pipe.txt").c_str(), 0600), 0);
  for (const char* name : {"zero.txt", "pipe.txt"}) {
    const fs::path p = dir_ / name;
    const std::string e = ioError([&] { readDigitizerFile(p); });
    EXPECT_NE(e.find(p.string() + ": cannot read: not a regular file"), std::string::npos) << e;
  }
  fs::create_symlink("/dev/zero", dir_ / "zero.toml");
  EXPECT_NE(ioError([&] { readRecipeFile(dir_ / "zero.toml"); }).find("not a regular file"), std::string::npos);
}

TEST_F(InputFileTest, AFileOverTheLimitIsRefusedWithItsSize) {
  std::ofstream(dir_ / "big.txt") << std::string(2000, '1');
  ImportOptions small;
  small.maxFileBytes = 1 << 10;
  const std::string e = ioError([&] { readDigitizerFile(dir_ / "big.txt", small); });
  EXPECT_NE(e.find("2000 bytes, more than the"), std::string::npos) << e;
  EXPECT_EQ(ioError([&] { requireInputFile(dir_ / "big.txt"); }), "no error");
}

TEST_F(InputFileTest, AMissingFileOrAFolderSaysSo) {
  EXPECT_NE(ioError([&] { requireInputFile(dir_ / "none.txt"); }).find("no such file"), std::string::npos);
  EXPECT_NE(ioError([&] { requireInputFile(dir_); }).find("is a directory"), std::string::npos);
}
