// The photo stages on the shipped sample's photo (samples/albifrons/photo-lateral.png,
// 2260 × 660): reading, grid calibration, silhouette.
#include <benchmark/benchmark.h>

#include "bodymodel/photo/grid_calibration.hpp"
#include "bodymodel/photo/read_photo.hpp"
#include "bodymodel/photo/silhouette.hpp"

using namespace bodymodel;

namespace {
const char* const kPhoto = BODYMODEL_SOURCE_DIR "/samples/albifrons/photo-lateral.png";

const photo::Image& sample() {
  static const photo::Image image = photo::readPhoto(kPhoto);
  return image;
}
}  // namespace

static void BM_ReadPhoto(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(photo::readPhoto(kPhoto));
}
BENCHMARK(BM_ReadPhoto)->Unit(benchmark::kMillisecond);

static void BM_CalibrateGrid(benchmark::State& state) {
  photo::GridCalibration c;
  for (auto _ : state) {
    c = photo::calibrateGrid(sample());
    benchmark::DoNotOptimize(c);
  }
  state.counters["rms_px"] = c.rmsPx;
  state.counters["intersections"] = c.intersectionsUsed;
}
BENCHMARK(BM_CalibrateGrid)->Unit(benchmark::kMillisecond);

static void BM_Silhouette(benchmark::State& state) {
  const photo::GridCalibration c = photo::calibrateGrid(sample());
  photo::Silhouette s;
  for (auto _ : state) {
    s = photo::findSilhouette(sample(), c);
    benchmark::DoNotOptimize(s);
  }
  state.counters["outline_points"] = static_cast<double>(s.outlinePx.size());
}
BENCHMARK(BM_Silhouette)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
