// readDigitizerFile: the reader for a path, chosen by its extension.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>
#include <system_error>

#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/importers/input_file.hpp"
#include "bodymodel/units.hpp"
#include "digitizer_parse.hpp"

namespace bodymodel {
namespace detail {
DigitizedSession readIgesFile(const std::string& path, const std::string& sourceName, const ImportOptions& options);
}  // namespace detail

namespace {

std::string lowercaseExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}


// A file that holds one unnamed curve is named after the file: a lab that traces each curve
// into its own file ("dorsal.txt", "section 7.txt") names them by the file names.
DigitizedSession namedAfterFile(DigitizedSession session, const std::filesystem::path& path) {
  if (session.curves.size() == 1 && session.curves[0].name.empty()) {
    DigitizedCurve& c = session.curves[0];
    c.name = path.stem().string();
    if (c.role == CurveRole::Unknown) c.role = roleFromName(c.name);
  }
  return session;
}

}  // namespace

DigitizedSession readDigitizerFile(const std::filesystem::path& path, const ImportOptions& options) {
  using Reader = DigitizedSession (*)(std::istream&, const std::string&, const ImportOptions&);
  const std::string ext = lowercaseExtension(path);
  const std::string name = path.string();
  Reader reader = nullptr;
  if (ext == ".txt" || ext == ".asc" || ext == ".dat" || ext == ".xyz") reader = &readMicroScribeText;
  else if (ext == ".csv") reader = &readCurveCsv;
  else if (ext == ".obj") reader = &readObjPolylines;
  else if (ext == ".stp" || ext == ".step") reader = &readStepCurves;
  else if (ext != ".igs" && ext != ".iges")
    throwInputError(SourceLocation{name, 0, 0},
                    "unknown digitizer file extension '" + path.extension().string() +
                        "'; expected .txt .asc .dat .xyz (MicroScribe text), .csv, .obj, .stp/.step or .igs/.iges");

  requireInputFile(path, options.maxFileBytes);
  if (reader == nullptr) {  // IGES: OCC reads the file itself; check it is not binary first
    std::ifstream in(path, std::ios::binary);
    const std::string bytes = detail::readWholeStream(in, name);
    detail::requireNoNulBytes(bytes, name);
    if (detail::trim(bytes).empty())
      throwInputError(SourceLocation{name, 1, 0}, "no curves (empty file); expected an IGES file");
    return namedAfterFile(detail::readIgesFile(name, name, options), path);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throwIoError(name, "cannot open for reading");
  return namedAfterFile(reader(in, name, options), path);
}

DigitizedSession readSession(const InputOptions& input) {
  ImportOptions options;
  options.scaleToMm = unitScaleToMm(input.units);
  DigitizedSession all;
  for (const auto& path : input.files) {
    DigitizedSession one = readDigitizerFile(path, options);
    for (auto& c : one.curves) all.curves.push_back(std::move(c));
    for (auto& w : one.warnings) all.warnings.push_back(std::move(w));
  }
  return all;
}

}  // namespace bodymodel
