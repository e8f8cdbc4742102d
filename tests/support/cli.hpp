#pragma once
// Runs the built papilio binary as a user would, capturing exit status, stdout and stderr.
#include <filesystem>
#include <string>
#include <vector>

namespace papilio::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `papilio args...` with stdin from /dev/null; arguments are passed without a shell.
CliResult run_papilio(const std::vector<std::string>& args);

}  // namespace papilio::test
