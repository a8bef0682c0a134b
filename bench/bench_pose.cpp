// Posing 10,000 video fields of the sample's tracking meshes with bodymodel::tracking::poseFields.
// Targets: the 90-face low mesh in ≤ 10 ms, the 1540-face high mesh in ≤ 100 ms, one thread.
//   build/bench/bench_pose
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "bodymodel/pipeline.hpp"
#include "bodymodel/tracking/model_from_build.hpp"
#include "bodymodel/tracking/pose.hpp"

namespace {

using namespace bodymodel;

const BodyModel& sample() {
  static const BodyModel m = build(recipeFromInputs({std::filesystem::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/recipe.toml"}));
  return m;
}

// 10,000 fields of a swimming fish: every DOF moving, bends up to a quarter of the body length.
tracking::DofMatrix fields(double lengthMm) {
  constexpr int kFields = 10000;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> position(-200, 200), angle(-180, 180), tilt(-30, 30), bend(-0.25, 0.25);
  tracking::DofMatrix dof(kFields, tracking::kDofCount);
  for (int f = 0; f < kFields; ++f)
    dof.row(f) << position(rng), position(rng), position(rng), angle(rng), tilt(rng), tilt(rng), bend(rng) * lengthMm,
        bend(rng) * lengthMm;
  return dof;
}

void posing(benchmark::State& state, bool high) {
  const tracking::TrackingModel model = tracking::makeTrackingModel(sample(), high ? sample().high : sample().low);
  const tracking::DofMatrix dof = fields(model.lengthMm);
  std::vector<double> out(static_cast<std::size_t>(dof.rows()) * 3 * model.nodeCount());
  tracking::poseFields(model, dof, {}, out);  // the bend table and the output's pages, outside the timing
  for (auto _ : state) {
    tracking::poseFields(model, dof, {}, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["fields"] = static_cast<double>(dof.rows());
  state.counters["nodes"] = static_cast<double>(model.nodeCount());
}

void BM_Pose10000FieldsLow90Faces(benchmark::State& state) { posing(state, false); }
void BM_Pose10000FieldsHigh1540Faces(benchmark::State& state) { posing(state, true); }

}  // namespace

BENCHMARK(BM_Pose10000FieldsLow90Faces)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Pose10000FieldsHigh1540Faces)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
