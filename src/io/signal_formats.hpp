// The format readers behind io::read_signal_file (include/raceway/io/signal_input.hpp); private
// to src/io. Each reader fills name, unit, values, scalars and, when the file gives it, the
// sample rate (0 otherwise: read_signal_file then asks for --sample-rate); read_signal_file
// applies the request's rate, the scale and the common checks.
#pragma once

#include <string>
#include <vector>

#include "raceway/core/error.hpp"
#include "raceway/io/signal_input.hpp"

namespace raceway::io::formats {

/// InputError at {path, 0} (the line unknown or irrelevant).
[[noreturn]] void fail(const std::string& path, const std::string& key, const std::string& value,
                       const std::string& problem, const std::string& valid = {});

/// "a, b, c" (at most `limit` names, then "… (N in all)").
std::string joined(const std::vector<std::string>& names, std::size_t limit = 40);

// MATLAB .mat (v5 and v7.3) through libmatio: src/io/mat_signal.cpp.
SampledSignal read_mat(const std::string& path, const SignalRequest& request);
std::vector<SignalListing> list_mat(const std::string& path);

// WAV/FLAC/AIFF/Ogg through libsndfile: src/io/audio_signal.cpp.
SampledSignal read_audio(const std::string& path, const SignalRequest& request);
std::vector<SignalListing> list_audio(const std::string& path);

// Universal File Format dataset 58 (ASCII) and 58b (binary): src/io/uff_signal.cpp.
SampledSignal read_uff(const std::string& path, const SignalRequest& request);
std::vector<SignalListing> list_uff(const std::string& path);

}  // namespace raceway::io::formats
