// Recipes: every key read, defaults kept, and bad values named by recipe file:line.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sstream>

#include "bodymodel/importers/recipe_reader.hpp"

using namespace bodymodel;

namespace {
Recipe parse(const std::string& text) {
  std::istringstream in(text);
  return readRecipe(in, "fish.toml", "/data/fish");
}
// Reading and validating, as a build does: syntax, types and limits.
std::string errorOf(const std::string& text) {
  try {
    validate(parse(text));
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(RecipeReader, ReadsEveryKey) {
  const Recipe r = parse(R"(specimen = "A. albifrons cast 3"
[input]
files = ["session.txt", "/abs/extra.csv"]
units = "in"
up = "-y"
snout = "rail-end"
[roles]
"curve 4" = "section"
top = "dorsal"
[photos]
lateral = "side.png"
grid_mm = 5
[tolerances]
digitizer_mm = 0.3
rail_contact_mm = 1.5
surface_mm = 0.02
print_mm = 0.01
[sweep]
maintain_height = true
[outputs]
low = "10x4"
high = "40x12"
print_triangles = 100000
formats = ["stl", "step"]
)");
  EXPECT_EQ(r.specimen, "A. albifrons cast 3");
  ASSERT_EQ(r.input.files.size(), 2u);
  EXPECT_EQ(r.input.files[0], std::filesystem::path("/data/fish/session.txt"));
  EXPECT_EQ(r.input.files[1], std::filesystem::path("/abs/extra.csv"));
  EXPECT_EQ(r.input.units, "in");
  ASSERT_TRUE(r.curves.up);
  EXPECT_EQ(*r.curves.up, Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(r.curves.snout, SnoutEnd::RailEnd);
  EXPECT_EQ(r.curves.roles.at("curve 4"), CurveRole::Section);
  EXPECT_EQ(r.curves.roles.at("top"), CurveRole::DorsalRail);
  EXPECT_EQ(*r.photos.lateral, std::filesystem::path("/data/fish/side.png"));
  EXPECT_DOUBLE_EQ(r.photos.gridMm, 5.0);
  EXPECT_DOUBLE_EQ(r.curves.digitizerToleranceMm, 0.3);
  EXPECT_DOUBLE_EQ(r.curves.railContactMm, 1.5);
  EXPECT_DOUBLE_EQ(r.sweep.toleranceMm, 0.02);
  EXPECT_DOUBLE_EQ(r.print.maxChordMm, 0.01);
  EXPECT_TRUE(r.sweep.maintainHeight);
  EXPECT_EQ(r.low.stations, 10);
  EXPECT_EQ(r.low.around, 4);
  EXPECT_EQ(r.high.stations, 40);
  EXPECT_EQ(*r.print.targetTriangles, 100000u);
  EXPECT_EQ(r.formats, (OutputFormats{OutputFormat::Stl, OutputFormat::Step}));
}

TEST(RecipeReader, AnEmptyRecipeKeepsTheDefaults) {
  const Recipe r = parse("");
  EXPECT_EQ(r.input.units, "mm");
  EXPECT_FALSE(r.curves.up);
  EXPECT_DOUBLE_EQ(r.curves.digitizerToleranceMm, 0.2);
  EXPECT_DOUBLE_EQ(r.curves.railContactMm, 1.0);
  EXPECT_DOUBLE_EQ(r.sweep.toleranceMm, 0.05);
  EXPECT_DOUBLE_EQ(r.print.maxChordMm, 0.0042);
  EXPECT_EQ(r.low.stations * r.low.around, 90);
  EXPECT_EQ(r.high.stations * r.high.around, 1540);
}

// What option.show() gives is how a recipe writes the value (the Python module reads it so,
// and help texts print it): every option, written back as a recipe, reads as the same value,
// including text that needs escaping.
TEST(RecipeReader, EveryShownValueReadsBackAsTheSameValue) {
  const Recipe r = parse(R"(specimen = "A. \"albifrons\" \\ cast\t3 \u0001"
[input]
files = ["session.txt", "/abs/extra.csv"]
units = "in"
up = "-y"
snout = "rail-end"
[photos]
lateral = "side.png"
grid_mm = 5
[tolerances]
print_mm = 0.01
[sweep]
maintain_height = true
[outputs]
low = "10x4"
print_triangles = 100000
formats = ["stl", "step"]
)");
  ASSERT_EQ(r.specimen, "A. \"albifrons\" \\ cast\t3 \x01");
  std::string written;
  for (const RecipeOption& option : recipeOptions())
    if (const auto shown = option.show(r)) written += fmt::format("{} = {}\n", option.key, *shown);
  const Recipe back = parse(written);
  for (const RecipeOption& option : recipeOptions()) EXPECT_EQ(option.show(back), option.show(r)) << option.key;
  EXPECT_EQ(back.specimen, r.specimen);
}

TEST(RecipeReaderBadInput, UnknownUnitNamesTheLine) {
  const std::string e = errorOf("[input]\nfiles = [\"a.txt\"]\nunits = \"furlongs\"\n");
  EXPECT_NE(e.find("fish.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown unit 'furlongs'; expected mm, cm or in"), std::string::npos) << e;
}

TEST(RecipeReaderBadInput, UnknownKeysWrongTypesAndBadValuesNameTheirLines) {
  EXPECT_NE(errorOf("specimen = \"x\"\ncolour = 3\n").find("fish.toml:2:"), std::string::npos);
  EXPECT_NE(errorOf("specimen = \"x\"\ncolour = 3\n").find("unknown key 'colour'"), std::string::npos);
  EXPECT_NE(errorOf("[tolerances]\nprint_mm = \"fine\"\n").find("fish.toml:2:"), std::string::npos);
  EXPECT_NE(errorOf("[tolerances]\n\ndigitizer_mm = -1\n").find("fish.toml:3:"), std::string::npos);
  EXPECT_NE(errorOf("[outputs]\nlow = \"15by6\"\n").find("fish.toml:2:"), std::string::npos);
  EXPECT_NE(errorOf("[input]\nup = \"sideways\"\n").find("fish.toml:2:"), std::string::npos);
  EXPECT_NE(errorOf("[roles]\nfoo = \"fin\"\n").find("fish.toml:2:"), std::string::npos);
  const std::string syntax = errorOf("[input\nfiles = 3\n");
  EXPECT_NE(syntax.find("fish.toml:1:"), std::string::npos) << syntax;
  EXPECT_NE(syntax.find("not a valid TOML recipe"), std::string::npos) << syntax;
}

TEST(RecipeReaderBadInput, MissingRecipeFileIsAnIoErrorNamingIt) {
  try {
    readRecipeFile("/nonexistent/recipe.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/recipe.toml"), std::string::npos);
  }
}
