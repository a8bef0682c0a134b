// MicroScribe text: what the digitizer utility types into a window, one point per line.
#include <string>
#include <string_view>
#include <utility>

#include "bodymodel/importers/digitizer.hpp"
#include "digitizer_parse.hpp"

namespace bodymodel {
namespace {

using detail::isBlankChar;

constexpr const char* kExpectedPointLine =
    "lines of 3 numbers (x y z) or 6 (x y z i j k), curves separated by blank or label lines";

// A line after leading blanks starts with '#', '//' or ';': a comment, i.e. a label.
bool startsWithCommentMarker(std::string_view s) {
  return !s.empty() && (s.front() == '#' || s.front() == ';' || (s.size() >= 2 && s[0] == '/' && s[1] == '/'));
}

// Label text: comment markers and blanks stripped from the front, blanks from the back.
std::string_view labelText(std::string_view s) {
  while (!s.empty()) {
    if (s.front() == '#' || s.front() == ';' || isBlankChar(s.front())) s.remove_prefix(1);
    else if (s.size() >= 2 && s[0] == '/' && s[1] == '/') s.remove_prefix(2);
    else break;
  }
  return detail::trim(s);
}

// Separators of a point line: blanks and commas, or (when the line has a ';') blanks and ';'
// with ',' as the decimal comma.
struct Separators {
  bool semicolon = false;
  bool is(char c) const { return isBlankChar(c) || (semicolon ? c == ';' : c == ','); }
};

// Next token of `line` from `pos`, skipping separators; empty at the end.
std::string_view nextToken(std::string_view line, std::size_t& pos, Separators sep) {
  while (pos < line.size() && sep.is(line[pos])) ++pos;
  const std::size_t start = pos;
  while (pos < line.size() && !sep.is(line[pos])) ++pos;
  return line.substr(start, pos - start);
}

// Lines from the start of `text` up to the first blank or non-numeric-looking one: the likely
// size of the curve that starts there. A cheap scan, so that curves are allocated once.
std::size_t countPointLikeLines(std::string_view text) {
  std::size_t count = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t first = pos;
    while (first < text.size() && isBlankChar(text[first])) ++first;
    const char c = first < text.size() ? text[first] : '\n';
    if (!((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.')) break;
    ++count;
    const std::size_t end = text.find('\n', first);
    if (end == std::string_view::npos) break;
    pos = end + 1;
  }
  return count;
}

class TextSessionBuilder {
 public:
  TextSessionBuilder(const std::string& sourceName, const ImportOptions& options)
      : sourceName_(sourceName), options_(options) {}

  void blankLine() { inCurve_ = false; }

  void label(std::string_view text, std::size_t line) {
    inCurve_ = false;
    // Consecutive labels: the last one names the next curve (no empty curves).
    pendingName_.assign(text);
    pendingLine_ = line;
  }

  // `textAhead`: the text after this line; a new curve reserves the point lines it sees there.
  void point(const double* values, bool hasStylus, std::size_t line, std::string_view textAhead) {
    if (!inCurve_) {
      DigitizedCurve& curve = session_.curves.emplace_back();
      curve.points.reserve(countPointLikeLines(textAhead) + 1);
      curve.name = std::move(pendingName_);
      curve.role = roleFromName(curve.name);
      curve.source = SourceLocation{sourceName_, pendingLine_ != 0 ? pendingLine_ : line, 0};
      pendingName_.clear();
      pendingLine_ = 0;
      inCurve_ = true;
    }
    session_.curves.back().points.push_back(
        detail::makePoint(values, hasStylus, options_, SourceLocation{sourceName_, line, 0}));
  }

  DigitizedSession finish(std::size_t lastLine) {
    detail::requireSomePoints(session_, SourceLocation{sourceName_, lastLine == 0 ? 1 : lastLine, 0},
                              kExpectedPointLine);
    return std::move(session_);
  }

 private:
  const std::string& sourceName_;
  const ImportOptions& options_;
  DigitizedSession session_;
  bool inCurve_ = false;
  std::string pendingName_;
  std::size_t pendingLine_ = 0;  // line of the pending label; 0 when none
};

// A first word that is a number but for a letter O typed for a zero (or l for a one), as in
// "1O.25 3.5 -2": a point line, not a label, and a label would end the curve silently.
void requireNotATypedNumber(std::string_view token, bool decimalComma, const SourceLocation& where) {
  std::string fixed(token);
  bool replaced = false;
  for (char& c : fixed) {
    if (c == 'O' || c == 'o') c = '0', replaced = true;
    if (c == 'l' || c == 'I') c = '1', replaced = true;
  }
  double value = 0.0;
  const bool hasDigit = token.find_first_of("0123456789") != std::string_view::npos;  // "O" alone is a name
  if (replaced && hasDigit && detail::parseNumber(fixed, value, decimalComma))
    throwInputError(where, "expected a number, found " + detail::quoted(token) +
                               " (a letter O or l typed for a digit?); point lines hold 3 numbers (x y z) or 6 (x y z i j k)");
}

}  // namespace

DigitizedSession readMicroScribeText(std::istream& in, const std::string& sourceName,
                                     const ImportOptions& options) {
  const std::string bytes = detail::readWholeStream(in, sourceName);
  detail::requireNoNulBytes(bytes, sourceName);
  detail::LineReader lines(detail::skipByteOrderMark(bytes));
  TextSessionBuilder builder(sourceName, options);
  detail::LabelDecoder labels;

  std::string_view line;
  while (lines.next(line)) {
    const std::size_t lineNumber = lines.lineNumber();
    std::size_t start = 0;
    while (start < line.size() && isBlankChar(line[start])) ++start;
    const std::string_view body = line.substr(start);
    if (body.empty()) {
      builder.blankLine();
      continue;
    }
    const SourceLocation where{sourceName, lineNumber, 0};
    if (startsWithCommentMarker(body)) {
      const std::string text = labels.decode(labelText(body), where);
      if (text.empty()) builder.blankLine();
      else builder.label(text, lineNumber);
      continue;
    }

    Separators sep;
    sep.semicolon = body.find(';') != std::string_view::npos;
    std::size_t pos = 0;
    std::string_view token = nextToken(body, pos, sep);
    if (token.empty()) {  // only separators, e.g. ",,,"
      builder.blankLine();
      continue;
    }
    double values[6];
    if (!detail::parseNumber(token, values[0], sep.semicolon)) {
      requireNotATypedNumber(token, sep.semicolon, where);
      // A non-numeric first word: the line names the next curve.
      builder.label(labels.decode(detail::trim(body), where), lineNumber);
      continue;
    }
    int count = 1;
    while (!(token = nextToken(body, pos, sep)).empty()) {
      double value = 0.0;
      if (!detail::parseNumber(token, value, sep.semicolon))
        throwInputError(where, "expected a number, found " + detail::quoted(token) +
                                   " (point lines hold 3 numbers (x y z) or 6 (x y z i j k))");
      if (count < 6) values[count] = value;
      ++count;
    }
    if (count != 3 && count != 6)
      throwInputError(where, "expected 3 numbers (x y z) or 6 (x y z i j k), found " + std::to_string(count));
    builder.point(values, count == 6, lineNumber, lines.rest());
  }
  DigitizedSession session = builder.finish(lines.lineNumber());
  labels.addWarning(session.warnings);
  return session;
}

}  // namespace bodymodel
