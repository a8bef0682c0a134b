// Messages for the mistakes people make in digitizer files, run as a user would: a label
// saved as Latin-1 and a blank line typed inside a section, each with its message and exit
// status, on copies of the shipped sample session.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/program_run.hpp"

namespace fs = std::filesystem;

namespace {

class ReaderMessages : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bodymodel_reader_messages_" +
                                        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ifstream in(std::string(BODYMODEL_SOURCE_DIR) + "/samples/albifrons/session.txt", std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    sample_ = text.str();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes `text` as session.txt and returns its path.
  fs::path writeSession(const std::string& text) const {
    const fs::path path = dir_ / "session.txt";
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // Line number (1-based) of the first line that is exactly `line`.
  std::size_t lineOf(const std::string& line) const {
    const std::size_t at = sample_.find("\n" + line + "\n");
    return at == std::string::npos ? 0 : 2 + static_cast<std::size_t>(std::count(sample_.begin(), sample_.begin() + at, '\n'));
  }
  // The sample with `text` inserted as a line before line `line`.
  std::string insertedBefore(std::size_t line, const std::string& text) const {
    std::size_t at = 0;
    for (std::size_t n = 1; n < line; ++n) at = sample_.find('\n', at) + 1;
    return sample_.substr(0, at) + text + "\n" + sample_.substr(at);
  }

  fs::path dir_;
  std::string sample_;
};

TEST_F(ReaderMessages, ALatin1LabelIsReadWithOneWarningNamingTheFileAndLine) {
  std::string latin1 = sample_;
  const std::size_t label = latin1.find("dorsal rail\n");
  ASSERT_EQ(label, 0u) << "the sample starts with its dorsal rail";
  latin1.replace(0, 11, "dorsal rail (R\xFC""ckenkante)");  // 0xFC: 'ü' in Latin-1
  const fs::path session = writeSession(latin1);
  const auto run = bodymodel::test::runProgram("check '" + session.string() + "'");
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("warning: " + session.string() +
                         ":1: the label 'dorsal rail (R\\xFCckenkante)' is not UTF-8: read as Latin-1, 'dorsal rail "
                         "(R\xC3\xBC""ckenkante)'; save the file as UTF-8 to be sure of its letters\n"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("dorsal rail (R\xC3\xBC""ckenkante) dorsal rail"), std::string::npos)
      << "the curve keeps its UTF-8 name\n" << run.out;
}

TEST_F(ReaderMessages, ABlankLineThatSplitsASectionIsSaidAtThatLine) {
  const std::size_t label = lineOf("section 5");
  ASSERT_GT(label, 0u);
  const std::size_t blank = label + 12;  // after the label and 11 of the section's points
  const fs::path session = writeSession(insertedBefore(blank, ""));
  const std::string expected = "error: " + session.string() + ":" + std::to_string(blank) +
                               ": a blank line splits section 'section 5' in two: its points go on at line " +
                               std::to_string(blank + 1) + ", ";
  for (const std::string command : {"check", "build"}) {
    SCOPED_TRACE(command);
    const std::string output = (dir_ / "out").string();
    const auto run =
        bodymodel::test::runProgram(command + " '" + session.string() + "'" + (command == "build" ? " -o '" + output + "'" : ""));
    EXPECT_EQ(run.status, 2) << run.out;
    EXPECT_EQ(run.out.rfind(expected, 0), 0u) << run.out;
    EXPECT_NE(run.out.find(" mm from where they stopped, and a section is one closed loop; remove the blank line (a "
                           "blank line ends a curve)\n"),
              std::string::npos)
        << run.out;
    EXPECT_FALSE(fs::exists(output)) << "nothing is written";
  }
}

}  // namespace
