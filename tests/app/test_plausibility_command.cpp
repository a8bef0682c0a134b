// Plausibility before work, run as a user would: an inch session built or checked without
// `--units in` is an input error (exit 2) that names the fix, before any output is made.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "app/program_run.hpp"

namespace fs = std::filesystem;

namespace {

class UnitPlausibility : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("bodymodel_unit_plausibility_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    const auto made = bodymodel::test::runProgram("simulate --units in --no-photo -o '" + (dir_ / "cast").string() + "'");
    ASSERT_EQ(made.status, 0) << made.out;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path UnitPlausibility::dir_;

TEST_F(UnitPlausibility, AnInchSessionWithoutUnitsInIsAnInputErrorNamingTheFix) {
  const fs::path session = dir_ / "cast/session.txt";
  const fs::path output = dir_ / "out";
  const std::string expected = "error: " + session.string() +
                               ":1: the body is 7.5 mm long in mm, not a plausible fish cast (20 to 2000 mm); if the "
                               "files are in inches, use --units in (190.0 mm); if the files are in centimetres, use "
                               "--units cm (74.8 mm)\n";
  for (const std::string command : {"check", "build"}) {
    SCOPED_TRACE(command);
    const auto run = bodymodel::test::runProgram(command + " '" + session.string() + "'" +
                                                 (command == "build" ? " -o '" + output.string() + "'" : ""));
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.out, expected);
    EXPECT_FALSE(fs::exists(output));
  }
}

TEST_F(UnitPlausibility, TheSameSessionWithUnitsInPasses) {
  const auto run = bodymodel::test::runProgram("check '" + (dir_ / "cast/session.txt").string() + "' --units in");
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("in in; body length 190.0 mm"), std::string::npos) << run.out;
}

TEST_F(UnitPlausibility, WrongUnitsAreNamedWhereTheyWereSet) {
  const fs::path recipe = dir_ / "cast/recipe.toml";
  // On the command line the units are no recipe line: the session is named.
  auto run = bodymodel::test::runProgram("check '" + recipe.string() + "' --units mm");
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_EQ(run.out.rfind("error: " + (dir_ / "cast/session.txt").string() + ":1: the body is 7.5 mm long in mm", 0), 0u)
      << run.out;
  // In the recipe: its line.
  std::ifstream in(recipe);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("units = \"in\"");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 12, "units = \"mm\"");
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  const fs::path mmRecipe = dir_ / "cast/recipe-mm.toml";
  std::ofstream(mmRecipe) << text;
  run = bodymodel::test::runProgram("check '" + mmRecipe.string() + "'");
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_EQ(run.out.rfind("error: " + mmRecipe.string() + ":" + std::to_string(line) + ":", 0), 0u) << run.out;
  EXPECT_NE(run.out.find("use --units in (190.0 mm)"), std::string::npos) << run.out;
}

}  // namespace
