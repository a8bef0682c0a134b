// requireCleanModel: OCC's load check list, turned into one input error at the entity's line.
#include "occ_model_check.hpp"

#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <Interface_InterfaceModel.hxx>
#include <StepData_StepModel.hxx>
#include <XSControl_Reader.hxx>
#include <XSControl_WorkSession.hxx>

#include "bodymodel/error.hpp"
#include "digitizer_parse.hpp"

namespace bodymodel::detail {
namespace {

// Line of the STEP entity instance "#ident = ..." in `text`; 0 when not found.
std::size_t lineOfStepEntity(std::string_view text, int ident) {
  const std::string label = "#" + std::to_string(ident);
  LineReader lines(text);
  std::string_view line;
  while (lines.next(line)) {
    line = trim(line);
    if (line.substr(0, label.size()) != label) continue;
    const std::string_view after = trim(line.substr(label.size()));
    if (!after.empty() && after.front() == '=') return lines.lineNumber();
  }
  return 0;
}

}  // namespace

void requireCleanModel(const XSControl_Reader& reader, std::string_view stepText, const std::string& format,
                       const std::string& sourceName, const std::string& expected) {
  const Interface_CheckIterator checks = reader.WS()->ModelCheckList(Standard_False);
  const Handle(Interface_InterfaceModel) model = reader.Model();
  for (checks.Start(); checks.More(); checks.Next()) {
    const Handle(Interface_Check)& check = checks.Value();
    const Standard_Integer number = checks.Number();  // 0: a global (header) finding
    if (check.IsNull() || !check->HasFailed() || number <= 0 || model.IsNull() || number > model->NbEntities())
      continue;
    SourceLocation where{sourceName, 0, 0};
    std::string entity = "entity " + std::to_string(number);
    if (const Handle(StepData_StepModel) step = Handle(StepData_StepModel)::DownCast(model); !step.IsNull()) {
      const Standard_Integer ident = step->IdentLabel(model->Value(number));
      entity = "entity #" + std::to_string(ident);
      where.line = lineOfStepEntity(stepText, ident);
    }
    throwInputError(where, "invalid " + format + " " + entity + " (" + std::string(trim(check->CFail(1))) +
                               "); expected " + expected);
  }
}

}  // namespace bodymodel::detail
