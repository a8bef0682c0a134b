// report.html (bodymodel/exporters/report.hpp): written by every build, made again from the
// folder's files with the same bytes, self-contained, with the figures' element counts the
// build gives; the correction section from corrections.csv and correction.png; the errors.
// The browser test (tests/exporters/browser) opens the page in Chromium.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "../../exporters/src/sha256.hpp"
#include "bodymodel/error.hpp"
#include "bodymodel/exporters/outputs.hpp"
#include "bodymodel/exporters/report.hpp"
#include "bodymodel/pipeline.hpp"
#include "output_folder_support.hpp"

using namespace bodymodel;
namespace fs = std::filesystem;
using bodymodel::test::fileBytes;
using bodymodel::test::putFile;

namespace {

const fs::path kSample = fs::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/recipe.toml";

// The sample's output folder, written once for the suite.
const fs::path& sampleOutput() {
  static const fs::path out = [] {
    const fs::path dir = bodymodel::test::scratchPath("report", "sample");
    writeOutputs(build(recipeFromInputs({kSample})), dir);
    return dir;
  }();
  return out;
}

// The text of the element <svg id="`id`" ...>...</svg>, or "" when the page has none.
std::string svgOf(const std::string& html, const std::string& id) {
  const auto start = html.find("<svg id=\"" + id + "\"");
  if (start == std::string::npos) return "";
  return html.substr(start, html.find("</svg>", start) - start);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// The sample's folder goes when the tests are done.
struct RemoveSampleOutput : ::testing::Environment {
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(bodymodel::test::scratchPath("report", "sample"), ignored);
  }
};
const auto* const kCleanUp = ::testing::AddGlobalTestEnvironment(new RemoveSampleOutput);

nlohmann::json readJson(const fs::path& file) { return nlohmann::json::parse(fileBytes(file)); }

fs::path copyOfSample(const std::string& name) {
  const fs::path dir = bodymodel::test::scratchPath("report", name);
  fs::copy(sampleOutput(), dir);
  return dir;
}

}  // namespace

TEST(Report, EveryBuildWritesItAndTheManifestListsIt) {
  const std::string html = fileBytes(sampleOutput() / "report.html");
  ASSERT_FALSE(html.empty());
  EXPECT_LT(html.size(), 5u * 1024 * 1024);
  const nlohmann::json manifest = readJson(sampleOutput() / "manifest.json");
  ASSERT_TRUE(bodymodel::test::manifestOutput(manifest, "report.html"));
  EXPECT_EQ((*bodymodel::test::manifestOutput(manifest, "report.html"))["kind"], "report");
  // An earlier build's own file: the next build into the folder replaces it.
  const auto earlier = earlierBuildOutput(sampleOutput());
  ASSERT_TRUE(earlier);
  EXPECT_NE(std::find(earlier->begin(), earlier->end(), "report.html"), earlier->end());
}

TEST(Report, MadeAgainFromTheFolderItIsTheSameBytes) {
  EXPECT_EQ(reportHtml(sampleOutput()), fileBytes(sampleOutput() / "report.html"));
  const fs::path copy = copyOfSample("again");
  fs::remove(copy / "report.html");
  writeReport(copy);
  EXPECT_EQ(fileBytes(copy / "report.html"), fileBytes(sampleOutput() / "report.html"));
  for (const auto& e : fs::directory_iterator(copy))
    EXPECT_EQ(e.path().filename().string().find(".report"), std::string::npos) << e.path();  // nothing left beside it
  fs::remove_all(copy);
}

TEST(Report, NeedsNoNetworkAndNoOtherFile) {
  const std::string html = fileBytes(sampleOutput() / "report.html");
  // The only URL is the SVG namespace, which names and loads nothing.
  std::string rest = html;
  for (const std::string ns : {"http://www.w3.org/2000/svg"})
    for (auto at = rest.find(ns); at != std::string::npos; at = rest.find(ns)) rest.erase(at, ns.size());
  EXPECT_EQ(rest.find("http:"), std::string::npos);
  EXPECT_EQ(rest.find("https:"), std::string::npos);
  EXPECT_EQ(rest.find("<link"), std::string::npos);
  EXPECT_EQ(rest.find("@import"), std::string::npos);
  EXPECT_EQ(std::regex_search(rest, std::regex("(src|href)=\"(?!data:|#)")), false);
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);  // and the page forbids any other request
}

TEST(Report, FiguresHoldWhatTheBuildMade) {
  const std::string html = fileBytes(sampleOutput() / "report.html");
  const nlohmann::json curves = readJson(sampleOutput() / "curves.json");
  const nlohmann::json points = readJson(sampleOutput() / "points.json");
  ASSERT_EQ(points["curves"].size(), curves["curves"].size());
  std::size_t pointCount = 0;
  for (std::size_t i = 0; i < curves["curves"].size(); ++i) {
    EXPECT_EQ(points["curves"][i]["name"], curves["curves"][i]["name"]);
    EXPECT_EQ(points["curves"][i]["points"].size(), curves["curves"][i]["points"]);
    pointCount += points["curves"][i]["points"].size();
  }
  EXPECT_EQ(pointCount, 473u);  // every point of the session: the sample has no duplicate and no slip
  EXPECT_TRUE(points["removed_points"].empty());
  for (const char* view : {"side", "top", "front"})
    EXPECT_EQ(count(svgOf(html, std::string("fig-curves-") + view), "class=\"curve\""), curves["curves"].size()) << view;
  for (const char* view : {"side", "top"}) {
    EXPECT_EQ(count(svgOf(html, std::string("fig-low-") + view), "class=\"face\""), 90u) << view;
    EXPECT_EQ(count(svgOf(html, std::string("fig-high-") + view), "class=\"face\""), 1540u) << view;
    EXPECT_GT(count(svgOf(html, std::string("fig-print-") + view), "class=\"shaded\""), 1000u) << view;
    // A closed body seen from one side shows about half of its faces.
    const std::size_t fit = count(svgOf(html, std::string("fig-fit-") + view), "class=\"shaded\"");
    EXPECT_GT(fit, 1540u / 4) << view;
    EXPECT_LT(fit, 1540u) << view;
  }
  EXPECT_EQ(count(svgOf(html, "fig-pose-top"), "class=\"face pose-rest\""), 90u);
  EXPECT_EQ(count(svgOf(html, "fig-pose-top"), "class=\"face pose-lateral\""), 90u);
  EXPECT_EQ(count(svgOf(html, "fig-pose-side"), "class=\"face pose-dv\""), 90u);
  EXPECT_EQ(count(svgOf(html, "fig-colour-bar"), "<rect"), 20u);
  const nlohmann::json manifest = readJson(sampleOutput() / "manifest.json");
  for (const auto& w : manifest["quality"]["worst_points"]) EXPECT_NE(html.find(w["source"].get<std::string>()), std::string::npos);
  for (const auto& input : manifest["input_checksums"]) EXPECT_NE(html.find(input["sha256"].get<std::string>()), std::string::npos);
  EXPECT_NE(html.find(manifest["tool"].get<std::string>()), std::string::npos);
  EXPECT_NE(html.find("<canvas id=\"viewer\""), std::string::npos);
  // The sample has a lateral photo: the figure inlined and one table row per section.
  EXPECT_NE(html.find("<img id=\"fig-correction\" alt=\"correction\" src=\"data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(html.find("No reference photo given."), std::string::npos);
  const std::size_t table = html.find("<table id=\"corrections\">");
  ASSERT_NE(table, std::string::npos);
  const std::string rows = html.substr(table, html.find("</table>", table) - table);
  EXPECT_EQ(count(rows, "<tr>"), 1 + manifest["correction"]["stations"].size());
}

TEST(Report, TheManifestChecksumsAreTheInputsSha256) {
  EXPECT_EQ(detail::sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(detail::sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(detail::sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),  // 56 bytes: two last blocks
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(detail::sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  const nlohmann::json manifest = readJson(sampleOutput() / "manifest.json");
  ASSERT_EQ(manifest["input_checksums"].size(), 3u);  // the session, the recipe and its photo
  for (const auto& input : manifest["input_checksums"])
    EXPECT_EQ(input["sha256"], detail::sha256Hex(fileBytes(input["path"].get<std::string>()))) << input["path"];
}

TEST(Report, ShowsTheCorrectionFigureAndTableWhenTheFolderHasThem) {
  const fs::path dir = copyOfSample("correction");
  // A PNG's signature stands for the figure (the page embeds the bytes as they are), and a
  // table of two stations.
  putFile(dir / "correction.png", "\x89PNG\r\n\x1a\n");
  putFile(dir / "corrections.csv", "station_x_mm,height_scale,width_scale\n3.19,1.02,0.98\n6.20,1.01,\"0.97\"\n");
  const std::string html = reportHtml(dir);
  EXPECT_NE(html.find("<img id=\"fig-correction\" alt=\"correction\" src=\"data:image/png;base64,iVBORw0KGgo=\">"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>station_x_mm</th><th>height_scale</th><th>width_scale</th></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>6.20</td><td>1.01</td><td>0.97</td></tr>"), std::string::npos);
  EXPECT_EQ(html.find("No reference photo given."), std::string::npos);
  fs::remove_all(dir);
}

TEST(Report, RemovedPointsAreMarkedByFileAndLine) {
  // The sample with one point of section 8 moved 7 mm off it: a stylus slip.
  const fs::path dir = bodymodel::test::scratchPath("report", "slip");
  const fs::path sampleDir = kSample.parent_path();
  std::ifstream in(sampleDir / "session.txt");
  std::string text, line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 303) line = "-51.608\t-55.309\t228.790";  // was -55.608 -59.309 224.790
    text += line + "\n";
  }
  putFile(dir / "in/session.txt", text);
  putFile(dir / "in/recipe.toml", "[input]\nfiles = [\"session.txt\"]\n[outputs]\nlow = \"15x6\"\nhigh = \"70x22\"\n");
  writeOutputs(build(recipeFromInputs({dir / "in/recipe.toml"})), dir / "out");
  const nlohmann::json points = readJson(dir / "out/points.json");
  ASSERT_EQ(points["removed_points"].size(), 1u);
  const auto& removed = points["removed_points"][0];
  EXPECT_EQ(removed["at"], (dir / "in/session.txt").string() + ":303");
  EXPECT_EQ(removed["curve"], "section 8");
  EXPECT_NE(removed["why"].get<std::string>().find("stylus slip"), std::string::npos);
  const std::string html = fileBytes(dir / "out/report.html");
  for (const char* view : {"side", "top", "front"}) {
    const std::string fig = svgOf(html, std::string("fig-curves-") + view);
    EXPECT_EQ(count(fig, "class=\"removed\""), 1u) << view;
    EXPECT_NE(fig.find(">session.txt:303</text>"), std::string::npos) << view;
  }
  EXPECT_NE(html.find("<table id=\"removed-points\">"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Report, AFolderThatIsNoOutputIsAnInputErrorNamingIt) {
  const fs::path dir = bodymodel::test::scratchPath("report", "notoutput");
  putFile(dir / "notes.txt", "mine\n");
  try {
    writeReport(dir);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(e.where().file, dir.string());
    EXPECT_NE(e.message().find("not a bodymodel output folder"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  fs::remove_all(dir);
}

TEST(Report, AListedFileThatIsDamagedIsAnIoErrorNamingItAndTheOldReportStays) {
  const fs::path dir = copyOfSample("damaged");
  const std::string old = fileBytes(dir / "report.html");
  putFile(dir / "high-70x22.ply", fileBytes(dir / "high-70x22.ply").substr(0, 1000));
  try {
    writeReport(dir);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
    EXPECT_EQ(e.where().file, (dir / "high-70x22.ply").string());
  }
  EXPECT_EQ(fileBytes(dir / "report.html"), old);
  fs::remove_all(dir);
}

TEST(Report, AReportThatCannotBeReplacedIsAnIoErrorNamingIt) {
  const fs::path dir = copyOfSample("blocked");
  fs::remove(dir / "report.html");
  fs::create_directories(dir / "report.html/inside");  // a folder where the file goes: rename cannot replace it
  try {
    writeReport(dir);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
    EXPECT_EQ(e.where().file, (dir / "report.html").string());
  }
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().find(".report"), std::string::npos);
  fs::remove_all(dir);
}
