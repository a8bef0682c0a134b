#include "bodymodel/error.hpp"

#include <utility>

namespace bodymodel {

std::string SourceLocation::str() const {
  std::string out = file;
  if (line > 0) {
    out += ':' + std::to_string(line);
    if (column > 0) out += ':' + std::to_string(column);
  }
  return out;
}

const char* toString(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Input: return "input";
    case ErrorKind::Geometry: return "geometry";
    case ErrorKind::Io: return "io";
    case ErrorKind::Internal: return "internal";
  }
  return "internal";
}

namespace {
std::string withLocation(const SourceLocation& where, const std::string& message) {
  return where.empty() ? message : where.str() + ": " + message;
}
}  // namespace

Error::Error(ErrorKind kind, std::string message, SourceLocation where)
    : std::runtime_error(withLocation(where, message)),
      kind_(kind),
      message_(std::move(message)),
      where_(std::move(where)) {}

void throwInputError(const SourceLocation& where, std::string message) {
  throw Error(ErrorKind::Input, std::move(message), where);
}

void throwGeometryError(std::string message, const SourceLocation& where) {
  throw Error(ErrorKind::Geometry, std::move(message), where);
}

void throwIoError(const std::string& path, std::string message) {
  throw Error(ErrorKind::Io, std::move(message), SourceLocation{path, 0, 0});
}

std::string Warning::str() const { return withLocation(where, message); }

}  // namespace bodymodel
