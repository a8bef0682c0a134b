// CSV sessions: a header naming curve,x,y,z (and optionally i,j,k), one point per row.
#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "bodymodel/importers/digitizer.hpp"
#include "digitizer_parse.hpp"
#include "bodymodel/importers/text_tokens.hpp"

namespace bodymodel {
namespace {

constexpr const char* kExpectedHeader = "a header row naming at least the columns curve,x,y,z";

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool isSkippedLine(std::string_view line) {
  const std::string_view t = detail::trim(line);
  return t.empty() || t.front() == '#';
}

}  // namespace

DigitizedSession readCurveCsv(std::istream& in, const std::string& sourceName, const ImportOptions& options) {
  const std::string bytes = detail::readWholeStream(in, sourceName);
  detail::requireNoNulBytes(bytes, sourceName);
  detail::LineReader lines(detail::skipByteOrderMark(bytes));

  std::string_view line;
  bool haveHeader = false;
  while (lines.next(line)) {
    if (!isSkippedLine(line)) {
      haveHeader = true;
      break;
    }
  }
  if (!haveHeader)
    throwInputError(SourceLocation{sourceName, std::max<std::size_t>(1, lines.lineNumber()), 0},
                    std::string("no points (empty file); expected ") + kExpectedHeader + " and rows of points");

  const std::size_t headerLine = lines.lineNumber();
  const SourceLocation headerWhere{sourceName, headerLine, 0};
  detail::LabelDecoder labels;
  const std::string headerText = labels.decode(line, headerWhere);
  const char delimiter = detectCsvDelimiter(headerText);
  std::vector<std::string> fields;
  if (!splitCsvRow(headerText, delimiter, fields)) throwInputError(headerWhere, "unclosed quote, or text after a closing quote, in the header; expected " + std::string(kExpectedHeader));
  const std::vector<std::string> header = fields;

  // Column index of each name we use; -1 when absent. Order: curve x y z i j k.
  constexpr std::array<const char*, 7> kNames = {"curve", "x", "y", "z", "i", "j", "k"};
  std::array<int, 7> column;
  column.fill(-1);
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string name = lowercase(header[c]);
    for (std::size_t n = 0; n < kNames.size(); ++n)
      if (name == kNames[n] && column[n] < 0) column[n] = static_cast<int>(c);
  }
  std::string missing;
  for (std::size_t n = 0; n < 4; ++n)
    if (column[n] < 0) missing += (missing.empty() ? "" : ",") + std::string(kNames[n]);
  if (!missing.empty()) {
    std::string found;
    for (const std::string& h : header) found += (found.empty() ? "" : ",") + h;
    throwInputError(headerWhere, "CSV header lacks column(s) " + missing + "; expected " + kExpectedHeader +
                                     " (found " + detail::quoted(found) + ")");
  }
  const bool hasStylus = column[4] >= 0 && column[5] >= 0 && column[6] >= 0;
  const int usedColumns = hasStylus ? 7 : 4;
  const bool decimalComma = delimiter == ';';

  DigitizedSession session;
  std::unordered_map<std::string, std::size_t> curveIndex;  // curve value -> index in session.curves
  while (lines.next(line)) {
    if (isSkippedLine(line)) continue;
    const std::size_t lineNumber = lines.lineNumber();
    const SourceLocation where{sourceName, lineNumber, 0};
    if (!splitCsvRow(line, delimiter, fields)) throwInputError(where, "unclosed quote, or text after a closing quote; expected a row of " + std::to_string(header.size()) + " fields");
    if (fields.size() != header.size())
      throwInputError(where, "ragged row: expected " + std::to_string(header.size()) +
                                 " fields as in the header (line " + std::to_string(headerLine) + "), found " +
                                 std::to_string(fields.size()));
    double values[6];
    for (int n = 1; n < usedColumns; ++n) {
      const std::string& field = fields[static_cast<std::size_t>(column[static_cast<std::size_t>(n)])];
      if (!detail::parseNumber(field, values[n - 1], decimalComma))
        throwInputError(where, std::string("expected a number in column '") + kNames[static_cast<std::size_t>(n)] +
                                   "', found " + detail::quoted(field));
    }
    const std::string& curveName = fields[static_cast<std::size_t>(column[0])];
    auto [it, isNew] = curveIndex.try_emplace(curveName, session.curves.size());
    if (isNew) {
      DigitizedCurve& curve = session.curves.emplace_back();
      curve.name = labels.decode(curveName, where);
      curve.role = roleFromName(curve.name);
      curve.source = where;
    }
    session.curves[it->second].points.push_back(detail::makePoint(values, hasStylus, options, where));
  }
  detail::requireSomePoints(session, SourceLocation{sourceName, lines.lineNumber(), 0},
                            "rows of points below the header (curve,x,y,z)");
  labels.addWarning(session.warnings);
  return session;
}

}  // namespace bodymodel
