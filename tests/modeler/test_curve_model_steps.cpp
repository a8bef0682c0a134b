// The curve model's steps one at a time (modeler/src/curve_model_steps.hpp), on curves whose
// answers are known: roles and names, the dorsal rail, rail contacts, winding around the
// axis, section order and crossings.
#include <gtest/gtest.h>

#include <functional>

#include "../../modeler/src/curve_model_steps.hpp"
#include "bodymodel/curve_fit.hpp"

namespace bodymodel::detail {
namespace {

DigitizedCurve traced(const std::string& name, const std::vector<Point3>& points, std::size_t firstLine) {
  DigitizedCurve c;
  c.name = name;
  c.role = roleFromName(name);
  for (const Point3& p : points) c.points.push_back({p, Point3::Zero(), {"steps.txt", firstLine++, 0}});
  c.source = c.points.front().source;
  return c;
}

std::vector<Point3> line(const Point3& a, const Point3& b, int count = 20) {
  std::vector<Point3> out;
  for (int i = 0; i < count; ++i) out.push_back(a + (b - a) * i / (count - 1.0));
  return out;
}

// `count` points of a loop a ↦ f(a), a = 2π i / count.
std::vector<Point3> loop(const std::function<Point3(double)>& f, int count = 48) {
  std::vector<Point3> out;
  for (int i = 0; i < count; ++i) out.push_back(f(2 * M_PI * i / count));
  return out;
}

// A faired section around the x axis with its rail contacts at the top and bottom of the loop.
FairedCurve section(const std::string& name, const std::function<Point3(double)>& f, double station) {
  FairedCurve s;
  s.name = name;
  s.role = CurveRole::Section;
  s.source = {"steps.txt", 7, 0};
  s.curve = fitClosedCurve(loop(f)).curve;
  s.dorsal.point = f(0.0);
  s.ventral.point = f(M_PI);
  s.stationMm = station;
  return s;
}

auto ring(double x, double r) {
  return [=](double a) { return Point3(x, r * std::sin(a), r * std::cos(a)); };
}

std::string errorOf(const std::function<void()>& run) {
  try {
    run();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(CurveModelSteps, ClassifyNamesUnnamedCurvesAndTakesRolesFromOptionsNamesThenShape) {
  DigitizedSession session;
  session.curves.push_back(DigitizedCurve{});  // empty: left out
  session.curves.push_back(traced("", line({0, 0, 5}, {100, 0, 5}), 10));
  session.curves.push_back(traced("", loop(ring(40, 5)), 40));
  session.curves.push_back(traced("edge B", line({0, 0, -5}, {100, 0, -5}), 100));
  session.curves.push_back(traced("section 9", loop(ring(60, 5)), 200));
  CurveModelOptions o;
  o.roles["edge B"] = CurveRole::VentralRail;
  Warnings warnings;
  const ClassifiedCurves c = classifyCurves(session, o, warnings);
  ASSERT_EQ(c.curves.size(), 4u);
  EXPECT_EQ(c.firstSource.str(), "steps.txt:10") << "the first point of the first non-empty curve";
  EXPECT_EQ(c.curves[0].curve.name, "curve 1");
  EXPECT_EQ(c.curves[0].curve.role, CurveRole::Rail);
  EXPECT_FALSE(c.curves[0].closed);
  EXPECT_NEAR(c.curves[0].rawGapMm, 100.0, 1e-12);
  EXPECT_EQ(c.curves[1].curve.name, "curve 2");
  EXPECT_EQ(c.curves[1].curve.role, CurveRole::Section) << "unnamed and closed";
  EXPECT_TRUE(c.curves[1].closed);
  EXPECT_EQ(c.curves[2].curve.role, CurveRole::VentralRail) << "from the options";
  EXPECT_EQ(c.curves[3].curve.role, CurveRole::Section) << "from the name";
  ASSERT_EQ(warnings.size(), 1u) << "the roles the shapes decided are said, once";
  EXPECT_NE(warnings[0].message.find("roles decided by shape, as no name gives them: 1 closed (sections) 'curve 2', 1 open (rails) 'curve 1'"),
            std::string::npos) << warnings[0].message;
  EXPECT_EQ(warnings[0].where.str(), "steps.txt:10");
}

TEST(CurveModelSteps, PickRailsByNameElseByTheUpAxisElseTheFirstIsDorsal) {
  auto classified = [](const std::string& first, const std::string& second) {
    std::vector<ClassifiedCurve> c(4);
    c[0].curve = traced(first, line({0, 0, -5}, {100, 0, -5}), 1);
    c[1].curve = traced("section 1", loop(ring(30, 5)), 30);
    c[2].curve = traced(second, line({0, 0, 5}, {100, 0, 5}), 100);
    c[3].curve = traced("section 2", loop(ring(60, 5)), 200);
    for (auto& k : c) {
      if (k.curve.role == CurveRole::Unknown) k.curve.role = CurveRole::Rail;
      k.closed = k.curve.role == CurveRole::Section;
    }
    return c;
  };
  CurveModelOptions o;
  Warnings warnings;
  auto named = classified("ventral rail", "dorsal rail");
  RailChoice r = pickRails(named, o, {}, warnings);
  EXPECT_TRUE(warnings.empty()) << "names decided";
  EXPECT_EQ(r.dorsal, 2u);
  EXPECT_EQ(r.ventral, 0u);
  EXPECT_EQ(r.sections, (std::vector<std::size_t>{1, 3}));
  auto unnamed = classified("rail a", "rail b");
  EXPECT_EQ(pickRails(unnamed, o, {}, warnings).dorsal, 0u) << "no names, no up axis: the first";
  ASSERT_EQ(warnings.size(), 1u) << "and it says so";
  EXPECT_NE(warnings[0].message.find("'rail a' is taken as the dorsal rail and 'rail b' as the ventral one because of their order"),
            std::string::npos) << warnings[0].message;
  o.up = Eigen::Vector3d::UnitZ();
  unnamed = classified("rail a", "rail b");
  r = pickRails(unnamed, o, {}, warnings);
  EXPECT_EQ(r.dorsal, 2u) << "the one higher along up";
  EXPECT_EQ(unnamed[2].curve.role, CurveRole::DorsalRail);
  EXPECT_EQ(unnamed[0].curve.role, CurveRole::VentralRail);
  auto twice = classified("dorsal rail", "dorsal edge rail");
  EXPECT_NE(errorOf([&] { pickRails(twice, o, {}, warnings); }).find("steps.txt:100: rails 'dorsal rail' and 'dorsal edge rail' are both named dorsal rail"),
            std::string::npos);
}

TEST(CurveModelSteps, RailContactIsWhereTheSectionMeetsTheRail) {
  FairedCurve rail;
  rail.curve = fitOpenCurve(line({0, 0, 5}, {100, 0, 5}, 30)).curve;
  const FairedCurve s = section("section 1", ring(40, 5), 40);
  const RailContact c = railContact(s, rail);
  EXPECT_LT((c.point - Point3(40, 0, 5)).norm(), 1e-3);
  EXPECT_LT(c.gapMm, 1e-3);
  EXPECT_NEAR(c.railParameter, 0.4, 1e-3);
  EXPECT_LT(std::min(c.sectionParameter, 1.0 - c.sectionParameter), 2e-3) << "the loop starts at the top";
}

TEST(CurveModelSteps, WindingAroundTheAxisCountsTurns) {
  EXPECT_EQ(std::abs(windingAroundAxis(section("once", ring(40, 5), 40))), 1);
  FairedCurve aside = section("aside", [](double a) { return Point3(40, 8 + 2 * std::sin(a), 2 * std::cos(a)); }, 40);
  aside.dorsal.point = aside.ventral.point = Point3(40, 0, 0);  // the axis passes outside the loop
  EXPECT_EQ(windingAroundAxis(aside), 0);
  FairedCurve twice = section("twice", [](double a) { return Point3(40, 5 * std::sin(2 * a), 5 * std::cos(2 * a)); }, 40);
  twice.ventral.point = Point3(40, 0, -5);
  EXPECT_EQ(std::abs(windingAroundAxis(twice)), 2);
}

TEST(CurveModelSteps, OrderThenNumbersThenCrossings) {
  std::vector<FairedCurve> sections = {section("section 3", ring(60, 5), 60), section("section 1", ring(20, 5), 20),
                                       section("section 2", ring(40, 5), 40)};
  orderSections(sections);
  EXPECT_EQ(sections[0].name, "section 1");
  EXPECT_EQ(sections[2].name, "section 3");
  EXPECT_EQ(errorOf([&] { checkSectionNumbers(sections); }), "no error");
  EXPECT_EQ(errorOf([&] { checkSectionsDoNotCross(sections); }), "no error");
  std::swap(sections[1].name, sections[2].name);  // 1, 3, 2 from snout to tail: the numbers turn at 2
  EXPECT_NE(errorOf([&] { checkSectionNumbers(sections); }).find("steps.txt:7: section 'section 2' lies between 'section 3' and 'the tail'"),
            std::string::npos);
  sections.pop_back();
  EXPECT_EQ(errorOf([&] { checkSectionNumbers(sections); }), "no error") << "two sections say nothing about the order";
  sections.push_back(section("section 2", ring(60, 5), 60));
  // A loop tilted from x = 32 (dorsal) to x = 48 (ventral) cuts the plane section at x = 40.
  sections[2] = section("tilted", [](double a) { return Point3(40 - 8 * std::cos(a), 5 * std::sin(a), 5 * std::cos(a)); }, 40.5);
  EXPECT_NE(errorOf([&] { checkSectionsDoNotCross(sections); }).find("section 'tilted' crosses section 'section 3' (steps.txt:7)"),
            std::string::npos);
}

}  // namespace
}  // namespace bodymodel::detail
