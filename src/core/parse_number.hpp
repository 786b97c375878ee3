// Reading a double from text by std::from_chars' rules, also where the standard library lacks
// the floating-point from_chars (the libc++ of the web build's emscripten).
#pragma once

#include <charconv>

namespace slerpviz {

// strtod on a copy of [first, last), held to from_chars' general format: no leading space or '+'
// (invalid_argument), "0x1p3" is the number 0 followed by "x1p3" (strtod would read hex),
// overflow and underflow to zero are result_out_of_range with v unchanged (subnormals are
// read). "inf" and "nan" are read as from_chars reads them; callers that want finite numbers check.
std::from_chars_result fromCharsByStrtod(const char* first, const char* last, double& v);

// std::from_chars(first, last, v) where the library has it, else fromCharsByStrtod.
inline std::from_chars_result parseDouble(const char* first, const char* last, double& v) {
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
    return std::from_chars(first, last, v);
#else
    return fromCharsByStrtod(first, last, v);
#endif
}

} // namespace slerpviz
