// A user-given value in a message: at most ~80 characters of it, so that a 5 MB string or a
// 128 KB flag is never echoed whole, and control characters cannot garble the terminal.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace slerpviz {

inline constexpr size_t kQuoteMax = 80;

// 'text' in single quotes; longer than max: its first max characters, then "…' (N bytes)".
// Bytes below 0x20 and 0x7f are shown as \xNN.
std::string quotedValue(std::string_view text, size_t max = kQuoteMax);

// The same without the quotes (for values that are already numbers or JSON).
std::string clipped(std::string_view text, size_t max = kQuoteMax);

} // namespace slerpviz
