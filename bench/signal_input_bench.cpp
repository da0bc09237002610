// Reading measured data (issue 19 speed target: < 0.3 s): a 10 MB .mat struct field
// (bearing.gs, MATLAB v5, uncompressed, written here by the Level 5 MAT-file layout) and a 20 MB
// headerless tab-separated text file of 4 channels (IMS layout), one channel selected. Both
// through io::read_signal_file, the entry point every command uses. Counter: MB/s of file read.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "raceway/io/signal_input.hpp"

namespace {

namespace fs = std::filesystem;

void put_u32(std::string& out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out += static_cast<char>((v >> (8 * b)) & 0xFF);
}

void put_element(std::string& out, std::uint32_t type, const std::string& data) {
  put_u32(out, type);
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  out += data;
  out.append((8 - data.size() % 8) % 8, '\0');
}

// miMATRIX of class `cls` (6 double, 2 struct) with dims 1×n and `name`, then `payload`.
std::string matrix(std::uint32_t cls, std::uint32_t rows, std::uint32_t cols,
                   const std::string& name, const std::string& payload) {
  std::string flags, dims, body;
  put_u32(flags, cls);
  put_u32(flags, 0);
  put_u32(dims, rows);
  put_u32(dims, cols);
  put_element(body, 6, flags);  // miUINT32
  put_element(body, 5, dims);   // miINT32
  put_element(body, 1, name);   // miINT8
  body += payload;
  std::string out;
  put_element(out, 14, body);
  return out;
}

std::string double_field(const std::vector<double>& values) {
  std::string real(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  std::string payload;
  put_element(payload, 9, real);  // miDOUBLE
  return matrix(6, static_cast<std::uint32_t>(values.size()), 1, "", payload);
}

// bearing = struct('gs', samples, 'sr', 48828): field-name length (small element), the names
// in 32-byte slots, then one miMATRIX per field.
std::string mfpt_struct_file(std::size_t samples) {
  std::vector<double> gs(samples);
  for (std::size_t n = 0; n < samples; ++n) gs[n] = std::sin(0.01 * static_cast<double>(n));
  std::string payload;
  put_u32(payload, (4u << 16) | 5u);  // small element: miINT32, 4 bytes
  put_u32(payload, 32);
  std::string names(64, '\0');
  names.replace(0, 2, "gs");
  names.replace(32, 2, "sr");
  put_element(payload, 1, names);
  payload += double_field(gs);
  payload += double_field({48828.0});
  std::string out = "MATLAB 5.0 MAT-file, raceway signal_input_bench";
  out.resize(116, ' ');
  out.append(8, '\0');
  out += std::string("\x00\x01", 2) + "IM";
  return out + matrix(2, 1, 1, "bearing", payload);
}

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("raceway_bench_" + std::to_string(::getpid()) + "_" + name);
}

void BM_MatStructField10MB(benchmark::State& state) {
  const fs::path path = scratch("mfpt.mat");
  std::ofstream(path, std::ios::binary) << mfpt_struct_file(10 * 1024 * 1024 / 8);
  raceway::io::SignalRequest request;
  request.signal = "bearing.gs";
  for (auto _ : state) {
    auto signal = raceway::io::read_signal_file(path.string(), request);
    benchmark::DoNotOptimize(signal.values.data());
  }
  state.counters["MB/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(fs::file_size(path)) / 1e6,
      benchmark::Counter::kIsRate);
  fs::remove(path);
}
BENCHMARK(BM_MatStructField10MB)->Unit(benchmark::kMillisecond);

void BM_HeaderlessText20MB(benchmark::State& state) {
  const fs::path path = scratch("ims.txt");
  {
    std::ofstream out(path);
    char line[128];
    std::size_t bytes = 0;
    for (std::size_t n = 0; bytes < 20'000'000; ++n) {
      const double x = std::sin(0.01 * static_cast<double>(n));
      const int length =
          std::snprintf(line, sizeof line, "%.6f\t%.6f\t%.6f\t%.6f\n", x, -x, 0.5 * x, 2 * x);
      out.write(line, length);
      bytes += static_cast<std::size_t>(length);
    }
  }
  raceway::io::SignalRequest request;
  request.column = 3;
  request.sample_rate = 20000.0;
  for (auto _ : state) {
    auto signal = raceway::io::read_signal_file(path.string(), request);
    benchmark::DoNotOptimize(signal.values.data());
  }
  state.counters["MB/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(fs::file_size(path)) / 1e6,
      benchmark::Counter::kIsRate);
  fs::remove(path);
}
BENCHMARK(BM_HeaderlessText20MB)->Unit(benchmark::kMillisecond);

}  // namespace
