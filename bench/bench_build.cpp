// The whole `bodymodel build` of the shipped sample, as a user runs it (program start,
// every stage, every file). Targets (issue 4): <= 2 s on a 2-core machine, peak memory
// <= 300 MB (the `peak_rss_mb` counter: the largest child process so far).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <string>

static void BM_BuildSample(benchmark::State& state) {
  const std::string out = (std::filesystem::temp_directory_path() / "bodymodel_bench_build").string();
  const std::string command = std::string(BODYMODEL_PROGRAM) + " build " BODYMODEL_SOURCE_DIR "/samples/albifrons/recipe.toml -o " +
                              out + " --quiet";
  for (auto _ : state) {
    if (std::system(command.c_str()) != 0) {
      state.SkipWithError("bodymodel build failed");
      break;
    }
  }
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  state.counters["peak_rss_mb"] = usage.ru_maxrss / 1024.0;
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_BuildSample)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

BENCHMARK_MAIN();
