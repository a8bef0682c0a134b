#pragma once
// The one project exception type, and the source locations that input errors carry.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace bodymodel {

// Where something came from: a file and a 1-based line (and column, 0 when unknown).
struct SourceLocation {
  std::string file;      // path as the user gave it; empty when not from a file
  std::size_t line = 0;  // 1-based; 0 when unknown
  std::size_t column = 0;  // 1-based; 0 when unknown

  bool empty() const { return file.empty() && line == 0; }
  // "file:line[:column]", or "file", or "" when empty.
  std::string str() const;
};

enum class ErrorKind {
  Input,     // bad user input: malformed file, impossible option; exit status 2
  Geometry,  // the input is well-formed but describes an impossible shape; exit status 2
  Io,        // a file cannot be read or written; exit status 2
  Internal,  // a bug or an unexpected library failure; exit status 1
};

const char* toString(ErrorKind kind);

// Thrown by every stage. what() is "FILE:LINE: message" when a location is known.
class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string message, SourceLocation where = {});

  ErrorKind kind() const { return kind_; }
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  ErrorKind kind_;
  std::string message_;
  SourceLocation where_;
};

[[noreturn]] void throwInputError(const SourceLocation& where, std::string message);
[[noreturn]] void throwGeometryError(std::string message, const SourceLocation& where = {});
[[noreturn]] void throwIoError(const std::string& path, std::string message);

// A non-fatal finding (a removed duplicate point, a removed stylus slip, ...).
struct Warning {
  SourceLocation where;
  std::string message;
  std::string str() const;  // "file:line: message"
};
using Warnings = std::vector<Warning>;

}  // namespace bodymodel
