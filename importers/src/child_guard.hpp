#pragma once
// Runs a third-party parser that can crash on damaged input (OpenCASCADE's STEP and IGES
// readers, assimp's zip reader: found by fuzzing) in a forked child process, so that a
// segfault, an abort or a hang becomes one input error naming the file instead of the end
// of the program. Private to importers/src.
#include <chrono>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>

namespace bodymodel::detail {

// The input a child reads, and how its death is reported:
//   "SOURCE: the file is damaged: READER crashed on it (HOW); expected EXPECTED".
struct ChildRead {
  std::string sourceName;  // the input as errors name it
  std::string reader;      // what runs in the child, e.g. "OpenCASCADE's STEP reader"
  std::string expected;    // what a good input is, e.g. "a valid STEP file with curves"
  // A child still running after this long is killed and reported as hanging; sessions and
  // meshes are read in seconds at most.
  std::chrono::milliseconds timeout = std::chrono::seconds(60);
};

// Runs `work` in a forked child and returns the bytes it returns. A bodymodel::Error thrown
// in the child is thrown here again (kind, message, location); any other exception becomes
// an Internal error. A child killed by a signal, ending without a reply or running past the
// timeout gives one Input error at read.sourceName. When the process cannot fork, `work`
// runs in this process.
std::string runInChild(const std::function<std::string()>& work, const ChildRead& read);

// Runs `work` in a forked child only to learn whether it survives: its result and its
// errors are dropped, because the caller then runs it again in this process (where a fuzzer
// sees its coverage). A crash or a hang throws as runInChild does.
void requireSurvivesInChild(const std::function<void()>& work, const ChildRead& read);

// Packing a child's reply: a trivially copyable value appended as its bytes, and read back
// from the front of `in` (false when too few bytes are left).
template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}
template <class T>
bool take(std::string_view& in, T& value) {
  if (in.size() < sizeof value) return false;
  std::memcpy(static_cast<void*>(&value), in.data(), sizeof value);
  in.remove_prefix(sizeof value);
  return true;
}

}  // namespace bodymodel::detail
