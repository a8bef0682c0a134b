// The forked-child guard: results and errors come back as they were, and a child that
// crashes or hangs becomes one input error naming the file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include "../../importers/src/child_guard.hpp"
#include "bodymodel/error.hpp"

namespace bodymodel::detail {
namespace {

using namespace std::chrono_literals;

const ChildRead kRead{"damaged.step", "the test reader", "a good file", 60s};

// The error `run` throws; fails the test when it throws nothing or something else.
template <class Run>
Error errorOf(Run run) {
  try {
    run();
  } catch (const Error& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw a non-bodymodel exception: " << e.what();
    return Error(ErrorKind::Internal, e.what());
  }
  ADD_FAILURE() << "no error";
  return Error(ErrorKind::Internal, "no error");
}

TEST(ChildGuard, TheResultComesBackWhole) {
  std::string big(3 << 20, '\0');  // larger than a pipe's buffer, with every byte value
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7919 % 256);
  EXPECT_EQ(runInChild([&] { return big; }, kRead), big);
  EXPECT_EQ(runInChild([] { return std::string(); }, kRead), "");
}

TEST(ChildGuard, TheWorkRunsInAnotherProcess) {
  const pid_t parent = ::getpid();
  EXPECT_NE(runInChild([] { return std::to_string(::getpid()); }, kRead), std::to_string(parent));
}

TEST(ChildGuard, AnErrorComesBackWithItsKindAndLocation) {
  const Error e = errorOf([] {
    runInChild([]() -> std::string { throwInputError(SourceLocation{"in.step", 12, 3}, "a bad entity"); }, kRead);
  });
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(e.where().file, "in.step");
  EXPECT_EQ(e.where().line, 12u);
  EXPECT_EQ(e.where().column, 3u);
  EXPECT_EQ(e.message(), "a bad entity");
  EXPECT_EQ(std::string(e.what()), "in.step:12:3: a bad entity");

  const Error io = errorOf([] { runInChild([]() -> std::string { throwIoError("out.txt", "cannot write"); }, kRead); });
  EXPECT_EQ(io.kind(), ErrorKind::Io);
  EXPECT_EQ(std::string(io.what()), "out.txt: cannot write");

  const Error other = errorOf([] { runInChild([]() -> std::string { throw std::logic_error("a bug"); }, kRead); });
  EXPECT_EQ(other.kind(), ErrorKind::Internal);
  EXPECT_EQ(std::string(other.what()), "damaged.step: a bug");
}

TEST(ChildGuard, ASegfaultIsOneInputErrorNamingTheFile) {
  const Error e = errorOf([] {
    runInChild(
        []() -> std::string {
          std::raise(SIGSEGV);
          return "not reached";
        },
        kRead);
  });
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(std::string(e.what()),
            "damaged.step: the file is damaged: the test reader crashed on it (segmentation fault); expected a good file");
}

TEST(ChildGuard, AnAbortIsOneInputErrorNamingTheFile) {
  const Error e = errorOf([] { runInChild([]() -> std::string { std::abort(); }, kRead); });
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(std::string(e.what()),
            "damaged.step: the file is damaged: the test reader crashed on it (abort); expected a good file");
}

TEST(ChildGuard, AChildThatExitsWithoutAReplyIsAnInputError) {
  const Error e = errorOf([] { runInChild([]() -> std::string { std::_Exit(3); }, kRead); });
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_NE(std::string(e.what()).find("crashed on it (exit status 3)"), std::string::npos) << e.what();
}

TEST(ChildGuard, AHangIsKilledAtTheTimeout) {
  ChildRead read = kRead;
  read.timeout = 300ms;
  const auto start = std::chrono::steady_clock::now();
  const Error e = errorOf([&] {
    runInChild(
        []() -> std::string {
          for (;;) std::this_thread::sleep_for(1s);
        },
        read);
  });
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(std::string(e.what()),
            "damaged.step: the file is damaged or too large: the test reader did not finish within 300 ms; "
            "expected a good file");
  EXPECT_GE(took, 300ms);
  EXPECT_LT(took, 10s);
}

TEST(ChildGuard, SurvivingIgnoresTheChildsErrorsButNotItsCrash) {
  EXPECT_NO_THROW(requireSurvivesInChild([] { throwInputError({"x", 1, 0}, "refused"); }, kRead));
  EXPECT_NO_THROW(requireSurvivesInChild([] {}, kRead));
  const Error e = errorOf([] { requireSurvivesInChild([] { std::raise(SIGSEGV); }, kRead); });
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(std::string(e.what()).rfind("damaged.step: the file is damaged: the test reader crashed on it", 0), 0u)
      << e.what();
}

}  // namespace
}  // namespace bodymodel::detail
