#pragma once
// A small analytic "fish" for curve-model tests: an asymmetric spindle 100 mm long,
// traced as two rails and elliptic sections, optionally posed in a digitizer frame.
// (The realistic simulator lives in bodymodel/simulate; this one is tiny on purpose, so
// that each bad-input test can bend exactly one thing.)
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "bodymodel/curve.hpp"

namespace bodymodel::testing {

inline double spindleDorsal(double x) { return 9.0 * std::sqrt(std::max(x, 0.0) / 100.0) * (1.0 - x / 100.0) * 2.0; }
inline double spindleVentral(double x) { return -1.3 * spindleDorsal(x); }
inline double spindleHalfWidth(double x) { return 0.35 * (spindleDorsal(x) - spindleVentral(x)); }

struct SyntheticOptions {
  std::vector<double> stations = {10, 20, 30, 45, 60, 75};  // section x positions, mm
  int railPoints = 60;
  int sectionPoints = 24;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();   // body -> digitizer
  bool labelled = true;
  std::string file = "synthetic.txt";
};

inline Point3 spindleSectionPoint(double x, double a) {
  // a = 0 dorsal, increasing toward +y (the right side)
  const double zc = 0.5 * (spindleDorsal(x) + spindleVentral(x));
  const double hz = 0.5 * (spindleDorsal(x) - spindleVentral(x));
  return {x, spindleHalfWidth(x) * std::sin(a), zc + hz * std::cos(a)};
}

inline DigitizedSession makeSpindleSession(const SyntheticOptions& o = {}) {
  DigitizedSession s;
  std::size_t line = 1;
  auto add = [&](const std::string& name, const std::vector<Point3>& pts) {
    DigitizedCurve c;
    if (o.labelled) c.name = name;
    c.role = roleFromName(c.name);
    c.source = {o.file, line, 0};
    if (o.labelled) ++line;
    for (const Point3& p : pts) c.points.push_back({o.pose * p, Point3::Zero(), {o.file, line++, 0}});
    ++line;  // blank line
    s.curves.push_back(std::move(c));
  };
  std::vector<Point3> dorsal, ventral;
  for (int i = 0; i < o.railPoints; ++i) {
    const double x = 100.0 * i / (o.railPoints - 1);
    dorsal.push_back({x, 0, spindleDorsal(x)});
    ventral.push_back({x, 0, spindleVentral(x)});
  }
  add("dorsal rail", dorsal);
  add("ventral rail", ventral);
  int k = 0;
  for (double x : o.stations) {
    std::vector<Point3> ring;
    for (int i = 0; i < o.sectionPoints; ++i) ring.push_back(spindleSectionPoint(x, 2 * M_PI * i / o.sectionPoints));
    add("section " + std::to_string(++k), ring);
  }
  return s;
}

}  // namespace bodymodel::testing
