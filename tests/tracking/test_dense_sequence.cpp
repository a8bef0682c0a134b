// Keys to every field: interpolation through the keys, scipy's spline-then-sosfiltfilt
// (tests/data/tracking/dense_sequence.json), constants kept, and the limits.
#include <gtest/gtest.h>

#include <cmath>

#include "bodymodel/error.hpp"
#include "bodymodel/tracking/dense_sequence.hpp"
#include "tracking/tracking_test_util.hpp"

namespace bodymodel::tracking {
namespace {

using testing::eigenMatrix;
using testing::elementwiseRelativeDifference;
using testing::loadReference;
using testing::relativeDifference;
using testing::vectorOf;

DofSequence keysOf(const nlohmann::json& c) {
  DofSequence keys;
  keys.fields = vectorOf(c["fields"]);
  keys.dof = eigenMatrix(c["dof"]);
  return keys;
}

SequenceOptions unfiltered() {
  SequenceOptions options;
  options.filter = false;
  return options;
}

TEST(DenseSequence, DefaultsAreTheSourceWorkflows) {
  const SequenceOptions options;
  EXPECT_TRUE(options.filter);
  EXPECT_EQ(options.order, 5);
  EXPECT_EQ(options.cornerHz, 6.0);
  EXPECT_EQ(options.fieldRateHz, 59.94);
}

TEST(DenseSequence, InterpolationPassesExactlyThroughTheKeysAndMatchesScipy) {
  const nlohmann::json reference = loadReference("dense_sequence.json");
  for (const auto& c : reference["cases"]) {
    const DofSequence keys = keysOf(c);
    const DofSequence dense = denseDofSequence(keys, unfiltered());
    ASSERT_EQ(dense.fields, vectorOf(c["dense_fields"]));
    ASSERT_EQ(dense.dof.rows(), static_cast<Eigen::Index>(dense.fields.size()));
    for (std::size_t k = 0; k < keys.fields.size(); ++k) {
      const auto row = static_cast<Eigen::Index>(keys.fields[k] - dense.fields.front());
      EXPECT_EQ(dense.dof.row(row), keys.dof.row(static_cast<Eigen::Index>(k))) << "key at field " << keys.fields[k];
    }
    EXPECT_LE(relativeDifference(dense.dof, eigenMatrix(c["interpolated"])), 1e-12);
  }
}

TEST(DenseSequence, FilteredMatchesScipySplineThenSosfiltfilt) {
  const nlohmann::json reference = loadReference("dense_sequence.json");
  double worst = 0.0;
  for (const auto& c : reference["cases"]) {
    SequenceOptions options;
    options.order = reference["order"];
    options.cornerHz = reference["corner_hz"];
    options.fieldRateHz = reference["field_rate_hz"];
    const DofSequence dense = denseDofSequence(keysOf(c), options);
    const double difference = elementwiseRelativeDifference(dense.dof, eigenMatrix(c["filtered"]));
    EXPECT_LE(difference, 1e-10) << dense.fields.size() << " fields";
    worst = std::max(worst, difference);
  }
  std::printf("largest relative difference of the filtered dense DOF to scipy: %.3g\n", worst);
}

TEST(DenseSequence, ConstantSequenceComesBackUnchanged) {
  DofSequence keys;
  keys.fields = {0, 8, 16, 24, 32, 40};
  Eigen::Matrix<double, 1, 8> level;
  level << 102.5, -40.25, 7.0, 33.0, -5.5, 0.0, 2.5, -1.25;
  keys.dof = level.replicate(6, 1);
  const DofSequence dense = denseDofSequence(keys);
  ASSERT_EQ(dense.dof.rows(), 41);
  for (Eigen::Index r = 0; r < dense.dof.rows(); ++r)
    for (Eigen::Index d = 0; d < 8; ++d)
      EXPECT_LE(std::abs(dense.dof(r, d) - level[d]), 1e-12 * std::max(1.0, std::abs(level[d]))) << r << " " << d;
}

TEST(DenseSequence, TimedKeysCoverTheWholeFieldsBetween) {
  DofSequence keys;
  keys.fields = {0.3 * 59.94, 1.1 * 59.94};  // 17.98 .. 65.93
  keys.dof = DofMatrix::Zero(2, 8);
  keys.dof(1, 0) = 10.0;
  const DofSequence dense = denseDofSequence(keys, unfiltered());
  ASSERT_EQ(dense.fields.front(), 18.0);
  ASSERT_EQ(dense.fields.back(), 65.0);
  const double slope = 10.0 / (keys.fields[1] - keys.fields[0]);
  for (std::size_t i = 0; i < dense.fields.size(); ++i)
    EXPECT_NEAR(dense.dof(static_cast<Eigen::Index>(i), 0), slope * (dense.fields[i] - keys.fields[0]), 1e-12);
}

TEST(DenseSequence, TooShortToFilterSaysWhatToDo) {
  DofSequence keys;
  keys.fields = {0, 8, 17};  // 18 fields: not more than order 5's pad length
  keys.dof = DofMatrix::Zero(3, 8);
  try {
    denseDofSequence(keys);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("18 fields; the zero-phase filter of order 5 needs more than 18"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("turn filtering off"), std::string::npos) << e.what();
  }
  EXPECT_EQ(denseDofSequence(keys, unfiltered()).dof.rows(), 18);
  keys.fields.back() = 18;
  EXPECT_EQ(denseDofSequence(keys).dof.rows(), 19);
}

TEST(DenseSequence, LimitsAndBadKeys) {
  DofSequence keys;
  keys.fields = {0, 1e9};
  keys.dof = DofMatrix::Zero(2, 8);
  EXPECT_THROW(denseDofSequence(keys), Error);  // beyond maxFields
  keys.fields = {0.2, 0.7};
  EXPECT_THROW(denseDofSequence(keys, unfiltered()), Error);  // no whole field
  keys.fields = {3, 3};
  EXPECT_THROW(denseDofSequence(keys, unfiltered()), Error);
  keys.fields = {0};
  keys.dof = DofMatrix::Zero(1, 8);
  EXPECT_THROW(denseDofSequence(keys, unfiltered()), Error);
  keys.fields = {0, 40};
  keys.dof = DofMatrix::Zero(2, 8);
  SequenceOptions badCorner;
  badCorner.cornerHz = 30.0;
  EXPECT_THROW(denseDofSequence(keys, badCorner), Error);
}

}  // namespace
}  // namespace bodymodel::tracking
