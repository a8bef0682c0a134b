// The option table: one name per place and one default, the one in the stage's struct;
// docs/recipe.md says the same; validate() checks a recipe the same way whatever made it.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "bodymodel/recipe_options.hpp"

using namespace bodymodel;

namespace {

struct DocRow {
  std::string flag, defaultValue, meaning;
};

// The rows of docs/recipe.md's option table: | `key` | `--flag` | `default` | meaning |
std::map<std::string, DocRow> documentedOptions() {
  std::ifstream in(std::string(BODYMODEL_SOURCE_DIR) + "/docs/recipe.md");
  std::map<std::string, DocRow> rows;
  std::string line;
  auto unquote = [](std::string cell) {
    cell.erase(0, cell.find_first_not_of(' '));
    cell.erase(cell.find_last_not_of(' ') + 1);
    if (cell.size() >= 2 && cell.front() == '`' && cell.back() == '`') cell = cell.substr(1, cell.size() - 2);
    return cell;
  };
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream row(line.substr(1));
    std::string cell;
    while (std::getline(row, cell, '|')) cells.push_back(unquote(cell));
    if (cells.size() >= 3) rows[cells[0]] = {cells[1], cells[2], cells.size() >= 4 ? cells[3] : ""};
  }
  return rows;
}

std::string errorOf(const Recipe& r) {
  try {
    validate(r);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

Recipe withFile() {
  Recipe r;
  r.input.files = {"session.txt"};
  return r;
}

}  // namespace

TEST(RecipeOptions, KeysFlagsAndNamesAreUnique) {
  std::set<std::string_view> keys, flags, names;
  for (const RecipeOption& o : recipeOptions()) {
    EXPECT_TRUE(keys.insert(o.key).second) << o.key;
    EXPECT_TRUE(names.insert(o.name()).second) << o.name();
    if (!o.flag.empty()) EXPECT_TRUE(flags.insert(o.flag).second) << o.flag;
    EXPECT_EQ(findRecipeOption(o.key), &o);
    EXPECT_EQ(findRecipeOption(o.name()), &o);
  }
  EXPECT_EQ(findRecipeOption("tolerances.colour_mm"), nullptr);
}

TEST(RecipeOptions, DocsListEveryOptionWithItsFlagAndTheStructDefault) {
  const auto docs = documentedOptions();
  ASSERT_FALSE(docs.empty()) << "no option table found in docs/recipe.md";
  const Recipe defaults;
  for (const RecipeOption& o : recipeOptions()) {
    const auto row = docs.find(std::string(o.key));
    ASSERT_NE(row, docs.end()) << o.key << " is missing from docs/recipe.md";
    if (o.flag.empty()) EXPECT_EQ(row->second.flag.rfind("--", 0), std::string::npos) << o.key;
    else EXPECT_EQ(row->second.flag, o.flag) << o.key;
    EXPECT_EQ(row->second.defaultValue, o.show(defaults).value_or("unset")) << o.key;
  }
  for (const auto& [key, row] : docs) EXPECT_NE(findRecipeOption(key), nullptr) << key << " is documented but not an option";
}

// The values an option takes from a fixed list are named in its row too.
TEST(RecipeOptions, DocsNameEveryOutputFormatAndEveryRole) {
  const auto docs = documentedOptions();
  const auto formats = docs.find("outputs.formats");
  ASSERT_NE(formats, docs.end());
  std::set<std::string> words;
  std::string word;
  for (const char c : formats->second.meaning + " ") {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-') word += c;
    else if (!word.empty()) words.insert(std::exchange(word, std::string()));
  }
  for (const OutputFormat f : kOutputFormats) EXPECT_TRUE(words.count(toString(f))) << toString(f) << " is not in the row of outputs.formats";
  std::ifstream in(std::string(BODYMODEL_SOURCE_DIR) + "/docs/recipe.md");
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("`[roles]`"), std::string::npos);
  for (const char* role : {"dorsal", "ventral", "rail", "section"})
    EXPECT_NE(page.find(fmt::format("`{}`", role)), std::string::npos) << role << " is not named as a role in docs/recipe.md";
}

TEST(RecipeOptions, DefaultsAreTheStagesOwn) {
  const Recipe r;
  EXPECT_EQ(r.curves.digitizerToleranceMm, CurveModelOptions{}.digitizerToleranceMm);
  EXPECT_EQ(r.sweep.toleranceMm, SweepOptions{}.toleranceMm);
  EXPECT_EQ(r.print.maxChordMm, PrintMeshOptions{}.maxChordMm);
  EXPECT_EQ(*findRecipeOption("print_mm")->show(r), "0.0042");
  EXPECT_EQ(*findRecipeOption("low")->show(r), "\"15x6\"");
  EXPECT_EQ(*findRecipeOption("rail_contact_mm")->show(r), "1.0");
  EXPECT_FALSE(findRecipeOption("print_triangles")->show(r));
}

TEST(RecipeOptions, TextValuesAreConvertedToTheOptionsType) {
  Recipe r;
  const SourceLocation cli{"command line", 0, 0};
  setRecipeOptionText(r, *findRecipeOption("--print-tolerance"), "0.01", cli);
  setRecipeOptionText(r, *findRecipeOption("--low"), "10x4", cli);
  setRecipeOptionText(r, *findRecipeOption("--maintain-height"), "true", cli);
  setRecipeOptionText(r, *findRecipeOption("--formats"), "stl,step", cli);
  setRecipeOptionText(r, *findRecipeOption("--up"), "-y", cli);
  setRecipeOptionText(r, *findRecipeOption("--print-triangles"), "5000", cli);
  EXPECT_DOUBLE_EQ(r.print.maxChordMm, 0.01);
  EXPECT_EQ(r.low.stations, 10);
  EXPECT_EQ(r.low.around, 4);
  EXPECT_TRUE(r.sweep.maintainHeight);
  EXPECT_EQ(r.formats, (OutputFormats{OutputFormat::Stl, OutputFormat::Step}));
  EXPECT_EQ(*r.curves.up, Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(*r.print.targetTriangles, 5000u);
  EXPECT_EQ(r.origins.at("tolerances.print_mm").file, "command line");
  EXPECT_THROW(setRecipeOptionText(r, *findRecipeOption("--print-tolerance"), "fine", cli), Error);
  EXPECT_THROW(setRecipeOptionText(r, *findRecipeOption("--print-triangles"), "12.5", cli), Error);
  EXPECT_THROW(setRecipeOptionText(r, *findRecipeOption("--formats"), "stl,dwg", cli), Error);
  EXPECT_THROW(setRecipeOptionText(r, *findRecipeOption("--low"), "15by6", cli), Error);
}

TEST(RecipeValidate, LimitsAreTheStagesAndNameTheOrigin) {
  EXPECT_EQ(errorOf(withFile()), "no error");
  Recipe few = withFile();
  few.print.targetTriangles = 50;
  EXPECT_NE(errorOf(few).find("'outputs.print_triangles' must be at least 100, found 50"), std::string::npos) << errorOf(few);
  setRecipeOptionText(few, *findRecipeOption("print_triangles"), "50", {"command line", 0, 0});
  EXPECT_NE(errorOf(few).find("command line: '--print-triangles' must be at least 100, found 50"), std::string::npos)
      << errorOf(few);
  Recipe coarse = withFile();
  setRecipeOption(coarse, *findRecipeOption("low"), std::string("1x6"), {"fish.toml", 7, 1});
  EXPECT_NE(errorOf(coarse).find("fish.toml:7:1: 'outputs.low' must have at least 2 stations"), std::string::npos)
      << errorOf(coarse);
  Recipe negative = withFile();
  negative.sweep.toleranceMm = -1;
  EXPECT_NE(errorOf(negative).find("'tolerances.surface_mm' must be a positive number of mm, found -1"), std::string::npos);
  Recipe units = withFile();
  units.input.units = "furlongs";
  EXPECT_NE(errorOf(units).find("unknown unit 'furlongs'"), std::string::npos);
  EXPECT_NE(errorOf(Recipe{}).find("names no digitizer file"), std::string::npos);
  for (double fraction : {0.0, 1.0, -0.2, std::nan("")}) {
    Recipe rigid = withFile();
    setRecipeOptionText(rigid, *findRecipeOption("--rigid-fraction"), fmt::format("{}", fraction), {"command line", 0, 0});
    EXPECT_NE(errorOf(rigid).find("'--rigid-fraction' must be between 0 and 1 (exclusive)"), std::string::npos) << errorOf(rigid);
  }
}
