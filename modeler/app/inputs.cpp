#include "inputs.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "bodymodel/pipeline.hpp"

namespace bodymodel::app {

void addInputOptions(CLI::App& command, InputArguments& args) {
  // Not ->required(): a missing INPUT is reported after unknown options (resolveRecipe).
  command.add_option("INPUT", args.inputs, "a recipe (.toml) and/or digitizer files (.txt .csv .obj .igs .stp); required");
  const Recipe defaults;
  for (const RecipeOption& option : recipeOptions()) {
    if (option.flag.empty()) continue;
    const auto shown = option.show(defaults);
    const std::string help = fmt::format("{} (recipe: {}; default: {})", option.help, option.key, shown ? *shown : "unset");
    CLI::Option* o = option.type == OptionType::Flag ? command.add_flag(std::string(option.flag), help)
                                                      : command.add_option(std::string(option.flag), help);
    args.options.emplace_back(&option, o);
  }
}

Recipe resolveRecipe(const InputArguments& args) {
  if (args.inputs.empty())
    throwInputError({"command line", 0, 0}, "no INPUT: expected a recipe (.toml) or digitizer files (.txt .csv .obj .igs .stp)");
  std::vector<std::filesystem::path> inputs(args.inputs.begin(), args.inputs.end());
  Recipe recipe = recipeFromInputs(inputs);
  const SourceLocation cli{"command line", 0, 0};
  for (const auto& [option, given] : args.options) {
    if (given->count() == 0) continue;
    const std::string text = option->type == OptionType::Flag ? "true" : given->as<std::string>();
    setRecipeOptionText(recipe, *option, text, cli);
  }
  validate(recipe);
  return recipe;
}

}  // namespace bodymodel::app
