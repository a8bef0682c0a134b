// MicroScribe text writer: exact layout, fixed decimals, no signed zeros, determinism for a
// simulated session, and a round trip through the MicroScribe text reader.
#include <gtest/gtest.h>

#include <sstream>

#include "bodymodel/exporters/session_writer.hpp"
#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"

using namespace bodymodel;

namespace {
DigitizedSession twoCurves() {
  DigitizedSession s;
  DigitizedCurve a;
  a.name = "dorsal rail";
  for (const Point3& p : {Point3(1.0, -2.5, 3.14159), Point3(-0.0001, 10.0, -7.25)}) a.points.push_back({p, Point3::Zero(), {}});
  DigitizedCurve b;
  b.name = "section 1";
  b.points.push_back({Point3(0.00049, -0.0004, 123.4565), Point3::Zero(), {}});
  s.curves = {a, b};
  return s;
}

DigitizedSession read(const std::string& text, double scale = 1.0) {
  std::istringstream in(text);
  ImportOptions o;
  o.scaleToMm = scale;
  return readMicroScribeText(in, "session.txt", o);
}
}  // namespace

TEST(SessionWriter, WritesLabelledTabSeparatedFixedDecimals) {
  EXPECT_EQ(microScribeText(twoCurves()),
            "dorsal rail\n1.000\t-2.500\t3.142\n0.000\t10.000\t-7.250\n"
            "\nsection 1\n0.000\t0.000\t123.457\n");
}

TEST(SessionWriter, UnlabelledSeparatesCurvesByBlankLinesOnlyAndHonoursDecimals) {
  SessionTextOptions o;
  o.labelled = false;
  o.decimals = 4;
  EXPECT_EQ(microScribeText(twoCurves(), o), "1.0000\t-2.5000\t3.1416\n-0.0001\t10.0000\t-7.2500\n\n0.0005\t-0.0004\t123.4565\n");
}

TEST(SessionWriter, SimulatedSessionTextIsByteIdenticalForASeedAndDiffersAcrossSeeds) {
  const std::string a = microScribeText(simulateCast().session), b = microScribeText(simulateCast().session);
  SimulateOptions other;
  other.seed = 2;
  const std::string c = microScribeText(simulateCast(other).session);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_GT(a.size(), 5000u);
}

TEST(SessionWriter, RoundTripsThroughTheMicroScribeReader) {
  const SimulatedCast cast = simulateCast();
  const DigitizedSession back = read(microScribeText(cast.session));
  ASSERT_EQ(back.curves.size(), cast.session.curves.size());
  for (std::size_t c = 0; c < back.curves.size(); ++c) {
    EXPECT_EQ(back.curves[c].name, cast.session.curves[c].name);
    EXPECT_EQ(back.curves[c].role, cast.session.curves[c].role);
    ASSERT_EQ(back.curves[c].points.size(), cast.session.curves[c].points.size());
    for (std::size_t i = 0; i < back.curves[c].points.size(); ++i)
      EXPECT_LT((back.curves[c].points[i].position - cast.session.curves[c].points[i].position).cwiseAbs().maxCoeff(),
                0.0005 + 1e-9);
  }
}

TEST(SessionWriter, UnlabelledInchSessionRoundTripsToTheSameCurvesInMm) {
  SimulateOptions o;
  o.units = "in";
  o.labelled = false;
  const SimulatedCast inches = simulateCast(o), mm = simulateCast();
  SessionTextOptions text;
  text.labelled = false;
  text.decimals = 4;
  const DigitizedSession back = read(microScribeText(inches.session, text), 25.4);
  ASSERT_EQ(back.curves.size(), mm.session.curves.size());
  for (std::size_t c = 0; c < back.curves.size(); ++c) {
    EXPECT_TRUE(back.curves[c].name.empty());
    ASSERT_EQ(back.curves[c].points.size(), mm.session.curves[c].points.size());
    for (std::size_t i = 0; i < back.curves[c].points.size(); ++i)
      EXPECT_LT((back.curves[c].points[i].position - mm.session.curves[c].points[i].position).cwiseAbs().maxCoeff(),
                0.00005 * 25.4 + 1e-9);
  }
}
