// fromCharsByStrtod: see parse_number.hpp.
#include "parse_number.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace slerpviz {

std::from_chars_result fromCharsByStrtod(const char* first, const char* last, double& v) {
    std::string copy(first, last); // strtod needs the terminating NUL
    const size_t sign = !copy.empty() && copy[0] == '-' ? 1 : 0;
    if (copy.size() <= sign || copy[sign] == '+' ||
        std::isspace(static_cast<unsigned char>(copy[sign])))
        return {first, std::errc::invalid_argument};
    if (copy.size() > sign + 1 && copy[sign] == '0' && (copy[sign + 1] == 'x' || copy[sign + 1] == 'X'))
        copy.resize(sign + 1);
    errno = 0;
    char* end = nullptr;
    const double d = std::strtod(copy.c_str(), &end);
    if (end == copy.c_str()) return {first, std::errc::invalid_argument};
    const char* ptr = first + (end - copy.c_str());
    // strtod also says ERANGE for a subnormal result, which from_chars returns as it is.
    if (errno == ERANGE && (d == 0.0 || std::isinf(d))) return {ptr, std::errc::result_out_of_range};
    v = d;
    return {ptr, std::errc()};
}

} // namespace slerpviz
