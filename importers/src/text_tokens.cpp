#include "bodymodel/importers/text_tokens.hpp"

#include <algorithm>
#include <cstdio>

namespace bodymodel {

std::string quotedToken(std::string_view token) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c < 0x20 || c >= 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (token.size() > kMax) out += "...";
  return out + "'";
}

char detectCsvDelimiter(std::string_view header) {
  const auto semicolons = std::count(header.begin(), header.end(), ';');
  const auto tabs = std::count(header.begin(), header.end(), '\t');
  const auto commas = std::count(header.begin(), header.end(), ',');
  if (semicolons > commas && semicolons >= tabs) return ';';
  if (tabs > commas) return '\t';
  return ',';
}

namespace {
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
std::string_view trimBlanks(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}
}  // namespace

bool splitCsvRow(std::string_view row, char delimiter, std::vector<std::string>& fields) {
  fields.clear();
  std::size_t pos = 0;
  while (true) {
    while (pos < row.size() && row[pos] != delimiter && isBlank(row[pos])) ++pos;
    std::string field;
    if (pos < row.size() && row[pos] == '"') {
      bool closed = false;
      for (++pos; pos < row.size(); ++pos) {
        if (row[pos] != '"') {
          field += row[pos];
        } else if (pos + 1 < row.size() && row[pos + 1] == '"') {
          field += '"';
          ++pos;
        } else {
          closed = true;
          ++pos;
          break;
        }
      }
      if (!closed) return false;
      const std::size_t next = std::min(row.find(delimiter, pos), row.size());
      if (!trimBlanks(row.substr(pos, next - pos)).empty()) return false;
      pos = next;
    } else {
      const std::size_t start = pos;
      while (pos < row.size() && row[pos] != delimiter) ++pos;
      field.assign(trimBlanks(row.substr(start, pos - start)));
    }
    fields.push_back(std::move(field));
    if (pos >= row.size()) return true;
    ++pos;  // the delimiter
  }
}

}  // namespace bodymodel
