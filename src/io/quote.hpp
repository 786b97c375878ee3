// A user-given value in a message: at most ~80 characters of it, so that a 5 MB string or a
// 128 KB flag is never echoed whole, and control characters cannot garble the terminal.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace slerpviz {

inline constexpr size_t kQuoteMax = 80;

// 'text' in single quotes; longer than max: its first max characters, then "…' (N bytes)".
// Bytes below 0x20 and 0x7f are shown as \xNN, and so are the C1 controls (U+0080..U+009F).
std::string quotedValue(std::string_view text, size_t max = kQuoteMax);

// A file's name in a message: as it is when it is printable and at most 2 * kQuoteMax bytes (so
// that messages about ordinary files read naturally), else quotedValue (a name from a hostile
// file cannot retitle or clear the terminal, or split the one-line message).
std::string shownPath(std::string_view path);

// The same without the quotes (for values that are already numbers or JSON).
std::string clipped(std::string_view text, size_t max = kQuoteMax);

} // namespace slerpviz
