// `bodymodel build` and `bodymodel check` on the shipped sample, run as a user would.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "output_folder_support.hpp"
#include "app/program_run.hpp"
#include "bodymodel/importers/mesh_reader.hpp"
#include "bodymodel/recipe_options.hpp"

namespace fs = std::filesystem;

namespace {
using bodymodel::test::ProgramRun;
ProgramRun run(const std::string& arguments) { return bodymodel::test::runProgram(arguments); }

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kRecipe = std::string(BODYMODEL_SOURCE_DIR) + "/samples/albifrons/recipe.toml";

fs::path scratch(const std::string& name) { return bodymodel::test::scratchPath("app", name); }

const nlohmann::json* output(const nlohmann::json& manifest, const std::string& path) {
  return bodymodel::test::manifestOutput(manifest, path);
}
}  // namespace

TEST(CheckCommand, ReportsTwoRailsAndFifteenSectionsOfTheSample) {
  const ProgramRun r = run("check " + kRecipe);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 rails, 15 sections"), std::string::npos) << r.out;
  // worst fairing RMS within 0.1 mm of the simulated 0.2 mm noise
  const auto at = r.out.find("worst fairing RMS ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LE(std::stod(r.out.substr(at + 18)), 0.3);
  EXPECT_NE(r.out.find("digitized points to surface RMS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("session.txt:"), std::string::npos) << "worst points name file:line\n" << r.out;
}

// The program is the library's pipeline plus its writers (tests/pipeline and
// tests/exporters/test_outputs check the figures); here: that it runs them and says so.
TEST(BuildCommand, SampleGivesTheContractedMeshesAndSaysSo) {
  const fs::path out = scratch("build");
  const ProgramRun r = run("build " + kRecipe + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("low 15x6: 90 faces, 86 nodes; high 70x22: 1540 faces, 1520 nodes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("watertight yes, 1 part(s)"), std::string::npos) << r.out;
  nlohmann::json m;
  std::ifstream(out / "manifest.json") >> m;
  const auto* low = output(m, "low-15x6.obj");
  ASSERT_TRUE(low);
  EXPECT_EQ((*low)["faces"], 90);
  EXPECT_EQ(m["tool"], std::string("bodymodel ") + BODYMODEL_VERSION);
  EXPECT_TRUE(fs::exists(out / "surface.step"));
  EXPECT_EQ(bodymodel::readMesh(out / "low-15x6.ply").faces.size(), 90u);
  fs::remove_all(out);
}

TEST(Program, VersionComesFromTheProject) {
  const ProgramRun r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, std::string("bodymodel ") + BODYMODEL_VERSION + "\n");
}

// --help is made from the option table: every flag, with its recipe key and the default that
// the stage's own struct holds.
TEST(Program, HelpNamesEveryOptionWithItsKeyAndStructDefault) {
  for (const std::string command : {"build", "check"}) {
    const ProgramRun r = run(command + " --help");
    ASSERT_EQ(r.status, 0) << r.out;
    const bodymodel::Recipe defaults;
    for (const bodymodel::RecipeOption& o : bodymodel::recipeOptions()) {
      if (o.flag.empty()) continue;
      const auto at = r.out.find(std::string(o.flag) + " ");
      ASSERT_NE(at, std::string::npos) << command << " --help lacks " << o.flag << "\n" << r.out;
      const std::string line = r.out.substr(at, r.out.find("\n", r.out.find("default:", at)) - at);
      EXPECT_NE(line.find(std::string("recipe: ") + std::string(o.key)), std::string::npos) << line;
      EXPECT_NE(line.find("default: " + o.show(defaults).value_or("unset")), std::string::npos) << line;
    }
  }
}

// One validate(): the same limit, the same words, from a recipe file, the command line and code.
TEST(Program, ALimitIsCheckedAlikeFromRecipeCommandLineAndLibrary) {
  const fs::path dir = scratch("limits");
  fs::create_directories(dir);
  fs::copy_file(fs::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/session.txt", dir / "session.txt");
  std::ofstream(dir / "recipe.toml") << "[input]\nfiles = [\"session.txt\"]\n\n[outputs]\nprint_triangles = 50\n";
  const std::string expected = "must be at least 100, found 50";
  const ProgramRun fromFile = run("build " + (dir / "recipe.toml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(fromFile.status, 2);
  EXPECT_NE(fromFile.out.find("recipe.toml:5:19: 'outputs.print_triangles' " + expected), std::string::npos) << fromFile.out;
  const ProgramRun fromFlag = run("build " + kRecipe + " --print-triangles 50 -o " + (dir / "out").string());
  EXPECT_EQ(fromFlag.status, 2);
  EXPECT_NE(fromFlag.out.find("command line: '--print-triangles' " + expected), std::string::npos) << fromFlag.out;
  bodymodel::Recipe inCode;
  inCode.input.files = {dir / "session.txt"};
  inCode.print.targetTriangles = 50;
  try {
    bodymodel::validate(inCode);
    ADD_FAILURE() << "50 triangles passed";
  } catch (const bodymodel::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'outputs.print_triangles' " + expected), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(BuildCommand, SameInputsGiveByteIdenticalGeometryFiles) {
  const fs::path a = scratch("det_a"), b = scratch("det_b");
  ASSERT_EQ(run("build " + kRecipe + " -o " + a.string() + " --quiet").status, 0);
  ASSERT_EQ(run("build " + kRecipe + " -o " + b.string() + " --quiet").status, 0);
  const std::size_t compared = bodymodel::test::expectSameFilesButManifest(a, b);
  EXPECT_GE(compared, 17u);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(BuildCommand, AFailureLeavesAnExistingOutputFolderUntouched) {
  const fs::path out = scratch("atomic");
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "earlier results";
  const fs::path bad = scratch("bad_input");
  fs::create_directories(bad);
  std::ofstream(bad / "session.txt") << "dorsal rail\n1 2 3\n4 5 6\n7 8 9\n10 11 12\n\nsection 1\n1 2\n";
  const ProgramRun r = run("build " + (bad / "session.txt").string() + " -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("session.txt:8:"), std::string::npos) << r.out;
  EXPECT_EQ(bytes(out / "keep.txt"), "earlier results");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 1u);
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find("." + out.filename().string() + ".partial"), std::string::npos)
        << "staging folder left behind: " << e.path();
  fs::remove_all(out);
  fs::remove_all(bad);
}

// A STEP file that crashes OpenCASCADE's loader (fuzzing found it; a segfault before) and the
// input it was first reported with, when the checkout has it.
TEST(CheckCommand, AStepFileThatCrashesTheCadReaderIsOneInputError) {
  std::vector<fs::path> files{fs::path(BODYMODEL_SOURCE_DIR) / "tests/fuzz/corpus/step/crash_empty_parameter_in_nested_lists.step"};
  if (const fs::path reported = fs::path(BODYMODEL_SHARED_DIR) / "regressions/step-reader-segv.step"; fs::exists(reported))
    files.push_back(reported);
  for (const fs::path& file : files) {
    const ProgramRun r = run("check '" + file.string() + "'");
    EXPECT_EQ(r.status, 2) << file << " (-1: ended by a signal)\n" << r.out;
    EXPECT_EQ(r.out, "error: " + file.string() +
                         ": the file is damaged: OpenCASCADE's STEP reader crashed on it (segmentation fault); "
                         "expected a valid STEP file with curves\n");
  }
}

TEST(BuildCommand, UsageErrorsExitWithStatus2) {
  EXPECT_EQ(run("build").status, 2);
  EXPECT_EQ(run("build " + kRecipe + " --low 1x6 -o /tmp/never").status, 2);
  const ProgramRun r = run("build " + kRecipe + " --units furlongs -o /tmp/never");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown unit 'furlongs'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists("/tmp/never"));
}

// The output folder is the user's: the program refuses what would destroy a file and keeps
// everything it did not write.
TEST(BuildCommand, OutputFolderRulesProtectTheUsersFiles) {
  const fs::path cast = scratch("cast1");
  ASSERT_EQ(run("simulate -o " + cast.string()).status, 0);
  std::ofstream(cast / "notes.txt") << "cast made 2026-03-02";
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(cast)) before[e.path().filename().string()] = bytes(e.path());
  const std::string recipe = (cast / "recipe.toml").string();

  const ProgramRun intoInputs = run("build " + recipe + " -o " + cast.string() + " --force");
  EXPECT_EQ(intoInputs.status, 2) << intoInputs.out;
  EXPECT_NE(intoInputs.out.find("holds the input"), std::string::npos) << intoInputs.out;
  const ProgramRun intoFile = run("build " + recipe + " -o " + (cast / "notes.txt").string());
  EXPECT_EQ(intoFile.status, 2) << intoFile.out;
  EXPECT_NE(intoFile.out.find("is a file, not a folder"), std::string::npos) << intoFile.out;
  const ProgramRun intoHere = run("build " + recipe + " -o . 2>&1; cd " + cast.string() + " && " + BODYMODEL_BINARY_PATH +
                                  " build recipe.toml -o .");
  EXPECT_EQ(intoHere.status, 2) << intoHere.out;
  EXPECT_NE(intoHere.out.find("is the current folder or holds it"), std::string::npos) << intoHere.out;
  std::map<std::string, std::string> after;
  for (const auto& e : fs::directory_iterator(cast)) after[e.path().filename().string()] = bytes(e.path());
  EXPECT_EQ(after, before) << "a refused build touched the cast's folder";

  // An earlier output is replaced, a file the user put there is kept; a foreign folder needs --force.
  const fs::path out = scratch("rules_out");
  ASSERT_EQ(run("build " + recipe + " -o " + out.string() + " --quiet").status, 0);
  std::ofstream(out / "reading-notes.txt") << "mine";
  ASSERT_EQ(run("build " + recipe + " -o " + out.string() + " --quiet --formats obj").status, 0);
  EXPECT_EQ(bytes(out / "reading-notes.txt"), "mine");
  EXPECT_FALSE(fs::exists(out / "print.stl")) << "an earlier output's own file that was not written again";
  EXPECT_TRUE(fs::exists(out / "low-15x6.obj"));
  const fs::path foreign = scratch("rules_foreign");
  fs::create_directories(foreign);
  std::ofstream(foreign / "thesis.tex") << "chapter 1";
  EXPECT_EQ(run("build " + recipe + " -o " + foreign.string() + " --quiet").status, 2);
  EXPECT_EQ(run("simulate -o " + foreign.string()).status, 2);
  ASSERT_EQ(run("build " + recipe + " -o " + foreign.string() + " --quiet --force").status, 0);
  EXPECT_EQ(bytes(foreign / "thesis.tex"), "chapter 1");
  EXPECT_TRUE(fs::exists(foreign / "manifest.json"));
  // A simulation over an earlier simulation is fine, and keeps the notes.
  EXPECT_EQ(run("simulate -o " + cast.string()).status, 0);
  EXPECT_EQ(bytes(cast / "notes.txt"), "cast made 2026-03-02");
  for (const fs::path& p : {cast, out, foreign}) fs::remove_all(p);
}

// A session whose every point was recorded twice: hundreds of warnings of one kind, which the
// terminal (stdout, and stderr with --quiet) summarises in a few lines naming warnings.txt.
TEST(BuildCommand, ManyWarningsAreSummarisedOnTheTerminal) {
  const fs::path dir = scratch("doubled");
  fs::create_directories(dir);
  std::ifstream session(std::string(BODYMODEL_SOURCE_DIR) + "/samples/albifrons/session.txt");
  std::ofstream doubled(dir / "session.txt");
  std::size_t points = 0;
  for (std::string line; std::getline(session, line);) {
    doubled << line << "\n";
    if (!line.empty() && (std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-')) {
      doubled << line << "\n";
      ++points;
    }
  }
  doubled.close();
  const fs::path out = dir / "out";
  const ProgramRun r = run("build " + (dir / "session.txt").string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(" warnings of 1 kind(s); the first of each kind:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" x duplicate point in '…' removed (repeats line #)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the warnings one by one: " + (out / "warnings.txt").string()), std::string::npos) << r.out;
  std::size_t lines = 0;
  for (const char c : r.out) lines += c == '\n';
  EXPECT_LT(lines, 20u) << r.out;
  EXPECT_GT(points, 400u);
  const ProgramRun quiet = bodymodel::test::runProgram("build " + (dir / "session.txt").string() + " -o " + out.string() + " --quiet",
                                                       "2>&1 >/dev/null");
  EXPECT_EQ(quiet.status, 0) << quiet.out;
  EXPECT_NE(quiet.out.find(" x duplicate point in '…' removed"), std::string::npos) << quiet.out;
  EXPECT_TRUE(fs::exists(out / "warnings.txt"));
  fs::remove_all(dir);
}
