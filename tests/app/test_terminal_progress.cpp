// Progress on the terminal: a slow run in a pseudo-terminal shows its long stages with their
// time; the same run through a pipe, or with --quiet, shows none.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/program_run.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;
using test::runProgram;

// The program run with stdin, stdout and stderr on a pseudo-terminal, as in a user's shell;
// everything it wrote to the terminal.
test::ProgramRun runInTerminal(const std::string& arguments) {
  test::ProgramRun r;
  int master = -1;
  const pid_t child = forkpty(&master, nullptr, nullptr, nullptr);
  if (child < 0) return r;
  if (child == 0) {
    const std::string command = std::string(BODYMODEL_BINARY_PATH) + " " + arguments;
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(master, buffer, sizeof buffer);
    if (n <= 0) break;  // EIO once the child has closed the terminal
    r.out.append(buffer, static_cast<std::size_t>(n));
  }
  close(master);
  int raw = 0;
  waitpid(child, &raw, 0);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

// The status line is rewritten in place with a carriage return and an erase-line.
constexpr const char* kEraseLine = "\r\x1b[K";

class TerminalProgress : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("bodymodel-terminal-progress-test-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  // A build whose print mesh (a 0.4 µm chord: about 850,000 triangles) and its validation, on
  // one thread, take well over half a second each.
  static std::string slowBuild(const std::string& out) {
    return "build " + (fs::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/recipe.toml").string() +
           " --print-tolerance 0.0004 --formats stl --jobs 1 -o " + (dir_ / out).string();
  }
  static fs::path dir_;
};
fs::path TerminalProgress::dir_;

TEST_F(TerminalProgress, ASlowBuildOnATerminalShowsItsLongStagesWithTheirTime) {
  const auto run = runInTerminal(slowBuild("terminal"));
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find(kEraseLine), std::string::npos) << run.out;
  EXPECT_TRUE(run.out.find("validate print done in ") != std::string::npos || run.out.find("print mesh done in ") != std::string::npos)
      << run.out;
  // The summary comes after the status line is erased, on a line of its own.
  const auto summary = run.out.find("outputs in ");
  ASSERT_NE(summary, std::string::npos) << run.out;
  EXPECT_EQ(run.out.find(" ...", summary), std::string::npos) << run.out;
  // The short stages (under half a second) are not shown.
  EXPECT_EQ(run.out.find("low mesh"), std::string::npos) << run.out;
}

TEST_F(TerminalProgress, ThroughAPipeOrWithQuietThereIsNone) {
  const auto piped = runProgram(slowBuild("piped"));
  ASSERT_EQ(piped.status, 0) << piped.out;
  EXPECT_EQ(piped.out.find('\r'), std::string::npos) << piped.out;
  EXPECT_EQ(piped.out.find("done in"), std::string::npos) << piped.out;
  EXPECT_NE(piped.out.find("outputs in "), std::string::npos) << piped.out;
  // A surface tolerance the sample's curves cannot meet: a warning with its figures.
  const auto quiet = runInTerminal(slowBuild("quiet") + " --quiet --surface-tolerance 0.01");
  ASSERT_EQ(quiet.status, 0) << quiet.out;
  EXPECT_EQ(quiet.out.find(kEraseLine), std::string::npos) << quiet.out;
  EXPECT_EQ(quiet.out.find("done in"), std::string::npos) << quiet.out;
  // --quiet keeps the warnings.
  EXPECT_NE(quiet.out.find("warning:"), std::string::npos) << quiet.out;
}

TEST_F(TerminalProgress, ALongPoseSequenceShowsHowManyFieldsAreWritten) {
  const auto built = runProgram("build " + (fs::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/recipe.toml").string() + " -o " +
                                (dir_ / "model").string() + " --quiet");
  ASSERT_EQ(built.status, 0) << built.out;
  // 100 s of video at 59.94 fields per second: 6000 fields, each an OBJ of its own (about a
  // second to write).
  std::ofstream(dir_ / "keys.csv") << "field,x,y,z,yaw,pitch,roll,lateral,dv\n0,0,0,0,0,0,0,0,0\n3000,50,0,0,30,0,0,6,0\n"
                                      "5999,100,0,0,0,0,0,0,0\n";
  const std::string pose = "pose " + (dir_ / "model" / "tracking.json").string() + " --sequence " + (dir_ / "keys.csv").string() +
                           " -o ";
  const auto terminal = runInTerminal(pose + (dir_ / "fields-terminal").string());
  ASSERT_EQ(terminal.status, 0) << terminal.out;
  EXPECT_TRUE(fs::exists(dir_ / "fields-terminal" / "field-05999.obj"));
  EXPECT_NE(terminal.out.find("pose sequence done in "), std::string::npos) << terminal.out;
  EXPECT_NE(terminal.out.find(" %)"), std::string::npos) << terminal.out;  // the fraction of fields written
  fs::remove_all(dir_ / "fields-terminal");  // 60 MB each
  const auto piped = runProgram(pose + (dir_ / "fields-piped").string());
  ASSERT_EQ(piped.status, 0) << piped.out;
  EXPECT_EQ(piped.out, "");
  fs::remove_all(dir_ / "fields-piped");
  const auto quiet = runInTerminal(pose + (dir_ / "fields-quiet").string() + " --quiet");
  ASSERT_EQ(quiet.status, 0) << quiet.out;
  EXPECT_EQ(quiet.out, "");
}

}  // namespace
}  // namespace bodymodel
