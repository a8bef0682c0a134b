// STEP and IGES writers with reproducible headers (see cad_writers.hpp).
#include "bodymodel/exporters/cad_writers.hpp"

#include <APIHeaderSection_MakeHeader.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Writer.hxx>
#include <StepBasic_Product.hxx>
#include <StepData_StepModel.hxx>
#include <TCollection_HAsciiString.hxx>

#include <ostream>
#include <mutex>

#include "bodymodel/error.hpp"
#include "bodymodel/occ_translators.hpp"
#include "bodymodel/opencascade_messages.hpp"
#include "bodymodel/text_file.hpp"
#include "bodymodel/version.hpp"

namespace bodymodel {
namespace {

// The fixed header date: STEP's ISO 8601 time stamp and IGES's 15-character form.
constexpr const char* kStepTimeStamp = "2000-01-01T00:00:00";
constexpr const char* kIgesDate = "20000101.000000";
constexpr const char* kIgesSystem = "bodymodel (Open CASCADE 7.6)";

// STEP's originating system and preprocessor: the tool with its version.
std::string stepSystem() { return std::string("bodymodel ") + versionString() + " (Open CASCADE 7.6)"; }

// Header strings: printable ASCII only (both formats are ASCII files).
std::string headerText(const std::string& text, const std::string& fallback) {
  std::string out = text.empty() ? fallback : text;
  for (char& c : out) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte > 0x7e) c = '_';
  }
  return out;
}

Handle(TCollection_HAsciiString) hstring(const std::string& text) { return new TCollection_HAsciiString(text.c_str()); }

void checkShape(const TopoDS_Shape& shape, const std::filesystem::path& path) {
  if (shape.IsNull()) throwGeometryError("cannot write an empty shape to " + path.string());
}

// OCC writes through its own file handling; check the result is really there.
void checkWritten(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || std::filesystem::file_size(path, ec) == 0)
    throwIoError(path.string(), "the CAD writer produced no file" + writeFailureReason(path));
}

}  // namespace

void writeStep(const TopoDS_Shape& shape, const std::filesystem::path& path, const CadWriteOptions& options) {
  silenceOpenCascadeMessages();
  checkShape(shape, path);
  const std::lock_guard<std::mutex> lock(occTranslatorMutex());  // Interface_Static is process-wide
  STEPControl_Controller::Init();
  Interface_Static::SetCVal("write.step.schema", "AP214IS");
  Interface_Static::SetCVal("write.step.unit", "MM");
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
  const std::string specimen = headerText(options.specimen, "bodymodel surface");

  STEPControl_Writer writer;
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone)
    throwGeometryError("Open CASCADE could not translate the shape to STEP for " + path.string());

  // OCC names the product "Open CASCADE STEP translator 7.6 N", N counting the writes of
  // the process; name it after the specimen instead, which is stable and more useful.
  const Handle(StepData_StepModel) model = writer.Model();
  for (Standard_Integer i = 1; i <= model->NbEntities(); ++i) {
    const Handle(StepBasic_Product) product = Handle(StepBasic_Product)::DownCast(model->Value(i));
    if (product.IsNull()) continue;
    product->SetId(hstring(specimen));
    product->SetName(hstring(specimen));
  }

  // The header is filled in at Transfer with the current time; replace it.
  APIHeaderSection_MakeHeader header(writer.Model());
  header.SetName(hstring(headerText(path.filename().string(), "surface.step")));
  header.SetTimeStamp(hstring(kStepTimeStamp));
  header.SetAuthorValue(1, hstring("bodymodel"));
  header.SetOrganizationValue(1, hstring(""));
  header.SetPreprocessorVersion(hstring(stepSystem()));
  header.SetOriginatingSystem(hstring(stepSystem()));
  header.SetAuthorisation(hstring(""));
  header.SetDescriptionValue(1, hstring("specimen: " + specimen + "; units: mm"));

  if (writer.Write(path.string().c_str()) != IFSelect_RetDone)
    throwIoError(path.string(), "cannot write the STEP file" + writeFailureReason(path));
  checkWritten(path);
}

void writeIges(const TopoDS_Shape& shape, const std::filesystem::path& path, const CadWriteOptions& options) {
  silenceOpenCascadeMessages();
  checkShape(shape, path);
  const std::lock_guard<std::mutex> lock(occTranslatorMutex());  // Interface_Static is process-wide
  IGESControl_Controller::Init();
  Interface_Static::SetIVal("write.iges.brep.mode", 1);

  IGESControl_Writer writer("MM", 1);  // 1: B-rep mode (solids as entity 186)
  if (!writer.AddShape(shape)) throwGeometryError("Open CASCADE could not translate the shape to IGES for " + path.string());
  writer.ComputeModel();

  IGESData_GlobalSection global = writer.Model()->GlobalSection();
  const std::string specimen = headerText(options.specimen, "bodymodel surface");
  global.SetSendName(hstring(specimen));
  global.SetReceiveName(hstring(specimen));
  global.SetFileName(hstring(headerText(path.filename().string(), "surface.igs")));
  global.SetSystemId(hstring(kIgesSystem));
  global.SetInterfaceVersion(hstring(kIgesSystem));
  global.SetDate(hstring(kIgesDate));
  global.SetLastChangeDate(hstring(kIgesDate));
  global.SetAuthorName(hstring("bodymodel"));
  global.SetCompanyName(hstring(""));
  writer.Model()->SetGlobalSection(global);

  // Write through our own stream so that a failure is ours to report.
  writeFileWith(path, [&](std::ostream& out) {
    if (!writer.Write(out)) throwIoError(path.string(), "cannot write the IGES file" + writeFailureReason(path));
  });
  checkWritten(path);
}

}  // namespace bodymodel
