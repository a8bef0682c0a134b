#include "bodymodel/exporters/report.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <future>
#include <iterator>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/outputs.hpp"
#include "bodymodel/parallel.hpp"
#include "bodymodel/text_file.hpp"
#include "bodymodel/tracking/tracking_json.hpp"
#include "report_sections.hpp"
#include "report_svg.hpp"
#include "written_file_check.hpp"

namespace bodymodel {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using detail::report::MeshFile;
using detail::report::ReportFolder;

std::optional<std::string> readIfPresent(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!in && !in.eof()) throwIoError(file.string(), "cannot be read for the report");
  return bytes;
}

json readJson(const fs::path& file) {
  const std::optional<std::string> text = readIfPresent(file);
  if (!text) throwIoError(file.string(), "is missing: the report is made from it");
  json doc = json::parse(*text, nullptr, false);
  if (doc.is_discarded()) throwIoError(file.string(), "is not valid JSON");
  return doc;
}

// The grid or print mesh file to draw: of the manifest's outputs of `kind` whose name starts
// with `prefix`, the first in a format that keeps quads (PLY, OFF, OBJ), else any.
MeshFile meshFile(const fs::path& folder, const json& manifest, std::string_view kind, std::string_view prefix) {
  std::string chosen;
  int rank = 99;
  for (const auto& o : manifest["outputs"]) {
    if (!o.is_object() || o.value("kind", "") != kind) continue;
    const std::string path = o.value("path", ""), format = o.value("format", "");
    if (path.rfind(prefix, 0) != 0 || fs::path(path).filename() != fs::path(path)) continue;
    static const std::vector<std::string> kPreferred = {"ply", "off", "obj", "stl", "3mf", "glb", "gltf", "stl-ascii"};
    const int r = static_cast<int>(std::find(kPreferred.begin(), kPreferred.end(), format) - kPreferred.begin());
    if (r < rank) rank = r, chosen = path;
  }
  if (chosen.empty()) return {};
  return {chosen, detail::readWrittenMesh(folder / chosen)};
}

ReportFolder readFolder(const fs::path& folder, std::launch launch) {
  if (!earlierBuildOutput(folder))
    throwInputError({folder.string(), 0, 0},
                    "is not a bodymodel output folder: it holds no manifest.json written by bodymodel build");
  ReportFolder f;
  f.manifest = readJson(folder / "manifest.json");
  // The print mesh, the largest file, is read beside the others.
  std::future<MeshFile> print = std::async(launch, [&] { return meshFile(folder, f.manifest, "print-mesh", "print"); });
  if (fs::exists(folder / "curves.json")) f.curves = readJson(folder / "curves.json");
  if (fs::exists(folder / "points.json")) f.points = readJson(folder / "points.json");
  f.low = meshFile(folder, f.manifest, "grid-mesh", "low-");
  f.high = meshFile(folder, f.manifest, "grid-mesh", "high-");
  f.print = print.get();
  if (fs::exists(folder / "tracking.json")) f.tracking = tracking::readTrackingJson(folder / "tracking.json");
  f.correctionsCsv = readIfPresent(folder / "corrections.csv");
  f.correctionPng = readIfPresent(folder / "correction.png");
  f.dorsalCorrectionsCsv = readIfPresent(folder / "corrections-dorsal.csv");
  f.dorsalCorrectionPng = readIfPresent(folder / "correction-dorsal.png");
  return f;
}

constexpr const char* kStyle = R"CSS(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 960px; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; border-bottom: 1px solid #ccc; margin-top: 2em; }
figure { margin: 1em 0; } figcaption { font-size: 0.85em; color: #555; }
svg.figure { background: #fafafa; border: 1px solid #ddd; display: block; }
table { border-collapse: collapse; font-size: 0.85em; margin: 0.5em 0; }
td, th { border: 1px solid #ddd; padding: 2px 6px; text-align: left; }
table.pairs td:first-child { color: #555; }
canvas#viewer { border: 1px solid #ddd; cursor: grab; width: 900px; height: 420px; }
.missing { color: #a00; } nav a { margin-right: 0.8em; font-size: 0.9em; }
img#fig-correction, img#fig-correction-dorsal { max-width: 100%; border: 1px solid #ddd; }
)CSS";

}  // namespace

std::string reportHtml(const fs::path& folder, int threads) {
  const std::launch launch = resolveThreads(threads) > 1 ? std::launch::async : std::launch::deferred;
  const ReportFolder f = readFolder(folder, launch);
  namespace r = detail::report;
  const double scale = r::figureScale(f);
  const std::string specimen = f.manifest.value("specimen", "");
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  // No request may leave the page: nothing but inline styles, scripts and data: images.
  html += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
          "script-src 'unsafe-inline'; img-src data:\">\n";
  html += fmt::format("<title>bodymodel report: {}</title>\n<style>{}</style>\n</head>\n<body>\n", r::escaped(specimen), kStyle);
  html += fmt::format("<h1>{}</h1>\n", r::escaped(specimen));
  html += "<nav><a href=\"#summary\">summary</a><a href=\"#view-3d\">3-D view</a><a href=\"#curves\">curves</a>"
          "<a href=\"#meshes\">meshes</a><a href=\"#print\">print mesh</a><a href=\"#fit\">fit</a>"
          "<a href=\"#correction\">correction</a><a href=\"#poses\">poses</a><a href=\"#quality\">quality</a>"
          "<a href=\"#warnings\">warnings</a><a href=\"#timings\">timings</a><a href=\"#inputs\">inputs</a></nav>\n";
  // The print mesh's section (its shaded figure: the longest to draw) is drawn beside the rest.
  std::future<std::string> print = std::async(launch, [&] { return r::printSection(f, scale); });
  html += r::summarySection(f);
  html += r::viewerSection(f);
  html += r::curvesSection(f, scale);
  html += r::meshesSection(f, scale);
  const std::string fit = r::fitSection(f, scale);
  html += print.get();
  html += fit;
  html += r::correctionSection(f);
  html += r::posesSection(f, scale);
  html += r::qualitySection(f);
  html += r::warningsSection(f);
  html += r::timingsSection(f);
  html += r::inputsSection(f);
  html += "<p>Units: mm. Frame: " + r::escaped(f.manifest.value("frame", "")) + ".</p>\n</body>\n</html>\n";
  return html;
}

void writeReport(const fs::path& folder) {
  const std::string html = reportHtml(folder);
  const fs::path target = folder / "report.html";
  const fs::path temporary = folder / fmt::format(".report.html.partial-{}", ::getpid());
  try {
    writeTextFile(temporary, html);
    detail::checkWrittenText(temporary, html);
    const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
      const std::string reason = std::strerror(errno);
      if (fd >= 0) ::close(fd);
      throwIoError(target.string(), "cannot be written: " + reason);
    }
    ::close(fd);
    std::error_code ec;
    fs::rename(temporary, target, ec);
    if (ec) throwIoError(target.string(), "cannot be replaced: " + ec.message());
  } catch (const Error& e) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    if (e.kind() == ErrorKind::Io && e.where().file == temporary.string()) throwIoError(target.string(), e.message());
    throw;
  }
}

}  // namespace bodymodel
