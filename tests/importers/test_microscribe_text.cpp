// MicroScribe text reader: points, labels, curve breaks, separators, units and bad input.
#include <gtest/gtest.h>

#include "importers/import_test_util.hpp"

namespace bodymodel {
namespace {

using testing::errorOf;
using testing::parse;

DigitizedSession text(const std::string& s, const ImportOptions& options = {}) {
  return parse(&readMicroScribeText, s, "s.txt", options);
}
Error textError(const std::string& s, const ImportOptions& options = {}) {
  return errorOf(&readMicroScribeText, s, "bad.txt", options);
}

TEST(MicroScribeText, LabelsNameCurvesAndSetRoles) {
  const DigitizedSession s = text(
      "# dorsal\n"
      "1 2 3\n"
      "4 5 6\n"
      "// ventral rail\n"
      "7 8 9\n"
      "section 7\n"
      "10 11 12\n"
      "; xsec 8 \n"
      "13 14 15\n");
  ASSERT_EQ(s.curves.size(), 4u);
  EXPECT_EQ(s.curves[0].name, "dorsal");
  EXPECT_EQ(s.curves[0].role, CurveRole::DorsalRail);
  EXPECT_EQ(s.curves[1].name, "ventral rail");
  EXPECT_EQ(s.curves[1].role, CurveRole::VentralRail);
  EXPECT_EQ(s.curves[2].name, "section 7");
  EXPECT_EQ(s.curves[2].role, CurveRole::Section);
  EXPECT_EQ(s.curves[3].name, "xsec 8");
  EXPECT_EQ(s.curves[3].role, CurveRole::Section);
  ASSERT_EQ(s.curves[0].points.size(), 2u);
  EXPECT_EQ(s.curves[0].points[1].position, Point3(4, 5, 6));
  EXPECT_EQ(s.curves[3].points[0].position, Point3(13, 14, 15));
  EXPECT_TRUE(s.warnings.empty());
}

TEST(MicroScribeText, SourcesAreLabelLineAndPointLines) {
  const DigitizedSession s = text("dorsal\n1 2 3\n\n4 5 6\n7 8 9\n");
  ASSERT_EQ(s.curves.size(), 2u);
  EXPECT_EQ(s.curves[0].source.str(), "s.txt:1");                 // the label line
  EXPECT_EQ(s.curves[0].points[0].source.str(), "s.txt:2");
  EXPECT_EQ(s.curves[1].source.str(), "s.txt:4");                 // unnamed: its first point
  EXPECT_EQ(s.curves[1].name, "");
  EXPECT_EQ(s.curves[1].role, CurveRole::Unknown);
  EXPECT_EQ(s.curves[1].points[1].source.str(), "s.txt:5");
}

TEST(MicroScribeText, BlankLinesAndRepeatedLabelsMakeNoEmptyCurves) {
  const DigitizedSession s = text(
      "\n\n# session 2024-03-01\n# dorsal\n\n\n1 2 3\n1 2 4\n\n\n\n# ventral\n\n#\n2 2 2\n\n");
  ASSERT_EQ(s.curves.size(), 2u);
  EXPECT_EQ(s.curves[0].name, "dorsal");  // the last label before the points wins
  EXPECT_EQ(s.curves[0].source.line, 4u);
  EXPECT_EQ(s.curves[0].points.size(), 2u);
  EXPECT_EQ(s.curves[1].name, "ventral");
  EXPECT_EQ(s.curves[1].points.size(), 1u);
}

TEST(MicroScribeText, BlankLineEndsCurve) {
  const DigitizedSession s = text("1 2 3\n4 5 6\n   \t\n7 8 9\n");
  ASSERT_EQ(s.curves.size(), 2u);
  EXPECT_EQ(s.curves[0].points.size(), 2u);
  EXPECT_EQ(s.curves[1].points.size(), 1u);
}

TEST(MicroScribeText, MixedSeparatorsSignsAndExponents) {
  const DigitizedSession s = text("1.5,\t-2.25 ,  +3e1\n  .5\t\t1.,-0\n");
  ASSERT_EQ(s.curves.size(), 1u);
  EXPECT_EQ(s.curves[0].points[0].position, Point3(1.5, -2.25, 30.0));
  EXPECT_EQ(s.curves[0].points[1].position, Point3(0.5, 1.0, 0.0));
}

TEST(MicroScribeText, SemicolonLinesUseDecimalComma) {
  const DigitizedSession s = text("12,5;3,25;-1,0\n1;2 ; 3\n");
  ASSERT_EQ(s.curves[0].points.size(), 2u);
  EXPECT_EQ(s.curves[0].points[0].position, Point3(12.5, 3.25, -1.0));
  EXPECT_EQ(s.curves[0].points[1].position, Point3(1, 2, 3));
}

TEST(MicroScribeText, SixNumbersFillTheStylus) {
  const DigitizedSession s = text("1 2 3 0 0 -1\n4 5 6\n");
  const auto& p = s.curves[0].points;
  EXPECT_EQ(p[0].position, Point3(1, 2, 3));
  EXPECT_EQ(p[0].stylus, Point3(0, 0, -1));
  EXPECT_EQ(p[1].stylus, Point3::Zero());
}

TEST(MicroScribeText, InchesScaleToMillimetres) {
  ImportOptions inches;
  inches.scaleToMm = 25.4;
  const DigitizedSession s = text("1 -0.5 2 0 1 0\n", inches);
  EXPECT_EQ(s.curves[0].points[0].position, Point3(25.4, -12.7, 50.8));
  EXPECT_EQ(s.curves[0].points[0].stylus, Point3(0, 1, 0));  // a direction, not scaled
}

TEST(MicroScribeText, CrlfAndByteOrderMark) {
  const DigitizedSession s = text("\xEF\xBB\xBF# dorsal\r\n1 2 3\r\n4 5 6\r\n\r\nventral\r\n7 8 9");
  ASSERT_EQ(s.curves.size(), 2u);
  EXPECT_EQ(s.curves[0].name, "dorsal");
  EXPECT_EQ(s.curves[0].points[1].position, Point3(4, 5, 6));
  EXPECT_EQ(s.curves[1].name, "ventral");
  EXPECT_EQ(s.curves[1].points[0].source.line, 6u);
}

TEST(MicroScribeText, Utf8LabelsAreKept) {
  const DigitizedSession s = text("Rückenlinie (dorsal)\n1 2 3\n");
  EXPECT_EQ(s.curves[0].name, "Rückenlinie (dorsal)");
  EXPECT_EQ(s.curves[0].role, CurveRole::DorsalRail);
}

TEST(MicroScribeTextErrors, EmptyFile) {
  EXPECT_INPUT_ERROR(textError(""), "bad.txt:1", "no points");
}

TEST(MicroScribeTextErrors, OnlyBlanksAndLabels) {
  EXPECT_INPUT_ERROR(textError("\n# dorsal\n\nventral\n\n"), "bad.txt:5", "no points");
}

TEST(MicroScribeTextErrors, NulBytes) {
  EXPECT_INPUT_ERROR(textError(std::string("1 2 3\n4 5\0 6\n", 12)), "bad.txt:2", "binary");
}

TEST(MicroScribeTextErrors, ControlBytesAndInvalidUtf8) {
  EXPECT_INPUT_ERROR(textError("1 2 3\n\x01\x02\x03garbage\n"), "bad.txt:2", "binary");
  // Neither UTF-8 nor Latin-1 (bytes 0x80-0x9F are control codes there); Latin-1 is read, below.
  EXPECT_INPUT_ERROR(textError("1 2 3\n\x81\x8D\xC3(\n"), "bad.txt:2", "not UTF-8");
}

TEST(MicroScribeText, ALatin1LabelIsReadAsUtf8WithOneWarningAtItsLine) {
  std::istringstream in("R\xFC""ckenkante\n1 2 3\n4 5 6\n\n# Bauchkante \xB1 0,5 mm\n7 8 9\n8 9 10\n");
  const DigitizedSession s = readMicroScribeText(in, "latin1.txt");
  ASSERT_EQ(s.curves.size(), 2u);
  EXPECT_EQ(s.curves[0].name, "R\xC3\xBC""ckenkante");  // UTF-8 "Rückenkante"
  EXPECT_EQ(s.curves[1].name, "Bauchkante \xC2\xB1 0,5 mm");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0].str(),
            "latin1.txt:1: the label 'R\\xFCckenkante' is not UTF-8: read as Latin-1, 'R\xC3\xBC""ckenkante' (and 1 "
            "more label of this file); save the file as UTF-8 to be sure of its letters");
}

TEST(MicroScribeTextErrors, WrongNumberCounts) {
  EXPECT_INPUT_ERROR(textError("1 2 3\n1 2\n"), "bad.txt:2",
                     "expected 3 numbers (x y z) or 6 (x y z i j k), found 2");
  EXPECT_INPUT_ERROR(textError("1 2 3 4\n"), "bad.txt:1",
                     "expected 3 numbers (x y z) or 6 (x y z i j k), found 4");
  EXPECT_INPUT_ERROR(textError("\n1 2 3 4 5\n"), "bad.txt:2", "found 5");
  EXPECT_INPUT_ERROR(textError("1 2 3 4 5 6 7\n"), "bad.txt:1", "found 7");
  EXPECT_INPUT_ERROR(textError("1 2 3 4 5 6 7 8 9 10\n"), "bad.txt:1", "found 10");
  EXPECT_INPUT_ERROR(textError("5\n"), "bad.txt:1", "found 1");
}

TEST(MicroScribeTextErrors, NonNumberInPointLine) {
  EXPECT_INPUT_ERROR(textError("1 2 3\n1 2 x3\n"), "bad.txt:2", "expected a number, found 'x3'");
  EXPECT_INPUT_ERROR(textError("1 2 3.0.0\n"), "bad.txt:1", "expected a number");
}

// Hand-editing mistakes: a letter O typed for a zero would make the line a label and end the
// curve there; a file saved as UTF-16 is not "binary data".
TEST(MicroScribeTextErrors, ALetterOForAZeroIsABadNumberNotALabel) {
  EXPECT_INPUT_ERROR(textError("dorsal\n1 2 3\n1O.5 2 3\n4 5 6\n"), "bad.txt:3",
                     "expected a number, found '1O.5' (a letter O or l typed for a digit?)");
  EXPECT_INPUT_ERROR(textError("1 2 3\n2l.5,4,5\n"), "bad.txt:2", "found '2l.5'");
  // Names that merely hold an O or an l stay names.
  std::istringstream names("Outline\n1 2 3\nO\n4 5 6\nsection 10\n7 8 9\n");
  const DigitizedSession s = readMicroScribeText(names, "ok.txt");
  ASSERT_EQ(s.curves.size(), 3u);
  EXPECT_EQ(s.curves[1].name, "O");
  EXPECT_EQ(s.curves[2].name, "section 10");
}

TEST(MicroScribeTextErrors, Utf16SaysSaveAsUtf8) {
  std::string utf16 = "\xFF\xFE";
  for (char c : std::string("dorsal\n1 2 3\n")) utf16 += c, utf16 += '\0';
  EXPECT_INPUT_ERROR(textError(utf16), "bad.txt:1", "the file is UTF-16 text; expected UTF-8 or ASCII text: save it again as UTF-8");
  std::string noMark;
  for (char c : std::string("1 2 3\n4 5 6\n")) noMark += c, noMark += '\0';
  EXPECT_INPUT_ERROR(textError(noMark), "bad.txt:1", "UTF-16");
}

TEST(MicroScribeTextErrors, NanAndInfinity) {
  EXPECT_INPUT_ERROR(textError("1 2 3\n1 nan 3\n"), "bad.txt:2", "NaN");
  EXPECT_INPUT_ERROR(textError("1 2 -inf\n"), "bad.txt:1", "infinite");
  EXPECT_INPUT_ERROR(textError("nan 2 3\n"), "bad.txt:1", "NaN");  // a number, not a label
  EXPECT_INPUT_ERROR(textError("1 2 3 0 NaN 1\n"), "bad.txt:1", "NaN");
}

TEST(MicroScribeTextErrors, AbsurdMagnitudes) {
  EXPECT_INPUT_ERROR(textError("1 2 3\n\n1 2 1e7\n"), "bad.txt:3", "absurd magnitude");
  EXPECT_INPUT_ERROR(textError("1 2 1e400\n"), "bad.txt:1", "absurd magnitude");
  ImportOptions inches;
  inches.scaleToMm = 25.4;
  EXPECT_NO_THROW(text("0 0 4999\n"));
  EXPECT_INPUT_ERROR(textError("0 0 200\n", inches), "bad.txt:1", "absurd magnitude");  // 5080 mm
}

}  // namespace
}  // namespace bodymodel
