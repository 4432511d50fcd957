#pragma once
/// @file Text helpers for messages about user input: the "did you mean" hint and braced lists
/// (docs/style.md §5), shared by the readers (io/) and the engines that compile their specs.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ferro {

/// Optimal-string-alignment edit distance, ASCII case-insensitive.
int EditDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is close enough to be a likely typo: a single character
/// only matches case-insensitively; longer words allow one edit per three characters (at least one).
std::optional<std::string> ClosestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// "{a, b, c}".
std::string JoinBraced(const std::vector<std::string>& items);

/// `text` without a leading UTF-8 byte-order mark (spreadsheets write one; it is not part of the
/// first line).
std::string_view WithoutByteOrderMark(std::string_view text);

}  // namespace ferro
