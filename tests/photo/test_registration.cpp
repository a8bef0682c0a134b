// Registration of a lateral (and a top) outline to the model's: a known similarity is recovered, and a
// mirrored outline is an input error naming the photo.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/registration.hpp"
#include "photo_test_support.hpp"

using namespace bodymodel;

namespace {

// The truth body's outline placed on a grid by scale s, rotation a (radians) and shift t.
std::vector<Eigen::Vector2d> placed(const std::vector<Eigen::Vector2d>& body, double s, double a, const Eigen::Vector2d& t,
                                    bool mirrored = false) {
  std::vector<Eigen::Vector2d> out;
  for (Eigen::Vector2d p : body) {
    if (mirrored) p.x() = -p.x();  // the other side: snout and tail swap on the photo
    out.push_back(s * Eigen::Vector2d(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y()) + t);
  }
  return out;
}

}  // namespace

TEST(Registration, RecoversAKnownSimilarityBothWaysRound) {
  const auto& body = phototest::truthBody();
  const std::vector<Eigen::Vector2d> model = body.lateralOutline(400);
  for (double angle : {0.03, std::numbers::pi - 0.05}) {  // snout left, and the photo turned upside down
    const auto photo = placed(body.lateralOutline(1500), 1.02, angle, {110.0, 30.0});
    const photo::Registration r = photo::registerLateralPhoto(model, body.length(), photo, "p.png");
    EXPECT_NEAR(r.scale, 1.02, 5e-4) << angle;  // point-to-point ICP slides slowly along the body
    EXPECT_LT(r.rmsMm, 0.01);
    EXPECT_GT(r.mirroredRmsMm, 0.5);
    EXPECT_NEAR(r.photoLengthMm, 1.02 * body.length(), 0.05);
    double worst = 0.0;
    Eigen::Vector2d at = Eigen::Vector2d::Zero();
    for (const auto& p : r.outlineBody)  // without the last 3 mm, the tail filament (as for the silhouette)
      if (const double d = phototest::distanceToPolygon(p, model); d > worst && p.x() < body.length() - 3.0) worst = d, at = p;
    EXPECT_LT(worst, 0.2) << angle << " at " << at.transpose();  // largest near the tail tip: the head holds the placement
  }
}

TEST(Registration, AMirroredOutlineIsAnInputErrorNamingThePhoto) {
  const auto& body = phototest::truthBody();
  const auto photo = placed(body.lateralOutline(1500), 1.0, 0.01, {110.0, 30.0}, true);
  try {
    photo::registerLateralPhoto(body.lateralOutline(400), body.length(), photo, "side-b.png");
    FAIL() << "a mirrored outline was registered";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("side-b.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mirrored"), std::string::npos) << e.what();
  }
}

// A top outline: the registration recovers its similarity; a fish's top outline is symmetric,
// so the mirrored placement fits as well, and that is no error.
TEST(Registration, ATopOutlineIsRegisteredAndItsSymmetryIsNoError) {
  const auto& body = phototest::truthBody();
  const std::vector<Eigen::Vector2d> model = body.dorsalOutline(400);
  const auto photo = placed(body.dorsalOutline(1500), 0.99, -0.02, {120.0, 40.0});
  const photo::Registration r = photo::registerDorsalPhoto(model, body.length(), photo, "top.png");
  EXPECT_NEAR(r.scale, 0.99, 5e-4);
  EXPECT_LT(r.rmsMm, 0.01);
  EXPECT_LT(r.mirroredRmsMm, 0.05);  // nearly as good: the outline is its own mirror image
  double worst = 0.0;
  for (const auto& p : r.outlineBody)
    if (p.x() < body.length() - 3.0) worst = std::max(worst, phototest::distanceToPolygon(p, model));
  EXPECT_LT(worst, 0.2);
}

// A top outline that is not symmetric (the model bent sideways, and the photo of the same bent
// fish seen from below): the mirrored placement fits clearly better, an input error naming it.
TEST(Registration, ATopOutlineSeenFromBelowIsAnInputErrorWhenItCanBeTold) {
  const auto& body = phototest::truthBody();
  auto bent = [&](std::vector<Eigen::Vector2d> outline) {
    for (auto& p : outline)
      if (p.x() > 50.0) p.y() += 8.0 * std::pow((p.x() - 50.0) / (body.length() - 50.0), 3.0);
    return outline;
  };
  const std::vector<Eigen::Vector2d> model = bent(body.dorsalOutline(400));
  const auto photo = placed(bent(body.dorsalOutline(1500)), 1.0, 0.01, {120.0, 40.0}, true);
  try {
    photo::registerDorsalPhoto(model, body.length(), photo, "below.png");
    FAIL() << "a top outline seen from below was registered";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("below.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mirrored"), std::string::npos) << e.what();
  }
}
