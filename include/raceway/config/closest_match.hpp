// "Did you mean …?": the closest of a set of names to a misspelt one (edit distance), for the
// messages of every reader. Free of toml++, so layers above config can use it.
#pragma once

#include <initializer_list>
#include <set>
#include <string>
#include <string_view>

namespace raceway::config {

/// The closest of `candidates` to `word` by edit distance, or "" when none is close enough.
std::string closest_match(std::string_view word,
                          std::initializer_list<std::string_view> candidates);
std::string closest_match(std::string_view word, const std::set<std::string>& candidates);

}  // namespace raceway::config
