// Butterworth design and zero-phase filtering against scipy (tests/data/tracking/butterworth.json)
// and against what a low-pass must do: unit gain at 0 Hz, -3 dB at the corner, constants kept.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "bodymodel/error.hpp"
#include "bodymodel/tracking/butterworth.hpp"
#include "tracking/tracking_test_util.hpp"

namespace bodymodel::tracking {
namespace {

using testing::eigenMatrix;
using testing::eigenVector;
using testing::elementwiseRelativeDifference;
using testing::loadReference;

// |H(e^{i w})| of the sections at `hz`.
double gainAt(const SosMatrix& sos, double hz, double rateHz) {
  const std::complex<double> z = std::polar(1.0, 2 * std::numbers::pi * hz / rateHz);
  std::complex<double> h = 1.0;
  for (Eigen::Index s = 0; s < sos.rows(); ++s)
    h *= (sos(s, 0) * z * z + sos(s, 1) * z + sos(s, 2)) / (sos(s, 3) * z * z + sos(s, 4) * z + sos(s, 5));
  return std::abs(h);
}

TEST(Butterworth, DesignMatchesScipyButterSos) {
  const nlohmann::json reference = loadReference("butterworth.json");
  double worstSos = 0.0, worstZi = 0.0;
  for (const auto& design : reference["designs"]) {
    const int order = design["order"];
    const double corner = design["corner_hz"], rate = design["rate_hz"];
    SCOPED_TRACE(::testing::Message() << "order " << order << ", " << corner << " Hz at " << rate << " Hz");
    const SosMatrix sos = butterworthLowpass(order, corner, rate);
    ASSERT_EQ(sos.rows(), (order + 1) / 2);
    const double sosDifference = elementwiseRelativeDifference(sos, eigenMatrix(design["sos"]));
    const double ziDifference = elementwiseRelativeDifference(sosfiltZi(sos), eigenMatrix(design["zi"]));
    EXPECT_LE(sosDifference, 1e-10);
    EXPECT_LE(ziDifference, 1e-10);
    worstSos = std::max(worstSos, sosDifference);
    worstZi = std::max(worstZi, ziDifference);
  }
  std::printf("largest relative difference to scipy: sos %.3g, sosfilt_zi %.3g (%zu designs)\n", worstSos, worstZi,
              reference["designs"].size());
}

TEST(Butterworth, SosfiltfiltMatchesScipy) {
  const nlohmann::json reference = loadReference("butterworth.json");
  double worst = 0.0;
  for (const auto& c : reference["sosfiltfilt"]) {
    const int order = c["order"];
    const double corner = c["corner_hz"], rate = c["rate_hz"];
    const Eigen::VectorXd x = eigenVector(c["x"]);
    SCOPED_TRACE(::testing::Message() << "order " << order << ", " << corner << " Hz at " << rate << " Hz, "
                                    << x.size() << " samples");
    const SosMatrix sos = butterworthLowpass(order, corner, rate);
    EXPECT_EQ(sosfiltfiltPadLength(sos), c["padlen"].get<Eigen::Index>());
    const double difference = elementwiseRelativeDifference(sosfiltfilt(sos, x), eigenVector(c["y"]));
    EXPECT_LE(difference, 1e-10);
    worst = std::max(worst, difference);
  }
  std::printf("largest relative difference to scipy's sosfiltfilt: %.3g (%zu signals)\n", worst,
              reference["sosfiltfilt"].size());
}

TEST(Butterworth, FifthOrderAtSixHzOfFieldRate) {
  const SosMatrix sos = butterworthLowpass(5, 6.0, 59.94);
  ASSERT_EQ(sos.rows(), 3);
  // As scipy pairs them: the real pole with a pole at the origin first, the zero at the origin
  // with the poles nearest the unit circle last.
  EXPECT_EQ(sos(0, 5), 0.0);
  EXPECT_NE(sos(0, 2), 0.0);
  EXPECT_EQ(sos(2, 2), 0.0);
  EXPECT_NE(sos(2, 5), 0.0);
  EXPECT_EQ(sosfiltfiltPadLength(sos), 18);
  EXPECT_NEAR(gainAt(sos, 0.0, 59.94), 1.0, 1e-12);
  EXPECT_NEAR(gainAt(sos, 6.0, 59.94), std::sqrt(0.5), 1e-12);  // -3 dB at the corner
  EXPECT_LT(gainAt(sos, 12.0, 59.94), std::pow(0.5, 5) * 1.05);  // 30 dB per octave above it
  for (Eigen::Index s = 0; s < sos.rows(); ++s) EXPECT_EQ(sos(s, 3), 1.0);
}

TEST(Butterworth, EveryOrderHasUnitDcGainAndHalfPowerAtTheCorner) {
  for (int order = 1; order <= 12; ++order) {
    for (double corner : {0.5, 6.0, 20.0, 29.0}) {
      const SosMatrix sos = butterworthLowpass(order, corner, 59.94);
      EXPECT_NEAR(gainAt(sos, 0.0, 59.94), 1.0, 1e-11) << order << " " << corner;
      EXPECT_NEAR(gainAt(sos, corner, 59.94), std::sqrt(0.5), 1e-11) << order << " " << corner;
    }
  }
}

TEST(Butterworth, ConstantComesBackUnchanged) {
  for (int order : {1, 2, 3, 5, 8}) {
    const SosMatrix sos = butterworthLowpass(order, 6.0, 59.94);
    for (double level : {0.0, 1.0, -37.25, 1234.5}) {
      const Eigen::VectorXd x = Eigen::VectorXd::Constant(sosfiltfiltPadLength(sos) + 1 + 40, level);
      const Eigen::VectorXd y = sosfiltfilt(sos, x);
      EXPECT_LE((y.array() - level).abs().maxCoeff(), 1e-12 * std::max(1.0, std::abs(level)))
          << "order " << order << ", level " << level;
    }
  }
}

TEST(Butterworth, StraightLineComesBackUnchangedAwayFromTheEnds) {
  // Zero phase and unit gain at 0 Hz pass a ramp unchanged once the start-up transient (the
  // initial states are a step's, not a ramp's) has died away.
  const SosMatrix sos = butterworthLowpass(5, 6.0, 59.94);
  Eigen::VectorXd x(400);
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = 3.0 + 0.25 * static_cast<double>(i);
  const Eigen::VectorXd y = sosfiltfilt(sos, x);
  std::printf("ramp: largest change %.3g at the ends, %.3g from sample 100 to 300\n", (y - x).cwiseAbs().maxCoeff(),
              (y - x).segment(100, 200).cwiseAbs().maxCoeff());
  EXPECT_LE((y - x).segment(100, 200).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Butterworth, SosfiltFromZiHoldsTheSteadyState) {
  const SosMatrix sos = butterworthLowpass(4, 5.0, 59.94);
  SosState state = sosfiltZi(sos) * 2.5;
  const Eigen::VectorXd y = sosfilt(sos, Eigen::VectorXd::Constant(30, 2.5), state);
  EXPECT_LE((y.array() - 2.5).abs().maxCoeff(), 1e-12);
}

TEST(Butterworth, SignalsNoLongerThanThePadLengthAreAnError) {
  const SosMatrix sos = butterworthLowpass(5, 6.0, 59.94);
  EXPECT_NO_THROW(sosfiltfilt(sos, Eigen::VectorXd::Zero(19)));
  try {
    sosfiltfilt(sos, Eigen::VectorXd::Zero(18));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("pad length 18"), std::string::npos) << e.what();
  }
}

TEST(Butterworth, OrderAndCornerOutOfRangeAreErrors) {
  for (int order : {0, -1, kMaxButterworthOrder + 1}) EXPECT_THROW(butterworthLowpass(order, 6.0, 59.94), Error);
  for (double corner : {0.0, -1.0, 29.97, 40.0, double(NAN)}) EXPECT_THROW(butterworthLowpass(5, corner, 59.94), Error);
  EXPECT_THROW(butterworthLowpass(5, 6.0, 0.0), Error);
  EXPECT_THROW(butterworthLowpass(5, 6.0, INFINITY), Error);
  EXPECT_NO_THROW(butterworthLowpass(kMaxButterworthOrder, 6.0, 59.94));
}

}  // namespace
}  // namespace bodymodel::tracking
