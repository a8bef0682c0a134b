#pragma once
// Helpers of the importer tests: parse a string, and expect one bodymodel::Error.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/digitizer.hpp"

namespace bodymodel::testing {

using Reader = DigitizedSession (*)(std::istream&, const std::string&, const ImportOptions&);

inline DigitizedSession parse(Reader reader, const std::string& text, const std::string& name = "s.txt",
                              const ImportOptions& options = {}) {
  std::istringstream in(text);
  return reader(in, name, options);
}

// The error `reader` throws on `text`; fails the test when it throws nothing or something else.
inline Error errorOf(Reader reader, const std::string& text, const std::string& name = "bad.txt",
                     const ImportOptions& options = {}) {
  try {
    parse(reader, text, name, options);
  } catch (const Error& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw a non-bodymodel exception: " << e.what();
    return Error(ErrorKind::Internal, e.what());
  }
  ADD_FAILURE() << "no error for input:\n" << text;
  return Error(ErrorKind::Internal, "no error");
}

}  // namespace bodymodel::testing

// Asserts an Input error whose message starts with `where` ("FILE:LINE") and contains `words`.
#define EXPECT_INPUT_ERROR(error_expr, where, words)                              \
  do {                                                                             \
    const ::bodymodel::Error e_ = (error_expr);                                    \
    EXPECT_EQ(e_.kind(), ::bodymodel::ErrorKind::Input) << e_.what();              \
    EXPECT_EQ(std::string(e_.what()).rfind(std::string(where) + ":", 0), 0u)       \
        << "expected '" << (where) << ":' at the start of: " << e_.what();        \
    EXPECT_NE(std::string(e_.what()).find(words), std::string::npos)               \
        << "expected '" << (words) << "' in: " << e_.what();                       \
  } while (0)
