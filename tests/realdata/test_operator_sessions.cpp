// Property tests: many operators digitize the same body (simulate/operator_session.hpp), and
// every session must build a valid print mesh within the fidelity floor of its body, or fail
// with an input error that names a file and line. Bodies: the simulated species (always), the
// real archerfish and bodies made from X-ray outlines of real fish (real-fish data kept outside
// the repository; skipped when it is absent).
//
// BODYMODEL_PROPERTY_SESSIONS sets the sessions per body (default 10; the CTest label
// `property` runs 50), BODYMODEL_PROPERTY_FIRST_SEED the first seed (default 1: seeds 1..N).
// BODYMODEL_PROPERTY_KEEP=1 keeps the session folders (their paths are
// printed) to look at a failure with `bodymodel check`; BODYMODEL_PROPERTY_VERBOSE=1 prints every
// built session's figures and where its worst point is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>

#include "bodymodel/exporters/session_writer.hpp"
#include "bodymodel/importers/mesh_reader.hpp"
#include "bodymodel/pipeline.hpp"
#include "bodymodel/simulate/operator_session.hpp"
#include "bodymodel/simulate/parametric_body.hpp"
#include "bodymodel/simulate/truth_bodies.hpp"
#include "realdata/fidelity.hpp"

using namespace bodymodel;
namespace fs = std::filesystem;

namespace {

const fs::path kRealData = fs::path(BODYMODEL_SHARED_DIR) / "realdata";

struct TruthBody {
  std::string name;
  Mesh mesh;            // body frame, mm
  double rmsFloorMm;    // fidelity floors of the print mesh against the truth
  double hausdorffFloorMm;
  OperatorStyle style = {};
};

int sessionsPerBody() {
  const char* text = std::getenv("BODYMODEL_PROPERTY_SESSIONS");
  const int n = text ? std::atoi(text) : 0;
  return n > 0 ? n : 10;
}

// The first seed (default 1), to look at one session again without running those before it.
int firstSeed() {
  const char* text = std::getenv("BODYMODEL_PROPERTY_FIRST_SEED");
  const int n = text ? std::atoi(text) : 0;
  return n > 0 ? n : 1;
}

// The archerfish file has the body along +z (head at -z), dorsal +y and the width along x.
Mesh archerfishBodyFrame(Mesh mesh) {
  Point3 lo = mesh.vertices[0], hi = lo;
  for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  for (auto& v : mesh.vertices) v = Point3(v.z() - lo.z(), v.x() - 0.5 * (lo.x() + hi.x()), v.y() - 0.5 * (lo.y() + hi.y()));
  return mesh;
}

std::optional<TruthBody> truthBody(const std::string& name) {
  if (name == "albifrons") return TruthBody{name, ParametricBody(albifronsParameters()).mesh(400, 128), 0.2, 1.0};
  if (name == "eel") return TruthBody{name, ParametricBody(eelParameters()).mesh(500, 128), 0.2, 1.0};
  if (name == "stout") return TruthBody{name, ParametricBody(stoutParameters()).mesh(300, 128), 0.2, 1.0};
  if (name == "archerfish") {
    const fs::path file = kRealData / "archerfish_finless.stl";
    if (!fs::exists(file)) return std::nullopt;
    return TruthBody{name, archerfishBodyFrame(readMesh(file)), 0.3, 1.5};
  }
  const fs::path file = kRealData / "krm_fish_outlines.toml";
  if (!fs::exists(file)) return std::nullopt;
  for (const auto& outline : readKrmOutlines(file))
    if (outline.name == name) {
      // Sections spread over the whole body, the last one at the caudal peduncle: behind the
      // last section the sweep can only carry that section's shape, scaled with the rails, to
      // the tail, and these tails are wide and flat (the outlines end at the caudal fin).
      OperatorStyle style;
      style.firstStationMax = 0.05;
      style.lastStationMin = 0.93;
      style.lastStationMax = 0.98;
      return TruthBody{name, outlineBodyMesh(outline), 0.001 * outline.lengthMm, 0.005 * outline.lengthMm, style};
    }
  return std::nullopt;
}

// A session written as its operator's files: session.txt (MicroScribe text) and recipe.toml.
fs::path writeSession(const OperatorSession& s, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  writeMicroScribeText(s.session, dir / "session.txt", {s.units == "in" ? 4 : 3, true, false});
  std::ofstream(dir / "recipe.toml") << "[input]\nfiles = [\"session.txt\"]\nunits = \"" << s.units << "\"\n";
  return dir / "recipe.toml";
}

Mesh toModelFrame(Mesh truth, const OperatorSession& s, const BodyModel& model) {
  const Eigen::Isometry3d map = model.curves.digitizerToBody * s.bodyToDigitizer;
  for (auto& v : truth.vertices) v = map * v;
  return truth;
}

// RMS of the built mesh's vertices to the truth in each tenth of the body length, for a look at
// where a session misses.
std::string rmsByTenths(const Mesh& built, const Mesh& truth) {
  const test_support::MeshDistance distance(truth);
  double lo = built.vertices[0].x(), hi = lo;
  for (const auto& v : built.vertices) lo = std::min(lo, v.x()), hi = std::max(hi, v.x());
  std::vector<double> sum(10, 0.0), count(10, 0.0);
  for (const auto& v : built.vertices) {
    const int bin = std::clamp(static_cast<int>(10.0 * (v.x() - lo) / (hi - lo)), 0, 9);
    const double d = distance(v);
    sum[bin] += d * d, count[bin] += 1;
  }
  std::string out = "; RMS by tenths:";
  for (int b = 0; b < 10; ++b) out += " " + std::to_string(std::sqrt(sum[b] / std::max(1.0, count[b]))).substr(0, 5);
  return out;
}

class OperatorSessions : public ::testing::TestWithParam<std::string> {};

TEST_P(OperatorSessions, EveryOperatorBuildsWithinTheFloorOrGetsAnInputError) {
  const auto body = truthBody(GetParam());
  if (!body) GTEST_SKIP() << kRealData << " is absent";
  const int sessions = sessionsPerBody();
  const fs::path root = fs::temp_directory_path() / ("bodymodel-operators-" + body->name + "-" + std::to_string(::getpid()));
  int built = 0, inputErrors = 0;
  double worstRms = 0.0, worstHausdorff = 0.0, length = 0.0, worstBulge = 0.0;
  std::string worstRmsSession, worstHausdorffSession;
  for (int seed = firstSeed(); seed < firstSeed() + sessions; ++seed) {
    const OperatorSession s = digitizeLikeAnOperator(body->mesh, static_cast<std::uint64_t>(seed), body->style);
    const fs::path recipe = writeSession(s, root / std::to_string(seed));
    length = s.bodyLengthMm;
    try {
      BuildOptions options;
      options.threads = 1;
      const BodyModel model = build(recipeFromInputs({recipe}), options);
      ASSERT_TRUE(model.print.validation.closed && model.print.validation.orientedOutward && !model.print.validation.selfIntersecting)
          << s.summary;
      worstBulge = std::max(worstBulge, model.surface.beyondRailsMm);  // reported, not yet held to the tolerance
      for (const auto& w : model.warnings)  // no point of these sessions slipped: a removal is a lost keel
        EXPECT_EQ(w.message.find("stylus slip"), std::string::npos) << body->name << " " << s.summary << ": " << w.str();
      const test_support::Fidelity f = test_support::fidelity(toModelFrame(body->mesh, s, model), model.print.mesh.mesh);
      EXPECT_LE(f.rmsMm, body->rmsFloorMm) << body->name << " " << s.summary;
      EXPECT_LE(f.hausdorffMm, body->hausdorffFloorMm) << body->name << " " << s.summary << "; worst at x = " << f.worstAt.x()
                                                        << " mm, y = " << f.worstAt.y() << ", z = " << f.worstAt.z();
      if (std::getenv("BODYMODEL_PROPERTY_VERBOSE"))
        std::printf("%s %s: RMS %.3f mm, Hausdorff %.3f mm at (%.2f, %.2f, %.2f)%s\n", body->name.c_str(), s.summary.c_str(), f.rmsMm,
                    f.hausdorffMm, f.worstAt.x(), f.worstAt.y(), f.worstAt.z(), rmsByTenths(model.print.mesh.mesh, toModelFrame(body->mesh, s, model)).c_str());
      if (f.rmsMm > worstRms) worstRms = f.rmsMm, worstRmsSession = s.summary;
      if (f.hausdorffMm > worstHausdorff) worstHausdorff = f.hausdorffMm, worstHausdorffSession = s.summary;
      ++built;
    } catch (const Error& e) {
      // An input the user can fix is acceptable, when it says where; anything else is a failure.
      const bool located = !e.where().file.empty() && e.where().line > 0;
      EXPECT_TRUE((e.kind() == ErrorKind::Input || e.kind() == ErrorKind::Geometry) && located)
          << body->name << " " << s.summary << ": " << toString(e.kind()) << " error: " << e.what();
      ++inputErrors;
      std::printf("%s %s: %s\n", body->name.c_str(), s.summary.c_str(), e.what());
    }
  }
  if (std::getenv("BODYMODEL_PROPERTY_KEEP")) std::printf("sessions kept in %s\n", root.c_str());
  else fs::remove_all(root);
  std::printf("%s (%.1f mm): %d sessions, %d built, %d input errors; worst RMS %.3f mm (%s), worst Hausdorff %.3f mm (%s); "
              "the surface reaches up to %.3f mm past the rails\n",
              body->name.c_str(), length, sessions, built, inputErrors, worstRms, worstRmsSession.c_str(), worstHausdorff,
              worstHausdorffSession.c_str(), worstBulge);
  RecordProperty("built", built);
  RecordProperty("worst_rms_um", static_cast<int>(worstRms * 1000));
  RecordProperty("worst_hausdorff_um", static_cast<int>(worstHausdorff * 1000));
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

// Bodies here build within their floor in all 50 sessions (`BODYMODEL_PROPERTY_SESSIONS=50`),
// or end in an input error at a file:line. The archerfish: 48 build, all within the floor
// (worst 0.297 mm RMS, 1.422 mm Hausdorff), and 2 end in a section error: a section 1.7 mm off
// the ventral rail, and one whose fairing folds back by 0.08 mm at its ventral keel (steps back
// up to the surface tolerance are straightened: docs/sweep.md). AtlanticMackerel_19.52cm (a second, smaller mackerel):
// at worst 0.089 % RMS and 0.459 % Hausdorff of its length. Of the 26 outlines,
// AtlanticMackerel_backbone_* and SkipjackTuna_backbone_41.18cm repeat another entry's body
// outline value for value, and the *_backboneSkull_* entries are the same fish with a slightly
// different outline: no bodies of their own (AtlanticMackerel_backboneSkull_26.94cm passes 50
// sessions too).
INSTANTIATE_TEST_SUITE_P(Bodies, OperatorSessions,
                         ::testing::Values("albifrons", "eel", "stout", "archerfish", "Sardine", "Cod", "AtlanticMackerel_26.94cm",
                                           "AtlanticMackerel_19.52cm"),
                         testName);

// Bodies that do not yet build within their floor in every session (disabled in the default
// suite; the `property` label runs them). Figures at 50 sessions (BODYMODEL_PROPERTY_SESSIONS=50),
// with the tail's width following the last sections (docs/sweep.md), as within / built, worst
// RMS and Hausdorff in % of the length:
// - WhiteCatfish_185 46/50 (0.126 %, 0.528 %), StripedBass_205 41/50 (0.137 %, 0.643 %),
//   LargemouthBass_620 43/50 (0.156 %, 0.674 %); not instantiated here, LargemouthBass_627 44/50
//   (0.164 %, 0.718 %), StripedBass_628 45/50 (0.123 %, 0.547 %), Sandfish_175_Male 38/50
//   (0.178 %, 0.865 %); SkipjackTuna_41.18cm 41/50 (0.255 %, 1.447 %) before the rule.
// - Every miss but the sandfish's is a session of 8-11 sections over the whole body, between two
//   sections where the width-to-height ratio changes fast: the basses' caudal peduncle (at 85-92 %
//   of the length the ratio falls from 0.6 to 0.4 between sections 30 mm apart, and the blend,
//   without overshoot, runs under it), the catfish's flat head (6-7 %). The sandfish misses at
//   its snout (1-5 %) with any number of sections, the tuna where its caudal keels widen while
//   its height drops (85-93 %).
// The _Lateral and _Broadside entries (width and height swapped: wider than tall) are no fish
// shape and miss too.
INSTANTIATE_TEST_SUITE_P(DISABLED_NotYetWithinTheFloor, OperatorSessions,
                         ::testing::Values("WhiteCatfish_185", "StripedBass_205", "SkipjackTuna_41.18cm", "LargemouthBass_620"), testName);

}  // namespace
