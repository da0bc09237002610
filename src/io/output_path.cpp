#include "raceway/io/output_path.hpp"

#include <fmt/core.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "raceway/core/error.hpp"

namespace raceway::io {

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {};
  struct stat sb {};
  if (a.empty() || b.empty()) return false;
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

bool writes_through(const std::string& path) {
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0) return false;
  return S_ISCHR(s.st_mode) || S_ISFIFO(s.st_mode);
}

void check_output_path(const std::string& path, OutputKind kind,
                       const std::vector<std::string>& inputs, const std::string& option) {
  const SourceLocation where{"<command line>", 0};
  if (path.empty()) throw InputError(where, option, "\"\"", "an empty output path");
  for (const std::string& input : inputs) {
    if (same_file(path, input)) {
      throw InputError(where, option, path,
                       input == path ? "the output is the input file: writing it would destroy it"
                                     : fmt::format("the output is the same file as the input {}: "
                                                   "writing it would destroy it",
                                                   input),
                       "a different output file");
    }
  }
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0) return;  // a new file (its directory is checked later)
  if (S_ISDIR(s.st_mode)) {
    throw InputError(
        where, option, path, "is an existing directory",
        "a file name, e.g. " +
            (path.empty() || path.back() == '/' ? path + "results" : path + "/results") +
            (kind == OutputKind::hdf5 ? ".h5" : ".csv"));
  }
  if (S_ISREG(s.st_mode)) return;
  if (kind == OutputKind::text && (S_ISCHR(s.st_mode) || S_ISFIFO(s.st_mode))) return;
  throw InputError(where, option, path,
                   kind == OutputKind::hdf5
                       ? "is not a regular file (a FIFO, device or socket): an HDF5 file "
                         "must be a regular file"
                       : "is not a regular file, a character device or a FIFO",
                   kind == OutputKind::hdf5 ? "a regular file path, e.g. results.h5"
                                            : "a regular file path, or /dev/stdout");
}

void require_replaceable(const std::string& path) {
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0) return;
  if (!S_ISREG(s.st_mode)) {
    throw std::runtime_error(
        fmt::format("{}: exists and is not a regular file: not replacing it", path));
  }
}

}  // namespace raceway::io
