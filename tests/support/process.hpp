#pragma once
// Runs a real executable for CLI tests and captures what a user would see.
#include <string>
#include <vector>

namespace cg::test {

struct ProcessResult {
  int exit_code = -1;  // the exit status, or 128 + signal number when killed by a signal
  std::string out;
  std::string err;
};

// Runs `argv` (argv[0] is the executable path) in `working_dir` (empty: the current one) with
// the environment changes `env` ("NAME=value", or "NAME=" to unset) and `stdin_text` as input.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& working_dir = "",
                          const std::vector<std::string>& env = {}, const std::string& stdin_text = "");

}  // namespace cg::test
