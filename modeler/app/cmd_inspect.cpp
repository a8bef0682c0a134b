// `bodymodel inspect FILE... [--json] [--no-self-intersections]`: reads each mesh file and
// prints its counts and validity (vertices, faces, parts, boundary, closed, manifold,
// orientation, degenerate faces, self-intersection, volume, area, bounding box); a STEP or
// IGES file is read as a B-rep (solids, shells, faces, closed, OpenCASCADE's validity
// checks, volume, area, bounding box).
// Exit status 0 when every file was read, 2 otherwise (each failure: "error: FILE: ...").
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/cad_reader.hpp"
#include "bodymodel/importers/mesh_reader.hpp"
#include "bodymodel/mesh_validation.hpp"
#include "commands.hpp"
#include "bodymodel/exporters/validation_json.hpp"

namespace bodymodel::app {
namespace {

struct InspectArguments {
  std::vector<std::string> files;
  bool json = false;
  bool noSelfIntersections = false;
};

const char* yesNo(bool b) { return b ? "yes" : "no"; }


void printBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max);

void printText(const std::string& file, const MeshValidation& v) {
  fmt::print("{}\n", file);
  fmt::print("  vertices            {}\n", v.vertices);
  fmt::print("  faces               {} ({} triangles, {} quads)\n", v.faces, v.triangleFaces, v.quadFaces);
  fmt::print("  parts               {}\n", v.parts);
  fmt::print("  boundary edges      {}\n", v.boundaryEdges);
  fmt::print("  closed              {}\n", yesNo(v.closed));
  fmt::print("  manifold            {} ({} non-manifold edges, {} non-manifold vertices)\n", yesNo(v.manifold),
             v.nonManifoldEdges, v.nonManifoldVertices);
  fmt::print("  orientation         {}\n", orientationName(v));
  fmt::print("  degenerate faces    {}\n", v.degenerateFaces);
  fmt::print("  self-intersection   {}\n", v.selfIntersectionsChecked ? yesNo(v.selfIntersecting) : "not checked");
  if (v.volume)
    fmt::print("  volume              {:.3f} mm³\n", *v.volume);
  else
    fmt::print("  volume              n/a (not closed)\n");
  fmt::print("  area                {:.3f} mm²\n", v.area);
  printBox(v.boxMin, v.boxMax);
  fmt::print("  edges               {} (shortest {:.6g} mm, longest {:.6g} mm)\n", v.edges, v.shortestEdge, v.longestEdge);
}

void printBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  const Eigen::Vector3d size = max - min;
  fmt::print("  bounding box        ({:.3f}, {:.3f}, {:.3f}) to ({:.3f}, {:.3f}, {:.3f}) mm, size {:.3f} x {:.3f} x {:.3f} mm\n",
             min.x(), min.y(), min.z(), max.x(), max.y(), max.z(), size.x(), size.y(), size.z());
}

std::string findingsText(const CadValidation& v) {
  std::string text;
  for (const std::string& finding : v.booleanFindings) text += (text.empty() ? "" : ", ") + finding;
  return text;
}

void printText(const std::string& file, const CadValidation& v) {
  fmt::print("{}\n", file);
  fmt::print("  format              {} (B-rep)\n", v.format);
  fmt::print("  solids              {}\n", v.solids);
  fmt::print("  shells              {} ({} closed)\n", v.shells, v.closedShells);
  fmt::print("  faces               {}\n", v.faces);
  fmt::print("  edges               {}\n", v.edges);
  fmt::print("  closed              {}\n", yesNo(v.closed));
  fmt::print("  valid               {} (BRepCheck_Analyzer)\n", yesNo(v.valid));
  if (v.booleanValid)
    fmt::print("  boolean check       {} (BRepAlgoAPI_Check{}{})\n", yesNo(*v.booleanValid),
               v.booleanFindings.empty() ? "" : ": ", findingsText(v));
  else
    fmt::print("  boolean check       {} (BRepAlgoAPI_Check)\n", v.booleanNote);
  if (v.volumeMm3)
    fmt::print("  volume              {:.3f} mm³\n", *v.volumeMm3);
  else
    fmt::print("  volume              n/a (no solid)\n");
  fmt::print("  area                {:.3f} mm²\n", v.areaMm2);
  printBox(v.boxMin, v.boxMax);
}

nlohmann::ordered_json toJson(const std::string& file, const CadValidation& v) {
  nlohmann::ordered_json j;
  j["path"] = file;
  j["format"] = v.format;
  j["solids"] = v.solids;
  j["shells"] = v.shells;
  j["closed_shells"] = v.closedShells;
  j["faces"] = v.faces;
  j["edges"] = v.edges;
  j["closed"] = v.closed;
  j["valid"] = v.valid;
  j["boolean_check_valid"] = v.booleanValid ? nlohmann::ordered_json(*v.booleanValid) : nullptr;
  j["boolean_check_findings"] = v.booleanFindings;
  if (!v.booleanValid) j["boolean_check_note"] = v.booleanNote;
  j["volume_mm3"] = v.volumeMm3 ? nlohmann::ordered_json(*v.volumeMm3) : nullptr;
  j["area_mm2"] = v.areaMm2;
  j["bbox_min_mm"] = {v.boxMin.x(), v.boxMin.y(), v.boxMin.z()};
  j["bbox_max_mm"] = {v.boxMax.x(), v.boxMax.y(), v.boxMax.z()};
  return j;
}

nlohmann::ordered_json toJson(const std::string& file, const MeshValidation& v) {
  nlohmann::ordered_json j;
  j["path"] = file;
  j.update(validationJson(v));
  return j;
}

// "FILE: message", adding the file when the error does not already name it.
std::string describe(const std::string& file, const Error& e) {
  return e.where().file.empty() ? file + ": " + e.what() : std::string(e.what());
}

void runInspect(const InspectArguments& args) {
  MeshValidationOptions options;
  options.checkSelfIntersections = !args.noSelfIntersections;
  auto report = nlohmann::ordered_json::array();
  std::size_t failures = 0;
  for (std::size_t i = 0; i < args.files.size(); ++i) {
    const std::string& file = args.files[i];
    std::string failure;
    // Reads, validates and reports one file of either kind.
    const auto inspectOne = [&](const auto& validation) {
      if (args.json) {
        report.push_back(toJson(file, validation));
      } else {
        if (i > 0) fmt::print("\n");
        printText(file, validation);
      }
    };
    try {
      if (isCadFile(file))
        inspectOne(readCadValidation(file));
      else
        inspectOne(validateMesh(readMesh(file), options));
    } catch (const Error& e) {
      failure = describe(file, e);
    } catch (const std::exception& e) {
      failure = file + ": internal: " + e.what();
    }
    if (!failure.empty()) {
      ++failures;
      std::fflush(stdout);
      std::fprintf(stderr, "error: %s\n", failure.c_str());
      if (args.json) report.push_back({{"path", file}, {"error", failure}});
    }
  }
  if (args.json) fmt::print("{}\n", report.dump(2));
  std::fflush(stdout);
  if (failures > 0) throw CLI::RuntimeError(2);  // messages already printed
}

}  // namespace

void addInspectCommand(CLI::App& app) {
  auto args = std::make_shared<InspectArguments>();
  auto* sub = app.add_subcommand("inspect", "counts and validity of any mesh file (OBJ PLY OFF STL 3MF glTF ...) or STEP/IGES solid");
  sub->add_option("FILE", args->files, "mesh files, or STEP/IGES files (read as B-rep solids), to inspect")->required();
  sub->add_flag("--json", args->json, "print the findings as a JSON array, one object per file");
  sub->add_flag("--no-self-intersections", args->noSelfIntersections,
                "skip the self-intersection test (slow on meshes of millions of faces)");
  sub->callback([args] { runInspect(*args); });
}

}  // namespace bodymodel::app
