// CSV reader: header columns in any order, grouping by curve, stylus, bad input.
#include <gtest/gtest.h>

#include "bodymodel/importers/text_tokens.hpp"

#include "importers/import_test_util.hpp"

namespace bodymodel {
namespace {

using testing::errorOf;
using testing::parse;

DigitizedSession csv(const std::string& s, const ImportOptions& options = {}) {
  return parse(&readCurveCsv, s, "s.csv", options);
}
Error csvError(const std::string& s) { return errorOf(&readCurveCsv, s, "bad.csv"); }

TEST(CurveCsv, Latin1CurveNamesAreReadAsUtf8WithOneWarning) {
  const DigitizedSession s = csv("curve,x,y,z,H\xF6he\nR\xFC""ckenkante,1,2,3,a\nR\xFC""ckenkante,4,5,6,b\n");
  ASSERT_EQ(s.curves.size(), 1u);
  EXPECT_EQ(s.curves[0].name, "R\xC3\xBC""ckenkante");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0].where.str(), "s.csv:1");  // the header's 'Höhe' comes first
  EXPECT_NE(s.warnings[0].message.find("(and 1 more label of this file)"), std::string::npos) << s.warnings[0].message;
}

TEST(CurveCsv, ColumnsInAnyOrderAndCaseWithExtraColumns) {
  const DigitizedSession s = csv(
      "Z, note ,X,Curve,y\n"
      "3,a,1,dorsal,2\n"
      "6,b,4,section 1,5\n"
      "9,c,7,dorsal,8\n");
  ASSERT_EQ(s.curves.size(), 2u);
  EXPECT_EQ(s.curves[0].name, "dorsal");
  EXPECT_EQ(s.curves[0].role, CurveRole::DorsalRail);
  ASSERT_EQ(s.curves[0].points.size(), 2u);
  EXPECT_EQ(s.curves[0].points[0].position, Point3(1, 2, 3));
  EXPECT_EQ(s.curves[0].points[1].position, Point3(7, 8, 9));
  EXPECT_EQ(s.curves[0].points[1].source.str(), "s.csv:4");
  EXPECT_EQ(s.curves[0].source.str(), "s.csv:2");  // first point row
  EXPECT_EQ(s.curves[1].name, "section 1");
  EXPECT_EQ(s.curves[1].role, CurveRole::Section);
  EXPECT_EQ(s.curves[1].points[0].position, Point3(4, 5, 6));
  EXPECT_EQ(s.curves[1].points[0].stylus, Point3::Zero());
}

TEST(CurveCsv, CurvesInOrderOfFirstAppearance) {
  const DigitizedSession s = csv("curve,x,y,z\nb,1,1,1\na,2,2,2\nb,3,3,3\nc,4,4,4\na,5,5,5\n");
  ASSERT_EQ(s.curves.size(), 3u);
  EXPECT_EQ(s.curves[0].name, "b");
  EXPECT_EQ(s.curves[1].name, "a");
  EXPECT_EQ(s.curves[2].name, "c");
  EXPECT_EQ(s.curves[1].points[1].position, Point3(5, 5, 5));
}

TEST(CurveCsv, StylusColumnsQuotesBomCrlfAndInches) {
  ImportOptions inches;
  inches.scaleToMm = 25.4;
  const DigitizedSession s = csv(
      "\xEF\xBB\xBF" "curve,x,y,z,i,j,k\r\n\"ventral, left\",1,0,2,0,0,1\r\n\r\n# comment\r\n\"ventral, left\",0,1,0,1,0,0\r\n",
      inches);
  ASSERT_EQ(s.curves.size(), 1u);
  EXPECT_EQ(s.curves[0].name, "ventral, left");
  EXPECT_EQ(s.curves[0].points[0].position, Point3(25.4, 0, 50.8));
  EXPECT_EQ(s.curves[0].points[0].stylus, Point3(0, 0, 1));
  EXPECT_EQ(s.curves[0].points[1].source.line, 5u);
}

TEST(CurveCsv, SemicolonDelimiterTakesDecimalComma) {
  const DigitizedSession s = csv("curve;x;y;z\nrail;1,5;-2,25;3\n");
  EXPECT_EQ(s.curves[0].points[0].position, Point3(1.5, -2.25, 3));
  EXPECT_EQ(s.curves[0].role, CurveRole::Rail);
}

TEST(CurveCsvErrors, EmptyAndHeaderOnly) {
  EXPECT_INPUT_ERROR(csvError(""), "bad.csv:1", "no points");
  EXPECT_INPUT_ERROR(csvError("curve,x,y,z\n\n"), "bad.csv:2", "no points");
}

TEST(CurveCsvErrors, MissingColumns) {
  EXPECT_INPUT_ERROR(csvError("\ncurve,x,y\nd,1,2\n"), "bad.csv:2", "lacks column(s) z");
  EXPECT_INPUT_ERROR(csvError("x,y,z\n1,2,3\n"), "bad.csv:1", "lacks column(s) curve");
  EXPECT_INPUT_ERROR(csvError("1,2,3\n"), "bad.csv:1", "curve,x,y,z");
}

TEST(CurveCsvErrors, RaggedRows) {
  EXPECT_INPUT_ERROR(csvError("curve,x,y,z\nd,1,2,3\nd,1,2\n"), "bad.csv:3", "expected 4 fields");
  EXPECT_INPUT_ERROR(csvError("curve,x,y,z\nd,1,2,3,4\n"), "bad.csv:2", "found 5");
}

TEST(CurveCsvErrors, BadNumbersNanAbsurdBinary) {
  EXPECT_INPUT_ERROR(csvError("curve,x,y,z\nd,1,two,3\n"), "bad.csv:2", "column 'y'");
  EXPECT_INPUT_ERROR(csvError("curve,x,y,z\nd,1,,3\n"), "bad.csv:2", "expected a number");
  EXPECT_INPUT_ERROR(csvError("curve,x,y,z\nd,1,2,nan\n"), "bad.csv:2", "NaN");
  EXPECT_INPUT_ERROR(csvError("curve,x,y,z\nd,1,2,inf\n"), "bad.csv:2", "infinite");
  EXPECT_INPUT_ERROR(csvError("curve,x,y,z\nd,1,2,3\nd,-9e9,0,0\n"), "bad.csv:3", "absurd magnitude");
  EXPECT_INPUT_ERROR(csvError(std::string("curve,x,y,z\nd,1,2\0,3\n", 22)), "bad.csv:2", "binary");
  EXPECT_INPUT_ERROR(csvError("curve,x,y,z\n\"d,1,2,3\n"), "bad.csv:2", "unclosed quote");
  // Text after a closing quote is not dropped silently (it was, while the DOF-sequence reader
  // refused it; both use one splitter now).
  EXPECT_INPUT_ERROR(csvError("curve,x,y,z\n\"dorsal\" rail,1,2,3\n"), "bad.csv:2", "text after a closing quote");
}

TEST(CsvRows, QuotedFieldsHoldDelimitersAndQuotesAndKeepTheirBlanks) {
  std::vector<std::string> f;
  ASSERT_TRUE(splitCsvRow(R"( "a, ""b"" " ,  c  ,,"")", ',', f));
  EXPECT_EQ(f, (std::vector<std::string>{R"(a, "b" )", "c", "", ""}));
  ASSERT_TRUE(splitCsvRow("x;1,5;\t2 ", ';', f));
  EXPECT_EQ(f, (std::vector<std::string>{"x", "1,5", "2"}));
  ASSERT_TRUE(splitCsvRow("", ',', f));
  EXPECT_EQ(f, (std::vector<std::string>{""}));
  EXPECT_FALSE(splitCsvRow(R"(a,"b)", ',', f));
  EXPECT_FALSE(splitCsvRow(R"(a,"b"c,d)", ',', f));
}

}  // namespace
}  // namespace bodymodel
