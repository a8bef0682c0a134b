#pragma once
// The one table of recipe options: each option's TOML key, command-line flag, type, help
// text, and how it is set on and shown from a Recipe. The recipe reader, the command line,
// the Python module and docs/recipe.md all follow this table, so an option has one name per
// place and one default (the one in its stage's Options struct).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "bodymodel/recipe.hpp"

namespace bodymodel {

enum class OptionType {
  Number,    // a real number (TOML float or integer)
  Count,     // a whole number
  Flag,      // true or false
  Text,      // a string
  TextList,  // a list of strings (TOML array; comma-separated on the command line)
};
const char* toString(OptionType type);

using OptionValue = std::variant<double, std::int64_t, bool, std::string, std::vector<std::string>>;

struct RecipeOption {
  std::string_view key;   // TOML key with its table, e.g. "tolerances.print_mm"
  std::string_view flag;  // command-line option, e.g. "--print-tolerance"; empty: recipe only
  OptionType type;
  std::string_view help;  // one line: what it is, with its unit
  // Sets the option from a value of `type` (text values are parsed: "15x6", "+z", ...).
  // A value that cannot mean anything is an input error at `where`; limits are validate()'s.
  void (*set)(Recipe& recipe, const OptionValue& value, const SourceLocation& where);
  // The value as a recipe writes it (0.2, "15x6", true, ["obj", "stl"]); empty when unset.
  std::optional<std::string> (*show)(const Recipe& recipe);

  // The keyword name in Python and the last part of the key: "print_mm" -> "print_mm".
  std::string_view name() const { return key.substr(key.rfind('.') + 1); }
};

// Every option, in the order of docs/recipe.md.
std::span<const RecipeOption> recipeOptions();

// By TOML key ("tolerances.print_mm"), command-line flag ("--print-tolerance") or short name
// ("print_mm"); nullptr when there is none.
const RecipeOption* findRecipeOption(std::string_view keyFlagOrName);

// Sets an option and records where it was set (recipe.origins).
void setRecipeOption(Recipe& recipe, const RecipeOption& option, const OptionValue& value, const SourceLocation& where);
// The same from text, as the command line gives it: converted to the option's type first
// ("0.01" for a number, "true"/"false" for a flag, "obj,stl" for a list).
void setRecipeOptionText(Recipe& recipe, const RecipeOption& option, const std::string& text, const SourceLocation& where);

// Parsers the table uses, for callers that take the same spellings.
// "+z", "-y", "x" -> unit axis; "auto" -> empty.
std::optional<Eigen::Vector3d> parseUpAxis(const std::string& text, const SourceLocation& where);
// "auto", "rail-start", "rail-end".
SnoutEnd parseSnoutEnd(const std::string& text, const SourceLocation& where);
// "15x6" -> 15 stations, 6 around (the limits are validate()'s).
GridMeshOptions parseGridSize(const std::string& text, const SourceLocation& where);
// "dorsal", "ventral", "rail", "section" (also "dorsal rail", "ventral rail").
CurveRole parseRole(const std::string& text, const SourceLocation& where);

}  // namespace bodymodel
