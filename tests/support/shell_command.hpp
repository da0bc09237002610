// Runs a shell command for tests that drive executables (the CLI, mpirun, /usr/bin/python3)
// and captures stdout, stderr and the exit code.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace raceway::test {

struct CommandResult {
  int exit_code = -1;  ///< the command's exit status, −1 if it did not exit normally
  std::string out;
  std::string err;
};

/// The whole content of a file ("" if it cannot be read).
inline std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `text` in single quotes for /bin/sh (built by append: GCC 12's -Wrestrict misfires on
/// "'" + std::string).
inline std::string quoted(const std::string& text) {
  std::string q(1, '\'');
  q.append(text).push_back('\'');
  return q;
}

/// Run `command` with /bin/sh; stderr goes through a temporary file.
inline CommandResult run_shell(const std::string& command) {
  char err_path[] = "/tmp/raceway_test_err_XXXXXX";
  const int fd = mkstemp(err_path);
  if (fd >= 0) close(fd);
  CommandResult result;
  FILE* pipe = popen((command + " 2>'" + err_path + "'").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = read_text_file(err_path);
  std::remove(err_path);
  return result;
}

}  // namespace raceway::test
