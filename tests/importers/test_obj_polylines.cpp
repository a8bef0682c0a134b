// OBJ polyline reader: v/l/o/g, relative indices, joining, bad input.
#include <gtest/gtest.h>

#include "importers/import_test_util.hpp"

namespace bodymodel {
namespace {

using testing::errorOf;
using testing::parse;

DigitizedSession obj(const std::string& s, const ImportOptions& options = {}) {
  return parse(&readObjPolylines, s, "s.obj", options);
}
Error objError(const std::string& s) { return errorOf(&readObjPolylines, s, "bad.obj"); }

TEST(ObjPolylines, NamedPolylinesWithVertexSources) {
  const DigitizedSession s = obj(
      "# exported\n"
      "v 0 0 0\n"
      "v 1 0 0\n"
      "v 2 0 0\n"
      "o dorsal rail\n"
      "l 1 2 3\n"
      "g section 4\n"
      "v 0 1 1 1.0\n"
      "v 0 -1 1\n"
      "l 4 5 4\n");
  ASSERT_EQ(s.curves.size(), 2u);
  EXPECT_EQ(s.curves[0].name, "dorsal rail");
  EXPECT_EQ(s.curves[0].role, CurveRole::DorsalRail);
  EXPECT_EQ(s.curves[0].source.str(), "s.obj:5");  // the 'o' line
  ASSERT_EQ(s.curves[0].points.size(), 3u);
  EXPECT_EQ(s.curves[0].points[2].position, Point3(2, 0, 0));
  EXPECT_EQ(s.curves[0].points[2].source.str(), "s.obj:4");  // the 'v' line
  EXPECT_EQ(s.curves[1].name, "section 4");
  EXPECT_EQ(s.curves[1].role, CurveRole::Section);
  ASSERT_EQ(s.curves[1].points.size(), 3u);
  EXPECT_EQ(s.curves[1].points[1].position, Point3(0, -1, 1));
  EXPECT_EQ(s.curves[1].points[2].source.line, 8u);
}

TEST(ObjPolylines, NegativeIndicesAreRelative) {
  const DigitizedSession s = obj("v 1 1 1\nv 2 2 2\nv 3 3 3\nl -3 -2 -1\nv 4 4 4\nl -1 -4\n");
  ASSERT_EQ(s.curves.size(), 2u);
  EXPECT_EQ(s.curves[0].points[0].position, Point3(1, 1, 1));
  EXPECT_EQ(s.curves[0].points[2].position, Point3(3, 3, 3));
  EXPECT_EQ(s.curves[1].points[0].position, Point3(4, 4, 4));
  EXPECT_EQ(s.curves[1].points[1].position, Point3(1, 1, 1));
  EXPECT_EQ(s.curves[1].source.str(), "s.obj:5");  // unnamed: its first point's 'v' line
}

TEST(ObjPolylines, ContinuingSegmentsOfOneNameAreJoined) {
  const DigitizedSession s = obj(
      "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\n"
      "o ventral\nl 1 2\nl 2 3\nl 3/1 4/2\n"  // one curve 1-2-3-4
      "l 1 4\n"                                // does not continue: a new curve
      "o other\nl 4 1\n");                     // another name: not joined
  ASSERT_EQ(s.curves.size(), 3u);
  ASSERT_EQ(s.curves[0].points.size(), 4u);
  EXPECT_EQ(s.curves[0].points[3].position, Point3(3, 0, 0));
  EXPECT_EQ(s.curves[1].points.size(), 2u);
  EXPECT_EQ(s.curves[2].name, "other");
}

TEST(ObjPolylines, ForwardReferencesScaleAndIgnoredStatements) {
  ImportOptions inches;
  inches.scaleToMm = 25.4;
  const DigitizedSession s = obj("l 1 2\nvn 0 0 1\nf 1 2 3\nv 1 0 0\nv 0 1 0 0.5 0.5 0.5\nv 0 0 1\n", inches);
  ASSERT_EQ(s.curves.size(), 1u);
  EXPECT_EQ(s.curves[0].points[0].position, Point3(25.4, 0, 0));
  EXPECT_EQ(s.curves[0].points[1].position, Point3(0, 25.4, 0));
}

TEST(ObjPolylinesErrors, OutOfRangeIndices) {
  EXPECT_INPUT_ERROR(objError("v 0 0 0\nv 1 1 1\nl 1 3\n"), "bad.obj:3", "out of range");
  EXPECT_INPUT_ERROR(objError("v 0 0 0\nl -2 1\n"), "bad.obj:2", "out of range");
  EXPECT_INPUT_ERROR(objError("v 0 0 0\nl 0 1\n"), "bad.obj:2", "out of range");
}

TEST(ObjPolylinesErrors, MalformedStatements) {
  EXPECT_INPUT_ERROR(objError("v 0 0\n"), "bad.obj:1", "expected 'v x y z'");
  EXPECT_INPUT_ERROR(objError("v 0 zero 0\n"), "bad.obj:1", "expected a number");
  EXPECT_INPUT_ERROR(objError("v 0 0 0\nv 1 1 1\nl 1 b\n"), "bad.obj:3", "expected a vertex index");
  EXPECT_INPUT_ERROR(objError("v 0 0 0\nl 1\n"), "bad.obj:2", "at least 2 vertex indices");
}

TEST(ObjPolylinesErrors, NoPolylinesNanAbsurdBinary) {
  EXPECT_INPUT_ERROR(objError(""), "bad.obj:1", "no points");
  EXPECT_INPUT_ERROR(objError("v 0 0 0\nv 1 1 1\nf 1 2 1\n"), "bad.obj:3", "no polylines");
  EXPECT_INPUT_ERROR(objError("v 0 nan 0\n"), "bad.obj:1", "NaN");
  EXPECT_INPUT_ERROR(objError("v 0 0 0\nv 0 0 -inf\n"), "bad.obj:2", "infinite");
  EXPECT_INPUT_ERROR(objError("v 0 0 6000\n"), "bad.obj:1", "absurd magnitude");
  EXPECT_INPUT_ERROR(objError(std::string("v 0 0 0\n\0\0\0", 11)), "bad.obj:2", "binary");
}

}  // namespace
}  // namespace bodymodel
