// The curve model on an analytic spindle: roles, frame, order, fairing, and every
// geometric bad input the curve model owns (each error names file:line).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "bodymodel/curve_model.hpp"
#include "modeler/synthetic_session.hpp"

using namespace bodymodel;
using bodymodel::testing::makeSpindleSession;
using bodymodel::testing::SyntheticOptions;

namespace {
Eigen::Isometry3d somePose() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
                   Eigen::AngleAxisd(2.1, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(250, -120, 40);
  return pose;
}

// The first curve of `role` cut in two as a blank line in its points would: the second half
// becomes an unlabelled curve of its own. Returns the curve's name and the second half.
std::pair<std::string, DigitizedCurve> splitByABlankLine(DigitizedSession& s, CurveRole role) {
  std::size_t k = 0;
  while (s.curves[k].role != role && k + 1 < s.curves.size()) ++k;
  EXPECT_EQ(s.curves[k].role, role);
  DigitizedCurve& whole = s.curves[k];
  const std::size_t half = whole.points.size() / 2;
  DigitizedCurve tail;
  tail.points.assign(whole.points.begin() + static_cast<std::ptrdiff_t>(half), whole.points.end());
  tail.source = tail.points.front().source;  // unlabelled: it starts with its first point
  whole.points.resize(half);
  const std::string name = whole.name;  // `whole` does not survive the insert
  s.curves.insert(s.curves.begin() + static_cast<std::ptrdiff_t>(k) + 1, tail);
  return {name, tail};
}

std::string errorOf(const DigitizedSession& s, const CurveModelOptions& o = {}) {
  try {
    buildCurveSet(s, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(CurveModel, RecoversTheBodyFrameFromAPosedSession) {
  SyntheticOptions so;
  so.pose = somePose();
  const CurveSet set = buildCurveSet(makeSpindleSession(so));
  EXPECT_NEAR(set.bodyLengthMm, 100.0, 1e-6);
  // digitizerToBody undoes the pose
  const Eigen::Isometry3d identity = set.digitizerToBody * so.pose;
  EXPECT_LT((identity.matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-6);
  EXPECT_EQ(set.dorsalRail.role, CurveRole::DorsalRail);
  EXPECT_EQ(set.ventralRail.role, CurveRole::VentralRail);
  ASSERT_EQ(set.sections.size(), 6u);
  for (std::size_t k = 1; k < set.sections.size(); ++k) EXPECT_LT(set.sections[k - 1].stationMm, set.sections[k].stationMm);
  EXPECT_NEAR(set.sections[0].stationMm, 10.0, 0.05);
  for (const auto& s : set.sections) {
    EXPECT_LT(s.dorsal.gapMm, 0.05);
    EXPECT_LT(s.ventral.gapMm, 0.05);
    EXPECT_GT(s.dorsal.point.z(), 0.0);
    EXPECT_LT(s.ventral.point.z(), 0.0);
    EXPECT_LT(s.fairRmsMm, 0.05);  // exact points on a smooth ellipse
  }
}

TEST(CurveModel, UnlabelledCurvesGetRolesFromShapeAndTheSnoutFromTheHeightProfile) {
  SyntheticOptions so;
  so.labelled = false;
  so.pose = somePose();
  DigitizedSession s = makeSpindleSession(so);
  // trace the rails tail -> snout: the frame must still put the snout at the origin
  std::reverse(s.curves[0].points.begin(), s.curves[0].points.end());
  std::reverse(s.curves[1].points.begin(), s.curves[1].points.end());
  const CurveSet set = buildCurveSet(s);
  EXPECT_EQ(set.sections.size(), 6u);
  const Eigen::Isometry3d identity = set.digitizerToBody * so.pose;
  EXPECT_LT((identity.matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-6);
}

TEST(CurveModel, UpAxisDecidesWhichUnnamedRailIsDorsal) {
  SyntheticOptions so;
  so.labelled = false;
  DigitizedSession s = makeSpindleSession(so);
  std::swap(s.curves[0], s.curves[1]);  // ventral rail first
  CurveModelOptions o;
  o.up = Eigen::Vector3d::UnitZ();
  const CurveSet set = buildCurveSet(s, o);
  EXPECT_GT(set.dorsalRail.points[10].position.z(), 0.0);
  EXPECT_GT(set.digitizerToBody.linear()(2, 2), 0.99);  // body z = digitizer z
  // without `up`, the first open curve is dorsal: the fish comes out upside down
  const CurveSet flipped = buildCurveSet(s);
  EXPECT_LT(flipped.digitizerToBody.linear()(2, 2), -0.99);
}

TEST(CurveModel, DuplicatesAndStylusSlipsAreRemovedWithWarningsNamingTheirLines) {
  DigitizedSession s = makeSpindleSession();
  auto& ring = s.curves[3].points;
  ring.insert(ring.begin() + 5, ring[4]);  // a duplicate
  ring[11].position += Point3(0, 0, 6.0);  // a slip off the cast
  const std::size_t slipLine = ring[11].source.line;
  const CurveSet set = buildCurveSet(s);
  bool duplicate = false, slip = false;
  for (const auto& w : set.warnings) {
    duplicate |= w.message.find("duplicate") != std::string::npos && w.where.line == ring[5].source.line;
    slip |= w.message.find("slip") != std::string::npos && w.where.line == slipLine;
  }
  EXPECT_TRUE(duplicate);
  EXPECT_TRUE(slip);
  EXPECT_EQ(set.sections[1].points.size(), 23u);
  EXPECT_LT(set.sections[1].fairMaxMm, 0.1);
}

TEST(CurveModelBadInput, SectionWithTooFewPoints) {
  SyntheticOptions so;
  DigitizedSession s = makeSpindleSession(so);
  s.curves[4].points.resize(4);
  EXPECT_NE(errorOf(s).find("synthetic.txt:" + std::to_string(s.curves[4].source.line) + ": section 'section 3' has 4 points"),
            std::string::npos) << errorOf(s);
}

TEST(CurveModelBadInput, CurveOfRepeatedPoints) {
  DigitizedSession s = makeSpindleSession();
  for (auto& p : s.curves[2].points) p.position = s.curves[2].points[0].position;
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("synthetic.txt:" + std::to_string(s.curves[2].source.line) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("only of repeated points"), std::string::npos) << e;
}

TEST(CurveModelBadInput, NoRails) {
  DigitizedSession s = makeSpindleSession();
  s.curves.erase(s.curves.begin(), s.curves.begin() + 2);
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("synthetic.txt:" + std::to_string(s.curves[0].source.line) + ": no rails"), std::string::npos) << e;
}

TEST(CurveModelBadInput, ThreeRails) {
  DigitizedSession s = makeSpindleSession();
  DigitizedCurve extra = s.curves[0];
  extra.name = "rail 3";
  extra.role = CurveRole::Rail;
  extra.source.line = 999;
  for (auto& p : extra.points) p.position.z() += 2;
  s.curves.push_back(extra);
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("synthetic.txt:999: a third rail 'rail 3'"), std::string::npos) << e;
}

TEST(CurveModelBadInput, SectionFarFromTheRails) {
  DigitizedSession s = makeSpindleSession();
  for (auto& p : s.curves[5].points) p.position.z() += 3.0;  // lifted off the ventral rail
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("synthetic.txt:" + std::to_string(s.curves[5].source.line) + ": section 'section 4' passes"), std::string::npos) << e;
  EXPECT_NE(e.find("within 1.00 mm (plus half the"), std::string::npos) << e;
}

TEST(CurveModelBadInput, SectionsOutOfOrder) {
  DigitizedSession s = makeSpindleSession();
  std::swap(s.curves[3].name, s.curves[4].name);  // "section 3" now lies before "section 2"
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("expected the numbers in section names to follow the body"), std::string::npos) << e;
  EXPECT_NE(e.find("synthetic.txt:"), std::string::npos) << e;
}

TEST(CurveModelBadInput, CrossingSections) {
  SyntheticOptions so;
  so.stations = {10, 20, 30, 45, 60, 75};
  DigitizedSession s = makeSpindleSession(so);
  // section 5 becomes a tilted loop on the body: dorsal at x = 42, ventral at x = 62, so it
  // cuts through section 4 (x = 45)
  auto& ring = s.curves[6].points;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const double a = 2 * M_PI * i / ring.size();
    ring[i].position = bodymodel::testing::spindleSectionPoint(52.0 - 10.0 * std::cos(a), a);
  }
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("crosses section"), std::string::npos) << e;
  EXPECT_NE(e.find("synthetic.txt:"), std::string::npos) << e;
}

// Curves are faired on several threads, each into its own slot: the same curves, warnings in
// the same order, and the same first error, whatever the thread count.
TEST(CurveModel, ThreadCountChangesNothing) {
  DigitizedSession s = makeSpindleSession();
  s.curves[3].points[11].position += Point3(0, 0, 6.0);  // a slip: one warning
  s.curves[6].points.insert(s.curves[6].points.begin() + 3, s.curves[6].points[2]);  // a duplicate: another
  CurveModelOptions one, three;
  one.threads = 1;
  three.threads = 3;
  const CurveSet a = buildCurveSet(s, one), b = buildCurveSet(s, three);
  ASSERT_EQ(a.sections.size(), b.sections.size());
  for (std::size_t k = 0; k < a.sections.size(); ++k) {
    const auto& ca = *a.sections[k].curve;
    const auto& cb = *b.sections[k].curve;
    ASSERT_EQ(ca.NbPoles(), cb.NbPoles());
    for (int i = 1; i <= ca.NbPoles(); ++i) EXPECT_TRUE(ca.Pole(i).IsEqual(cb.Pole(i), 0.0)) << k << " pole " << i;
  }
  EXPECT_EQ(a.dorsalRail.fairRmsMm, b.dorsalRail.fairRmsMm);
  ASSERT_EQ(a.warnings.size(), b.warnings.size());
  ASSERT_GE(a.warnings.size(), 2u);
  for (std::size_t k = 0; k < a.warnings.size(); ++k) EXPECT_EQ(a.warnings[k].str(), b.warnings[k].str());
  // Two bad sections: both thread counts name the first one.
  for (auto& p : s.curves[5].points) p.position.z() += 3.0;
  for (auto& p : s.curves[7].points) p.position.z() += 3.0;
  EXPECT_EQ(errorOf(s, one), errorOf(s, three));
  EXPECT_NE(errorOf(s, one).find(":" + std::to_string(s.curves[5].source.line) + ":"), std::string::npos) << errorOf(s, one);
}

// Roles nobody gave are said; a [roles] entry must name a curve the session has; plain words
// for the edges are rails.
TEST(CurveModel, RolesThatNoNameGaveAreSaidAndUnknownRoleNamesAreErrors) {
  DigitizedSession s = makeSpindleSession();
  for (auto& c : s.curves) c.name.clear(), c.role = CurveRole::Unknown;  // unlabelled: blank lines only
  const CurveSet set = buildCurveSet(s);
  std::vector<std::string> roleWarnings;
  for (const auto& w : set.warnings)
    if (w.message.find("roles decided by shape") != std::string::npos || w.message.find("because of their order") != std::string::npos)
      roleWarnings.push_back(w.message);
  ASSERT_EQ(roleWarnings.size(), 2u);
  EXPECT_NE(roleWarnings[0].find("closed (sections)"), std::string::npos) << roleWarnings[0];
  CurveModelOptions o;
  o.roles["curve 99"] = CurveRole::Section;
  o.roleSources["curve 99"] = {"fish.toml", 7, 12};
  const std::string e = errorOf(s, o);
  EXPECT_NE(e.find("fish.toml:7:12: [roles] names the curve 'curve 99', which the session does not have"), std::string::npos) << e;
  // [roles] can name a generated name too.
  CurveModelOptions byName;
  byName.roles["curve 1"] = CurveRole::DorsalRail;
  byName.roles["curve 2"] = CurveRole::VentralRail;
  Warnings none;
  for (const auto& w : buildCurveSet(s, byName).warnings) EXPECT_EQ(w.message.find("because of their order"), std::string::npos) << w.message;
  EXPECT_EQ(roleFromName("back"), CurveRole::DorsalRail);
  EXPECT_EQ(roleFromName("belly line"), CurveRole::VentralRail);
  EXPECT_EQ(roleFromName("Top"), CurveRole::DorsalRail);
  EXPECT_EQ(roleFromName("bottom edge"), CurveRole::VentralRail);
  EXPECT_EQ(roleFromName("section 3"), CurveRole::Section);
}

TEST(CurveModelBadInput, ASectionPastedTwiceNamesBothCopies) {
  DigitizedSession s = makeSpindleSession();
  DigitizedCurve copy = s.curves[4];
  for (auto& p : copy.points) p.source.line += 1000;
  copy.source.line += 1000;
  s.curves.insert(s.curves.begin() + 5, copy);
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("synthetic.txt:" + std::to_string(copy.source.line) + ": curve '" + copy.name + "' repeats the curve at synthetic.txt:" +
                   std::to_string(s.curves[4].source.line) + " point for point"),
            std::string::npos) << e;
}

// A blank line typed inside a rail: said at that line, not as "a third rail".
TEST(CurveModelBadInput, ABlankLineThatSplitsARailIsNamedAtItsLine) {
  DigitizedSession s = makeSpindleSession();
  const auto [name, tail] = splitByABlankLine(s, CurveRole::DorsalRail);
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("synthetic.txt:" + std::to_string(tail.source.line - 1) + ": a blank line splits '" + name + "' in two"),
            std::string::npos) << e;
}

// A blank line typed inside a section: the labelled first half is a section, the rest an
// unlabelled open curve; said at the blank line, not as "a third rail".
TEST(CurveModelBadInput, ABlankLineThatSplitsASectionIsNamedAtItsLine) {
  DigitizedSession s = makeSpindleSession();
  const auto [name, tail] = splitByABlankLine(s, CurveRole::Section);
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("synthetic.txt:" + std::to_string(tail.source.line - 1) + ": a blank line splits section '" + name +
                   "' in two: its points go on at line " + std::to_string(tail.source.line)),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("a section is one closed loop; remove the blank line"), std::string::npos) << e;
}

// The height profile puts the snout at the end nearer the tallest part (true of most fish, not
// of an archerfish); sections numbered from the snout the other way turn the frame round, and
// a warning says so.
TEST(CurveModel, SectionNumbersOutvoteTheHeightProfileForTheSnout) {
  SyntheticOptions so;
  so.pose = somePose();
  DigitizedSession s = makeSpindleSession(so);
  const CurveSet asNamed = buildCurveSet(s);
  std::vector<std::string> names;
  for (const auto& c : s.curves)
    if (c.role == CurveRole::Section) names.push_back(c.name);
  std::size_t k = names.size();
  for (auto& c : s.curves)
    if (c.role == CurveRole::Section) c.name = names[--k];  // numbered from the other end
  const CurveSet turned = buildCurveSet(s);
  // The same body, its x axis reversed: the snout of one is the tail of the other.
  const Eigen::Isometry3d between = turned.digitizerToBody * asNamed.digitizerToBody.inverse();
  EXPECT_NEAR((between * Point3(0, 0, 0)).x(), asNamed.bodyLengthMm, 1e-6);
  EXPECT_NEAR(between.linear()(0, 0), -1.0, 1e-9);
  bool warned = false;
  for (const auto& w : turned.warnings) warned |= w.message.find("section numbers start") != std::string::npos;
  EXPECT_TRUE(warned);
  for (const auto& w : asNamed.warnings) EXPECT_EQ(w.message.find("section numbers start"), std::string::npos) << w.str();
}

// A keel-shaped section whose only point on the dorsal rail slipped 4 mm off it: the slip is
// removed, and then the trace misses the rail; the error names the removed point's line too.
TEST(CurveModelBadInput, ASectionThatMissesTheRailOnceItsSlipIsRemovedNamesTheSlip) {
  DigitizedSession s = makeSpindleSession();
  DigitizedCurve& section = s.curves[5];  // 'section 4', 24 points from a = 0 (on the dorsal rail)
  ASSERT_EQ(section.name, "section 4");
  for (auto& p : section.points) p.position.y() *= 0.2;  // narrow: a sharp keel at the back
  const std::size_t slipLine = section.points[0].source.line;
  section.points[0].position.z() += 4.0;  // the one point on the rail, slipped up off it
  // Its neighbours within 45° on either side are missing: the trace cuts the keel 2.9 mm low.
  section.points.erase(section.points.end() - 2, section.points.end());
  section.points.erase(section.points.begin() + 1, section.points.begin() + 3);
  const std::string e = errorOf(s);
  EXPECT_NE(e.find("section 'section 4' passes"), std::string::npos) << e;
  EXPECT_NE(e.find("from the dorsal rail"), std::string::npos) << e;
  EXPECT_NE(e.find("the point at synthetic.txt:" + std::to_string(slipLine) + ", removed as a stylus slip ("), std::string::npos) << e;
  EXPECT_NE(e.find("lay 4.00 mm from that rail"), std::string::npos) << e;
  EXPECT_NE(e.find("digitize that point again"), std::string::npos) << e;
}
