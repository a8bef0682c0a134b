// Plausibility of the body length for the declared units: known answers for the mistakes
// (inches or centimetres read as mm, mm declared as inches) and the bounds themselves.
#include <gtest/gtest.h>

#include "bodymodel/plausibility.hpp"

namespace bodymodel {
namespace {

std::string messageOf(double lengthMm, const std::string& units) {
  try {
    requirePlausibleBodyLength(lengthMm, units, SourceLocation{"session.txt", 1, 0});
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    return e.what();
  }
  return {};
}

TEST(Plausibility, FishCastsFrom20To2000MmPass) {
  for (const double length : {20.0, 120.0, 190.0, 465.0, 2000.0}) EXPECT_EQ(messageOf(length, "mm"), "") << length;
  EXPECT_EQ(messageOf(190.0, "in"), "");  // the length is in mm whatever the files' unit
}

TEST(Plausibility, AnInchSessionReadAsMmNamesTheUnitsThatFitIt) {
  EXPECT_EQ(messageOf(7.5, "mm"),
            "session.txt:1: the body is 7.5 mm long in mm, not a plausible fish cast (20 to 2000 mm); if the files are "
            "in inches, use --units in (190.5 mm); if the files are in centimetres, use --units cm (75.0 mm)");
}

TEST(Plausibility, AMmSessionDeclaredInInchesNamesMm) {
  EXPECT_EQ(messageOf(190.0 * 25.4, "in"),
            "session.txt:1: the body is 4826.0 mm long in in, not a plausible fish cast (20 to 2000 mm); if the files "
            "are in millimetres, use --units mm (190.0 mm); if the files are in centimetres, use --units cm (1900.0 mm)");
}

TEST(Plausibility, ALengthNoUnitExplainsSaysToCheckTheScale) {
  EXPECT_EQ(messageOf(0.01, "mm"),
            "session.txt:1: the body is 0.0 mm long in mm, not a plausible fish cast (20 to 2000 mm); check the units "
            "(--units mm, cm or in) and the scale of the digitizer");
}

}  // namespace
}  // namespace bodymodel
