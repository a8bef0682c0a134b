#pragma once
// Shared pieces of the digitizer readers (private to importers/src): reading a stream whole,
// walking its lines, parsing numbers without iostreams, and checking coordinates.
#include <cstddef>
#include <istream>
#include <string>
#include <string_view>

#include "bodymodel/curve.hpp"
#include "bodymodel/importers/digitizer.hpp"

namespace bodymodel::detail {

// The whole stream as bytes; an Io error naming `sourceName` when the stream fails.
std::string readWholeStream(std::istream& in, const std::string& sourceName);

// Throws an Input error at the line of the first NUL byte ("binary data, expected text").
void requireNoNulBytes(std::string_view text, const std::string& sourceName);

// Drops a UTF-8 byte-order mark.
std::string_view skipByteOrderMark(std::string_view text);

// Walks lines; strips "\n" and a trailing "\r"; counts lines from 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : rest_(text) {}
  // False at the end. A final line without "\n" is still a line.
  bool next(std::string_view& line) {
    if (rest_.empty()) return false;
    const std::size_t end = rest_.find('\n');
    if (end == std::string_view::npos) {
      line = rest_;
      rest_ = {};
    } else {
      line = rest_.substr(0, end);
      rest_.remove_prefix(end + 1);
    }
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++number_;
    return true;
  }
  std::size_t lineNumber() const { return number_; }  // of the line last returned
  std::string_view rest() const { return rest_; }       // the text after that line

 private:
  std::string_view rest_;
  std::size_t number_ = 0;
};

inline bool isBlankChar(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
std::string_view trim(std::string_view s);

// Parses the whole of `token` as a decimal number (leading '+' allowed; nan/inf parse and are
// caught by the coordinate checks). With `decimalComma`, ',' stands for '.'. False when any
// character is left over.
bool parseNumber(std::string_view token, double& value, bool decimalComma = false);

// `token` quoted for an error message: control and non-ASCII bytes escaped, long tokens cut.
std::string quoted(std::string_view token);

// Label text for a curve name: must be UTF-8 without control characters (else an Input error
// "not text" at `where`).
void requireTextLabel(std::string_view label, const SourceLocation& where);

// Label text of one file as UTF-8. UTF-8 is kept; text that is not UTF-8 but is Latin-1
// (ISO 8859-1, what older Windows and Mac editors save: every byte from 0xA0 up a letter or
// sign, as 0xFC for 'ü' in "Rückenkante") is converted; anything else is the Input error of
// requireTextLabel. The file gets one warning for all its converted labels.
class LabelDecoder {
 public:
  std::string decode(std::string_view label, const SourceLocation& where);
  // "FILE:LINE: the label '...' is not UTF-8: read as Latin-1, 'Rückenkante' (and N more ...)".
  void addWarning(Warnings& warnings) const;

 private:
  std::size_t converted_ = 0;
  SourceLocation first_;
  std::string firstOriginal_, firstConverted_;
};

// Checks and scales one point: every value finite, |scaled coordinate| <= maxAbsCoordinateMm.
// `values` holds x y z and, when `hasStylus`, i j k.
DigitizedPoint makePoint(const double* values, bool hasStylus, const ImportOptions& options,
                         SourceLocation where);

// An Input error when no curve has a point: "no points; expected ...".
void requireSomePoints(const DigitizedSession& session, const SourceLocation& endOfInput,
                       const std::string& whatWasExpected);

}  // namespace bodymodel::detail
