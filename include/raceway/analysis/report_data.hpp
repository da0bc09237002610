// The numbers behind `raceway report` (docs/report.md): everything a figure shows is computed
// here in C++ with the signal layer (spectra, envelope, peaks and fault-family labels,
// statistics, decimation for plotting) and handed to python/raceway_report.py as one JSON
// document, so the plotting script only draws and the figures agree with `raceway analyze`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace raceway::app {

struct ReportDataOptions {
  std::string signal;  ///< channel for spectrum, envelope, histogram ("" = first acceleration)
  std::string body;    ///< body for the orbit / phase plane ("" = the signal's body)
};

/// True when `path` is a CSV written by `raceway curve` (recognised by its header line).
bool is_curve_csv(const std::string& path);

/// Report data of a results file (HDF5 or CSV, io::read_results). InputError naming the file
/// or option when it is not a results file or a named channel/body is absent.
nlohmann::json results_report_data(const std::string& path, const ReportDataOptions& options);

/// Report data of a `raceway curve` CSV. InputError naming the file and line on a bad row.
nlohmann::json curve_report_data(const std::string& path);

}  // namespace raceway::app
