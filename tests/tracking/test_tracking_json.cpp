// tracking.json: what a build writes reads back as the same model; bad files name where.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "bodymodel/error.hpp"
#include "bodymodel/tracking/tracking_json.hpp"
#include "tracking/sample_model.hpp"

namespace bodymodel::tracking {
namespace {

using sample::lowModel;

std::string errorOf(const std::string& text) {
  std::istringstream in(text);
  try {
    readTrackingJson(in, "t.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    return e.what();
  }
  return "no error";
}

TEST(TrackingJson, RoundTripGivesTheSameModelAndTheSamePoses) {
  const TrackingModel& m = lowModel();
  const std::string text = trackingJson(m, "fish");
  std::istringstream in(text);
  const TrackingModel back = readTrackingJson(in, "tracking.json");
  EXPECT_EQ(back.rest.vertices, m.rest.vertices);
  EXPECT_EQ(back.rest.faces, m.rest.faces);
  EXPECT_EQ(back.midline, m.midline);
  EXPECT_EQ(back.lengthMm, m.lengthMm);
  EXPECT_EQ(back.rigidLengthMm, m.rigidLengthMm);
  EXPECT_EQ(back.grid.stations, 15);
  EXPECT_EQ(back.grid.around, 6);
  Dof d;
  d.lateralMm = 12;
  d.yawDeg = 33;
  EXPECT_EQ(poseVertices(back, d), poseVertices(m, d));
  EXPECT_EQ(trackingJson(back, "fish"), text);
}

TEST(TrackingJson, DocumentsTheDofsInColumnOrderWithUnits) {
  const auto doc = nlohmann::json::parse(trackingJson(lowModel(), "fish"));
  ASSERT_EQ(doc["dof"].size(), 8u);
  for (int i = 0; i < kDofCount; ++i) EXPECT_EQ(doc["dof"][i]["name"], std::string(dofNames()[static_cast<std::size_t>(i)]));
  EXPECT_EQ(doc["dof"][3]["unit"], "degree");
  EXPECT_EQ(doc["dof"][6]["unit"], "mm");
  EXPECT_EQ(doc["rings"].size(), 16u);
  EXPECT_EQ(doc["rings"][1]["nodes"].size(), 6u);
  EXPECT_DOUBLE_EQ(doc["rings"][1]["station_x_mm"].get<double>(), doc["midline"][1][0].get<double>());
  EXPECT_EQ(doc["order"].size(), 4u);
}

TEST(TrackingJson, BadFilesAreInputErrorsThatSayWhere) {
  EXPECT_NE(errorOf("{\n  \"format\": \"bodymodel-tracking\",\n  \"version\": 1,\n  oops\n}").find("t.json:4:3"), std::string::npos)
      << errorOf("{\n  \"format\": \"bodymodel-tracking\",\n  \"version\": 1,\n  oops\n}");
  EXPECT_NE(errorOf("[1, 2]").find("not a tracking.json"), std::string::npos);
  EXPECT_NE(errorOf("{\"format\": \"bodymodel-tracking\", \"version\": 7}").find("version 7"), std::string::npos);
  auto doc = nlohmann::json::parse(trackingJson(lowModel(), "fish"));
  doc.erase("midline");
  EXPECT_NE(errorOf(doc.dump()).find("no 'midline'"), std::string::npos);
  doc = nlohmann::json::parse(trackingJson(lowModel(), "fish"));
  doc["faces"][3][1] = 999;
  EXPECT_NE(errorOf(doc.dump()).find("face 3"), std::string::npos);
  doc = nlohmann::json::parse(trackingJson(lowModel(), "fish"));
  doc["grid"] = {16, 6};
  EXPECT_NE(errorOf(doc.dump()).find("16x6 grid mesh"), std::string::npos) << errorOf(doc.dump());
  doc = nlohmann::json::parse(trackingJson(lowModel(), "fish"));
  doc["rings"][2]["nodes"][0] = 0;
  EXPECT_NE(errorOf(doc.dump()).find("ring 2"), std::string::npos);
  doc = nlohmann::json::parse(trackingJson(lowModel(), "fish"));
  doc["vertices"][5] = {1, "a", 3};
  EXPECT_NE(errorOf(doc.dump()).find("vertex 5"), std::string::npos);
  EXPECT_NE(errorOf("").find("t.json:1:1"), std::string::npos) << errorOf("");
}

}  // namespace
}  // namespace bodymodel::tracking
