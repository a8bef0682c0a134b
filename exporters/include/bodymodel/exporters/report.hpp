#pragma once
// report.html: one self-contained page that shows what a build made (docs/report.md). It is
// made from the files of an output folder only (manifest.json, curves.json, points.json, the grid
// and print mesh files, tracking.json, and corrections.csv and correction.png when the build has them),
// so `bodymodel report DIR` makes the same bytes as the build wrote. No network: the style,
// the figures (SVG) and the 3-D view (a small WebGL script) are all inside the page.
#include <filesystem>
#include <string>

namespace bodymodel {

// The text of report.html for the output folder `folder`. Throws an Input error naming the
// folder when it holds no bodymodel manifest.json, an Io error naming the file when a file the
// manifest lists cannot be read or is not what bodymodel writes.
// threads: 0 every core the machine has; 1 none beside the caller's (the same text either way).
std::string reportHtml(const std::filesystem::path& folder, int threads = 0);

// Writes `folder`/report.html again from the folder's files: written beside it and renamed over
// it, so a failure leaves the old report. Errors as reportHtml, and an Io error naming
// report.html when it cannot be written.
void writeReport(const std::filesystem::path& folder);

}  // namespace bodymodel
