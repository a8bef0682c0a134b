// `bodymodel report OUT`: report.html made again from an output folder, the same bytes as the
// build wrote; a folder that is no output, and a missing argument, are usage errors (exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/program_run.hpp"
#include "output_folder_support.hpp"

namespace fs = std::filesystem;
using bodymodel::test::fileBytes;

namespace {

const std::string kRecipe = std::string(BODYMODEL_SOURCE_DIR) + "/samples/albifrons/recipe.toml";

fs::path scratch(const std::string& name) { return bodymodel::test::scratchPath("report_command", name); }

}  // namespace

TEST(ReportCommand, GivesTheSameBytesAsTheBuildWrote) {
  const fs::path out = scratch("same");
  ASSERT_EQ(bodymodel::test::runProgram("build " + kRecipe + " -o " + out.string() + " --quiet").status, 0);
  const std::string built = fileBytes(out / "report.html");
  ASSERT_FALSE(built.empty());
  fs::remove(out / "report.html");
  const auto run = bodymodel::test::runProgram("report " + out.string());
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_EQ(run.out, "wrote " + out.string() + "/report.html\n");
  EXPECT_EQ(fileBytes(out / "report.html"), built);
  EXPECT_EQ(bodymodel::test::runProgram("report " + out.string() + " --quiet").out, "");
  EXPECT_EQ(fileBytes(out / "report.html"), built);
  // The next build into the folder takes report.html as its own (no --force needed).
  EXPECT_EQ(bodymodel::test::runProgram("build " + kRecipe + " -o " + out.string() + " --quiet").status, 0);
  fs::remove_all(out);
}

TEST(ReportCommand, AFolderThatIsNoOutputIsAnErrorNamingIt) {
  const fs::path dir = scratch("notoutput");
  bodymodel::test::putFile(dir / "notes.txt", "mine\n");
  const auto run = bodymodel::test::runProgram("report " + dir.string());
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "error: " + dir.string() +
                         ": is not a bodymodel output folder: it holds no manifest.json written by bodymodel build\n");
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  EXPECT_EQ(bodymodel::test::runProgram("report").status, 2);
  fs::remove_all(dir);
}
