// `bodymodel simulate` end to end: the files it writes agree with the library (session text,
// pose, stations, photo mapping), options reach the output, bad input leaves nothing behind,
// and the committed sample (samples/albifrons) is exactly what the default command writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bodymodel/exporters/session_writer.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"

using namespace bodymodel;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bodymodel_simulate_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

// Runs the program; returns its exit status.
int run(const std::string& arguments, const fs::path& log) {
  const std::string command = std::string("\"") + BODYMODEL_BINARY_PATH + "\" " + arguments + " > \"" + log.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(SimulateCommand, WritesTheSessionAndATruthThatAgreesWithTheLibrary) {
  const fs::path out = scratch("seed3");
  ASSERT_EQ(run("simulate --seed 3 --sections 9 --bend-mm 4 -o \"" + out.string() + "\"", out.string() + ".log"), 0)
      << slurp(out.string() + ".log");
  for (const char* f : {"session.txt", "recipe.toml", "truth.json", "truth.obj", "photo-lateral.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  SimulateOptions o;
  o.seed = 3;
  o.sectionCount = 9;
  o.bendMm = 4.0;
  const SimulatedCast cast = simulateCast(o);
  EXPECT_EQ(slurp(out / "session.txt"), microScribeText(cast.session));

  const auto truth = nlohmann::json::parse(slurp(out / "truth.json"));
  EXPECT_EQ(truth["seed"], 3);
  EXPECT_EQ(truth["units"], "mm");
  EXPECT_EQ(truth["options"]["bend_mm"], 4.0);
  ASSERT_EQ(truth["stations_mm"].size(), 9u);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_DOUBLE_EQ(truth["stations_mm"][k].get<double>(), cast.stationsMm[k]);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_DOUBLE_EQ(truth["pose"]["body_to_digitizer"][r][c].get<double>(), cast.bodyToDigitizer.matrix()(r, c));
  EXPECT_EQ(truth["photo"]["body_to_pixel"].size(), 3u);
  EXPECT_NEAR(truth["noise"]["per_axis_sigma_mm"].get<double>(), 0.2 / std::sqrt(3.0), 1e-12);
  // Each curve's recorded lines hold its points.
  const auto& curves = truth["session"]["curves"];
  ASSERT_EQ(curves.size(), 11u);
  std::vector<std::string> lines;
  std::istringstream text(slurp(out / "session.txt"));
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  for (const auto& c : curves) {
    EXPECT_EQ(lines[c["label_line"].get<std::size_t>() - 1], c["name"].get<std::string>());
    EXPECT_EQ(c["last_line"].get<std::size_t>() - c["first_line"].get<std::size_t>() + 1, c["points"].get<std::size_t>());
  }
  EXPECT_EQ(lines.size(), curves.back()["last_line"].get<std::size_t>());

  const std::string obj = slurp(out / "truth.obj");
  std::size_t vertices = 0, faces = 0;
  std::istringstream objLines(obj);
  for (std::string line; std::getline(objLines, line);) vertices += line.rfind("v ", 0) == 0, faces += line.rfind("f ", 0) == 0;
  EXPECT_EQ(vertices, 199u * 48u + 2u);
  EXPECT_EQ(faces, 200u * 48u);
  const std::string recipe = slurp(out / "recipe.toml");
  EXPECT_NE(recipe.find("specimen = \"Apteronotus albifrons (simulated cast, seed 3)\""), std::string::npos);
  EXPECT_NE(recipe.find("lateral = \"photo-lateral.png\""), std::string::npos);
  fs::remove_all(out.parent_path());
}

TEST(SimulateCommand, InchesUnlabelledShuffledNoPhoto) {
  const fs::path out = scratch("inches");
  ASSERT_EQ(run("simulate --units in --unlabelled --shuffle --no-photo -o \"" + out.string() + "\"", out.string() + ".log"), 0)
      << slurp(out.string() + ".log");
  EXPECT_FALSE(fs::exists(out / "photo-lateral.png"));
  const std::string recipe = slurp(out / "recipe.toml");
  EXPECT_NE(recipe.find("units = \"in\""), std::string::npos);
  EXPECT_EQ(recipe.find("[photos]"), std::string::npos);
  const std::string session = slurp(out / "session.txt");
  const std::string firstLine = session.substr(0, session.find('\n'));
  EXPECT_EQ(firstLine.find("rail"), std::string::npos);  // unlabelled: starts with a point
  const std::string firstNumber = firstLine.substr(0, firstLine.find('\t'));
  EXPECT_EQ(firstNumber.size() - firstNumber.find('.') - 1, 4u);  // 4 decimals in inches
  const auto truth = nlohmann::json::parse(slurp(out / "truth.json"));
  EXPECT_FALSE(truth.contains("photo"));
  EXPECT_EQ(truth["mm_per_file_unit"], 25.4);
  fs::remove_all(out.parent_path());
}

// A photo taken from 300 mm: its recipe names the camera's height, its truth the parallax, and
// a build of the (undistorted) cast corrects the parallax and moves nothing.
TEST(SimulateCommand, CameraHeightGivesAPhotoWithParallaxThatTheBuildCorrects) {
  const fs::path out = scratch("camera");
  ASSERT_EQ(run("simulate --seed 3 --camera-height 300 -o \"" + out.string() + "\"", out.string() + ".log"), 0)
      << slurp(out.string() + ".log");
  EXPECT_NE(slurp(out / "recipe.toml").find("camera_height_mm = 300"), std::string::npos);
  const auto truth = nlohmann::json::parse(slurp(out / "truth.json"));
  ASSERT_TRUE(truth["photo"].contains("parallax"));
  EXPECT_EQ(truth["photo"]["parallax"]["camera_height_mm"], 300.0);
  const fs::path built = out.string() + "-built";
  ASSERT_EQ(run("build \"" + (out / "recipe.toml").string() + "\" -o \"" + built.string() + "\" --quiet", built.string() + ".log"), 0)
      << slurp(built.string() + ".log");
  const auto manifest = nlohmann::json::parse(slurp(built / "manifest.json"));
  EXPECT_EQ(manifest["correction"]["parallax"]["camera_height_mm"], 300.0);
  EXPECT_LT(manifest["correction"]["max_move_mm"].get<double>(), 0.05);
  EXPECT_NEAR(manifest["correction"]["registration"]["scale"].get<double>(), 1.0, 0.005);
  EXPECT_TRUE(fs::exists(built / "correction.png"));
  fs::remove_all(out.parent_path());
}

// --photo-dorsal: the top photo of the undistorted fish beside the lateral one, named in the
// recipe and described in truth.json; a build of a cast bent 6 mm sideways and 12 % wider
// corrects it against the top photo, and writes the top photo's table and figure.
TEST(SimulateCommand, PhotoDorsalGivesATopPhotoThatTheBuildCorrectsAgainst) {
  const fs::path out = scratch("dorsal");
  ASSERT_EQ(run("simulate --seed 5 --lateral-bend-mm 6 --width-change 0.12 --photo-dorsal -o \"" + out.string() + "\"",
                out.string() + ".log"),
            0)
      << slurp(out.string() + ".log");
  EXPECT_TRUE(fs::exists(out / "photo-dorsal.png"));
  EXPECT_NE(slurp(out / "recipe.toml").find("dorsal = \"photo-dorsal.png\""), std::string::npos);
  const auto truth = nlohmann::json::parse(slurp(out / "truth.json"));
  ASSERT_TRUE(truth.contains("photo_dorsal"));
  EXPECT_EQ(truth["photo_dorsal"]["file"], "photo-dorsal.png");
  EXPECT_EQ(truth["photo_dorsal"]["view"].get<std::string>().substr(0, 6), "dorsal");
  EXPECT_EQ(truth["distortions"]["width_change"], 0.12);
  const fs::path built = out.string() + "-built";
  ASSERT_EQ(run("build \"" + (out / "recipe.toml").string() + "\" -o \"" + built.string() + "\" --quiet", built.string() + ".log"), 0)
      << slurp(built.string() + ".log");
  const auto manifest = nlohmann::json::parse(slurp(built / "manifest.json"));
  ASSERT_TRUE(manifest.contains("correction_dorsal"));
  EXPECT_TRUE(manifest["correction_dorsal"]["applied"].get<bool>());
  EXPECT_GT(manifest["correction_dorsal"]["max_move_mm"].get<double>(), 3.0);
  EXPECT_NEAR(manifest["correction_dorsal"]["registration"]["scale"].get<double>(), 1.0, 0.01);
  EXPECT_TRUE(fs::exists(built / "corrections-dorsal.csv"));
  EXPECT_TRUE(fs::exists(built / "correction-dorsal.png"));
  EXPECT_NE(slurp(built / "report.html").find("id=\"fig-correction-dorsal\""), std::string::npos);
  fs::remove_all(out.parent_path());
}

TEST(SimulateCommand, UnknownSpeciesOrBadOptionIsAnInputErrorAndWritesNothing) {
  const fs::path out = scratch("bad");
  EXPECT_EQ(run("simulate --species eigenmannia -o \"" + out.string() + "\"", out.string() + ".log"), 2);
  EXPECT_NE(slurp(out.string() + ".log").find("species"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("simulate --sections 90 -o \"" + out.string() + "\"", out.string() + ".log"), 2);
  EXPECT_NE(slurp(out.string() + ".log").find("2..60"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(out.parent_path());
}

TEST(SimulateCommand, CommittedSampleIsWhatTheDefaultCommandWrites) {
  const fs::path sample = fs::path(BODYMODEL_SOURCE_DIR) / "samples" / "albifrons";
  if (!fs::exists(sample / "session.txt")) GTEST_SKIP() << "no sample at " << sample;
  const fs::path out = scratch("sample");
  ASSERT_EQ(run("simulate -o \"" + out.string() + "\"", out.string() + ".log"), 0);
  for (const char* f : {"session.txt", "recipe.toml", "truth.json", "truth.obj", "photo-lateral.png"})
    EXPECT_TRUE(slurp(out / f) == slurp(sample / f)) << f << " differs from the committed sample";
  fs::remove_all(out.parent_path());
}
