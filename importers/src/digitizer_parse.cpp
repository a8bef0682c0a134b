#include "digitizer_parse.hpp"

#include "bodymodel/importers/text_tokens.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <utility>

namespace bodymodel::detail {

std::string readWholeStream(std::istream& in, const std::string& sourceName) {
  if (!in) throwIoError(sourceName, "cannot read: the stream is not open or has failed");
  std::string bytes;
  std::streambuf* buffer = in.rdbuf();
  if (buffer == nullptr) throwIoError(sourceName, "cannot read: no stream buffer");
  // A seekable stream (file, string) is read in one go; others in chunks. Both are far faster
  // than istreambuf_iterator.
  std::size_t used = 0;
  const auto here = buffer->pubseekoff(0, std::ios_base::cur, std::ios_base::in);
  const auto end = buffer->pubseekoff(0, std::ios_base::end, std::ios_base::in);
  if (here != std::streampos(-1) && end != std::streampos(-1) && end >= here) {
    buffer->pubseekpos(here, std::ios_base::in);
    const auto size = static_cast<std::size_t>(end - here);
    bytes.resize(size);
    const std::streamsize got = buffer->sgetn(bytes.data(), static_cast<std::streamsize>(size));
    used = got > 0 ? static_cast<std::size_t>(got) : 0;
  }
  constexpr std::size_t kChunk = 1 << 16;
  while (true) {
    bytes.resize(used + kChunk);
    const std::streamsize got = buffer->sgetn(bytes.data() + used, static_cast<std::streamsize>(kChunk));
    if (got <= 0) break;
    used += static_cast<std::size_t>(got);
  }
  bytes.resize(used);
  if (in.bad()) throwIoError(sourceName, "read error");
  return bytes;
}

void requireNoNulBytes(std::string_view text, const std::string& sourceName) {
  const void* nul = std::memchr(text.data(), '\0', text.size());
  if (nul == nullptr) return;
  // UTF-16 (what some Windows editors save as "Unicode"): a byte-order mark, or every other
  // byte zero in text that is otherwise plain ASCII.
  const bool bom = text.size() >= 2 && ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF'));
  std::size_t zeros = 0, sampled = std::min<std::size_t>(text.size(), 512);
  for (std::size_t i = 0; i < sampled; ++i) zeros += text[i] == '\0';
  if (bom || (sampled >= 8 && zeros * 2 >= sampled - 1))
    throwInputError(SourceLocation{sourceName, 1, 0},
                    "the file is UTF-16 text; expected UTF-8 or ASCII text: save it again as UTF-8 (\"UTF-8\" or \"ANSI\", "
                    "not \"Unicode\", in the editor's encoding choice)");
  const auto offset = static_cast<std::size_t>(static_cast<const char*>(nul) - text.data());
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
  throwInputError(SourceLocation{sourceName, line, 0},
                  "binary data (NUL byte); expected a text file of digitized points");
}

std::string_view skipByteOrderMark(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (isBlankChar(s.front()) || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (isBlankChar(s.back()) || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool parseNumber(std::string_view token, double& value, bool decimalComma) {
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
    if (!token.empty() && (token.front() == '+' || token.front() == '-')) return false;
  }
  if (token.empty()) return false;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  char copy[64];
  if (decimalComma && token.find(',') != std::string_view::npos) {
    if (token.size() >= sizeof copy) return false;
    std::replace_copy(first, last, copy, ',', '.');
    first = copy;
    last = copy + token.size();
  }
  const auto result = std::from_chars(first, last, value, std::chars_format::general);
  if (result.ptr != last) return false;
  if (result.ec == std::errc::result_out_of_range) {
    // 1e400 or 1e-400: a number all the same (not an infinity typed as such); the magnitude
    // check judges it.
    value = std::strtod(std::string(first, last).c_str(), nullptr);
    if (std::isinf(value)) value = std::copysign(std::numeric_limits<double>::max(), value);
    return true;
  }
  return result.ec == std::errc();
}

std::string quoted(std::string_view token) { return quotedToken(token); }

namespace {
// Length of the UTF-8 sequence starting at s[i], or 0 when it is not valid UTF-8.
std::size_t utf8SequenceLength(std::string_view s, std::size_t i) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned min = 0;
  if ((b0 & 0xE0) == 0xC0) { n = 2; min = 0x80; }
  else if ((b0 & 0xF0) == 0xE0) { n = 3; min = 0x800; }
  else if ((b0 & 0xF8) == 0xF0) { n = 4; min = 0x10000; }
  else return 0;
  if (i + n > s.size()) return 0;
  unsigned code = b0 & (0x7F >> n);
  for (std::size_t k = 1; k < n; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xC0) != 0x80) return 0;
    code = (code << 6) | (b & 0x3F);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return n;
}
}  // namespace

void requireTextLabel(std::string_view label, const SourceLocation& where) {
  for (std::size_t i = 0; i < label.size();) {
    const auto c = static_cast<unsigned char>(label[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7F)
      throwInputError(where, "binary data (control byte " + quoted(label.substr(i, 1)) +
                                 "); expected a text file of digitized points");
    const std::size_t n = utf8SequenceLength(label, i);
    if (n == 0)
      throwInputError(where, "invalid text (not UTF-8) in " + quoted(label) +
                                 "; expected a UTF-8 text file of digitized points");
    i += n;
  }
}

namespace {
// Latin-1 text: no control bytes (C0, DEL or the C1 range 0x80-0x9F, which Latin-1 leaves
// unused) and at least one byte from 0xA0 up.
bool isLatin1Text(std::string_view label) {
  bool high = false;
  for (const char c : label) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && byte != '\t') || (byte >= 0x7F && byte < 0xA0)) return false;
    high = high || byte >= 0xA0;
  }
  return high;
}

// Each Latin-1 byte is the code point of the same value: two UTF-8 bytes from 0x80 up.
std::string latin1ToUtf8(std::string_view label) {
  std::string out;
  out.reserve(label.size() * 2);
  for (const char c : label) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x80) {
      out += c;
    } else {
      out += static_cast<char>(0xC0 | (byte >> 6));
      out += static_cast<char>(0x80 | (byte & 0x3F));
    }
  }
  return out;
}

bool isUtf8(std::string_view label) {
  for (std::size_t i = 0; i < label.size();) {
    const std::size_t n = utf8SequenceLength(label, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}
}  // namespace

std::string LabelDecoder::decode(std::string_view label, const SourceLocation& where) {
  if (isUtf8(label) || !isLatin1Text(label)) {
    requireTextLabel(label, where);  // UTF-8 passes; the rest is the error it was
    return std::string(label);
  }
  std::string text = latin1ToUtf8(label);
  if (converted_++ == 0) {
    first_ = where;
    firstOriginal_ = quoted(label);
    firstConverted_ = text;
  }
  return text;
}

void LabelDecoder::addWarning(Warnings& warnings) const {
  if (converted_ == 0) return;
  std::string message = "the label " + firstOriginal_ + " is not UTF-8: read as Latin-1, '" + firstConverted_ + "'";
  if (converted_ > 1)
    message += " (and " + std::to_string(converted_ - 1) + " more label" + (converted_ > 2 ? "s" : "") +
               " of this file)";
  message += "; save the file as UTF-8 to be sure of its letters";
  warnings.push_back({first_, message});
}

DigitizedPoint makePoint(const double* values, bool hasStylus, const ImportOptions& options,
                         SourceLocation where) {
  const int count = hasStylus ? 6 : 3;
  for (int k = 0; k < count; ++k)
    if (!std::isfinite(values[k]))
      throwInputError(where, std::string(std::isnan(values[k]) ? "NaN" : "infinite") + " value in column " +
                                 std::to_string(k + 1) + "; expected finite numbers");
  DigitizedPoint point;
  point.position = Point3(values[0], values[1], values[2]) * options.scaleToMm;
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(point.position[k]) <= options.maxAbsCoordinateMm)) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "absurd magnitude: %c = %g mm is beyond %g mm; expected coordinates of a cast "
                    "(wrong units or a stray value?)",
                    "xyz"[k], point.position[k], options.maxAbsCoordinateMm);
      throwInputError(where, text);
    }
  }
  if (hasStylus) point.stylus = Point3(values[3], values[4], values[5]);
  point.source = std::move(where);
  return point;
}

void requireSomePoints(const DigitizedSession& session, const SourceLocation& endOfInput,
                       const std::string& whatWasExpected) {
  for (const DigitizedCurve& curve : session.curves)
    if (!curve.points.empty()) return;
  throwInputError(endOfInput, "no points; expected " + whatWasExpected);
}

}  // namespace bodymodel::detail
