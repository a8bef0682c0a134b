// The Python module `bodymodel`: bodymodel.build(...) runs the pipeline and returns a Model
// whose meshes are numpy arrays (docs/python.md).
#include "bindings.hpp"
#include "bodymodel/version.hpp"

PYBIND11_MODULE(bodymodel, module) {
  namespace bp = bodymodel::python;
  module.doc() =
      "bodymodel: stylus-digitizer sessions of animal casts to body models.\n\n"
      "build(inputs, **options) runs the whole pipeline on a recipe or digitizer files and returns a Model:\n"
      "its NURBS surface, the low and high tracking meshes and the print mesh as numpy arrays (mm, body frame),\n"
      "the fit figures and the manifest; Model.write(folder) writes every output file. Errors in the input\n"
      "raise bodymodel.Error naming the file and line.";
  module.attr("__version__") = bodymodel::versionString();
  // Each docstring starts with its Python signature, written for readers (pybind11's names
  // the C++ types: "inputs: object").
  pybind11::options options;
  options.disable_function_signatures();
  bp::bindErrors(module);
  bp::bindTracking(module);
  bp::bindModel(module);
  bp::bindBuild(module);
}
