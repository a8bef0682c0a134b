// report.html of the shipped sample, made from its output folder (bodymodel/exporters/
// report.hpp). Targets: under 200 ms to make and write, under 5 MB (the `report_mb` counter).
// The sample is built once into a temporary folder first (not timed):
//   build/bench/bench_report
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "bodymodel/exporters/outputs.hpp"
#include "bodymodel/exporters/report.hpp"
#include "bodymodel/pipeline.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& sampleOutput() {
  static const fs::path folder = [] {
    const fs::path dir = fs::temp_directory_path() / ("bodymodel-bench-report-" + std::to_string(::getpid()));
    const bodymodel::BodyModel model =
        bodymodel::build(bodymodel::recipeFromInputs({BODYMODEL_SOURCE_DIR "/samples/albifrons/recipe.toml"}));
    bodymodel::writeOutputs(model, dir);
    return dir;
  }();
  return folder;
}

// Making the page: reading the folder's files, every figure, the 3-D view's data.
void BM_ReportHtml(benchmark::State& state) {
  const fs::path& folder = sampleOutput();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string html = bodymodel::reportHtml(folder);
    bytes = html.size();
    benchmark::DoNotOptimize(html.data());
  }
  state.counters["report_mb"] = static_cast<double>(bytes) / (1024.0 * 1024.0);
}
BENCHMARK(BM_ReportHtml)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// What `bodymodel report OUT` does: the page, written beside report.html, checked, synced, renamed.
void BM_WriteReport(benchmark::State& state) {
  const fs::path& folder = sampleOutput();
  for (auto _ : state) bodymodel::writeReport(folder);
}
BENCHMARK(BM_WriteReport)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ignored;
  fs::remove_all(sampleOutput(), ignored);
  return 0;
}
