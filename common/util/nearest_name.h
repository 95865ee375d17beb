#pragma once
// "Did you mean …?" for misspelt names (flags, subcommands, settings): the
// candidate with the smallest optimal-string-alignment distance (Levenshtein
// with adjacent transpositions; Damerau, "A technique for computer detection and
// correction of spelling errors", CACM 1964), if it is close enough to be a typo.
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace duo {

inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// The closest candidate within a third of the name's length (at least 1, at
// most 3 edits), or "" when none is that close.
inline std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates) {
  const std::size_t allowed = std::clamp<std::size_t>(name.size() / 3, 1, 3);
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& c : candidates)
    if (const std::size_t d = edit_distance(name, c); d < best_distance) best = c, best_distance = d;
  return best;
}

// " (did you mean 'x'?)", or "" when nothing is close.
inline std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string near = nearest_name(name, candidates);
  return near.empty() ? "" : " (did you mean '" + near + "'?)";
}

}  // namespace duo
