#pragma once
// Running the `bodymodel` program from a test, as a user's shell would.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace bodymodel::test {

struct ProgramRun {
  int status = -1;  // exit status; -1 when ended by a signal
  std::string out;  // what `redirect` captured
};

// The program with `arguments`; `redirect` picks what is captured (default: stdout and stderr).
inline ProgramRun runProgram(const std::string& arguments, const std::string& redirect = "2>&1") {
  ProgramRun r;
  FILE* pipe = popen((std::string(BODYMODEL_BINARY_PATH) + " " + arguments + " " + redirect).c_str(), "r");
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) r.out += buffer;
  const int raw = pipe ? pclose(pipe) : -1;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

}  // namespace bodymodel::test
