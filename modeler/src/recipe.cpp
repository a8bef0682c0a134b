#include "bodymodel/recipe.hpp"

#include <fmt/format.h>

#include <cmath>

#include "bodymodel/recipe_options.hpp"
#include "bodymodel/units.hpp"

namespace bodymodel {

const char* toString(OutputFormat format) {
  switch (format) {
    case OutputFormat::Obj: return "obj";
    case OutputFormat::Ply: return "ply";
    case OutputFormat::Off: return "off";
    case OutputFormat::Stl: return "stl";
    case OutputFormat::StlAscii: return "stl-ascii";
    case OutputFormat::ThreeMf: return "3mf";
    case OutputFormat::Gltf: return "gltf";
    case OutputFormat::Glb: return "glb";
    case OutputFormat::Step: return "step";
    case OutputFormat::Iges: return "iges";
  }
  return "?";
}

std::optional<OutputFormat> outputFormatFromString(std::string_view name) {
  for (OutputFormat f : kOutputFormats)
    if (name == toString(f)) return f;
  return std::nullopt;
}

bool isMeshFormat(OutputFormat format) { return format != OutputFormat::Step && format != OutputFormat::Iges; }

OutputFormats defaultOutputFormats() {
  OutputFormats all(std::begin(kOutputFormats), std::end(kOutputFormats));
  all.erase(OutputFormat::StlAscii);
  all.erase(OutputFormat::Glb);
  return all;
}

namespace {

// Names an option in messages: its key, and its flag when it came from the command line.
class Checker {
 public:
  explicit Checker(const Recipe& recipe) : recipe_(recipe) {}

  SourceLocation origin(std::string_view key) const {
    const auto it = recipe_.origins.find(std::string(key));
    return it != recipe_.origins.end() ? it->second : SourceLocation{recipe_.file.string(), 0, 0};
  }
  [[noreturn]] void fail(std::string_view key, const std::string& what) const {
    const RecipeOption* option = findRecipeOption(key);
    const SourceLocation where = origin(key);
    std::string name = fmt::format("'{}'", key);
    if (option && !option->flag.empty() && where.file == "command line") name = fmt::format("'{}'", option->flag);
    throwInputError(where, fmt::format("{} {}", name, what));
  }
  void positive(std::string_view key, double value, std::string_view unit) const {
    if (!(value > 0.0 && std::isfinite(value))) fail(key, fmt::format("must be a positive number of {}, found {}", unit, value));
  }
  void grid(std::string_view key, const GridMeshOptions& g) const {
    if (g.stations < 2 || g.around < 3)
      fail(key, fmt::format("must have at least 2 stations and 3 faces around, found {}x{}", g.stations, g.around));
  }

 private:
  const Recipe& recipe_;
};

}  // namespace

void validate(const Recipe& recipe) {
  const Checker check(recipe);
  unitScaleToMm(recipe.input.units, check.origin("input.units"));
  check.positive("photos.grid_mm", recipe.photos.gridMm, "mm");
  if (recipe.photos.cameraHeightMm) check.positive("photos.camera_height_mm", *recipe.photos.cameraHeightMm, "mm");
  if (!(recipe.photos.liftMm >= 0.0 && std::isfinite(recipe.photos.liftMm)))
    check.fail("photos.lift_mm", fmt::format("must be 0 or a positive number of mm, found {}", recipe.photos.liftMm));
  check.positive("tolerances.digitizer_mm", recipe.curves.digitizerToleranceMm, "mm");
  check.positive("tolerances.rail_contact_mm", recipe.curves.railContactMm, "mm");
  check.positive("tolerances.surface_mm", recipe.sweep.toleranceMm, "mm");
  check.positive("tolerances.print_mm", recipe.print.maxChordMm, "mm");
  if (!(recipe.tracking.rigidFraction > 0.0 && recipe.tracking.rigidFraction < 1.0))
    check.fail("tracking.rigid_fraction", fmt::format("must be between 0 and 1 (exclusive), found {}", recipe.tracking.rigidFraction));
  check.grid("outputs.low", recipe.low);
  check.grid("outputs.high", recipe.high);
  if (recipe.print.targetTriangles && *recipe.print.targetTriangles < PrintMeshOptions::kMinTargetTriangles)
    check.fail("outputs.print_triangles", fmt::format("must be at least {}, found {}", PrintMeshOptions::kMinTargetTriangles,
                                                      *recipe.print.targetTriangles));
  if (recipe.input.files.empty())
    check.fail("input.files", "names no digitizer file: expected input.files in the recipe or files on the command line");
  if (recipe.print.threads < 0) check.fail("threads", fmt::format("must be 0 (all cores) or more, found {}", recipe.print.threads));
}

}  // namespace bodymodel
