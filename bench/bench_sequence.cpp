// Speed of the DOF-sequence stage on 10,000 fields (2.8 min of video) keyed every 8 fields:
// reading the keys' CSV, the spline to every field, and the 5th-order zero-phase filter.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "bodymodel/tracking/butterworth.hpp"
#include "bodymodel/tracking/dense_sequence.hpp"
#include "bodymodel/tracking/dof_sequence.hpp"

namespace {

using namespace bodymodel::tracking;

constexpr int kFields = 10'000;
constexpr int kKeyStep = 8;

// Keys every 8 fields of a fish swimming along x with a wagging tail.
const std::string& keysCsv() {
  static const std::string text = [] {
    std::string csv = "field,x,y,z,yaw,pitch,roll,lateral,dv\n";
    char row[256];
    for (int f = 0; f < kFields; f += kKeyStep) {
      const double t = f / kDefaultFieldRateHz;
      std::snprintf(row, sizeof row, "%d,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%.4f,%.4f\n", f, 40.0 * t, 5.0 * std::sin(0.3 * t),
                    -20.0 + std::sin(0.1 * t), 10.0 * std::sin(0.5 * t), 2.0 * std::cos(0.4 * t), 0.5 * std::sin(t),
                    8.0 * std::sin(2 * 3.14159265 * 1.5 * t), 0.5 * std::cos(0.7 * t));
      csv += row;
    }
    return csv;
  }();
  return text;
}

const DofSequence& keys() {
  static const DofSequence sequence = [] {
    std::istringstream in(keysCsv());
    return readDofSequence(in, "bench.csv");
  }();
  return sequence;
}

void BM_ReadDofSequence(benchmark::State& state) {
  for (auto _ : state) {
    std::istringstream in(keysCsv());
    benchmark::DoNotOptimize(readDofSequence(in, "bench.csv"));
  }
  state.counters["keys"] = static_cast<double>(keys().fields.size());
}
BENCHMARK(BM_ReadDofSequence)->Unit(benchmark::kMillisecond);

void BM_DenseSequence(benchmark::State& state) {
  SequenceOptions options;
  options.filter = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(denseDofSequence(keys(), options));
  state.counters["fields"] = static_cast<double>(denseDofSequence(keys(), options).fields.size());
}
BENCHMARK(BM_DenseSequence)->Arg(0)->ArgName("filter")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseSequence)->Arg(1)->ArgName("filter")->Unit(benchmark::kMillisecond);

void BM_Sosfiltfilt(benchmark::State& state) {
  const SosMatrix sos = butterworthLowpass(5, 6.0, kDefaultFieldRateHz);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(kFields);
  for (auto _ : state) benchmark::DoNotOptimize(sosfiltfilt(sos, x));
}
BENCHMARK(BM_Sosfiltfilt)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
