#include "bodymodel/tracking/tracking_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "bodymodel/error.hpp"

namespace bodymodel::tracking {
namespace {

using json = nlohmann::ordered_json;

json point(const Eigen::Vector3d& p) { return json::array({p.x(), p.y(), p.z()}); }

json dofDefinitions() {
  return json::array({
      {{"name", "x"}, {"unit", "mm"}, {"meaning", "snout position x"}},
      {{"name", "y"}, {"unit", "mm"}, {"meaning", "snout position y"}},
      {{"name", "z"}, {"unit", "mm"}, {"meaning", "snout position z"}},
      {{"name", "yaw"}, {"unit", "degree"}, {"meaning", "rotation about +z through the snout; positive turns +x toward +y"}},
      {{"name", "pitch"}, {"unit", "degree"}, {"meaning", "rotation about +y through the snout; positive turns +z toward +x (tail down)"}},
      {{"name", "roll"}, {"unit", "degree"}, {"meaning", "rotation about +x through the snout; positive turns +y toward +z"}},
      {{"name", "lateral"}, {"unit", "mm"}, {"meaning", "lateral bend: the tail tip moves this far along +y"}},
      {{"name", "dv"}, {"unit", "mm"}, {"meaning", "dorso-ventral bend: the tail tip moves this far along +z"}},
  });
}

json order() {
  return json::array({
      "scale about the snout: x by length, y by width, z by height",
      "bends behind the rigid body: the midline follows the cubic through the rigid body's midline and the displaced tail tip, "
      "at its rest length; each ring moves with its midline point and turns with the midline's tangent",
      "rotation about the snout: R = Rz(yaw) Ry(pitch) Rx(roll)",
      "translation of the snout to (x, y, z)",
  });
}

// Where a byte offset of `text` is, as file:line:column.
SourceLocation locate(const std::string& text, std::size_t offset, const std::string& source) {
  SourceLocation where{source, 1, 1};
  for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else {
      ++where.column;
    }
  }
  return where;
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const { throwInputError({source_, 0, 0}, what); }

  const json& member(const json& object, const char* name) const {
    const auto it = object.find(name);
    if (it == object.end()) fail(fmt::format("tracking.json has no '{}'", name));
    return *it;
  }
  double number(const json& j, const std::string& what) const {
    if (!j.is_number()) fail(fmt::format("{} must be a number, found {}", what, j.type_name()));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(fmt::format("{} must be finite", what));
    return v;
  }
  std::uint32_t index(const json& j, const std::string& what, std::size_t limit) const {
    if (!j.is_number_integer() || j.get<std::int64_t>() < 0 || static_cast<std::uint64_t>(j.get<std::int64_t>()) >= limit)
      fail(fmt::format("{} must be a node index from 0 to {}, found {}", what, limit - 1, j.dump()));
    return static_cast<std::uint32_t>(j.get<std::int64_t>());
  }
  Eigen::Vector3d vector(const json& j, const std::string& what) const {
    if (!j.is_array() || j.size() != 3) fail(fmt::format("{} must be [x, y, z], found {}", what, j.dump().substr(0, 60)));
    return {number(j[0], what), number(j[1], what), number(j[2], what)};
  }
  const json& array(const json& j, const std::string& what) const {
    if (!j.is_array()) fail(fmt::format("{} must be an array, found {}", what, j.type_name()));
    return j;
  }

 private:
  std::string source_;
};

TrackingModel fromJson(const json& doc, const std::string& source) {
  const Reader r(source);
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != "bodymodel-tracking")
    r.fail("not a tracking.json: expected an object with \"format\": \"bodymodel-tracking\"");
  const json& version = r.member(doc, "version");
  if (version != kTrackingJsonVersion)
    r.fail(fmt::format("tracking.json version {} is not one this program reads (version {})", version.dump(), kTrackingJsonVersion));
  const json& grid = r.array(r.member(doc, "grid"), "'grid'");
  if (grid.size() != 2 || !grid[0].is_number_integer() || !grid[1].is_number_integer() || grid[0].get<std::int64_t>() < 2 ||
      grid[1].get<std::int64_t>() < 3 || grid[0].get<std::int64_t>() > 100000 || grid[1].get<std::int64_t>() > 100000)
    r.fail(fmt::format("'grid' must be [L, A] with L ≥ 2 and A ≥ 3, found {}", grid.dump()));
  GridMeshOptions g;
  g.stations = static_cast<int>(grid[0].get<std::int64_t>());
  g.around = static_cast<int>(grid[1].get<std::int64_t>());
  const double fraction = r.number(r.member(doc, "rigid_fraction"), "'rigid_fraction'");

  Mesh mesh;
  const json& vertices = r.array(r.member(doc, "vertices"), "'vertices'");
  for (std::size_t i = 0; i < vertices.size(); ++i) mesh.vertices.push_back(r.vector(vertices[i], fmt::format("vertex {}", i)));
  const json& faces = r.array(r.member(doc, "faces"), "'faces'");
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const json& f = faces[i];
    if (!f.is_array() || f.size() < 3 || f.size() > 4) r.fail(fmt::format("face {} must list 3 or 4 node indices", i));
    Mesh::Face face{Mesh::kNone, Mesh::kNone, Mesh::kNone, Mesh::kNone};
    for (std::size_t k = 0; k < f.size(); ++k) face[k] = r.index(f[k], fmt::format("face {}", i), mesh.vertices.size());
    mesh.faces.push_back(face);
  }
  std::vector<Eigen::Vector3d> midline;
  const json& mid = r.array(r.member(doc, "midline"), "'midline'");
  for (std::size_t i = 0; i < mid.size(); ++i) midline.push_back(r.vector(mid[i], fmt::format("midline point {}", i)));
  TrackingModel model;
  try {
    model = makeTrackingModel(std::move(mesh), g, fraction, std::move(midline));
  } catch (const Error& e) {
    r.fail(e.message());
  }
  // The rings are written for readers; here they must agree with the grid's layout.
  const json& rings = r.array(r.member(doc, "rings"), "'rings'");
  if (rings.size() != static_cast<std::size_t>(g.stations) + 1)
    r.fail(fmt::format("'rings' lists {} rings, expected {} (snout pole, {} rings, tail pole)", rings.size(), g.stations + 1,
                       g.stations - 1));
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const json& nodes = r.array(r.member(rings[k], "nodes"), fmt::format("ring {} 'nodes'", k));
    const std::size_t count = k == 0 || k + 1 == rings.size() ? 1 : static_cast<std::size_t>(g.around);
    const std::size_t first = k == 0 ? 0 : k + 1 == rings.size() ? model.nodeCount() - 1 : 1 + (k - 1) * static_cast<std::size_t>(g.around);
    bool agrees = nodes.size() == count;
    for (std::size_t i = 0; agrees && i < count; ++i) agrees = nodes[i].is_number_integer() && nodes[i].get<std::int64_t>() == static_cast<std::int64_t>(first + i);
    if (!agrees) r.fail(fmt::format("ring {} does not list the nodes of the {}x{} grid's layout", k, g.stations, g.around));
  }
  return model;
}

}  // namespace

std::string trackingJson(const TrackingModel& m, const std::string& specimen) {
  json doc;
  doc["format"] = "bodymodel-tracking";
  doc["version"] = kTrackingJsonVersion;
  doc["specimen"] = specimen;
  doc["units"] = {{"length", "mm"}, {"angle", "degree"}};
  doc["frame"] = "body: origin at the snout tip, +x toward the tail tip, +z dorsal, +y the fish's right";
  doc["grid"] = {m.grid.stations, m.grid.around};
  doc["body_length_mm"] = m.lengthMm;
  doc["rigid_fraction"] = m.rigidFraction;
  doc["rigid_length_mm"] = m.rigidLengthMm;
  doc["tail_tip"] = point(m.tailTip);
  doc["dof"] = dofDefinitions();
  doc["order"] = order();
  json rings = json::array();
  for (int k = 0; k <= m.grid.stations; ++k) {
    json nodes = json::array();
    for (std::size_t i = 0; i < m.nodeCount(); ++i)
      if (m.ringOf(i) == k) nodes.push_back(i);
    rings.push_back({{"station_x_mm", m.stationMm(k)}, {"nodes", nodes}});
  }
  doc["rings"] = rings;
  json midline = json::array();
  for (const auto& p : m.midline) midline.push_back(point(p));
  doc["midline"] = midline;
  json vertices = json::array();
  for (const auto& p : m.rest.vertices) vertices.push_back(point(p));
  doc["vertices"] = vertices;
  json faces = json::array();
  for (const auto& f : m.rest.faces) {
    json face = {f[0], f[1], f[2]};
    if (!Mesh::isTriangle(f)) face.push_back(f[3]);
    faces.push_back(face);
  }
  doc["faces"] = faces;
  return doc.dump(1) + "\n";
}

TrackingModel readTrackingJson(std::istream& in, const std::string& sourceName) {
  // Kept as text too, so that a syntax error's byte offset becomes a line and column.
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto colon = what.find("error: ");  // nlohmann: "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
    if (colon != std::string::npos) what = what.substr(colon + 7);
    throwInputError(locate(text, e.byte == 0 ? 0 : e.byte - 1, sourceName), "tracking.json is not valid JSON: " + what);
  }
  try {
    return fromJson(doc, sourceName);
  } catch (const json::exception& e) {
    throwInputError({sourceName, 0, 0}, fmt::format("tracking.json: {}", e.what()));
  }
}

TrackingModel readTrackingJson(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwIoError(path.string(), "cannot open the tracking model for reading");
  return readTrackingJson(in, path.string());
}

}  // namespace bodymodel::tracking
