// STEP and IGES curves through OpenCASCADE: every edge becomes a digitized curve sampled about
// every millimetre of arc length. OCC types stay in this file.
#include <BRepAdaptor_Curve.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GCPnts_QuasiUniformAbscissa.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_IGESEntity.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <StepRepr_Representation.hxx>
#include <StepRepr_RepresentationItem.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TransferBRep.hxx>
#include <Transfer_TransientProcess.hxx>
#include <XSControl_TransferReader.hxx>
#include <XSControl_WorkSession.hxx>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/occ_translators.hpp"
#include "bodymodel/opencascade_messages.hpp"
#include "bodymodel/text_file.hpp"
#include "child_guard.hpp"
#include "digitizer_parse.hpp"
#include "occ_model_check.hpp"

namespace bodymodel {
namespace detail {
DigitizedSession readIgesFile(const std::string& path, const std::string& sourceName, const ImportOptions& options);
}  // namespace detail

namespace {

constexpr double kSampleSpacingMm = 1.0;        // arc length between samples of a CAD curve
constexpr int kMaxSamplesPerCurve = 1'000'000;  // a bound, so that a huge curve cannot exhaust memory

std::string nameOf(const Handle(Standard_Transient)& entity) {
  Handle(TCollection_HAsciiString) name;
  if (Handle(StepRepr_RepresentationItem) item = Handle(StepRepr_RepresentationItem)::DownCast(entity))
    name = item->Name();
  else if (Handle(StepRepr_Representation) rep = Handle(StepRepr_Representation)::DownCast(entity))
    name = rep->Name();
  else if (Handle(IGESData_IGESEntity) iges = Handle(IGESData_IGESEntity)::DownCast(entity))
    name = iges->HasName() ? iges->NameValue() : Handle(TCollection_HAsciiString)();
  if (name.IsNull()) return {};
  std::string text = std::string(detail::trim(name->ToCString()));
  if (text == "NONE") return {};  // STEP writers' placeholder for "no name"
  return text;
}

// Names of the edges the file names: every named entity passes its name to the edges it
// became (the first, most specific entity wins). Keyed by the edge's TShape.
std::map<const void*, std::string> edgeNames(const XSControl_Reader& reader) {
  std::map<const void*, std::string> names;
  const Handle(Interface_InterfaceModel) model = reader.Model();
  const Handle(XSControl_TransferReader) transfer = reader.WS()->TransferReader();
  if (model.IsNull() || transfer.IsNull()) return names;
  const Handle(Transfer_TransientProcess) process = transfer->TransientProcess();
  if (process.IsNull()) return names;
  for (Standard_Integer i = 1; i <= model->NbEntities(); ++i) {
    const Handle(Standard_Transient)& entity = model->Value(i);
    const std::string name = nameOf(entity);
    if (name.empty()) continue;
    const TopoDS_Shape shape = TransferBRep::ShapeResult(process, entity);
    if (shape.IsNull()) continue;
    for (TopExp_Explorer edges(shape, TopAbs_EDGE); edges.More(); edges.Next())
      names.try_emplace(edges.Current().TShape().get(), name);
  }
  return names;
}

// Samples `edge` about every kSampleSpacingMm (after scaling), from its first to last parameter
// along the edge's orientation.
std::vector<Point3> sampleEdge(const TopoDS_Edge& edge, double scaleToMm) {
  BRepAdaptor_Curve curve(edge);
  const double lengthMm = GCPnts_AbscissaPoint::Length(curve) * std::abs(scaleToMm);
  const double wanted = std::isfinite(lengthMm) ? std::ceil(lengthMm / kSampleSpacingMm) + 1.0 : 2.0;
  const int count = static_cast<int>(std::clamp(wanted, 2.0, static_cast<double>(kMaxSamplesPerCurve)));
  std::vector<Point3> points;
  points.reserve(static_cast<std::size_t>(count));
  GCPnts_QuasiUniformAbscissa sampler(curve, count);
  if (sampler.IsDone() && sampler.NbPoints() >= 2) {
    for (int i = 1; i <= sampler.NbPoints(); ++i) {
      const gp_Pnt p = curve.Value(sampler.Parameter(i));
      points.emplace_back(p.X(), p.Y(), p.Z());
    }
  } else {  // uniform in parameter when the curve is too irregular for arc-length sampling
    const double t0 = curve.FirstParameter(), t1 = curve.LastParameter();
    for (int i = 0; i < count; ++i) {
      const gp_Pnt p = curve.Value(t0 + (t1 - t0) * i / (count - 1));
      points.emplace_back(p.X(), p.Y(), p.Z());
    }
  }
  if (edge.Orientation() == TopAbs_REVERSED) std::reverse(points.begin(), points.end());
  return points;
}

DigitizedSession curvesOf(const XSControl_Reader& reader, const TopoDS_Shape& shape, const std::string& format,
                          const std::string& sourceName, const ImportOptions& options) {
  const SourceLocation where{sourceName, 0, 0};
  const std::map<const void*, std::string> names = edgeNames(reader);
  TopTools_IndexedMapOfShape edges;
  if (!shape.IsNull()) TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  DigitizedSession session;
  for (Standard_Integer i = 1; i <= edges.Extent(); ++i) {
    const TopoDS_Edge& edge = TopoDS::Edge(edges(i));
    if (BRep_Tool::Degenerated(edge)) continue;
    const std::vector<Point3> samples = sampleEdge(edge, options.scaleToMm);
    DigitizedCurve curve;
    const auto named = names.find(edge.TShape().get());
    if (named != names.end()) {
      detail::requireTextLabel(named->second, where);
      curve.name = named->second;
    }
    curve.role = roleFromName(curve.name);
    curve.source = where;
    curve.points.reserve(samples.size());
    for (const Point3& p : samples) {
      const double values[3] = {p.x(), p.y(), p.z()};
      curve.points.push_back(detail::makePoint(values, false, options, where));
    }
    session.curves.push_back(std::move(curve));
  }
  if (session.curves.empty())
    throwInputError(where, "no curves: the " + format + " file holds no edges or curves; expected curves (rails and sections)");
  return session;
}

// Sets an OCC translator parameter for the life of this object, then puts the old value back.
class ScopedStaticInteger {
 public:
  ScopedStaticInteger(const char* name, int value) : name_(name) {
    if (Interface_Static::IsPresent(name_)) {
      old_ = Interface_Static::IVal(name_);
      Interface_Static::SetIVal(name_, value);
      present_ = true;
    }
  }
  ~ScopedStaticInteger() {
    if (present_) Interface_Static::SetIVal(name_, old_);
  }
  ScopedStaticInteger(const ScopedStaticInteger&) = delete;
  ScopedStaticInteger& operator=(const ScopedStaticInteger&) = delete;

 private:
  const char* name_;
  int old_ = 0;
  bool present_ = false;
};

// Runs `read` and turns OpenCASCADE exceptions into input errors naming the file.
template <class Read>
DigitizedSession guarded(const std::string& format, const std::string& sourceName, Read read) {
  try {
    return read();
  } catch (const Error&) {
    throw;
  } catch (const Standard_Failure& failure) {
    throwInputError(SourceLocation{sourceName, 0, 0},
                    "cannot read the " + format + " file (" + std::string(failure.GetMessageString()) +
                        "); expected a valid " + format + " file with curves");
  } catch (const std::exception& failure) {
    throwInputError(SourceLocation{sourceName, 0, 0},
                    "cannot read the " + format + " file (" + failure.what() + "); expected a valid " + format +
                        " file with curves");
  }
}

// OpenCASCADE's STEP and IGES readers dereference null or wild pointers on some damaged
// files (found by fuzzing) instead of failing. So a forked child reads the file first; only
// when it survives does this process read it, and the result and any error are this
// process's own. Digitizer sessions are small: reading twice is cheap.
detail::ChildRead childRead(const std::string& format, const std::string& sourceName) {
  return {sourceName, "OpenCASCADE's " + format + " reader", "a valid " + format + " file with curves"};
}

DigitizedSession readStepText(const std::string& bytes, const std::string& sourceName, const ImportOptions& options) {
  silenceOpenCascadeMessages();
  return guarded("STEP", sourceName, [&] {
    STEPControl_Reader reader;
    std::istringstream text(bytes);
    if (reader.ReadStream(sourceName.c_str(), text) != IFSelect_RetDone)
      throwInputError(SourceLocation{sourceName, 0, 0},
                      "not a readable STEP file; expected an ISO 10303-21 file with curves");
    detail::requireCleanModel(reader, bytes, "STEP", sourceName, "a valid STEP file with curves");
    reader.TransferRoots();
    return curvesOf(reader, reader.OneShape(), "STEP", sourceName, options);
  });
}

DigitizedSession readIgesPath(const std::string& path, const std::string& sourceName, const ImportOptions& options) {
  silenceOpenCascadeMessages();
  return guarded("IGES", sourceName, [&] {
    IGESControl_Reader reader;  // registers the IGES parameters
    // By default the IGES reader splits B-splines at C0/C1 knots (a rational circle comes back
    // as three edges); a digitized section must stay one curve.
    const ScopedStaticInteger keepSplines("read.iges.bspline.continuity", 0);
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
      throwInputError(SourceLocation{sourceName, 0, 0}, "not a readable IGES file; expected an IGES file with curves");
    detail::requireCleanModel(reader, {}, "IGES", sourceName, "a valid IGES file with curves");
    reader.TransferRoots();
    return curvesOf(reader, reader.OneShape(), "IGES", sourceName, options);
  });
}

}  // namespace

DigitizedSession readStepCurves(std::istream& in, const std::string& sourceName, const ImportOptions& options) {
  const std::string bytes = detail::readWholeStream(in, sourceName);
  detail::requireNoNulBytes(bytes, sourceName);
  if (detail::trim(bytes).empty())
    throwInputError(SourceLocation{sourceName, 1, 0}, "no curves (empty file); expected a STEP (ISO 10303-21) file");
  // OpenCASCADE's translators share process-wide state: one reader or writer at a time. The
  // lock spans the fork too, so that no other thread is inside a translator (holding its
  // state half changed) when the child starts.
  const std::lock_guard<std::mutex> lock(occTranslatorMutex());
  detail::requireSurvivesInChild([&] { readStepText(bytes, sourceName, options); }, childRead("STEP", sourceName));
  return readStepText(bytes, sourceName, options);
}

namespace detail {
DigitizedSession readIgesFile(const std::string& path, const std::string& sourceName, const ImportOptions& options) {
  const std::lock_guard<std::mutex> lock(occTranslatorMutex());  // as for STEP, across the fork
  requireSurvivesInChild([&] { readIgesPath(path, sourceName, options); }, childRead("IGES", sourceName));
  return readIgesPath(path, sourceName, options);
}
}  // namespace detail

DigitizedSession readIgesCurves(std::istream& in, const std::string& sourceName, const ImportOptions& options) {
  const std::string bytes = detail::readWholeStream(in, sourceName);
  detail::requireNoNulBytes(bytes, sourceName);
  if (detail::trim(bytes).empty())
    throwInputError(SourceLocation{sourceName, 1, 0}, "no curves (empty file); expected an IGES file");
  // OCC 7.6 reads IGES only from a file: go through a private temporary one.
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  const std::filesystem::path temp = std::filesystem::temp_directory_path(ec) /
      ("bodymodel-iges-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".igs");
  struct RemoveOnExit {
    std::filesystem::path path;
    ~RemoveOnExit() { std::error_code ignored; std::filesystem::remove(path, ignored); }
  } cleanup{temp};
  try {
    writeTextFile(temp, bytes);
  } catch (const Error& e) {
    throwIoError(temp.string(), "cannot write a temporary copy of the IGES data (" + e.message() + ")");
  }
  return detail::readIgesFile(temp.string(), sourceName, options);
}

}  // namespace bodymodel
