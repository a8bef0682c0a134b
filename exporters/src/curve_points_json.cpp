#include "curve_points_json.hpp"

#include <cmath>
#include <map>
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

void addCurvePoints(json& doc, const BodyModel& m) {
  std::vector<const FairedCurve*> curves{&m.curves.dorsalRail, &m.curves.ventralRail};
  for (const auto& s : m.curves.sections) curves.push_back(&s);
  const auto& each = m.surface.raw.each;  // in the same order, when the surface was measured
  std::size_t next = 0;
  std::set<Place> kept;
  for (std::size_t i = 0; i < curves.size() && i < doc["curves"].size(); ++i) {
    json points = json::array();
    for (const DigitizedPoint& p : curves[i]->points) {
      json point{{"at", p.source.str()}, {"mm", position(p.position)}};
      if (next < each.size()) point["surface_mm"] = rounded(each[next++].distanceMm);
      points.push_back(std::move(point));
      kept.insert(placeOf(p.source));
    }
    doc["curves"][i]["digitized"] = std::move(points);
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
  doc["removed_points"] = std::move(removed);
}

}  // namespace bodymodel::detail
