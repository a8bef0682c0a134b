// Speed of the digitizer readers on a 1,000,000-point session held in memory: 2 rails and
// 13 sections (15 labelled curves), as MicroScribe text, CSV and OBJ polylines.
// Target: readMicroScribeText well under 1 s for the whole session.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "bodymodel/importers/digitizer.hpp"

namespace {

constexpr int kCurves = 15;
constexpr int kPointsPerCurve = 1'000'000 / kCurves + 1;  // 66,667 x 15 >= 1,000,000

std::string curveName(int c) {
  if (c == 0) return "dorsal rail";
  if (c == 1) return "ventral rail";
  return "section " + std::to_string(c - 1);
}

// Point i of curve c: rails along x, sections as ellipses, coordinates like a 190 mm fish.
void pointOf(int c, int i, double& x, double& y, double& z) {
  const double t = static_cast<double>(i) / kPointsPerCurve;
  if (c < 2) {
    x = 190.0 * t;
    y = 0.0;
    z = (c == 0 ? 1.0 : -1.0) * 20.0 * std::sin(3.14159265 * t);
  } else {
    const double a = 6.2831853 * t;
    x = 10.0 + 12.0 * (c - 2);
    y = 8.0 * std::sin(a);
    z = 18.0 * std::cos(a);
  }
}

const std::string& microScribeText() {
  static const std::string text = [] {
    std::string out;
    out.reserve(40u * kCurves * kPointsPerCurve);
    char line[96];
    out += "# MicroScribe session, mm\n";
    for (int c = 0; c < kCurves; ++c) {
      out += "# " + curveName(c) + "\n";
      for (int i = 0; i < kPointsPerCurve; ++i) {
        double x, y, z;
        pointOf(c, i, x, y, z);
        out.append(line, static_cast<std::size_t>(std::snprintf(line, sizeof line, "%.4f, %.4f, %.4f\n", x, y, z)));
      }
      out += "\n";
    }
    return out;
  }();
  return text;
}

const std::string& curveCsv() {
  static const std::string text = [] {
    std::string out = "curve,x,y,z\n";
    out.reserve(50u * kCurves * kPointsPerCurve);
    char line[128];
    for (int c = 0; c < kCurves; ++c) {
      const std::string name = curveName(c);
      for (int i = 0; i < kPointsPerCurve; ++i) {
        double x, y, z;
        pointOf(c, i, x, y, z);
        out.append(line, static_cast<std::size_t>(
                             std::snprintf(line, sizeof line, "%s,%.4f,%.4f,%.4f\n", name.c_str(), x, y, z)));
      }
    }
    return out;
  }();
  return text;
}

const std::string& objPolylines() {
  static const std::string text = [] {
    std::string out;
    out.reserve(50u * kCurves * kPointsPerCurve);
    char line[96];
    long long next = 1;
    for (int c = 0; c < kCurves; ++c) {
      out += "o " + curveName(c) + "\n";
      for (int i = 0; i < kPointsPerCurve; ++i) {
        double x, y, z;
        pointOf(c, i, x, y, z);
        out.append(line, static_cast<std::size_t>(std::snprintf(line, sizeof line, "v %.4f %.4f %.4f\n", x, y, z)));
      }
      out += "l";
      for (int i = 0; i < kPointsPerCurve; ++i) out += " " + std::to_string(next + i);
      out += "\n";
      next += kPointsPerCurve;
    }
    return out;
  }();
  return text;
}

template <auto Reader>
void readSession(benchmark::State& state, const std::string& text, const char* name) {
  std::size_t points = 0;
  for (auto _ : state) {
    std::istringstream in(text);
    const bodymodel::DigitizedSession session = Reader(in, name, bodymodel::ImportOptions{});
    points = 0;
    for (const auto& curve : session.curves) points += curve.points.size();
    benchmark::DoNotOptimize(points);
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points));
}

void BM_ReadMicroScribeText(benchmark::State& state) {
  readSession<&bodymodel::readMicroScribeText>(state, microScribeText(), "session.txt");
}
void BM_ReadCurveCsv(benchmark::State& state) { readSession<&bodymodel::readCurveCsv>(state, curveCsv(), "session.csv"); }
void BM_ReadObjPolylines(benchmark::State& state) {
  readSession<&bodymodel::readObjPolylines>(state, objPolylines(), "session.obj");
}

BENCHMARK(BM_ReadMicroScribeText)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ReadCurveCsv)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ReadObjPolylines)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
