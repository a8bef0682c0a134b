// Command-line conventions: every usage error is one "error: ..." line and exit status 2, an
// unknown option is named before a missing input, `help COMMAND` works, and --quiet keeps the
// warnings (on stderr).
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/program_run.hpp"
#include "output_folder_support.hpp"

namespace fs = std::filesystem;

namespace {

using bodymodel::test::ProgramRun;
ProgramRun program(const std::string& arguments, const std::string& redirect = "2>&1") {
  return bodymodel::test::runProgram(arguments, redirect);
}

const std::string kSampleDir = std::string(BODYMODEL_SOURCE_DIR) + "/samples/albifrons";
const std::string kRecipe = kSampleDir + "/recipe.toml";

}  // namespace

TEST(CommandLine, AnUnknownOptionIsNamedBeforeAMissingInput) {
  const ProgramRun r = program("build --bogus");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out.rfind("error: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("--bogus"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("INPUT"), std::string::npos) << r.out;
  const ProgramRun none = program("build");
  EXPECT_EQ(none.status, 2);
  EXPECT_EQ(none.out.rfind("error: command line: no INPUT", 0), 0u) << none.out;
  const ProgramRun unknown = program("frobnicate");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_EQ(unknown.out.rfind("error: ", 0), 0u) << unknown.out;
}

TEST(CommandLine, HelpOfACommandIsItsOptions) {
  const ProgramRun r = program("help build");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("--print-tolerance"), std::string::npos) << r.out;
  EXPECT_EQ(program("help").status, 0);
  const ProgramRun bad = program("help frobnicate");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("no command 'frobnicate'"), std::string::npos) << bad.out;
}

TEST(CommandLine, ANegativeSeedIsAUsageError) {
  const fs::path out = bodymodel::test::scratchPath("cli", "seed");
  const ProgramRun r = program("simulate --seed -1 -o " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("error: --seed: expected a whole number >= 0, found -1"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CommandLine, QuietPrintsNoSummaryButKeepsTheWarningsOnStderr) {
  const fs::path out = bodymodel::test::scratchPath("cli", "quiet");
  // The side photo given as the top one: a warning (its outline is not the fish's top view).
  const std::string build = "build " + kRecipe + " --photo-dorsal " + kSampleDir + "/photo-lateral.png -o " + out.string() + " --quiet";
  const ProgramRun stdoutOnly = program(build, "2>/dev/null");
  EXPECT_EQ(stdoutOnly.status, 0);
  EXPECT_EQ(stdoutOnly.out, "");
  const ProgramRun stderrOnly = program(build, "2>&1 1>/dev/null");
  EXPECT_EQ(stderrOnly.status, 0);
  EXPECT_NE(stderrOnly.out.find("the top photo's outline does not match the model's top view"), std::string::npos) << stderrOnly.out;
  fs::remove_all(out);
}

// A truth.json whose format is no string is simply not an earlier simulation.
TEST(CommandLine, AForeignTruthJsonIsAForeignFolderNotAnError) {
  const fs::path out = bodymodel::test::scratchPath("cli", "truth");
  fs::create_directories(out);
  std::ofstream(out / "truth.json") << "{\"format\": 3}";
  const ProgramRun r = program("simulate -o " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("is not empty and is no earlier bodymodel output"), std::string::npos) << r.out;
  fs::remove_all(out);
}
