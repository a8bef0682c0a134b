// The DOF sequence CSV: a header naming field or time and the 8 DOF, then one key per row.
#include "bodymodel/tracking/dof_sequence.hpp"

#include "bodymodel/importers/text_tokens.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/input_file.hpp"

namespace bodymodel::tracking {
namespace {

// Field numbers beyond 2^53 are no longer whole numbers in a double.
constexpr double kMaxAbsField = 9007199254740992.0;
// A kilometre or a million degrees: far beyond any fish in a tank; keeps the spline finite.
constexpr double kMaxAbsDof = 1e6;

constexpr const char* kExpectedColumns =
    "a 'field' (or 'time') column and the DOF columns x, y, z, yaw, pitch, roll, lateral, dv";

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

bool isSkipped(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

std::string lowercase(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// The shortest text that reads back as `value`.
std::string fieldText(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

// Walks lines: strips "\n" and a trailing "\r", counts from 1.
class Lines {
 public:
  explicit Lines(std::string_view text) : rest_(text) {}
  bool next(std::string_view& line) {
    if (rest_.empty()) return false;
    const std::size_t end = rest_.find('\n');
    line = rest_.substr(0, end);
    rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view rest_;
  std::size_t number_ = 0;
};

// Edit distance, for "did you mean" on a misspelt column name.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Column roles: the 8 DOF (0..7), then field and time.
constexpr std::size_t kField = 8;
constexpr std::size_t kTime = 9;
constexpr std::size_t kRoles = 10;

std::string_view roleName(std::size_t role) {
  if (role < 8) return kDofNames[role];
  return role == kField ? "field" : "time";
}

std::optional<std::size_t> roleOf(const std::string& lowercaseName) {
  for (std::size_t role = 0; role < kRoles; ++role)
    if (lowercaseName == roleName(role)) return role;
  return std::nullopt;
}

[[noreturn]] void throwUnknownColumn(const SourceLocation& where, const std::string& name) {
  const std::string lower = lowercase(name);
  std::string suggestion;
  std::size_t best = 3;  // suggest only names within two edits
  for (std::size_t role = 0; role < kRoles; ++role) {
    const std::size_t d = editDistance(lower, roleName(role));
    if (d < best && d < std::max<std::size_t>(lower.size(), 2)) {
      best = d;
      suggestion = " (did you mean '" + std::string(roleName(role)) + "'?)";
    }
  }
  throwInputError(where, "unknown column " + quotedToken(name) + suggestion + "; expected " + kExpectedColumns +
                             ", and no others");
}

// Column index of each role in the header; -1 when absent.
std::array<int, kRoles> readHeader(const std::vector<std::string>& header, const SourceLocation& where) {
  std::array<int, kRoles> column;
  column.fill(-1);
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c].empty())
      throwInputError(where, "column " + std::to_string(c + 1) + " of the header has no name; expected " + kExpectedColumns);
    const std::optional<std::size_t> role = roleOf(lowercase(header[c]));
    if (!role) throwUnknownColumn(where, header[c]);
    int& slot = column[*role];
    if (slot >= 0)
      throwInputError(where, "column '" + std::string(roleName(*role)) + "' appears twice (columns " +
                                 std::to_string(slot + 1) + " and " + std::to_string(c + 1) + ")");
    slot = static_cast<int>(c);
  }
  std::string missing;
  for (std::size_t role = 0; role < 8; ++role)
    if (column[role] < 0) missing += (missing.empty() ? "" : ", ") + std::string(kDofNames[role]);
  if (column[kField] < 0 && column[kTime] < 0) missing += (missing.empty() ? "" : ", ") + std::string("field (or time)");
  if (!missing.empty()) throwInputError(where, "the header lacks column(s) " + missing + "; expected " + kExpectedColumns);
  return column;
}

// Parses the whole of `token` as a decimal number (a leading '+' allowed); with `decimalComma`,
// ',' stands for '.'. Empty when it is no number; nan, inf and overflow come back as such.
std::optional<double> parseNumber(std::string_view token, bool decimalComma) {
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
    if (!token.empty() && (token.front() == '+' || token.front() == '-')) return std::nullopt;
  }
  if (token.empty()) return std::nullopt;
  std::string copy;
  if (decimalComma && token.find(',') != std::string_view::npos) {
    copy.assign(token);
    std::replace(copy.begin(), copy.end(), ',', '.');
    token = copy;
  }
  double value = 0.0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value, std::chars_format::general);
  if (result.ptr != token.data() + token.size()) return std::nullopt;
  if (result.ec == std::errc::result_out_of_range) return std::numeric_limits<double>::infinity();
  if (result.ec != std::errc()) return std::nullopt;
  return value;
}

double readValue(const std::string& text, std::string_view column, bool decimalComma, double maxAbs,
                 const SourceLocation& where) {
  const std::optional<double> value = parseNumber(text, decimalComma);
  if (!value) throwInputError(where, "expected a number in column '" + std::string(column) + "', found " + quotedToken(text));
  if (!std::isfinite(*value))
    throwInputError(where, std::string(std::isnan(*value) ? "NaN" : "an infinite value") + " in column '" +
                               std::string(column) + "' (" + quotedToken(text) + "); every value must be a finite number");
  if (!(std::abs(*value) <= maxAbs))
    throwInputError(where, "the value " + quotedToken(text) + " in column '" + std::string(column) +
                               "' is out of range; expected a finite number of magnitude at most " + fieldText(maxAbs));
  return *value;
}

std::string readWholeStream(std::istream& in, const std::string& sourceName) {
  if (!in) throwIoError(sourceName, "cannot read: the stream is not open or has failed");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throwIoError(sourceName, "read error");
  return bytes;
}

// A key's position as it appeared, for "does not come after" messages.
struct Previous {
  double value = 0.0;
  std::size_t line = 0;
};

void requireIncreasing(std::optional<Previous>& previous, double value, std::string_view column,
                       const SourceLocation& where) {
  if (previous && !(value > previous->value)) {
    const std::string what = std::string(column) + " " + fieldText(value);
    if (value == previous->value)
      throwInputError(where, what + " repeats the key of line " + std::to_string(previous->line) +
                                 "; each " + std::string(column) + " must appear once");
    throwInputError(where, what + " goes backwards (line " + std::to_string(previous->line) + " has " +
                               fieldText(previous->value) + "); keys must be in increasing " + std::string(column) +
                               " order");
  }
  previous = Previous{value, where.line};
}

}  // namespace

DofSequence readDofSequence(std::istream& in, const std::string& sourceName, double fieldRateHz) {
  if (!(fieldRateHz > 0.0) || !std::isfinite(fieldRateHz))
    throwInputError(SourceLocation{}, "the field rate must be a positive number of fields per second, not " +
                                          fieldText(fieldRateHz));
  std::string bytes = readWholeStream(in, sourceName);
  if (const void* nul = std::memchr(bytes.data(), '\0', bytes.size())) {
    const auto offset = static_cast<const char*>(nul) - bytes.data();
    const auto line = 1 + static_cast<std::size_t>(std::count(bytes.data(), bytes.data() + offset, '\n'));
    throwInputError(SourceLocation{sourceName, line, 0}, "binary data (a NUL byte); expected CSV text");
  }
  std::string_view text = bytes;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark

  Lines lines(text);
  std::string_view line;
  bool haveHeader = false;
  while (!haveHeader && lines.next(line)) haveHeader = !isSkipped(line);
  if (!haveHeader)
    throwInputError(SourceLocation{sourceName, std::max<std::size_t>(1, lines.number()), 0},
                    std::string("no header (empty file); expected a header row naming ") + kExpectedColumns +
                        ", then one key field per row");

  const std::size_t headerLine = lines.number();
  const SourceLocation headerWhere{sourceName, headerLine, 0};
  const char delimiter = detectCsvDelimiter(line);
  const bool decimalComma = delimiter == ';';
  std::vector<std::string> header;
  if (!splitCsvRow(line, delimiter, header)) throwInputError(headerWhere, "unclosed quote, or text after a closing quote, in the header");
  const std::array<int, kRoles> column = readHeader(header, headerWhere);

  std::vector<double> fields;
  std::vector<std::array<double, 8>> rows;
  std::optional<Previous> previousField, previousTime;
  std::vector<std::string> values;
  while (lines.next(line)) {
    if (isSkipped(line)) continue;
    const SourceLocation where{sourceName, lines.number(), 0};
    if (!splitCsvRow(line, delimiter, values)) throwInputError(where, "unclosed quote, or text after a closing quote");
    if (values.size() != header.size())
      throwInputError(where, "expected " + std::to_string(header.size()) + " values as in the header (line " +
                                 std::to_string(headerLine) + "), found " + std::to_string(values.size()));
    auto cell = [&](std::size_t role) -> const std::string& { return values[static_cast<std::size_t>(column[role])]; };

    std::array<double, 8> dof;
    for (std::size_t d = 0; d < 8; ++d) dof[d] = readValue(cell(d), kDofNames[d], decimalComma, kMaxAbsDof, where);

    std::optional<double> field;
    if (column[kTime] >= 0) {
      const double time = readValue(cell(kTime), "time", decimalComma, kMaxAbsField / fieldRateHz, where);
      requireIncreasing(previousTime, time, "time", where);
      field = time * fieldRateHz;
    }
    if (column[kField] >= 0) {
      field = readValue(cell(kField), "field", decimalComma, kMaxAbsField, where);
      if (*field != std::floor(*field))
        throwInputError(where, "field " + quotedToken(cell(kField)) +
                                   " is not a whole field number; give fractions of fields as seconds in a 'time' column");
    }
    requireIncreasing(previousField, *field, "field", where);  // times that round to one field too
    fields.push_back(*field);
    rows.push_back(dof);
  }

  if (rows.size() < 2)
    throwInputError(SourceLocation{sourceName, std::max<std::size_t>(lines.number(), headerLine), 0},
                    std::string(rows.empty() ? "no keys" : "only 1 key") +
                        "; a sequence needs at least 2 key fields to interpolate between");

  DofSequence sequence;
  sequence.fields = std::move(fields);
  sequence.dof.resize(static_cast<Eigen::Index>(rows.size()), 8);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t d = 0; d < 8; ++d) sequence.dof(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(d)) = rows[r][d];
  return sequence;
}

DofSequence readDofSequence(const std::filesystem::path& path, double fieldRateHz) {
  requireInputFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throwIoError(path.string(), "cannot open for reading");
  return readDofSequence(in, path.string(), fieldRateHz);
}

}  // namespace bodymodel::tracking
