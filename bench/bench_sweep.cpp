// The sweep on the shipped sample (samples/albifrons): curve model, and the sweep alone.
// Target (issue 3): the sweep in <= 100 ms.
#include <benchmark/benchmark.h>

#include "bodymodel/curve_model.hpp"
#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/sweep.hpp"

using namespace bodymodel;

namespace {
const DigitizedSession& sample() {
  static const DigitizedSession s = readDigitizerFile(BODYMODEL_SOURCE_DIR "/samples/albifrons/session.txt");
  return s;
}
}  // namespace

static void BM_CurveModel(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(buildCurveSet(sample()));
}
BENCHMARK(BM_CurveModel)->Unit(benchmark::kMillisecond);

static void BM_Sweep(benchmark::State& state) {
  const CurveSet curves = buildCurveSet(sample());
  BodySurface body;
  for (auto _ : state) {
    body = sweepSurface(curves);
    benchmark::DoNotOptimize(body);
  }
  state.counters["poles_around"] = body.controlPointsAround;
  state.counters["poles_along"] = body.controlPointsAlong;
  state.counters["raw_rms_mm"] = body.raw.rmsMm;
}
BENCHMARK(BM_Sweep)->Unit(benchmark::kMillisecond);

static void BM_DeviationReport(benchmark::State& state) {
  const CurveSet curves = buildCurveSet(sample());
  const BodySurface body = sweepSurface(curves);
  for (auto _ : state) benchmark::DoNotOptimize(measureDeviation(*body.surface, curves));
}
BENCHMARK(BM_DeviationReport)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
