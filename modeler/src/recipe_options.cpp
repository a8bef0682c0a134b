#include "bodymodel/recipe_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <charconv>
#include <sstream>

namespace bodymodel {

const char* toString(OptionType type) {
  switch (type) {
    case OptionType::Number: return "a number";
    case OptionType::Count: return "a whole number";
    case OptionType::Flag: return "true or false";
    case OptionType::Text: return "a string";
    case OptionType::TextList: return "a list of strings";
  }
  return "?";
}

std::optional<Eigen::Vector3d> parseUpAxis(const std::string& text, const SourceLocation& where) {
  if (text == "auto" || text.empty()) return std::nullopt;
  std::string t = text;
  double sign = 1.0;
  if (t[0] == '+' || t[0] == '-') {
    sign = t[0] == '-' ? -1.0 : 1.0;
    t = t.substr(1);
  }
  if (t == "x" || t == "X") return Eigen::Vector3d(sign, 0, 0);
  if (t == "y" || t == "Y") return Eigen::Vector3d(0, sign, 0);
  if (t == "z" || t == "Z") return Eigen::Vector3d(0, 0, sign);
  throwInputError(where, fmt::format("unknown up axis '{}'; expected auto, +x, -x, +y, -y, +z or -z", text));
}

SnoutEnd parseSnoutEnd(const std::string& text, const SourceLocation& where) {
  if (text == "auto") return SnoutEnd::Auto;
  if (text == "rail-start") return SnoutEnd::RailStart;
  if (text == "rail-end") return SnoutEnd::RailEnd;
  throwInputError(where, fmt::format("snout end '{}'; expected auto, rail-start or rail-end", text));
}

GridMeshOptions parseGridSize(const std::string& text, const SourceLocation& where) {
  GridMeshOptions g;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> g.stations >> x >> g.around) || (x != 'x' && x != 'X') || !in.eof())
    throwInputError(where, fmt::format("grid size '{}': expected LxA (stations x faces around), like 15x6", text));
  return g;
}

CurveRole parseRole(const std::string& text, const SourceLocation& where) {
  if (text == "dorsal" || text == "dorsal rail") return CurveRole::DorsalRail;
  if (text == "ventral" || text == "ventral rail") return CurveRole::VentralRail;
  if (text == "section") return CurveRole::Section;
  if (text == "rail") return CurveRole::Rail;
  throwInputError(where, fmt::format("role '{}'; expected \"dorsal\", \"ventral\", \"rail\" or \"section\"", text));
}

namespace {

// How a value of each type is written in a recipe.
std::string showNumber(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 1 -> 1.0: a TOML float
  return s;
}
// A TOML basic string: quotes, backslashes and control characters escaped, so that a
// specimen name or a path shows as a value a recipe reads back.
std::string showText(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\f': out += "\\f"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += fmt::format("\\u{:04X}", static_cast<unsigned char>(c));
        else out += c;
    }
  }
  return out + '"';
}
std::string showGrid(const GridMeshOptions& g) { return showText(fmt::format("{}x{}", g.stations, g.around)); }
std::string showAxis(const std::optional<Eigen::Vector3d>& up) {
  if (!up) return showText("auto");
  for (int i = 0; i < 3; ++i)
    if ((*up)[i] != 0) return showText(fmt::format("{}{}", (*up)[i] > 0 ? '+' : '-', "xyz"[i]));
  return showText("auto");
}
std::string showSnout(SnoutEnd s) {
  return showText(s == SnoutEnd::RailStart ? "rail-start" : s == SnoutEnd::RailEnd ? "rail-end" : "auto");
}
std::string showList(const std::vector<std::string>& items) {
  std::vector<std::string> quoted;
  for (const auto& i : items) quoted.push_back(showText(i));
  return fmt::format("[{}]", fmt::join(quoted, ", "));
}

const std::string& text(const OptionValue& v) { return std::get<std::string>(v); }
double number(const OptionValue& v) { return std::get<double>(v); }

OutputFormats parseFormats(const std::vector<std::string>& names, const SourceLocation& where) {
  OutputFormats formats;
  for (const auto& n : names) {
    const auto f = outputFormatFromString(n);
    if (!f) {
      std::vector<std::string> known;
      for (OutputFormat k : kOutputFormats) known.push_back(toString(k));
      throwInputError(where, fmt::format("unknown output format '{}'; expected some of {}", n, fmt::join(known, ", ")));
    }
    formats.insert(*f);
  }
  return formats;
}

using R = Recipe;
using V = OptionValue;
using L = SourceLocation;
using S = std::optional<std::string>;

const RecipeOption kOptions[] = {
    {"specimen", "--specimen", OptionType::Text, "free text that names the specimen in every output",
     [](R& r, const V& v, const L&) { r.specimen = text(v); }, [](const R& r) -> S { return showText(r.specimen); }},
    {"input.files", "", OptionType::TextList, "digitizer files; more may follow INPUT on the command line",
     [](R& r, const V& v, const L&) {
       r.input.files.clear();
       for (const auto& f : std::get<std::vector<std::string>>(v)) r.input.files.emplace_back(f);
     },
     [](const R& r) -> S {
       std::vector<std::string> names;
       for (const auto& f : r.input.files) names.push_back(f.string());
       return showList(names);
     }},
    {"input.units", "--units", OptionType::Text, "length unit of the digitizer files: mm, cm or in",
     [](R& r, const V& v, const L&) { r.input.units = text(v); }, [](const R& r) -> S { return showText(r.input.units); }},
    {"input.up", "--up", OptionType::Text, "digitizer axis that points dorsal: +x -x +y -y +z -z, or auto",
     [](R& r, const V& v, const L& w) { r.curves.up = parseUpAxis(text(v), w); },
     [](const R& r) -> S { return showAxis(r.curves.up); }},
    {"input.snout", "--snout", OptionType::Text, "which end of the rails is the snout: auto, rail-start or rail-end",
     [](R& r, const V& v, const L& w) { r.curves.snout = parseSnoutEnd(text(v), w); },
     [](const R& r) -> S { return showSnout(r.curves.snout); }},
    {"photos.lateral", "--photo-lateral", OptionType::Text, "reference photo of the fresh animal on its side over the grid",
     [](R& r, const V& v, const L&) { r.photos.lateral = text(v); },
     [](const R& r) -> S { return r.photos.lateral ? S(showText(r.photos.lateral->string())) : std::nullopt; }},
    {"photos.dorsal", "--photo-dorsal", OptionType::Text, "reference photo of the fresh animal seen from above",
     [](R& r, const V& v, const L&) { r.photos.dorsal = text(v); },
     [](const R& r) -> S { return r.photos.dorsal ? S(showText(r.photos.dorsal->string())) : std::nullopt; }},
    {"photos.grid_mm", "--grid-mm", OptionType::Number, "spacing of the photo's grid lines, mm",
     [](R& r, const V& v, const L&) { r.photos.gridMm = number(v); }, [](const R& r) -> S { return showNumber(r.photos.gridMm); }},
    {"photos.camera_height_mm", "--camera-height", OptionType::Number,
     "the camera's height above the grid, mm: corrects the photo outline's parallax; unset: no parallax correction",
     [](R& r, const V& v, const L&) { r.photos.cameraHeightMm = number(v); },
     [](const R& r) -> S { return r.photos.cameraHeightMm ? S(showNumber(*r.photos.cameraHeightMm)) : std::nullopt; }},
    {"photos.lift_mm", "--lift", OptionType::Number, "how far the fish floats above the grid, mm (with photos.camera_height_mm)",
     [](R& r, const V& v, const L&) { r.photos.liftMm = number(v); }, [](const R& r) -> S { return showNumber(r.photos.liftMm); }},
    {"photos.correct", "", OptionType::Flag,
     "correct the digitized curves against the lateral photo (false: measure and report only)",
     [](R& r, const V& v, const L&) { r.photos.correct = std::get<bool>(v); },
     [](const R& r) -> S { return r.photos.correct ? "true" : "false"; }},
    {"tolerances.digitizer_mm", "--digitizer-mm", OptionType::Number,
     "digitizer accuracy, mm: the fairing RMS target; rougher curves get a warning",
     [](R& r, const V& v, const L&) { r.curves.digitizerToleranceMm = number(v); },
     [](const R& r) -> S { return showNumber(r.curves.digitizerToleranceMm); }},
    {"tolerances.rail_contact_mm", "--rail-contact-mm", OptionType::Number,
     "every section's points pass this close to both rails (plus half their spacing there), mm",
     [](R& r, const V& v, const L&) { r.curves.railContactMm = number(v); },
     [](const R& r) -> S { return showNumber(r.curves.railContactMm); }},
    {"tolerances.surface_mm", "--surface-tolerance", OptionType::Number,
     "the surface reproduces the faired rails and sections within this, mm",
     [](R& r, const V& v, const L&) { r.sweep.toleranceMm = number(v); },
     [](const R& r) -> S { return showNumber(r.sweep.toleranceMm); }},
    {"tolerances.print_mm", "--print-tolerance", OptionType::Number,
     "print mesh chord tolerance, mm (one SLA-50 layer)",
     [](R& r, const V& v, const L&) { r.print.maxChordMm = number(v); },
     [](const R& r) -> S { return showNumber(r.print.maxChordMm); }},
    {"sweep.maintain_height", "--maintain-height", OptionType::Flag,
     "scale sections by the rail spacing in height only, keeping their width in mm",
     [](R& r, const V& v, const L&) { r.sweep.maintainHeight = std::get<bool>(v); },
     [](const R& r) -> S { return r.sweep.maintainHeight ? "true" : "false"; }},
    {"tracking.rigid_fraction", "--rigid-fraction", OptionType::Number,
     "rigid anterior body of the tracking model, a fraction of the body length (0 to 1); the bends act behind it",
     [](R& r, const V& v, const L&) { r.tracking.rigidFraction = number(v); },
     [](const R& r) -> S { return showNumber(r.tracking.rigidFraction); }},
    {"outputs.low", "--low", OptionType::Text, "tracking grid: L stations x A faces around",
     [](R& r, const V& v, const L& w) { r.low = parseGridSize(text(v), w); }, [](const R& r) -> S { return showGrid(r.low); }},
    {"outputs.high", "--high", OptionType::Text, "electrosensory grid: L stations x A faces around",
     [](R& r, const V& v, const L& w) { r.high = parseGridSize(text(v), w); }, [](const R& r) -> S { return showGrid(r.high); }},
    {"outputs.print_triangles", "--print-triangles", OptionType::Count,
     "a triangle budget for the print mesh instead of print_mm (met within 1 %); unset: the tolerance decides",
     [](R& r, const V& v, const L& w) {
       const std::int64_t n = std::get<std::int64_t>(v);
       if (n < 0) throwInputError(w, fmt::format("'outputs.print_triangles' must not be negative, found {}", n));
       r.print.targetTriangles = static_cast<std::size_t>(n);
     },
     [](const R& r) -> S { return r.print.targetTriangles ? S(std::to_string(*r.print.targetTriangles)) : std::nullopt; }},
    {"outputs.formats", "--formats", OptionType::TextList,
     "files to write: obj ply off stl stl-ascii 3mf gltf glb (meshes), step iges (solid)",
     [](R& r, const V& v, const L& w) { r.formats = parseFormats(std::get<std::vector<std::string>>(v), w); },
     [](const R& r) -> S {
       std::vector<std::string> names;
       for (OutputFormat f : r.formats) names.push_back(toString(f));
       return showList(names);
     }},
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

}  // namespace

std::span<const RecipeOption> recipeOptions() { return kOptions; }

const RecipeOption* findRecipeOption(std::string_view name) {
  for (const RecipeOption& o : kOptions)
    if (o.key == name || (!o.flag.empty() && o.flag == name) || o.name() == name) return &o;
  return nullptr;
}

void setRecipeOption(Recipe& recipe, const RecipeOption& option, const OptionValue& value, const SourceLocation& where) {
  option.set(recipe, value, where);
  recipe.origins[std::string(option.key)] = where;
}

void setRecipeOptionText(Recipe& recipe, const RecipeOption& option, const std::string& text, const SourceLocation& where) {
  const auto bad = [&] {
    throwInputError(where, fmt::format("'{}' must be {}, found '{}'", option.flag.empty() ? option.key : option.flag,
                                       toString(option.type), text));
  };
  switch (option.type) {
    case OptionType::Number: {
      double v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size()) bad();
      return setRecipeOption(recipe, option, v, where);
    }
    case OptionType::Count: {
      std::int64_t v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size()) bad();
      return setRecipeOption(recipe, option, v, where);
    }
    case OptionType::Flag:
      if (text != "true" && text != "false") bad();
      return setRecipeOption(recipe, option, text == "true", where);
    case OptionType::Text: return setRecipeOption(recipe, option, text, where);
    case OptionType::TextList: return setRecipeOption(recipe, option, splitList(text), where);
  }
}

}  // namespace bodymodel
