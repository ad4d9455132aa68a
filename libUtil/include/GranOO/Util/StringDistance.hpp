#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace Util {

// Edit distances between names, used to suggest the intended spelling when an input names an
// unknown plugin, attribute or function kind ("did you mean 'YoungModulus'?").
class StringDistance {
public:
  StringDistance() = delete;

  // Classic Levenshtein distance: the least number of single-character insertions, deletions
  // and substitutions turning a into b. Case-sensitive. O(|a|·|b|) time, O(|b|) memory.
  static std::size_t Levenshtein(const std::string& a, const std::string& b);

  // Up to maxCount candidates closest to word, compared case-insensitively, best first (ties by
  // name). A candidate qualifies when its distance is at most SuggestionThreshold(word) or when
  // one name contains the other (case-insensitive), so "Young" still finds "YoungModulus".
  static std::vector<std::string> ClosestNames(const std::string& word,
                                               const std::vector<std::string>& candidates,
                                               std::size_t maxCount = 3);

  // "did you mean 'A'?", "did you mean 'A' or 'B'?", "did you mean 'A', 'B' or 'C'?"; empty when
  // names is empty.
  static std::string DidYouMean(const std::vector<std::string>& names);

  // "'A', 'B', 'C'" (used in hints that list every known name).
  static std::string QuotedList(const std::vector<std::string>& names);

  // Largest distance still worth suggesting: about a third of the word, at least 2.
  static std::size_t SuggestionThreshold(const std::string& word);

  static std::string ToLower(const std::string& text);
};

} // namespace Util
