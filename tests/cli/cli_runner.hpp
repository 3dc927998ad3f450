// SPDX-License-Identifier: Apache-2.0
#pragma once
// Runs the built `ssrzson` through the shell and captures its exit code and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/test_support.hpp"

namespace ssr::testing {

struct CliRun {
  int exit_code = -1;  ///< -1 when it died of a signal (a crash)
  std::string output;  ///< stdout and stderr
};

/// Runs `shell_command` and returns its exit code and what it wrote to stdout.
inline CliRun run_shell(const std::string& shell_command) {
  CliRun run;
  FILE* pipe = popen(shell_command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline CliRun run_cli(const std::string& args) {
  return run_shell(std::string(SSR_CLI_PATH).append(" ").append(args).append(" 2>&1"));
}

struct SplitCliRun {
  int exit_code = -1;
  std::string out;  ///< stdout alone
  std::string err;  ///< stderr alone
};

/// Like run_cli, with stdout and stderr kept apart (stderr goes through a file).
inline SplitCliRun run_cli_split(const std::string& args) {
  static const auto dir = test_support::scratch_dir("cli_stderr");
  const auto err_file = dir / "stderr.txt";
  const CliRun run = run_shell(std::string(SSR_CLI_PATH).append(" ").append(args).append(" 2>").append(
      err_file.string()));
  std::ostringstream err;
  err << std::ifstream(err_file).rdbuf();
  std::filesystem::remove(err_file);
  return {run.exit_code, run.output, err.str()};
}

}  // namespace ssr::testing
