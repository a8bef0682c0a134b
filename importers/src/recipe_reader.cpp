#include "bodymodel/importers/recipe_reader.hpp"

#include "bodymodel/importers/input_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <fstream>
#include <set>
#include <sstream>


namespace bodymodel {
namespace {

SourceLocation at(const std::string& file, const toml::node& node) {
  return {file, static_cast<std::size_t>(node.source().begin.line), static_cast<std::size_t>(node.source().begin.column)};
}

// The node as a value of the option's type; a node of another type is an input error.
OptionValue valueOf(const RecipeOption& option, const toml::node& node, const std::string& file) {
  const auto wrongType = [&]() -> OptionValue {
    throwInputError(at(file, node), fmt::format("'{}' must be {}", option.key, toString(option.type)));
  };
  switch (option.type) {
    case OptionType::Number:
      if (auto v = node.value<double>()) return *v;  // integers convert too
      return wrongType();
    case OptionType::Count:
      if (auto v = node.as_integer()) return v->get();
      return wrongType();
    case OptionType::Flag:
      if (auto v = node.as_boolean()) return v->get();
      return wrongType();
    case OptionType::Text:
      if (auto v = node.as_string()) return v->get();
      return wrongType();
    case OptionType::TextList: {
      const toml::array* list = node.as_array();
      if (!list) return wrongType();
      std::vector<std::string> items;
      for (const toml::node& item : *list) {
        if (!item.is_string()) throwInputError(at(file, item), fmt::format("'{}' must hold strings", option.key));
        items.push_back(item.as_string()->get());
      }
      return items;
    }
  }
  return wrongType();
}

[[noreturn]] void unknownKey(const std::string& key, const toml::node& node, const std::string& file) {
  throwInputError(at(file, node), fmt::format("unknown key '{}'; see docs/recipe.md for the keys a recipe may have", key));
}

void readRoles(const toml::node& node, Recipe& r, const std::string& file) {
  const toml::table* roles = node.as_table();
  if (!roles) throwInputError(at(file, node), "'roles' must be a table ([roles])");
  for (const auto& [name, value] : *roles) {
    const auto* role = value.as_string();
    r.curves.roles[std::string(name.str())] = parseRole(role ? role->get() : "", at(file, value));
    r.curves.roleSources[std::string(name.str())] = at(file, value);
  }
}

void readOption(const std::string& key, const toml::node& node, Recipe& r, const std::string& file) {
  const RecipeOption* option = findRecipeOption(key);
  if (!option || option->key != key) unknownKey(key, node, file);
  setRecipeOption(r, *option, valueOf(*option, node, file), at(file, node));
}

std::filesystem::path resolve(const std::filesystem::path& base, const std::filesystem::path& path) {
  return path.is_absolute() ? path : base / path;
}

}  // namespace

Recipe readRecipe(std::istream& in, const std::string& sourceName, const std::filesystem::path& baseFolder) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  toml::table root;
  try {
    root = toml::parse(text, sourceName);
  } catch (const toml::parse_error& e) {
    throwInputError({sourceName, static_cast<std::size_t>(e.source().begin.line), static_cast<std::size_t>(e.source().begin.column)},
                    fmt::format("not a valid TOML recipe: {}", e.description()));
  }
  Recipe r;
  r.file = sourceName;
  for (const auto& [key, node] : root) {
    const std::string name(key.str());
    if (name == "roles") {
      readRoles(node, r, sourceName);
    } else if (const toml::table* table = node.as_table()) {
      for (const auto& [inner, value] : *table) readOption(name + "." + std::string(inner.str()), value, r, sourceName);
    } else {
      readOption(name, node, r, sourceName);
    }
  }
  for (auto& f : r.input.files) f = resolve(baseFolder, f);
  if (r.photos.lateral) r.photos.lateral = resolve(baseFolder, *r.photos.lateral);
  if (r.photos.dorsal) r.photos.dorsal = resolve(baseFolder, *r.photos.dorsal);
  return r;
}

Recipe readRecipeFile(const std::filesystem::path& path) {
  requireInputFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throwIoError(path.string(), "cannot open the recipe");
  return readRecipe(in, path.string(), path.parent_path());
}

}  // namespace bodymodel
