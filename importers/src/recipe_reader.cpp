#include "bodymodel/importers/recipe_reader.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <fstream>
#include <set>
#include <sstream>

#include "bodymodel/importers/units.hpp"

namespace bodymodel {
namespace {

SourceLocation at(const std::string& file, const toml::node& node) {
  return {file, static_cast<std::size_t>(node.source().begin.line), static_cast<std::size_t>(node.source().begin.column)};
}

class TableReader {
 public:
  TableReader(const toml::table& table, std::string file, std::string prefix)
      : table_(table), file_(std::move(file)), prefix_(std::move(prefix)) {}

  template <class T>
  std::optional<T> get(const std::string& key, const char* expected) {
    seen_.insert(key);
    const toml::node* node = table_.get(key);
    if (!node) return std::nullopt;
    if constexpr (std::is_same_v<T, double>) {
      if (auto v = node->value<double>()) return *v;  // integers convert too
    } else if constexpr (std::is_same_v<T, bool>) {
      if (auto v = node->as_boolean()) return v->get();
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      if (auto v = node->as_integer()) return v->get();
    } else {
      if (auto v = node->as_string()) return v->get();
    }
    throwInputError(at(file_, *node), fmt::format("'{}{}' must be {}", prefix_, key, expected));
  }
  std::optional<double> positive(const std::string& key) {
    auto v = get<double>(key, "a number");
    if (v && !(*v > 0.0 && std::isfinite(*v)))
      throwInputError(location(key), fmt::format("'{}{}' must be a positive number, found {}", prefix_, key, *v));
    return v;
  }
  const toml::node* node(const std::string& key) {
    seen_.insert(key);
    return table_.get(key);
  }
  SourceLocation location(const std::string& key) const {
    const toml::node* n = table_.get(key);
    return n ? at(file_, *n) : SourceLocation{file_, 0, 0};
  }
  void rejectUnknown(const std::set<std::string>& extra = {}) const {
    for (const auto& [key, value] : table_) {
      const std::string k(key.str());
      if (!seen_.count(k) && !extra.count(k))
        throwInputError(at(file_, value), fmt::format("unknown key '{}{}'; see docs/recipe.md for the keys a recipe may have", prefix_, k));
    }
  }

 private:
  const toml::table& table_;
  std::string file_, prefix_;
  std::set<std::string> seen_;
};

const toml::table* subtable(TableReader& parent, const std::string& key, const std::string& file) {
  const toml::node* n = parent.node(key);
  if (!n) return nullptr;
  if (!n->is_table()) throwInputError(at(file, *n), fmt::format("'{}' must be a table ([{}])", key, key));
  return n->as_table();
}

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& p) {
  std::filesystem::path path(p);
  return path.is_absolute() ? path : base / path;
}

}  // namespace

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

GridSize parseGridSize(const std::string& text, const SourceLocation& where) {
  GridSize g;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> g.stations >> x >> g.around) || (x != 'x' && x != 'X') || !in.eof() || g.stations < 2 || g.around < 3)
    throwInputError(where, fmt::format("grid size '{}': expected LxA with L >= 2 stations and A >= 3 around, like 15x6", text));
  return g;
}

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
  TableReader top(root, sourceName, "");
  if (auto v = top.get<std::string>("specimen", "a string")) r.specimen = *v;

  if (const toml::table* t = subtable(top, "input", sourceName)) {
    TableReader input(*t, sourceName, "input.");
    if (const toml::node* files = input.node("files")) {
      const toml::array* list = files->as_array();
      if (!list) throwInputError(at(sourceName, *files), "'input.files' must be a list of file names");
      for (const toml::node& f : *list) {
        if (!f.is_string()) throwInputError(at(sourceName, f), "'input.files' must hold file names (strings)");
        r.inputs.push_back(resolve(baseFolder, f.as_string()->get()));
      }
    }
    if (auto v = input.get<std::string>("units", "a string: mm, cm or in")) {
      unitScaleToMm(*v, input.location("units"));
      r.units = *v;
    }
    if (auto v = input.get<std::string>("up", "a string such as \"+z\" or \"auto\"")) r.up = parseUpAxis(*v, input.location("up"));
    if (auto v = input.get<std::string>("snout", "a string: auto, rail-start or rail-end"))
      r.snout = parseSnoutEnd(*v, input.location("snout"));
    input.rejectUnknown();
  }
  if (const toml::table* t = subtable(top, "roles", sourceName)) {
    for (const auto& [key, value] : *t) {
      const auto* s = value.as_string();
      const std::string role = s ? s->get() : "";
      CurveRole parsed = CurveRole::Unknown;
      if (role == "dorsal" || role == "dorsal rail") parsed = CurveRole::DorsalRail;
      else if (role == "ventral" || role == "ventral rail") parsed = CurveRole::VentralRail;
      else if (role == "section") parsed = CurveRole::Section;
      else if (role == "rail") parsed = CurveRole::Rail;
      else throwInputError(at(sourceName, value), fmt::format("role of '{}' must be \"dorsal\", \"ventral\", \"rail\" or \"section\"", key.str()));
      r.roles[std::string(key.str())] = parsed;
    }
  }
  if (const toml::table* t = subtable(top, "photos", sourceName)) {
    TableReader photos(*t, sourceName, "photos.");
    if (auto v = photos.get<std::string>("lateral", "a file name")) r.photoLateral = resolve(baseFolder, *v);
    if (auto v = photos.get<std::string>("dorsal", "a file name")) r.photoDorsal = resolve(baseFolder, *v);
    if (auto v = photos.positive("grid_mm")) r.gridMm = *v;
    photos.rejectUnknown();
  }
  if (const toml::table* t = subtable(top, "tolerances", sourceName)) {
    TableReader tol(*t, sourceName, "tolerances.");
    if (auto v = tol.positive("digitizer_mm")) r.digitizerMm = *v;
    if (auto v = tol.positive("rail_contact_mm")) r.railContactMm = *v;
    if (auto v = tol.positive("surface_mm")) r.surfaceMm = *v;
    if (auto v = tol.positive("print_mm")) r.printMm = *v;
    tol.rejectUnknown();
  }
  if (const toml::table* t = subtable(top, "sweep", sourceName)) {
    TableReader sweep(*t, sourceName, "sweep.");
    if (auto v = sweep.get<bool>("maintain_height", "true or false")) r.maintainHeight = *v;
    sweep.rejectUnknown();
  }
  if (const toml::table* t = subtable(top, "outputs", sourceName)) {
    TableReader out(*t, sourceName, "outputs.");
    if (auto v = out.get<std::string>("low", "a grid size like \"15x6\"")) r.low = parseGridSize(*v, out.location("low"));
    if (auto v = out.get<std::string>("high", "a grid size like \"70x22\"")) r.high = parseGridSize(*v, out.location("high"));
    if (auto v = out.get<std::int64_t>("print_triangles", "a whole number")) {
      if (*v < 100) throwInputError(out.location("print_triangles"), "'outputs.print_triangles' must be at least 100");
      r.printTriangles = static_cast<std::size_t>(*v);
    }
    if (const toml::node* f = out.node("formats")) {
      const toml::array* list = f->as_array();
      if (!list) throwInputError(at(sourceName, *f), "'outputs.formats' must be a list like [\"obj\", \"stl\"]");
      r.formats.clear();
      static const std::set<std::string> known = {"obj", "ply", "off", "stl", "stl-ascii", "3mf", "gltf", "glb", "step", "iges"};
      for (const toml::node& n : *list) {
        const auto* s = n.as_string();
        if (!s || !known.count(s->get()))
          throwInputError(at(sourceName, n), "unknown output format; expected obj, ply, off, stl, stl-ascii, 3mf, gltf, glb, step or iges");
        r.formats.push_back(s->get());
      }
    }
    out.rejectUnknown();
  }
  top.rejectUnknown({"input", "roles", "photos", "tolerances", "sweep", "outputs"});
  return r;
}

Recipe readRecipeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwIoError(path.string(), "cannot open the recipe");
  return readRecipe(in, path.string(), path.parent_path());
}

}  // namespace bodymodel
