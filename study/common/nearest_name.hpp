// The nearest known name to a misspelt one, for "did you mean" in error messages.
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace repose::study {

// Levenshtein distance: insertions, deletions and substitutions of one character.
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The candidate closest to name, if it is close enough to be a typo (at most 3 edits, or half
// the name's length for long names).
inline std::optional<std::string> nearest_name(const std::string& name,
                                               const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = static_cast<std::size_t>(-1);
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  if (!best || best_distance > std::max<std::size_t>(3, name.size() / 2)) return std::nullopt;
  return best;
}

}  // namespace repose::study
