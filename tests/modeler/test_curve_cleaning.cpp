// Stylus slips against simulated operators (simulate/operator_session.hpp): 3–6 mm slips at
// random points of sections and rails, traced at 1–4 mm spacing. Every slip must be removed
// with a warning at its line, and no other point: the bodies have sharp keels (the knifefish's
// ventral keel, the stout body's), and a section's point on a rail is never a slip.
#include <gtest/gtest.h>

#include <set>

#include "bodymodel/curve_cleaning.hpp"
#include "bodymodel/curve_model.hpp"
#include "bodymodel/simulate/operator_session.hpp"
#include "bodymodel/simulate/parametric_body.hpp"
#include "bodymodel/simulate/random.hpp"
#include "bodymodel/simulate/truth_bodies.hpp"

using namespace bodymodel;

namespace {

// Line numbers as a MicroScribe file would give them: a label line, then one per point.
void numberLines(DigitizedSession& session) {
  std::size_t line = 1;
  for (auto& curve : session.curves) {
    curve.source = {"operator.txt", line++, 0};
    for (auto& p : curve.points) p.source = {"operator.txt", line++, 0};
    ++line;  // the blank line between curves
  }
}

// Moves `count` random points (never a rail's end, never within 2 of another slip, never the
// point a section has on a rail, without which it could not meet the rail) by 3–6 mm at right
// angles to their curve; returns the lines moved.
std::set<std::size_t> addSlips(DigitizedSession& session, const OperatorSession& s, int count, std::uint64_t seed) {
  const double mmPerFileUnit = s.mmPerFileUnit;
  SimRandom random(seed);
  std::set<std::size_t> lines;
  while (static_cast<int>(lines.size()) < count) {
    auto& curve = session.curves[random.below(session.curves.size())];
    const bool rail = curve.role == CurveRole::DorsalRail || curve.role == CurveRole::VentralRail;
    const std::size_t n = curve.points.size();
    const std::size_t i = rail ? 1 + random.below(n - 2) : random.below(n);
    bool nearAnother = false;
    for (std::size_t k = 0; k < n; ++k)
      if (lines.count(curve.points[k].source.line) && (k + 2 >= i && k <= i + 2)) nearAnother = true;
    const Point3 body = s.bodyToDigitizer.inverse() * (curve.points[i].position * mmPerFileUnit);
    if (nearAnother || (!rail && std::abs(body.y()) < 1.0)) continue;
    const Point3 tangent = (curve.points[(i + 1) % n].position - curve.points[(i + n - 1) % n].position).normalized();
    Point3 direction(random.normal(), random.normal(), random.normal());
    direction = (direction - direction.dot(tangent) * tangent).normalized();
    curve.points[i].position += random.uniform(3.0, 6.0) / mmPerFileUnit * direction;
    lines.insert(curve.points[i].source.line);
  }
  return lines;
}

void expectSlipsFound(const Mesh& truth, const char* name, int sessions) {
  for (int seed = 1; seed <= sessions; ++seed) {
    OperatorSession s = digitizeLikeAnOperator(truth, static_cast<std::uint64_t>(seed));
    numberLines(s.session);
    const std::set<std::size_t> slips = addSlips(s.session, s, 3, 1000 + seed);
    for (auto& curve : s.session.curves)
      for (auto& p : curve.points) p.position *= s.mmPerFileUnit;  // the readers' unit conversion
    const CurveSet set = buildCurveSet(s.session);
    std::set<std::size_t> reported;
    for (const auto& w : set.warnings)
      if (w.message.find("stylus slip") != std::string::npos) reported.insert(w.where.line);
    EXPECT_EQ(reported, slips) << name << " " << s.summary;
  }
}

}  // namespace

TEST(StylusSlips, EverySlipOfASimulatedOperatorIsFoundAndNoKeelPoint) {
  expectSlipsFound(ParametricBody(albifronsParameters()).mesh(400, 128), "albifrons", 12);
  expectSlipsFound(ParametricBody(stoutParameters()).mesh(300, 128), "stout", 8);
}

TEST(StylusSlips, AFourMillimetreSlipAtThreeMillimetreSpacingIsFound) {
  // The case a test against the neighbours' chord misses: 4 mm off at 3 mm spacing, so the
  // point stands off its neighbours' chord by less than 1.5 chord lengths.
  DigitizedCurve ring;
  ring.name = "section 1";
  ring.role = CurveRole::Section;
  const double radius = 12.0;
  const int n = static_cast<int>(2 * M_PI * radius / 3.0);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    ring.points.push_back({Point3(50.0, radius * std::sin(a), radius * std::cos(a)), Point3::Zero(), {"ring.txt", std::size_t(i + 2), 0}});
  }
  ring.points[7].position *= 1.0;
  ring.points[7].position.y() += 4.0 * std::sin(2 * M_PI * 7 / n);
  ring.points[7].position.z() += 4.0 * std::cos(2 * M_PI * 7 / n);
  Warnings warnings;
  removeStylusSlips(ring, {}, true, warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].where.line, 9u);
  EXPECT_NE(warnings[0].message.find("4.0"), std::string::npos) << warnings[0].message;
  EXPECT_EQ(ring.points.size(), static_cast<std::size_t>(n - 1));
}

namespace {

// Rails of a body whose tail ends in a vertical edge 9.6 mm tall (the real archerfish's, its
// caudal fin cut off): the dorsal rail comes down the edge to the tip near its bottom, the
// ventral one goes up the rest. Points every `spacing` mm; the corners at the top and bottom
// of the edge are single points that stand 2-3 mm off the curve through the others.
std::pair<DigitizedCurve, DigitizedCurve> bladeTailRails(double spacing, std::uint64_t seed) {
  SimRandom noise(seed);
  auto trace = [&](const std::vector<Point3>& corners, const std::string& name, std::size_t firstLine) {
    DigitizedCurve c;
    c.name = name;
    c.role = roleFromName(name);
    std::size_t line = firstLine;
    for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
      const Point3 a = corners[k], b = corners[k + 1];
      const int steps = std::max(1, static_cast<int>(std::lround((b - a).norm() / spacing)));
      for (int s = 0; s < steps; ++s) {
        const Point3 p = a + (b - a) * (double(s) / steps) + 0.1 * Point3(noise.normal(), noise.normal(), noise.normal());
        c.points.push_back({p, Point3::Zero(), {"blade.txt", line++, 0}});
      }
    }
    c.points.push_back({corners.back(), Point3::Zero(), {"blade.txt", line, 0}});
    return c;
  };
  // snout at the origin; the edge at x = 68.6 from z = 8.1 (top corner) down to z = -1.5
  const DigitizedCurve dorsal = trace({{0, 0, 0}, {20, 0, 14}, {48, 0, 15}, {60, 0, 7.5}, {66, 0, 9.2}, {68.6, 0, 0}}, "dorsal rail", 2);
  const DigitizedCurve ventral = trace({{0, 0, 0}, {20, 0, -11}, {48, 0, -13}, {60, 0, -3.5}, {67.5, 0, -3.4}, {68.6, 0, 0}}, "ventral rail", 200);
  return {dorsal, ventral};
}

}  // namespace

TEST(StylusSlips, TheCornersOfABladeTailAreKeptAndASlipBesideThemIsFound) {
  for (double spacing : {2.0, 3.0, 3.5, 4.0}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      auto [dorsal, ventral] = bladeTailRails(spacing, seed);
      const std::size_t dorsalCount = dorsal.points.size(), ventralCount = ventral.points.size();
      Warnings warnings;
      removeRailSlips(dorsal, ventral, {}, 2.0, warnings);
      EXPECT_TRUE(warnings.empty()) << spacing << " mm, seed " << seed << ": " << warnings.front().str();
      EXPECT_EQ(dorsal.points.size(), dorsalCount);
      EXPECT_EQ(ventral.points.size(), ventralCount);
      // A slip off the rails' plane (down the flank) beside the tail's bottom corner is a slip.
      auto [d2, v2] = bladeTailRails(spacing, seed);
      DigitizedPoint& slipped = v2.points[v2.points.size() - 3];
      slipped.position.y() += 3.0 + 0.5 * static_cast<double>(seed);
      const std::size_t slipLine = slipped.source.line;
      Warnings found;
      removeRailSlips(d2, v2, {}, 2.0, found);
      ASSERT_EQ(found.size(), 1u) << spacing << " mm, seed " << seed;
      EXPECT_EQ(found[0].where.line, slipLine);
    }
  }
}
