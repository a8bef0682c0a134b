// runInChild: fork, run, send the reply through a pipe, and read a dead child as an input error.
#include "child_guard.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string_view>
#include <utility>

#include "bodymodel/error.hpp"

namespace bodymodel::detail {
namespace {

// The child's reply: a tag byte, then
//   'R' the result bytes;
//   'E' a bodymodel::Error: kind, line, column, length of the file name, file name, message;
//   'X' the text of another exception.

std::string encodeError(const Error& e) {
  std::string out(1, 'E');
  put(out, static_cast<std::int32_t>(e.kind()));
  put(out, static_cast<std::uint64_t>(e.where().line));
  put(out, static_cast<std::uint64_t>(e.where().column));
  put(out, static_cast<std::uint64_t>(e.where().file.size()));
  out += e.where().file;
  out += e.message();
  return out;
}

// Throws the error the child reported; returns the result bytes of an 'R' reply.
std::string decodeReply(std::string_view reply, const ChildRead& read) {
  const char tag = reply.front();
  reply.remove_prefix(1);
  if (tag == 'R') return std::string(reply);
  if (tag == 'E') {
    std::int32_t kind = 0;
    std::uint64_t line = 0, column = 0, fileLength = 0;
    if (take(reply, kind) && take(reply, line) && take(reply, column) && take(reply, fileLength) &&
        fileLength <= reply.size()) {
      SourceLocation where{std::string(reply.substr(0, fileLength)), static_cast<std::size_t>(line),
                           static_cast<std::size_t>(column)};
      throw Error(static_cast<ErrorKind>(kind), std::string(reply.substr(fileLength)), std::move(where));
    }
  } else if (tag == 'X') {
    throw Error(ErrorKind::Internal, std::string(reply), SourceLocation{read.sourceName, 0, 0});
  }
  throw Error(ErrorKind::Internal, read.reader + " sent a malformed reply from its child process",
              SourceLocation{read.sourceName, 0, 0});
}

std::string describeSignal(int signal) {
  switch (signal) {
    case SIGSEGV: return "segmentation fault";
    case SIGABRT: return "abort";
    case SIGBUS: return "bus error";
    case SIGFPE: return "arithmetic exception";
    case SIGILL: return "illegal instruction";
    case SIGKILL: return "killed, perhaps out of memory";
    default: return "signal " + std::to_string(signal);
  }
}

std::string describeDuration(std::chrono::milliseconds duration) {
  if (duration.count() % 1000 == 0) return std::to_string(duration.count() / 1000) + " s";
  return std::to_string(duration.count()) + " ms";
}

[[noreturn]] void throwCrashed(const ChildRead& read, const std::string& how) {
  throwInputError(SourceLocation{read.sourceName, 0, 0}, "the file is damaged: " + read.reader + " crashed on it (" +
                                                             how + "); expected " + read.expected);
}

[[noreturn]] void throwHung(const ChildRead& read) {
  throwInputError(SourceLocation{read.sourceName, 0, 0}, "the file is damaged or too large: " + read.reader +
                                                             " did not finish within " +
                                                             describeDuration(read.timeout) + "; expected " +
                                                             read.expected);
}

void writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

// The child: the signal itself ends it (no crash handler inherited from a sanitizer or a
// fuzzer runs, and no core is dumped for a damaged file), its output goes nowhere (the
// parent's error says it better), and it ends without the parent's exit handlers.
[[noreturn]] void runChild(const std::function<std::string()>& work, int replyFd) {
  for (const int signal : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) std::signal(signal, SIG_DFL);
  const rlimit noCore{0, 0};
  ::setrlimit(RLIMIT_CORE, &noCore);
  if (const int devnull = ::open("/dev/null", O_WRONLY); devnull >= 0) {
    ::dup2(devnull, STDOUT_FILENO);
    ::dup2(devnull, STDERR_FILENO);
  }
  std::string reply;
  try {
    reply = 'R' + work();
  } catch (const Error& e) {
    reply = encodeError(e);
  } catch (const std::exception& e) {
    reply = std::string("X") + e.what();
  } catch (...) {
    reply = "Xan unknown exception";
  }
  writeAll(replyFd, reply);
  ::_exit(0);
}

// Reads until the child closes the pipe; nothing when the deadline passes first.
std::optional<std::string> readUntilClosed(int fd, std::chrono::steady_clock::time_point deadline) {
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return std::nullopt;
    // Rounded up: a truncated wait would end the child up to a millisecond before its time.
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - now);
    pollfd wait{fd, POLLIN, 0};
    const int ready = ::poll(&wait, 1, static_cast<int>(std::min<std::int64_t>(left.count(), 1'000'000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return bytes;  // cannot wait: take what came; the exit status decides
    if (ready == 0) continue;     // the loop head sees whether the time is up
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return bytes;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
}

int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// The reply of a child that finished; nothing when no child could be started.
std::optional<std::string> forkAndRun(const std::function<std::string()>& work, const ChildRead& read) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return std::nullopt;
  std::fflush(nullptr);  // buffered output is written once, not once more by the child
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(work, fds[1]);
  }
  ::close(fds[1]);
  const std::optional<std::string> reply = readUntilClosed(fds[0], std::chrono::steady_clock::now() + read.timeout);
  ::close(fds[0]);
  if (!reply) {
    ::kill(pid, SIGKILL);
    waitFor(pid);
    throwHung(read);
  }
  const int status = waitFor(pid);
  if (WIFSIGNALED(status)) throwCrashed(read, describeSignal(WTERMSIG(status)));
  if (WEXITSTATUS(status) != 0) throwCrashed(read, "exit status " + std::to_string(WEXITSTATUS(status)));
  if (reply->empty()) throwCrashed(read, "it ended without a reply");
  return reply;
}

}  // namespace

std::string runInChild(const std::function<std::string()>& work, const ChildRead& read) {
  const std::optional<std::string> reply = forkAndRun(work, read);
  if (!reply) return work();  // cannot isolate: read in this process
  return decodeReply(*reply, read);
}

void requireSurvivesInChild(const std::function<void()>& work, const ChildRead& read) {
  forkAndRun(
      [&] {
        work();
        return std::string();
      },
      read);
}

}  // namespace bodymodel::detail
