// "Did you mean" for names a user typed: parameters, pipelines, presets, subcommands.
#pragma once

#include <string>
#include <vector>

namespace agrimap::pipeline {

// The candidate closest to `word` by edit distance (insertions, deletions, substitutions and
// swaps of neighbours, case-insensitive), when it is close enough to be a typo: at most one
// edit for words up to 4 letters, else a third of the word's length; or a candidate that
// starts with `word`. "" when none is.
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" for closest_name(), or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace agrimap::pipeline
