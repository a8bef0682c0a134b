// bodymodel.build(inputs, **options): Python arguments into a Recipe (through the one option
// table, by each option's short name), then bodymodel::build without the GIL.
#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "bodymodel/pipeline.hpp"
#include "bodymodel/recipe_options.hpp"
#include "model.hpp"

namespace bodymodel::python {
namespace {

constexpr const char* kThreadsKeyword = "threads";
constexpr const char* kStrictKeyword = "strict";

std::string typeName(py::handle value) { return py::str(py::type::handle_of(value).attr("__name__")); }

bool isPathLike(py::handle value) { return py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__"); }

// A str or os.PathLike as text (os.fsdecode: also a PathLike whose path is bytes).
std::string pathText(py::handle value) { return py::module_::import("os").attr("fsdecode")(value).cast<std::string>(); }

// `inputs`: one path, or a list of paths (at most one recipe among them, which recipeFromInputs checks).
std::vector<std::filesystem::path> inputPaths(const py::object& inputs) {
  std::vector<std::filesystem::path> paths;
  if (isPathLike(inputs)) {
    paths.emplace_back(pathText(inputs));
    return paths;
  }
  if (!py::isinstance<py::list>(inputs) && !py::isinstance<py::tuple>(inputs))
    throw py::type_error(fmt::format("build(): inputs must be a path (str or os.PathLike) or a list of paths, got {}", typeName(inputs)));
  for (py::handle item : inputs) {
    if (!isPathLike(item))
      throw py::type_error(fmt::format("build(): inputs must be paths (str or os.PathLike), got {} in the list", typeName(item)));
    paths.emplace_back(pathText(item));
  }
  return paths;
}

// The recipe option a keyword names: by short name ("print_mm") or whole key ("tolerances.print_mm").
const RecipeOption& optionNamed(const std::string& keyword) {
  for (const RecipeOption& option : recipeOptions())
    if (option.name() == keyword || option.key == keyword) return option;
  std::string known;
  for (const RecipeOption& option : recipeOptions()) known += fmt::format("{}, ", option.name());
  throw py::type_error(fmt::format("build() got an unexpected keyword argument '{}'; expected one of {}{}", keyword, known, kThreadsKeyword));
}

// A Python value as a value of the option's type: bool for a flag only, int for a count, any real
// number for a number, str (or a path) for text, and an iterable of those (not a bare str) for a list.
OptionValue optionValue(const RecipeOption& option, const std::string& keyword, const py::object& value) {
  const py::module_ numbers = py::module_::import("numbers");
  const bool isBool = py::isinstance<py::bool_>(value);
  const auto wrongType = [&](const char* expected) {
    return py::type_error(fmt::format("build(): keyword '{}' ({}) must be {}, got {}", keyword, option.key, expected, typeName(value)));
  };
  switch (option.type) {
    case OptionType::Number:
      if (isBool || !py::isinstance(value, numbers.attr("Real"))) throw wrongType("a number (float or int)");
      return py::float_(value).cast<double>();
    case OptionType::Count: {
      if (isBool || !py::isinstance(value, numbers.attr("Integral"))) throw wrongType("a whole number (int)");
      int overflow = 0;
      const long long n = PyLong_AsLongLongAndOverflow(py::int_(value).ptr(), &overflow);
      if (overflow != 0)
        throw py::value_error(fmt::format("build(): keyword '{}' ({}) is out of range: {}", keyword, option.key, py::str(value).cast<std::string>()));
      return static_cast<std::int64_t>(n);
    }
    case OptionType::Flag:
      if (!isBool) throw wrongType("True or False");
      return value.cast<bool>();
    case OptionType::Text:
      if (!isPathLike(value)) throw wrongType("a string");
      return pathText(value);
    case OptionType::TextList: {
      if (isPathLike(value) || !py::isinstance<py::iterable>(value)) throw wrongType("a list of strings");
      std::vector<std::string> items;
      for (py::handle item : value) {
        if (!isPathLike(item))
          throw py::type_error(fmt::format("build(): keyword '{}' ({}) must be a list of strings, got {} in it", keyword,
                                           option.key, typeName(item)));
        items.push_back(pathText(item));
      }
      return items;
    }
  }
  throw py::type_error(fmt::format("build(): keyword '{}' has an unknown option type", keyword));
}

int threadsValue(const py::object& value) {
  if (py::isinstance<py::bool_>(value) || !py::isinstance(value, py::module_::import("numbers").attr("Integral")))
    throw py::type_error(fmt::format("build(): keyword 'threads' must be an int, got {}", typeName(value)));
  const int threads = py::int_(value).cast<int>();
  if (threads < 0) throw py::value_error(fmt::format("build(): threads must be 0 (every core) or more, found {}", threads));
  return threads;
}

struct KeywordOption {
  const RecipeOption* option;
  OptionValue value;
  SourceLocation where;  // "keyword print_mm": what validate() and the setters name in errors
};

py::object buildModel(const py::object& inputs, const py::kwargs& keywords) {
  const std::vector<std::filesystem::path> paths = inputPaths(inputs);
  BuildOptions options;
  std::vector<KeywordOption> set;
  for (const auto& [key, value] : keywords) {
    const std::string keyword = py::str(key);
    if (keyword == kThreadsKeyword) {
      options.threads = threadsValue(py::reinterpret_borrow<py::object>(value));
      continue;
    }
    if (keyword == kStrictKeyword) {
      if (!py::isinstance<py::bool_>(value))
        throw py::type_error(fmt::format("build(): keyword 'strict' must be a bool, got {}", typeName(value)));
      options.strict = value.cast<bool>();
      continue;
    }
    const RecipeOption& option = optionNamed(keyword);
    set.push_back({&option, optionValue(option, keyword, py::reinterpret_borrow<py::object>(value)), {"keyword " + keyword, 0, 0}});
  }
  std::shared_ptr<const BodyModel> model;
  {
    const py::gil_scoped_release release;
    Recipe recipe = recipeFromInputs(paths);
    for (const KeywordOption& k : set) setRecipeOption(recipe, *k.option, k.value, k.where);
    model = std::make_shared<const BodyModel>(build(recipe, options));
  }
  return wrapModel(std::move(model), options.threads);
}

}  // namespace

void bindBuild(py::module_& module) {
  module.def("build", &buildModel, py::arg("inputs"),
             "build(inputs, **options) -> Model\n\n"
             "Runs the whole pipeline: reads the digitizer files, fairs the curves, sweeps the NURBS surface and makes\n"
             "the solid, the low and high grid meshes and the print mesh. Nothing is written; Model.write() does that.\n\n"
             "inputs: a recipe (.toml) path, or a list of digitizer files (.txt .csv .obj .igs .step) with at most\n"
             "    one recipe among them; paths are str or os.PathLike.\n"
             "options: any recipe option by its short name, overriding the recipe (docs/recipe.md):\n"
             "    units='in', up='+z', snout='rail-start', specimen='...', lateral='photo.png', grid_mm=10.0,\n"
             "    digitizer_mm=0.2, rail_contact_mm=1.0, surface_mm=0.05, print_mm=0.0042, maintain_height=True,\n"
             "    low='15x6', high='70x22', rigid_fraction=0.4, print_triangles=100000, formats=['stl', 'step'], files=[...].\n"
             "    Numbers take float or int, counts int, flags bool, text str, lists a list of str.\n"
             "threads: worker threads, 0 (default) = every core.\n"
             "strict: a tolerance not met is an error (bodymodel.Error) instead of a warning in Model.warnings.\n\n"
             "Raises TypeError for an unknown keyword or a value of the wrong type, and bodymodel.Error for bad input\n"
             "(naming the file and line, or the keyword) and impossible shapes. The GIL is released while building.");
}

}  // namespace bodymodel::python
