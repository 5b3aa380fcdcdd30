#pragma once
// "Did you mean" lists: the names of a candidate list closest to a name that matched nothing. The cost is bounded
// whatever the input: a name longer than max_suggestion_name_length gets no suggestions and costs no comparison; a
// candidate whose length differs from the name's by more than the acceptance limit is skipped without computing a
// distance; the edit distance itself is computed in a band of that limit around the diagonal and stops as soon as
// every entry of a row is above the limit. The work done is observable (suggestion_work), so tests can count it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace marops {

// Longer names are not searched (no variable, instance, type or key of the project comes near this length).
constexpr std::size_t max_suggestion_name_length = 256;

// Levenshtein distance of a and b when it is at most limit, else limit + 1 (computed in a band of width 2 limit + 1,
// with an early exit).
std::size_t bounded_edit_distance(const std::string& a, const std::string& b, std::size_t limit);

// Up to max_count names from candidates closest to name: edit distance at most max(3, |name| / 2), names containing
// the name (or contained in it) counted as distance 2; closest first, ties in candidate order.
std::vector<std::string> closest_names(const std::string& name, const std::vector<std::string>& candidates,
                                       std::size_t max_count = 3);

// The work every closest_names call in this process has done so far (all threads): candidates compared with the name
// (each a substring test, then a banded distance unless the length filter skips it), and cells of distance tables
// computed.
struct SuggestionWork {
  std::uint64_t comparisons = 0;
  std::uint64_t cells = 0;
};
SuggestionWork suggestion_work();

// For messages that quote a name the user gave: the name itself, or its first characters and its length.
std::string quoted_name(const std::string& name, std::size_t at_most = 80);

}  // namespace marops
