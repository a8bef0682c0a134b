#include "imgcodecs.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <type_traits>

#include <opencv2/imgcodecs.hpp>

#include "bodymodel/error.hpp"

namespace bodymodel::photo::detail {
namespace {
// The declared types and the ones called stay in step.
static_assert(std::is_same_v<decltype(static_cast<cv::Mat (*)(cv::InputArray, int)>(&cv::imdecode)), Decode>);
static_assert(std::is_same_v<decltype(static_cast<bool (*)(const cv::String&, cv::InputArray, std::vector<uchar>&,
                                                           const std::vector<int>&)>(&cv::imencode)),
                             Encode>);
constexpr const char* kImdecodeSymbol = "_ZN2cv8imdecodeERKNS_11_InputArrayEi";
constexpr const char* kImencodeSymbol =
    "_ZN2cv8imencodeERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEERKNS_11_InputArrayERSt6vectorIhSaIhEERKSB_IiSaIiEE";

struct Library {
  void* handle = nullptr;
  std::string problem;
};
const Library& library() {
  static const Library opened = [] {
    Library l;
    l.handle = ::dlopen(BODYMODEL_IMGCODECS_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!l.handle) l.problem = ::dlerror();
    return l;
  }();
  return opened;
}

template <class Function>
Function lookUp(const char* symbol, const char* what) {
  const Library& l = library();
  void* found = l.handle ? ::dlsym(l.handle, symbol) : nullptr;
  if (!found)
    throw Error(ErrorKind::Internal, fmt::format("cannot load OpenCV's image {} from {}: {}", what, BODYMODEL_IMGCODECS_LIBRARY,
                                                 l.handle ? fmt::format("no {}", symbol) : l.problem));
  return reinterpret_cast<Function>(found);
}
}  // namespace

Decode imdecode() {
  static const Decode decode = lookUp<Decode>(kImdecodeSymbol, "reader");
  return decode;
}

Encode imencode() {
  static const Encode encode = lookUp<Encode>(kImencodeSymbol, "writer");
  return encode;
}

}  // namespace bodymodel::photo::detail
