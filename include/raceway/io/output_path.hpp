// Outputs never destroy inputs (issue 17 findings 8, 9, 18): every command that writes a file
// checks its output path before any work.
//  - an output that is the same file as one of the command's inputs (device + inode, so
//    another spelling, a hard link or a symbolic link of the input counts) is refused;
//  - an existing directory is refused;
//  - an HDF5 output must be a regular file (or not exist yet): a FIFO or a device is refused;
//  - a text output (CSV) may name an existing character device or FIFO (/dev/stdout,
//    /dev/null): it is then written through, in place, never renamed over or replaced.
// Refusals are raceway::InputError (exit code 2) naming the option.
#pragma once

#include <string>
#include <vector>

namespace raceway::io {

enum class OutputKind { hdf5, text };

/// True when a and b name the same existing file (same device and inode).
bool same_file(const std::string& a, const std::string& b);

/// True when `path` exists and is a character device or a FIFO: a text output writes it in
/// place (no temporary file, no rename, no fsync).
bool writes_through(const std::string& path);

/// Check an output path before any work: not a directory, not one of `inputs` (empty
/// entries are skipped), and for HDF5 nothing but a regular file. InputError at
/// "<command line>", key `option`, otherwise.
void check_output_path(const std::string& path, OutputKind kind,
                       const std::vector<std::string>& inputs, const std::string& option = "-o");

/// Throws std::runtime_error when `path` exists and is not a regular file: rename(2) onto it
/// would replace a device, a FIFO or a directory entry that is not ours. Called right before
/// every rename into place.
void require_replaceable(const std::string& path);

}  // namespace raceway::io
