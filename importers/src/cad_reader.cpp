// STEP and IGES solids for `inspect`: read, counted, checked and measured in a child process.
// OCC types stay in this file.
#include "bodymodel/importers/cad_reader.hpp"

#include <BOPAlgo_CheckResult.hxx>
#include <BRepAlgoAPI_Check.hxx>
#include <BRepBndLib.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>

#include <cctype>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <string_view>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/input_file.hpp"
#include "bodymodel/occ_translators.hpp"
#include "bodymodel/opencascade_messages.hpp"
#include "child_guard.hpp"
#include "occ_model_check.hpp"

namespace bodymodel {
namespace {
using detail::put;
using detail::take;

std::string lowerExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

bool isIges(const std::filesystem::path& path) {
  const std::string extension = lowerExtension(path);
  return extension == ".igs" || extension == ".iges";
}

const char* statusName(BOPAlgo_CheckStatus status) {
  switch (status) {
    case BOPAlgo_BadType: return "BadType";
    case BOPAlgo_SelfIntersect: return "SelfIntersect";
    case BOPAlgo_TooSmallEdge: return "TooSmallEdge";
    case BOPAlgo_NonRecoverableFace: return "NonRecoverableFace";
    case BOPAlgo_IncompatibilityOfVertex: return "IncompatibilityOfVertex";
    case BOPAlgo_IncompatibilityOfEdge: return "IncompatibilityOfEdge";
    case BOPAlgo_IncompatibilityOfFace: return "IncompatibilityOfFace";
    case BOPAlgo_OperationAborted: return "OperationAborted";
    case BOPAlgo_GeomAbs_C0: return "GeomAbs_C0";
    case BOPAlgo_InvalidCurveOnSurface: return "InvalidCurveOnSurface";
    case BOPAlgo_NotValid: return "NotValid";
    default: return "Unknown";
  }
}

std::size_t countOf(const TopoDS_Shape& shape, TopAbs_ShapeEnum type) {
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(shape, type, map);
  return static_cast<std::size_t>(map.Extent());
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TopoDS_Shape readShape(const std::filesystem::path& path, const std::string& format) {
  const std::string source = path.string();
  const std::string expected = "a valid " + format + " file with a solid or surfaces";
  if (format == "IGES") {
    IGESControl_Reader reader;
    if (reader.ReadFile(source.c_str()) != IFSelect_RetDone)
      throwInputError(SourceLocation{source, 0, 0}, "not a readable IGES file; expected " + expected);
    detail::requireCleanModel(reader, {}, format, source, expected);
    reader.TransferRoots();
    return reader.OneShape();
  }
  STEPControl_Reader reader;
  if (reader.ReadFile(source.c_str()) != IFSelect_RetDone)
    throwInputError(SourceLocation{source, 0, 0}, "not a readable STEP file; expected " + expected);
  detail::requireCleanModel(reader, readText(path), format, source, expected);
  reader.TransferRoots();
  return reader.OneShape();
}

// Volume and area are integrated adaptively to this relative accuracy: OCC's fixed-order
// default is 0.2 % off on a body surface of 60 knot spans.
constexpr double kRelativeAccuracy = 1e-6;

CadValidation validate(const TopoDS_Shape& shape, const std::string& format, const std::string& source) {
  CadValidation v;
  v.format = format;
  v.faces = shape.IsNull() ? 0 : countOf(shape, TopAbs_FACE);
  if (v.faces == 0)
    throwInputError(SourceLocation{source, 0, 0},
                    "no faces: the " + format + " file holds no solid or surface; expected a B-rep solid");
  v.solids = countOf(shape, TopAbs_SOLID);
  v.edges = countOf(shape, TopAbs_EDGE);
  TopTools_IndexedMapOfShape shells;
  TopExp::MapShapes(shape, TopAbs_SHELL, shells);
  v.shells = static_cast<std::size_t>(shells.Extent());
  for (Standard_Integer i = 1; i <= shells.Extent(); ++i)
    if (BRep_Tool::IsClosed(TopoDS::Shell(shells(i)))) ++v.closedShells;
  v.closed = v.shells > 0 && v.closedShells == v.shells;

  v.valid = BRepCheck_Analyzer(shape).IsValid();

  if (v.solids > 0) {
    GProp_GProps volume;
    for (TopExp_Explorer solid(shape, TopAbs_SOLID); solid.More(); solid.Next()) {
      GProp_GProps one;
      BRepGProp::VolumeProperties(solid.Current(), one, kRelativeAccuracy);
      volume.Add(one);
    }
    v.volumeMm3 = volume.Mass();
  }
  GProp_GProps area;
  BRepGProp::SurfaceProperties(shape, area, kRelativeAccuracy);
  v.areaMm2 = area.Mass();
  Bnd_Box box;
  BRepBndLib::AddOptimal(shape, box, /*useTriangulation=*/Standard_False);
  if (!box.IsVoid()) {
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    v.boxMin = {x0, y0, z0};
    v.boxMax = {x1, y1, z1};
  }
  return v;
}

// BRepAlgoAPI_Check's findings, one "KIND x COUNT" per kind; empty when the shape passes.
std::vector<std::string> booleanFindings(const TopoDS_Shape& shape, bool& valid) {
  BRepAlgoAPI_Check check(shape, /*bTestSE=*/Standard_True, /*bTestSI=*/Standard_True);
  valid = check.IsValid();
  std::map<std::string, std::size_t> counts;
  for (const BOPAlgo_CheckResult& result : check.Result()) ++counts[statusName(result.GetCheckStatus())];
  std::vector<std::string> findings;
  for (const auto& [name, count] : counts) findings.push_back(name + " x " + std::to_string(count));
  return findings;
}

// The report as bytes for the trip from the child.
void putText(std::string& out, const std::string& text) {
  put(out, static_cast<std::uint64_t>(text.size()));
  out += text;
}
bool takeText(std::string_view& in, std::string& text) {
  std::uint64_t size = 0;
  if (!take(in, size) || size > in.size()) return false;
  text.assign(in.substr(0, size));
  in.remove_prefix(size);
  return true;
}

std::string encode(const CadValidation& v) {
  std::string out;
  putText(out, v.format);
  for (const std::size_t n : {v.solids, v.shells, v.closedShells, v.faces, v.edges}) put(out, static_cast<std::uint64_t>(n));
  for (const bool b : {v.closed, v.valid, v.volumeMm3.has_value()}) put(out, static_cast<std::uint8_t>(b));
  put(out, v.volumeMm3.value_or(0.0));
  put(out, v.areaMm2);
  put(out, v.boxMin);
  put(out, v.boxMax);
  return out;
}

CadValidation decode(std::string_view in, const std::string& source) {
  CadValidation v;
  std::uint64_t counts[5] = {};
  std::uint8_t flags[3] = {};
  double volume = 0.0;
  bool ok = takeText(in, v.format);
  for (std::uint64_t& n : counts) ok = ok && take(in, n);
  for (std::uint8_t& b : flags) ok = ok && take(in, b);
  ok = ok && take(in, volume) && take(in, v.areaMm2) && take(in, v.boxMin) && take(in, v.boxMax);
  if (!ok || !in.empty())
    throw Error(ErrorKind::Internal, "the CAD reader's child sent a malformed report", SourceLocation{source, 0, 0});
  v.solids = counts[0];
  v.shells = counts[1];
  v.closedShells = counts[2];
  v.faces = counts[3];
  v.edges = counts[4];
  v.closed = flags[0] != 0;
  v.valid = flags[1] != 0;
  if (flags[2] != 0) v.volumeMm3 = volume;
  return v;
}

// The Boolean check's reply: the verdict byte, then the findings.
std::string encodeFindings(bool valid, const std::vector<std::string>& findings) {
  std::string out(1, valid ? '1' : '0');
  for (const std::string& finding : findings) putText(out, finding);
  return out;
}

void decodeFindings(std::string_view in, CadValidation& v, const std::string& source) {
  if (in.empty()) throw Error(ErrorKind::Internal, "the Boolean check's child sent no verdict", SourceLocation{source, 0, 0});
  v.booleanValid = in.front() == '1';
  in.remove_prefix(1);
  while (!in.empty()) {
    std::string finding;
    if (!takeText(in, finding))
      throw Error(ErrorKind::Internal, "the Boolean check's child sent malformed findings", SourceLocation{source, 0, 0});
    v.booleanFindings.push_back(std::move(finding));
  }
}

std::string describeSeconds(std::chrono::milliseconds duration) {
  const double seconds = static_cast<double>(duration.count()) / 1000.0;
  std::string text = std::to_string(seconds);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text + " s";
}

}  // namespace

bool isCadFile(const std::filesystem::path& path) {
  const std::string extension = lowerExtension(path);
  return extension == ".step" || extension == ".stp" || isIges(path);
}

CadValidation readCadValidation(const std::filesystem::path& path, const CadReadOptions& options) {
  requireInputFile(path);
  const std::string source = path.string();
  const std::string format = isIges(path) ? "IGES" : "STEP";
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) == 0 && !ec)
    throwInputError(SourceLocation{source, 0, 0}, "the file is empty; expected " + std::string(format == "IGES" ? "an " : "a ") + format +
                                                      " file with a solid or surfaces");
  silenceOpenCascadeMessages();
  const detail::ChildRead read{source, "OpenCASCADE's " + format + " reader",
                               "a valid " + format + " file with a solid or surfaces", options.timeout};
  // OCC's translators share process-wide state; the lock spans the fork (see digitizer_cad.cpp).
  const std::lock_guard<std::mutex> lock(occTranslatorMutex());
  // Runs `work` on the file's shape, OCC's exceptions as input errors naming the file.
  const auto onShape = [&](const auto& work) {
    try {
      return work(readShape(path, format));
    } catch (const Standard_Failure& failure) {
      throwInputError(SourceLocation{source, 0, 0}, "cannot read the " + format + " file (" +
                                                        std::string(failure.GetMessageString()) + "); expected " +
                                                        read.expected);
    }
  };
  CadValidation v = decode(
      detail::runInChild([&] { return onShape([&](const TopoDS_Shape& shape) { return encode(validate(shape, format, source)); }); },
                         read),
      source);
  // The file reads: a Boolean check that crashes or runs too long is a finding, not an error.
  detail::ChildRead check = read;
  check.reader = "OpenCASCADE's Boolean check";
  check.timeout = options.booleanCheckTimeout;
  const auto start = std::chrono::steady_clock::now();
  try {
    decodeFindings(detail::runInChild(
                       [&] {
                         return onShape([](const TopoDS_Shape& shape) {
                           bool valid = false;
                           const std::vector<std::string> findings = booleanFindings(shape, valid);
                           return encodeFindings(valid, findings);
                         });
                       },
                       check),
                   v, source);
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::Input) throw;
    v.booleanNote = std::chrono::steady_clock::now() - start >= options.booleanCheckTimeout
                        ? "not finished within " + describeSeconds(options.booleanCheckTimeout)
                        : "OpenCASCADE's check crashed";
  }
  return v;
}

}  // namespace bodymodel
