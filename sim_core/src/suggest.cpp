#include "marops/core/suggest.hpp"

#include <algorithm>
#include <atomic>
#include <utility>

namespace marops {

namespace {
std::atomic<std::uint64_t> comparisons_{0};
std::atomic<std::uint64_t> cells_{0};
}  // namespace

std::size_t bounded_edit_distance(const std::string& a, const std::string& b, std::size_t limit) {
  const std::size_t n = a.size(), m = b.size();
  const std::size_t over = limit + 1;
  if ((n > m ? n - m : m - n) > limit) return over;
  // prev/cur hold row i of the table; entries outside the band |i - j| <= limit count as "over".
  std::vector<std::size_t> prev(m + 1, over), cur(m + 1, over);
  for (std::size_t j = 0; j <= std::min(m, limit); ++j) prev[j] = j;
  std::uint64_t cells = 0;
  for (std::size_t i = 1; i <= n; ++i) {
    const std::size_t lo = i > limit ? i - limit : 1;
    const std::size_t hi = std::min(m, i + limit);
    std::fill(cur.begin(), cur.end(), over);
    cur[0] = i <= limit ? i : over;
    std::size_t row_min = cur[0];
    for (std::size_t j = lo; j <= hi; ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      const std::size_t d = std::min({prev[j] + 1, cur[j - 1] + 1, sub, over});
      cur[j] = d;
      row_min = std::min(row_min, d);
    }
    cells += hi >= lo ? hi - lo + 1 : 0;
    std::swap(prev, cur);
    if (row_min > limit) {
      cells_ += cells;
      return over;
    }
  }
  cells_ += cells;
  return std::min(prev[m], over);
}

std::vector<std::string> closest_names(const std::string& name, const std::vector<std::string>& candidates,
                                       std::size_t max_count) {
  if (name.size() > max_suggestion_name_length) return {};
  const std::size_t limit = std::max<std::size_t>(3, name.size() / 2);
  std::vector<std::pair<std::size_t, const std::string*>> scored;
  for (const auto& c : candidates) {
    ++comparisons_;
    const bool contains = c.find(name) != std::string::npos || name.find(c) != std::string::npos;
    const std::size_t length_difference = c.size() > name.size() ? c.size() - name.size() : name.size() - c.size();
    if (!contains && length_difference > limit) continue;
    std::size_t d = bounded_edit_distance(name, c, limit);
    // Names containing the query (or contained in it) are good suggestions even when long.
    if (contains) d = std::min<std::size_t>(d, 2);
    if (d <= limit) scored.emplace_back(d, &c);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (const auto& [d, c] : scored) {
    if (out.size() >= max_count) break;
    out.push_back(*c);
  }
  return out;
}

SuggestionWork suggestion_work() { return SuggestionWork{comparisons_.load(), cells_.load()}; }

std::string quoted_name(const std::string& name, std::size_t at_most) {
  if (name.size() <= at_most) return name;
  return name.substr(0, at_most) + "... (" + std::to_string(name.size()) + " characters)";
}

}  // namespace marops
