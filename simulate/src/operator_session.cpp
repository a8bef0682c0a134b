#include "bodymodel/simulate/operator_session.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <utility>

#include "bodymodel/error.hpp"
#include "bodymodel/simulate/random.hpp"

namespace bodymodel {
namespace {
constexpr double kPi = std::numbers::pi;

// Independent random streams, so that e.g. the section count does not change the pose.
enum Stream : std::uint64_t { kStations = 101, kCuts, kTrace, kNoise, kPose, kUnits };

// Points along a polyline at steps of `spacing` ±25 % of arc length. Open: from the first to the
// last point, both included. Closed: once around, stopping one step short of the start.
// `clicks` are arc lengths that always get a point (a person clicks where the loop crosses a
// rail drawn on the cast); steps closer than a third of the spacing to a click are left out.
std::vector<Point3> trace(const std::vector<Point3>& poly, bool closed, double spacing, SimRandom& random,
                          const std::vector<double>& clicks = {}) {
  const std::size_t n = poly.size();
  std::vector<double> arc(1, 0.0);
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) arc.push_back(arc.back() + (poly[(i + 1) % n] - poly[i]).norm());
  auto at = [&](double s) {
    const std::size_t i = std::min<std::size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin(), arc.size() - 1);
    const double f = std::clamp((s - arc[i - 1]) / std::max(arc[i] - arc[i - 1], 1e-12), 0.0, 1.0);
    return Point3(poly[(i - 1) % n] + f * (poly[i % n] - poly[(i - 1) % n]));
  };
  std::vector<Point3> out;
  const double total = arc.back();
  const double end = closed ? total - 0.75 * spacing : total - 0.5 * spacing;
  std::vector<double> positions;
  for (double s = 0.0; s < end; s += spacing * random.uniform(0.75, 1.25)) positions.push_back(s);
  for (double click : clicks) {
    std::erase_if(positions, [&](double s) { return s > 0.0 && std::abs(s - click) < spacing / 3.0; });
    positions.insert(std::upper_bound(positions.begin(), positions.end(), click), click);
  }
  for (double s : positions) out.push_back(at(s));
  if (!closed) out.push_back(poly.back());
  return out;
}

double meanZ(const std::vector<Point3>& points) {
  double sum = 0.0;
  for (const auto& p : points) sum += p.z();
  return sum / static_cast<double>(points.size());
}

const std::vector<Point3>& largest(const std::vector<std::vector<Point3>>& loops) {
  return *std::max_element(loops.begin(), loops.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
}

// A uniformly random rotation (a normalized 4-D Gaussian is a uniform unit quaternion).
Eigen::Quaterniond randomRotation(SimRandom& random) {
  Eigen::Quaterniond q(random.normal(), random.normal(), random.normal(), random.normal());
  return q.normalized();
}
}  // namespace

std::vector<std::vector<Point3>> levelSetLoops(const Mesh& mesh, const std::vector<double>& values) {
  using Edge = std::pair<std::uint32_t, std::uint32_t>;
  std::map<Edge, int> edgeId;
  std::vector<Point3> edgePoint;
  std::vector<std::vector<int>> links;
  auto crossing = [&](std::uint32_t a, std::uint32_t b) -> int {
    if ((values[a] < 0.0) == (values[b] < 0.0)) return -1;
    const Edge key{std::min(a, b), std::max(a, b)};
    auto [it, inserted] = edgeId.emplace(key, static_cast<int>(edgePoint.size()));
    if (inserted) {
      const double t = values[a] / (values[a] - values[b]);
      edgePoint.push_back(mesh.vertices[a] + t * (mesh.vertices[b] - mesh.vertices[a]));
      links.emplace_back();
    }
    return it->second;
  };
  auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    int hits[3], count = 0;
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
      if (const int id = crossing(p, q); id >= 0) hits[count++] = id;
    if (count == 2) {
      links[static_cast<std::size_t>(hits[0])].push_back(hits[1]);
      links[static_cast<std::size_t>(hits[1])].push_back(hits[0]);
    }
  };
  for (const auto& f : mesh.faces) {
    triangle(f[0], f[1], f[2]);
    if (!Mesh::isTriangle(f)) triangle(f[0], f[2], f[3]);
  }
  std::vector<std::vector<Point3>> loops;
  std::vector<bool> used(edgePoint.size(), false);
  for (std::size_t start = 0; start < edgePoint.size(); ++start) {
    if (used[start] || links[start].size() != 2) continue;
    std::vector<Point3> loop;
    int previous = -1, current = static_cast<int>(start);
    bool closed = false;
    while (true) {
      used[static_cast<std::size_t>(current)] = true;
      loop.push_back(edgePoint[static_cast<std::size_t>(current)]);
      const auto& next = links[static_cast<std::size_t>(current)];
      if (next.size() != 2) break;  // an open end (the mesh has a boundary): not a loop
      const int step = next[0] != previous ? next[0] : next[1];
      if (step == static_cast<int>(start)) {
        closed = true;
        break;
      }
      if (used[static_cast<std::size_t>(step)]) break;
      previous = current;
      current = step;
    }
    if (closed && loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

OperatorSession digitizeLikeAnOperator(const Mesh& truth, std::uint64_t seed, const OperatorStyle& style) {
  if (truth.vertices.empty() || truth.faces.empty()) throwGeometryError("the truth body has no faces");
  double xMin = truth.vertices[0].x(), xMax = xMin;
  for (const auto& v : truth.vertices) xMin = std::min(xMin, v.x()), xMax = std::max(xMax, v.x());
  const double length = xMax - xMin;

  OperatorSession out;
  out.bodyLengthMm = length;
  SimRandom stations(mixSeed(seed, kStations)), cuts(mixSeed(seed, kCuts)), tracer(mixSeed(seed, kTrace)),
      noise(mixSeed(seed, kNoise)), poseRandom(mixSeed(seed, kPose)), unitsRandom(mixSeed(seed, kUnits));
  std::vector<double> values(truth.vertices.size());
  auto spacing = [&] { return tracer.uniform(style.minPointSpacingMm, style.maxPointSpacingMm); };

  // Rails: the mid-sagittal outline, split at its snout and tail tips (offset a hair off the
  // mesh's own y = 0 nodes so that no vertex lies on the cut).
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = truth.vertices[i].y() - 1e-7 * length;
  const auto outlines = levelSetLoops(truth, values);
  if (outlines.empty()) throwGeometryError("the truth body has no mid-sagittal outline");
  const auto& outline = largest(outlines);
  auto byX = [](const Point3& a, const Point3& b) { return a.x() < b.x(); };
  const auto snout = static_cast<std::size_t>(std::min_element(outline.begin(), outline.end(), byX) - outline.begin());
  std::vector<Point3> loop(outline.begin() + static_cast<std::ptrdiff_t>(snout), outline.end());
  loop.insert(loop.end(), outline.begin(), outline.begin() + static_cast<std::ptrdiff_t>(snout));
  const auto tail = static_cast<std::size_t>(std::max_element(loop.begin(), loop.end(), byX) - loop.begin());
  std::vector<Point3> first(loop.begin(), loop.begin() + static_cast<std::ptrdiff_t>(tail) + 1);
  std::vector<Point3> second(loop.begin() + static_cast<std::ptrdiff_t>(tail), loop.end());
  second.push_back(loop.front());
  std::reverse(second.begin(), second.end());
  if (meanZ(first) < meanZ(second)) std::swap(first, second);

  std::vector<std::pair<std::string, std::vector<Point3>>> curves;
  for (auto* rail : {&first, &second}) {
    std::vector<Point3> points = trace(*rail, false, spacing(), tracer);
    if (style.randomDirections && tracer.coin()) std::reverse(points.begin(), points.end());
    curves.emplace_back(rail == &first ? "dorsal rail" : "ventral rail", std::move(points));
  }

  // Stations: intervals of at least minSpacingMm, random, denser toward the head by a random amount.
  const double s0 = xMin + length * stations.uniform(style.firstStationMin, style.firstStationMax);
  const double s1 = xMin + length * stations.uniform(style.lastStationMin, style.lastStationMax);
  int count = style.minSections + static_cast<int>(stations.below(static_cast<std::uint64_t>(style.maxSections - style.minSections + 1)));
  count = std::max(2, std::min(count, 1 + static_cast<int>((s1 - s0) / style.minSpacingMm)));
  const double growth = stations.uniform(0.0, 2.0);
  std::vector<double> weights(static_cast<std::size_t>(count - 1));
  double weightSum = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i)
    weightSum += weights[i] = stations.uniform(0.6, 1.4) * (1.0 + growth * static_cast<double>(i) / std::max<double>(1.0, static_cast<double>(weights.size()) - 1.0));
  const double spare = (s1 - s0) - (count - 1) * style.minSpacingMm;
  out.stationsMm.push_back(s0);
  for (double w : weights) out.stationsMm.push_back(out.stationsMm.back() + style.minSpacingMm + spare * w / weightSum);

  double widestTilt = 0.0;
  for (std::size_t k = 0; k < out.stationsMm.size(); ++k) {
    const double x = out.stationsMm[k];
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = truth.vertices[i].x() - x - 1e-9 * length;
    const auto straight = levelSetLoops(truth, values);
    if (straight.empty()) throwGeometryError("no section of the truth body at x = " + std::to_string(x) + " mm");
    const auto& ring = largest(straight);
    Point3 centre = Point3::Zero();
    for (const auto& p : ring) centre += p;
    centre /= static_cast<double>(ring.size());
    double radius = 0.0;
    for (const auto& p : ring) radius = std::max(radius, (p - centre).norm());
    const double before = k > 0 ? x - out.stationsMm[k - 1] : 1e9, after = k + 1 < out.stationsMm.size() ? out.stationsMm[k + 1] - x : 1e9;
    const double gap = std::min({before, after, x - xMin, xMax - x});
    const double wobble = std::min(style.maxWobbleMm, 0.1 * gap);
    const double tiltMax = std::min(style.maxTiltDeg * kPi / 180.0, std::atan(std::max(0.0, 0.3 * gap - wobble) / std::max(radius, 1e-6)));
    const double tilt = cuts.uniform(0.0, tiltMax);
    widestTilt = std::max(widestTilt, tilt);
    const double axisAngle = cuts.uniform(0.0, 2.0 * kPi);
    const Point3 normal = Eigen::AngleAxisd(tilt, Point3(0.0, std::cos(axisAngle), std::sin(axisAngle))) * Point3::UnitX();
    const double a2 = wobble * cuts.uniform(0.0, 1.0), a3 = (wobble - a2) * cuts.uniform(0.0, 1.0);
    const double p2 = cuts.uniform(0.0, 2.0 * kPi), p3 = cuts.uniform(0.0, 2.0 * kPi);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const Point3& v = truth.vertices[i];
      const double phi = std::atan2(v.y() - centre.y(), v.z() - centre.z());
      values[i] = normal.dot(v - centre) - a2 * std::sin(2.0 * phi + p2) - a3 * std::sin(3.0 * phi + p3) - 1e-9 * length;
    }
    const auto cut = levelSetLoops(truth, values);
    if (cut.empty()) throwGeometryError("no section of the truth body at x = " + std::to_string(x) + " mm");
    std::vector<Point3> section = largest(cut);
    // Canonical: from the dorsal edge toward +y (clockwise seen from the snout in y–z).
    double area = 0.0;
    for (std::size_t i = 0; i < section.size(); ++i) {
      const Point3& p = section[i];
      const Point3& q = section[(i + 1) % section.size()];
      area += (p.y() - centre.y()) * (q.z() - centre.z()) - (q.y() - centre.y()) * (p.z() - centre.z());
    }
    if (area > 0.0) std::reverse(section.begin(), section.end());
    std::size_t start = static_cast<std::size_t>(std::max_element(section.begin(), section.end(), [](const Point3& a, const Point3& b) { return a.z() < b.z(); }) - section.begin());
    if (style.randomLoopStarts) start = tracer.below(section.size());
    std::rotate(section.begin(), section.begin() + static_cast<std::ptrdiff_t>(start), section.end());
    if (style.randomDirections && tracer.coin()) std::reverse(section.begin() + 1, section.end());
    double perimeter = 0.0;
    std::vector<double> clicks;  // where the loop crosses the rails' plane y = 0
    for (std::size_t i = 0; i < section.size(); ++i) {
      const Point3& a = section[i];
      const Point3& b = section[(i + 1) % section.size()];
      if (style.clickRailCrossings && i + 1 < section.size() && (a.y() < 0.0) != (b.y() < 0.0))
        clicks.push_back(perimeter + (b - a).norm() * a.y() / (a.y() - b.y()));
      perimeter += (b - a).norm();
    }
    curves.emplace_back("section " + std::to_string(k + 1), trace(section, true, std::min(spacing(), perimeter / 10.0), tracer, clicks));
  }

  // Units and pose; every coordinate gets its own noise in the digitizer's frame.
  out.units = unitsRandom.uniform() < style.inchesChance ? "in" : "mm";
  out.mmPerFileUnit = out.units == "in" ? 25.4 : 1.0;
  const Point3 direction = Point3(poseRandom.normal(), poseRandom.normal(), poseRandom.normal()).normalized();
  out.bodyToDigitizer = Eigen::Translation3d(poseRandom.uniform(200.0, 400.0) * direction) * randomRotation(poseRandom);
  for (auto& [name, points] : curves) {
    DigitizedCurve curve;
    curve.name = name;
    curve.role = roleFromName(name);
    for (const auto& p : points) {
      const Point3 noisy = out.bodyToDigitizer * p + style.noisePerAxisMm * Point3(noise.normal(), noise.normal(), noise.normal());
      curve.points.push_back({noisy / out.mmPerFileUnit, Point3::Zero(), {}});
    }
    out.session.curves.push_back(std::move(curve));
  }
  std::ostringstream summary;
  summary.precision(4);
  summary << "seed " << seed << ": " << out.stationsMm.size() << " sections at " << out.stationsMm.front() << ".." << out.stationsMm.back()
          << " mm of " << length << " mm, tilt <= " << widestTilt * 180.0 / kPi << " deg, units " << out.units;
  out.summary = summary.str();
  return out;
}

}  // namespace bodymodel
