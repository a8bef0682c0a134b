// `bodymodel report OUT [--quiet]`: makes OUT/report.html again from the files of the output
// folder OUT (bodymodel/exporters/report.hpp): the same bytes as the build wrote, as long as
// the folder's files are the build's. OUT must be a bodymodel output folder; report.html is
// replaced in one rename, so a failure leaves the old one.
#include <fmt/format.h>

#include <memory>
#include <string>

#include "bodymodel/exporters/report.hpp"
#include "commands.hpp"

namespace bodymodel::app {

void addReportCommand(CLI::App& app) {
  struct ReportArgs {
    std::string folder;
    bool quiet = false;
  };
  auto args = std::make_shared<ReportArgs>();
  auto* sub = app.add_subcommand("report", "write OUT/report.html again from the files of the output folder OUT");
  sub->add_option("OUT", args->folder, "an output folder of bodymodel build")->required();
  sub->add_flag("--quiet", args->quiet, "print nothing on success");
  sub->callback([args] {
    writeReport(args->folder);
    if (!args->quiet) fmt::print("wrote {}/report.html\n", args->folder);
  });
}

}  // namespace bodymodel::app
