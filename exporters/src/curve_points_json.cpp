#include "curve_points_json.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

namespace bodymodel::detail {
namespace {
using json = nlohmann::ordered_json;

// Coordinates to 0.1 µm: far below the digitizer's 0.2 mm, and short in the file.
double rounded(double v) { return std::round(v * 1e4) / 1e4; }

json position(const Point3& p) { return json::array({rounded(p.x()), rounded(p.y()), rounded(p.z())}); }

using Place = std::pair<std::string, std::size_t>;  // file, line
Place placeOf(const SourceLocation& s) { return {s.file, s.line}; }

}  // namespace

std::string pointsJson(const BodyModel& m) {
  std::vector<const FairedCurve*> curves{&m.curves.dorsalRail, &m.curves.ventralRail};
  for (const auto& s : m.curves.sections) curves.push_back(&s);
  const auto& each = m.surface.raw.each;  // in the same order, when the surface was measured
  std::size_t next = 0;
  std::set<Place> kept;
  json list = json::array();
  for (const FairedCurve* c : curves) {
    json points = json::array();
    for (const DigitizedPoint& p : c->points) {
      json point{{"at", p.source.str()}, {"mm", position(p.position)}};
      if (next < each.size()) point["surface_mm"] = rounded(each[next++].distanceMm);
      points.push_back(std::move(point));
      kept.insert(placeOf(p.source));
    }
    list.push_back({{"name", c->name}, {"role", toString(c->role)}, {"points", std::move(points)}});
  }
  // A point read but in no faired curve was removed: a duplicate, a slip, or a curve not used.
  std::map<Place, std::string> why;
  for (const Warning& w : m.warnings) why.emplace(placeOf(w.where), w.message);
  json removed = json::array();
  for (const DigitizedCurve& c : m.session.curves)
    for (const DigitizedPoint& p : c.points) {
      if (kept.count(placeOf(p.source))) continue;
      const auto reason = why.find(placeOf(p.source));
      removed.push_back({{"at", p.source.str()},
                         {"curve", c.name},
                         {"mm", position(m.curves.digitizerToBody * p.position)},
                         {"why", reason != why.end() ? reason->second : "not in any curve that was used"}});
    }
  // One point per line: a file a person can read and diff, a third of the size of dump(2).
  std::string text = "{\n  \"units\": \"mm\",\n  \"curves\": [";
  for (std::size_t i = 0; i < list.size(); ++i) {
    text += i ? ",\n" : "\n";
    text += "    {\"name\": " + list[i]["name"].dump() + ", \"role\": " + list[i]["role"].dump() + ", \"points\": [";
    const json& points = list[i]["points"];
    for (std::size_t k = 0; k < points.size(); ++k) text += (k ? ",\n      " : "\n      ") + points[k].dump();
    text += points.empty() ? "]}" : "\n    ]}";
  }
  text += "\n  ],\n  \"removed_points\": [";
  for (std::size_t k = 0; k < removed.size(); ++k) text += (k ? ",\n    " : "\n    ") + removed[k].dump();
  text += removed.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return text;
}

}  // namespace bodymodel::detail
