// Runs the real `raceway` executable for CLI tests and captures its output and exit code.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/test_paths.hpp"

namespace raceway::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Run `raceway ARGS` (ARGS already shell-quoted) from the source directory.
inline CliResult run_cli(const std::string& args) {
  char err_path[] = "/tmp/raceway_cli_err_XXXXXX";
  const int fd = mkstemp(err_path);
  if (fd >= 0) close(fd);
  const std::string command = std::string("cd '") + RACEWAY_SOURCE_DIR + "' && '" +
                              RACEWAY_CLI_PATH + "' " + args + " 2>'" + err_path + "'";
  CliResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  std::stringstream text;
  text << err.rdbuf();
  result.err = text.str();
  std::remove(err_path);
  return result;
}

/// The JSON that a successful run printed; a failed expectation (and an empty object) otherwise.
inline nlohmann::json json_of(const CliResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

}  // namespace raceway::test
