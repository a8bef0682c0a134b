// bodymodel.Error: what a bodymodel::Error becomes in Python, with its kind and location.
#include <Standard_Failure.hxx>

#include <exception>
#include <string>

#include "bindings.hpp"
#include "bodymodel/error.hpp"

namespace bodymodel::python {
namespace {

constexpr const char* kErrorDoc =
    "A bodymodel error: bad input, an impossible shape, a file that cannot be read or written, or a bug.\n\n"
    "str(e) is 'FILE:LINE: message' as the bodymodel program prints it. Attributes:\n"
    "  kind     'input', 'geometry', 'io' or 'internal'\n"
    "  file     the file the error comes from ('keyword NAME' for a build() keyword); None when unknown\n"
    "  line     1-based line in that file; None when unknown\n"
    "  column   1-based column; None when unknown\n"
    "  message  the message without the location";

// The exception class, made once at import and kept for the life of the interpreter.
py::handle errorType;

py::object orNone(std::size_t n) { return n > 0 ? py::object(py::int_(n)) : py::object(py::none()); }

// Sets the Python error indicator to a bodymodel.Error with these fields.
void raise(const char* kind, const std::string& what, const std::string& message, const SourceLocation& where) {
  py::object error = errorType(what);
  error.attr("kind") = kind;
  error.attr("file") = where.file.empty() ? py::object(py::none()) : py::object(py::str(where.file));
  error.attr("line") = orNone(where.line);
  error.attr("column") = orNone(where.column);
  error.attr("message") = message;
  PyErr_SetObject(errorType.ptr(), error.ptr());
}

}  // namespace

void bindErrors(py::module_& module) {
  // Class-level defaults, so that an Error made in Python has every attribute too.
  py::dict defaults;
  defaults["kind"] = "internal";
  defaults["file"] = py::none();
  defaults["line"] = py::none();
  defaults["column"] = py::none();
  defaults["message"] = "";
  errorType = PyErr_NewExceptionWithDoc("bodymodel.Error", kErrorDoc, PyExc_Exception, defaults.ptr());
  if (!errorType) throw py::error_already_set();
  module.add_object("Error", errorType);

  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const Error& e) {
      raise(toString(e.kind()), e.what(), e.message(), e.where());
    } catch (const Standard_Failure& e) {
      // OpenCASCADE's exceptions are not std::exceptions; one that escapes the library is a bug.
      const std::string message = std::string("Open CASCADE: ") + e.GetMessageString();
      raise(toString(ErrorKind::Internal), message, message, {});
    }
  });
}

}  // namespace bodymodel::python
