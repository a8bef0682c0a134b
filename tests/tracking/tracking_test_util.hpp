#pragma once
// Helpers of the tracking tests: scipy's reference values (tests/data/tracking/*.json, made by
// make_reference.py there), matrices from JSON, and the largest relative difference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace bodymodel::tracking::testing {

inline nlohmann::json loadReference(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(BODYMODEL_TEST_DATA_DIR) / "tracking" / name;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  return nlohmann::json::parse(in);
}

inline std::vector<double> vectorOf(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

inline Eigen::VectorXd eigenVector(const nlohmann::json& j) {
  const std::vector<double> v = vectorOf(j);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// A list of rows as a matrix.
inline Eigen::MatrixXd eigenMatrix(const nlohmann::json& j) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), j.empty() ? 0 : static_cast<Eigen::Index>(j[0].size()));
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) m(r, c) = j[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].get<double>();
  return m;
}

// max |a - b| / max |b|: the difference relative to the reference's magnitude.
inline double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  const double scale = b.cwiseAbs().maxCoeff();
  return (a - b).cwiseAbs().maxCoeff() / (scale > 0 ? scale : 1.0);
}

// max over entries of |a - b| / |b|, with entries of b that are exactly 0 required to be 0 in a.
inline double elementwiseRelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  double worst = 0.0;
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c)
      worst = std::max(worst, b(r, c) == 0.0 ? (a(r, c) == 0.0 ? 0.0 : INFINITY) : std::abs(a(r, c) - b(r, c)) / std::abs(b(r, c)));
  return worst;
}

}  // namespace bodymodel::tracking::testing
