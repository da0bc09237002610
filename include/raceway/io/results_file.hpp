// Simulation results on disk: a streaming writer (HDF5 or CSV) and a reader for both.
//
// DESIGN.md §3: outputs carry units; results are written to a temporary file and renamed when
// complete, so that a file under its final name is always finished (a sweep that finds it can
// skip the case on a rerun). A run that diverges is still renamed, but marked complete = 0 with
// the reason in `status`. The file layout is documented in docs/results.md.
//
// The writer sits at the end of the integrator's output loop (issue #4): append() copies one
// sample into a preallocated chunk buffer and only touches the disk once per chunk, so the
// recorder costs nothing measurable next to the right-hand side.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace raceway::io {

/// One recorded signal.
///
/// Names are unique within a file, non-empty, without leading or trailing spaces, and may not
/// contain '/', ',', '[', ']', '=' or control characters ('/' would make an HDF5 subgroup, the
/// others would break the CSV header); "." and ".." are not names. The unit is required (use "1"
/// for a dimensionless signal, "rad" for angles) and may not contain ',', '[', ']' or control
/// characters. The writer throws std::invalid_argument on a bad channel.
struct Channel {
  std::string name;         ///< dotted path, e.g. "shaft.x", "bearing_1.force.x"
  std::string unit;         ///< SI unit symbol, e.g. "m", "N", "m/s^2", "rad"
  std::string description;  ///< free text for a human reader, may be empty
};

enum class ResultsFormat { hdf5, csv };

/// Samples buffered between writes by default (0.2 s at 20 kHz).
inline constexpr std::size_t kDefaultChunkRows = 4096;

/// How the signal samples are stored (case files: [output] precision, compression).
struct SignalStorage {
  /// float32 halves the file (7 significant digits: 1e-7 relative, far below any sensor's
  /// noise); the time axis stays float64 either way.
  bool float32 = false;
  /// HDF5 only: shuffle + gzip level 1 on /signals (slower writing, ~20 % smaller for float64).
  bool compress = false;
};

/// What the file records about the run besides the signals. Attribute keys are made of
/// letters, digits, '_', '.' and '-'; the keys program_version, config_path, config_text,
/// complete and status are set by the writer itself and may not be used.
struct RunMetadata {
  std::string program_version;  ///< "raceway 0.1.0"
  std::string config_path;      ///< case file as given on the command line
  std::string config_text;      ///< the resolved configuration (TOML text), stored verbatim
  std::vector<std::pair<std::string, std::string>> text_attributes;  ///< {"integrator", "arkode"}
  std::vector<std::pair<std::string, double>> numeric_attributes;    ///< {"sample_rate", 20000}
};

/// Streams samples of a fixed set of channels to `path + ".partial"` and renames it to `path`
/// in finish(). Not thread-safe: one writer per thread (writers in different threads are fine,
/// Debian's serial HDF5 is built thread-safe).
class ResultsWriter {
 public:
  /// \param path        final file name; the data goes to `path + ".partial"` until finish()
  /// \param channels    the signals recorded at every sample, in file order
  /// \param metadata    stored as root attributes (HDF5) or leading '#' lines (CSV)
  /// \param format      hdf5 (default) or csv, independent of the extension of `path`
  /// \param chunk_rows  samples buffered between writes, 1 to 2^20 (also the HDF5 chunk
  ///                    length); a process killed mid-run loses at most this many samples
  /// Throws raceway::InputError naming the path when the file cannot be created (missing
  /// directory, no permission) and std::invalid_argument for a bad channel, attribute key or
  /// chunk_rows.
  /// \param storage     sample type and compression of the signals
  ResultsWriter(std::string path, std::vector<Channel> channels, RunMetadata metadata,
                ResultsFormat format = ResultsFormat::hdf5,
                std::size_t chunk_rows = kDefaultChunkRows, SignalStorage storage = {});
  /// Without finish() (an exception is unwinding past the run): closes and deletes the
  /// .partial file, so that no half-written file is mistaken for a result.
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  std::size_t channel_count() const;

  /// Record one sample. \param time [s] \param values one per channel, in channel order, in
  /// the channel's unit (dim channel_count(), else std::invalid_argument). No allocation;
  /// writes a chunk to disk every chunk_rows calls (std::runtime_error naming the file if that
  /// fails, e.g. disk full). Non-finite values are recorded as they are.
  void append(double time, std::span<const double> values);

  /// Samples appended so far (written or still buffered).
  std::size_t rows() const;

  /// Add or replace a root attribute; allowed any time before finish() (e.g. integrator
  /// statistics known only at the end). A key holds one value: setting it as a number
  /// replaces an earlier text value and vice versa.
  void set_attribute(const std::string& key, const std::string& value);
  void set_attribute(const std::string& key, double value);

  /// Write the buffered samples, store complete (1 or 0) and the status message, close the
  /// file, sync it to disk and rename `.partial` to `path` (replacing an older file of that
  /// name atomically). Call with complete = false for a diverged run: what was recorded is kept.
  /// Throws std::runtime_error naming the file on an I/O failure (the .partial is then
  /// deleted by the destructor); std::logic_error when called twice.
  void finish(bool complete, const std::string& status_message);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// A results file read back into memory.
struct ResultsData {
  std::vector<double> time;                            ///< [s], dim rows
  std::vector<Channel> channels;                       ///< in file order
  std::vector<std::vector<double>> values;             ///< values[c][row], dim channels x rows
  std::map<std::string, std::string> text_attributes;  ///< program_version, config_path,
                                                       ///< config_text, status, user keys
  std::map<std::string, double> numeric_attributes;    ///< complete (1 or 0), user keys
  std::string path;                                    ///< the file read, named in errors

  /// The samples of the channel called `name`. Throws raceway::InputError naming the file,
  /// the closest names and the known channels when there is none.
  const std::vector<double>& signal(const std::string& name) const;
};

/// Read a file written by ResultsWriter (or any HDF5/CSV file of the same layout). The format
/// is recognised by content (HDF5 signature), so a `.partial` file can be inspected too.
/// Throws raceway::InputError naming the file (and the line or dataset) on any failure.
ResultsData read_results(const std::string& path);

}  // namespace raceway::io
