// DOF sequence CSV: columns by name in any order, field numbers or times, and bad sequences
// with errors that name the file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/tracking/dof_sequence.hpp"

namespace bodymodel::tracking {
namespace {

DofSequence read(const std::string& text, double rate = kDefaultFieldRateHz) {
  std::istringstream in(text);
  return readDofSequence(in, "keys.csv", rate);
}

// Expects an Input error "keys.csv:LINE: ..." that contains `words`.
void expectError(const std::string& text, std::size_t line, const std::string& words) {
  try {
    read(text);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
    EXPECT_EQ(e.where().file, "keys.csv") << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("keys.csv:" + std::to_string(line) + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << "expected '" << words << "' in: " << e.what();
  }
}

const std::string kHeader = "field,x,y,z,yaw,pitch,roll,lateral,dv\n";

TEST(DofSequence, ColumnsByNameInAnyOrderAndCase) {
  const DofSequence s = read(
      "DV, Lateral ,roll,pitch,Yaw,z,y,x,Field\n"
      "8,7,6,5,4,3,2,1,0\n"
      "-8,-7,-6,-5,-4,-3,-2,-1.5,16\n");
  ASSERT_EQ(s.fields, (std::vector<double>{0, 16}));
  ASSERT_EQ(s.dof.rows(), 2);
  EXPECT_EQ(s.dof.row(0), (Eigen::Matrix<double, 1, 8>() << 1, 2, 3, 4, 5, 6, 7, 8).finished());
  EXPECT_EQ(s.dof.row(1), (Eigen::Matrix<double, 1, 8>() << -1.5, -2, -3, -4, -5, -6, -7, -8).finished());
}

TEST(DofSequence, TimesBecomeFieldsAtTheFieldRate) {
  const DofSequence s = read(
      "time,x,y,z,yaw,pitch,roll,lateral,dv\n"
      "0,0,0,0,0,0,0,0,0\n"
      "0.5,1,0,0,0,0,0,0,0\n"
      "2,2,0,0,0,0,0,0,0\n");
  EXPECT_EQ(s.fields, (std::vector<double>{0.0, 0.5 * 59.94, 2 * 59.94}));
  const DofSequence at60 = read("time,x,y,z,yaw,pitch,roll,lateral,dv\n0,0,0,0,0,0,0,0,0\n0.5,1,0,0,0,0,0,0,0\n", 60.0);
  EXPECT_EQ(at60.fields, (std::vector<double>{0.0, 30.0}));
}

TEST(DofSequence, FieldWinsOverTimeAndBothMustIncrease) {
  const DofSequence s = read("field,time,x,y,z,yaw,pitch,roll,lateral,dv\n0,0,0,0,0,0,0,0,0,0\n8,0.1335,1,0,0,0,0,0,0,0\n");
  EXPECT_EQ(s.fields, (std::vector<double>{0, 8}));
  expectError("field,time,x,y,z,yaw,pitch,roll,lateral,dv\n0,0.2,0,0,0,0,0,0,0,0\n8,0.1,1,0,0,0,0,0,0,0\n", 3,
              "time 0.1 goes backwards (line 2 has 0.2)");
}

TEST(DofSequence, SemicolonsWithDecimalCommaTabsBomCrlfAndComments) {
  const DofSequence semicolon = read("field;x;y;z;yaw;pitch;roll;lateral;dv\n0;1,5;0;0;0;0;0;0;0\n8;-2,25;0;0;0;0;0;0;0\n");
  EXPECT_EQ(semicolon.dof(0, 0), 1.5);
  EXPECT_EQ(semicolon.dof(1, 0), -2.25);
  const DofSequence tabs = read(
      "\xEF\xBB\xBF# keys of run 3\r\nfield\tx\ty\tz\tyaw\tpitch\troll\tlateral\tdv\r\n\r\n"
      "0\t1\t2\t3\t4\t5\t6\t7\t8\r\n# refitted\r\n9\t1\t2\t3\t4\t5\t6\t7\t+8e1\r\n");
  EXPECT_EQ(tabs.fields, (std::vector<double>{0, 9}));
  EXPECT_EQ(tabs.dof(1, 7), 80.0);
  const DofSequence quotes = read("\"field\",\"x\",y,z,yaw,pitch,roll,lateral,dv\n\"0\",1,0,0,0,0,0,0,0\n1,2,0,0,0,0,0,0,0\n");
  EXPECT_EQ(quotes.dof(1, 0), 2.0);
}

TEST(DofSequence, MissingColumnsAreNamed) {
  expectError("field,x,y,z,yaw,pitch,roll\n0,0,0,0,0,0,0\n", 1, "lacks column(s) lateral, dv");
  expectError("x,y,z,yaw,pitch,roll,lateral,dv\n0,0,0,0,0,0,0,0\n", 1, "lacks column(s) field (or time)");
  expectError("# comment\n\nfield\n0\n", 3, "lacks column(s) x, y, z, yaw, pitch, roll, lateral, dv");
}

TEST(DofSequence, UnknownDofNameIsAnErrorWithASuggestion) {
  expectError("field,x,y,z,yawn,pitch,roll,lateral,dv\n", 1, "unknown column 'yawn' (did you mean 'yaw'?)");
  expectError("field,x,y,z,yaw,pitch,roll,lateral,dv,heave\n", 1, "unknown column 'heave'; expected");
  expectError("frame,x,y,z,yaw,pitch,roll,lateral,dv\n", 1, "unknown column 'frame'");
  expectError("field,x,,z,yaw,pitch,roll,lateral,dv\n", 1, "column 3 of the header has no name");
  expectError("field,x,y,z,yaw,pitch,roll,lateral,dv,X\n", 1, "column 'x' appears twice (columns 2 and 10)");
}

TEST(DofSequence, FieldsGoingBackwardsOrRepeatedNameTheLine) {
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\n16,0,0,0,0,0,0,0,0\n8,0,0,0,0,0,0,0,0\n", 4,
              "field 8 goes backwards (line 3 has 16)");
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\n# c\n0,0,0,0,0,0,0,0,0\n", 4, "field 0 repeats the key of line 2");
  expectError("time,x,y,z,yaw,pitch,roll,lateral,dv\n1,0,0,0,0,0,0,0,0\n0.5,0,0,0,0,0,0,0,0\n", 3, "time 0.5 goes backwards");
  expectError("time,x,y,z,yaw,pitch,roll,lateral,dv\n1,0,0,0,0,0,0,0,0\n1,0,0,0,0,0,0,0,0\n", 3, "time 1 repeats");
}

TEST(DofSequence, NanInfAndBadNumbersNameLineAndColumn) {
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\n8,0,0,0,nan,0,0,0,0\n", 3, "NaN in column 'yaw' ('nan')");
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\n8,0,0,0,0,0,-inf,0,0\n", 3, "an infinite value in column 'roll'");
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\n8,0,0,0,0,0,0,1e999,0\n", 3, "column 'lateral'");
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\n8,0,0,0,0,0,0,0,2e6\n", 3, "out of range");
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\n8,0,1.2.3,0,0,0,0,0,0\n", 3, "expected a number in column 'y', found '1.2.3'");
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\n8,0,0,,0,0,0,0,0\n", 3, "expected a number in column 'z', found ''");
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\nNaN,0,0,0,0,0,0,0,0\n", 3, "NaN in column 'field'");
  expectError(kHeader + "0.5,0,0,0,0,0,0,0,0\n", 2, "field '0.5' is not a whole field number");
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\n8,0,0,0,0,0,0,0\n", 3, "expected 9 values as in the header (line 1), found 8");
  expectError(kHeader + "0,\"0,0,0,0,0,0,0,0\n", 2, "unclosed quote");
  expectError(kHeader + "0,\"0\"1,0,0,0,0,0,0,0\n", 2, "text after a closing quote");
}

TEST(DofSequence, FewerThanTwoKeysIsAnError) {
  expectError(kHeader, 1, "no keys; a sequence needs at least 2 key fields");
  expectError(kHeader + "0,0,0,0,0,0,0,0,0\n\n", 3, "only 1 key; a sequence needs at least 2");
  expectError("", 1, "no header (empty file)");
  expectError("# only a comment\n", 1, "no header (empty file)");
}

TEST(DofSequence, BinaryDataIsAnError) {
  std::string withNul = kHeader + "0,0,0,0,0,0,0,0,0\n";
  withNul += '\0';
  expectError(withNul, 3, "binary data");
}

TEST(DofSequence, FromAFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "bodymodel_test_dof_sequence";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "keys.csv";
  std::ofstream(path) << kHeader << "0,1,0,0,0,0,0,0,0\n8,2,0,0,0,0,0,0,0\n";
  const DofSequence s = readDofSequence(path);
  EXPECT_EQ(s.fields, (std::vector<double>{0, 8}));
  std::ofstream(path) << kHeader << "0,1,0,0,0,0,0,0,0\n";
  try {
    readDofSequence(path);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().str(), path.string() + ":2") << e.what();
  }
  EXPECT_THROW(readDofSequence(dir / "missing.csv"), Error);
  std::filesystem::remove_all(dir);
}

TEST(DofSequence, FieldRateMustBePositive) {
  EXPECT_THROW(read(kHeader, 0.0), Error);
  EXPECT_THROW(read(kHeader, -59.94), Error);
  EXPECT_THROW(read(kHeader, NAN), Error);
}

}  // namespace
}  // namespace bodymodel::tracking
