#include "bodymodel/exporters/pose_sequence_writers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/text_file.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
static_assert(std::endian::native == std::endian::little, "NPY and glTF buffers are written little-endian");

template <typename T>
void append(std::string& bytes, const T* values, std::size_t count) {
  bytes.append(reinterpret_cast<const char*>(values), count * sizeof(T));
}

std::string dofCsv(const std::vector<double>& fields, const Eigen::Ref<const tracking::DofMatrix>& dof) {
  std::string out = "field";
  for (std::string_view name : tracking::dofNames()) out += fmt::format(",{}", name);
  out += "\n";
  for (Eigen::Index f = 0; f < dof.rows(); ++f) {
    out += fmt::format("{}", fields[static_cast<std::size_t>(f)]);
    for (int c = 0; c < tracking::kDofCount; ++c) out += fmt::format(",{}", dof(f, c));
    out += "\n";
  }
  return out;
}

// Morph targets of the chosen fields against the rest mesh, their weights animated one field
// at a time (STEP), float32 as glTF wants.
void writeMotionGltf(const tracking::TrackingModel& model, const std::vector<double>& fields, const std::vector<double>& posed,
                     const PoseSequenceOptions& o, const fs::path& dir) {
  const std::size_t F = fields.size(), N = model.nodeCount();
  const std::size_t stride = std::max<std::size_t>(1, (F + static_cast<std::size_t>(o.gltfMaxTargets) - 1) /
                                                          static_cast<std::size_t>(std::max(1, o.gltfMaxTargets)));
  std::vector<std::size_t> chosen;
  for (std::size_t f = 0; f < F; f += stride) chosen.push_back(f);
  const std::size_t K = chosen.size();
  std::string bin;
  json accessors = json::array(), views = json::array();
  const auto view = [&](std::size_t offset, std::size_t length, std::optional<int> target) {
    json v{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
    if (target) v["target"] = *target;
    views.push_back(v);
    return views.size() - 1;
  };
  const auto positions = [&](const std::vector<float>& xyz) {
    std::array<float, 3> lo{xyz[0], xyz[1], xyz[2]}, hi = lo;
    for (std::size_t i = 0; i < xyz.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], xyz[i]);
      hi[i % 3] = std::max(hi[i % 3], xyz[i]);
    }
    const std::size_t offset = bin.size();
    append(bin, xyz.data(), xyz.size());
    accessors.push_back({{"bufferView", view(offset, xyz.size() * 4, 34962)}, {"componentType", 5126}, {"count", N},
                         {"type", "VEC3"}, {"min", lo}, {"max", hi}});
    return accessors.size() - 1;
  };
  std::vector<float> rest;
  for (const auto& v : model.rest.vertices)
    for (int c = 0; c < 3; ++c) rest.push_back(static_cast<float>(v[c]));
  const std::size_t restAccessor = positions(rest);
  std::vector<std::uint32_t> indices;
  for (const auto& f : model.rest.faces) {
    indices.insert(indices.end(), {f[0], f[1], f[2]});
    if (!Mesh::isTriangle(f)) indices.insert(indices.end(), {f[0], f[2], f[3]});
  }
  const std::size_t indexOffset = bin.size();
  append(bin, indices.data(), indices.size());
  accessors.push_back({{"bufferView", view(indexOffset, indices.size() * 4, 34963)}, {"componentType", 5125},
                       {"count", indices.size()}, {"type", "SCALAR"}});
  const std::size_t indexAccessor = accessors.size() - 1;
  json targets = json::array();
  for (std::size_t f : chosen) {
    std::vector<float> delta(3 * N);
    for (std::size_t i = 0; i < 3 * N; ++i) delta[i] = static_cast<float>(posed[f * 3 * N + i] - model.rest.vertices[i / 3][i % 3]);
    targets.push_back({{"POSITION", positions(delta)}});
  }
  std::vector<float> times, weights(K * K, 0.0f);
  for (std::size_t k = 0; k < K; ++k) {
    times.push_back(static_cast<float>((fields[chosen[k]] - fields.front()) / o.fieldRate));
    weights[k * K + k] = 1.0f;
  }
  const std::size_t timeOffset = bin.size();
  append(bin, times.data(), times.size());
  accessors.push_back({{"bufferView", view(timeOffset, times.size() * 4, std::nullopt)}, {"componentType", 5126},
                       {"count", K}, {"type", "SCALAR"}, {"min", {times.front()}}, {"max", {times.back()}}});
  const std::size_t timeAccessor = accessors.size() - 1;
  const std::size_t weightOffset = bin.size();
  append(bin, weights.data(), weights.size());
  accessors.push_back({{"bufferView", view(weightOffset, weights.size() * 4, std::nullopt)}, {"componentType", 5126},
                       {"count", K * K}, {"type", "SCALAR"}});
  const std::size_t weightAccessor = accessors.size() - 1;
  std::vector<double> startWeights(K, 0.0);
  startWeights[0] = 1.0;
  json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "bodymodel pose sequence"}};
  doc["scene"] = 0;
  doc["scenes"] = json::array({{{"nodes", {0}}}});
  doc["nodes"] = json::array({{{"mesh", 0}, {"name", "body"}}});
  doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", restAccessor}}},
                                                             {"indices", indexAccessor}, {"targets", targets}}})},
                                {"weights", startWeights}}});
  doc["animations"] = json::array({{{"name", "fields"},
                                    {"samplers", json::array({{{"input", timeAccessor}, {"output", weightAccessor},
                                                               {"interpolation", "STEP"}}})},
                                    {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}});
  doc["buffers"] = json::array({{{"uri", "motion.bin"}, {"byteLength", bin.size()}}});
  doc["bufferViews"] = views;
  doc["accessors"] = accessors;
  writeTextFile(dir / "motion.bin", bin);
  writeTextFile(dir / "motion.gltf", doc.dump(1) + "\n");
}

}  // namespace

void writeNpy(const fs::path& path, const std::vector<std::size_t>& shape, const std::vector<double>& values) {
  std::string dims;
  for (std::size_t d : shape) dims += fmt::format("{}, ", d);
  if (shape.size() > 1) dims.resize(dims.size() - 2);
  else if (shape.size() == 1) dims.resize(dims.size() - 1);
  std::string header = fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({}), }}", dims);
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  std::string bytes = "\x93NUMPY";
  bytes += '\x01';
  bytes += '\x00';
  const auto length = static_cast<std::uint16_t>(header.size());
  append(bytes, &length, 1);
  bytes += header;
  append(bytes, values.data(), values.size());
  writeTextFile(path, bytes);
}

std::vector<std::string> writePoseSequence(const tracking::TrackingModel& model, const std::vector<double>& fields,
                                           const Eigen::Ref<const tracking::DofMatrix>& dof, const fs::path& dir,
                                           const PoseSequenceOptions& o) {
  if (fields.size() != static_cast<std::size_t>(dof.rows()))
    throwInputError({}, fmt::format("pose sequence: {} field numbers for {} rows of DOF", fields.size(), dof.rows()));
  if (fields.empty()) throwInputError({}, "pose sequence: no fields to pose");
  if (!(o.fieldRate > 0)) throwInputError({}, fmt::format("pose sequence: field rate must be positive, found {}", o.fieldRate));
  const std::vector<double> posed = tracking::poseFields(model, dof, o.scale);  // every error before any file
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throwIoError(dir.string(), "cannot create the folder: " + ec.message());
  std::vector<std::string> written;
  writeTextFile(dir / "dof.csv", dofCsv(fields, dof));
  written.push_back("dof.csv");
  const std::size_t F = fields.size(), N = model.nodeCount();
  if (o.npy) {
    writeNpy(dir / "vertices.npy", {F, N, 3}, posed);
    written.push_back("vertices.npy");
  }
  if (!o.meshExtension.empty()) {
    const int digits = std::max(5, static_cast<int>(fmt::format("{}", F - 1).size()));
    Mesh mesh{std::vector<Eigen::Vector3d>(N), model.rest.faces};
    for (std::size_t f = 0; f < F; ++f) {
      std::memcpy(mesh.vertices.front().data(), posed.data() + f * 3 * N, 3 * N * sizeof(double));
      const std::string name = fmt::format("field-{:0{}}.{}", f, digits, o.meshExtension);
      MeshWriteOptions options;
      options.specimen = fmt::format("bodymodel pose, field {}", fields[f]);
      writeMesh(mesh, dir / name, options);
      written.push_back(name);
      if (o.onFieldWritten) o.onFieldWritten(f + 1, F);
    }
  }
  if (o.gltf) {
    writeMotionGltf(model, fields, posed, o, dir);
    written.push_back("motion.gltf");
    written.push_back("motion.bin");
  }
  return written;
}

}  // namespace bodymodel
