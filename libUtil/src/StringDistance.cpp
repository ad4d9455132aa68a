#include "GranOO/Util/StringDistance.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace Util {

std::size_t StringDistance::Levenshtein(const std::string& a, const std::string& b) {
  // row[j] holds the distance between the first i characters of a and the first j of b.
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0]; // distance(i-1, j-1)
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j]; // distance(i-1, j)
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string StringDistance::ToLower(const std::string& text) {
  std::string lower(text);
  for (char& c : lower)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

std::size_t StringDistance::SuggestionThreshold(const std::string& word) {
  return std::max<std::size_t>(2, word.size() / 3);
}

std::vector<std::string> StringDistance::ClosestNames(const std::string& word,
                                                      const std::vector<std::string>& candidates,
                                                      std::size_t maxCount) {
  const std::string lowerWord = ToLower(word);
  const std::size_t threshold = SuggestionThreshold(word);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const std::string& candidate : candidates) {
    const std::string lowerCandidate = ToLower(candidate);
    const std::size_t distance = Levenshtein(lowerWord, lowerCandidate);
    const bool contains =
        !lowerWord.empty() && (lowerCandidate.find(lowerWord) != std::string::npos ||
                               lowerWord.find(lowerCandidate) != std::string::npos);
    if (distance <= threshold || contains) scored.emplace_back(distance, candidate);
  }
  std::sort(scored.begin(), scored.end());
  scored.erase(std::unique(scored.begin(), scored.end()), scored.end());
  std::vector<std::string> names;
  for (std::size_t i = 0; i < scored.size() && i < maxCount; ++i)
    names.push_back(scored[i].second);
  return names;
}

std::string StringDistance::QuotedList(const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) list += ", ";
    list += '\'' + names[i] + '\'';
  }
  return list;
}

std::string StringDistance::DidYouMean(const std::vector<std::string>& names) {
  if (names.empty()) return {};
  std::string text = "did you mean ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += (i + 1 == names.size()) ? " or " : ", ";
    text += '\'' + names[i] + '\'';
  }
  return text + '?';
}

} // namespace Util
