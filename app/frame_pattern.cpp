// Frame patterns (see frame_pattern.hpp).
#include "frame_pattern.hpp"

#include <cctype>

namespace slerpviz {

std::string FramePattern::at(long long i) const {
    std::string num = std::to_string(i);
    if (int(num.size()) < width) num.insert(0, size_t(width) - num.size(), '0');
    return prefix + num + suffix;
}

namespace {
// The number at i: "%d" / "%04d" / "%4d" (ffmpeg pads both with zeros) or "{}" / "{04}". Its end
// (one past the 'd' or '}') and its digits, or 0 when there is none at i.
size_t numberEndAt(const std::string& name, size_t i, std::string& digits) {
    if (name[i] != '%' && name[i] != '{') return 0;
    const char close = name[i] == '%' ? 'd' : '}';
    size_t j = i + 1;
    while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j])))
        ++j;
    if (j == name.size() || name[j] != close) return 0;
    digits = name.substr(i + 1, j - i - 1);
    return j + 1;
}
} // namespace

std::optional<FramePattern> parseFramePattern(const std::string& name, std::string& error) {
    error.clear();
    // One pass from the left, as a regex search for "%%|%(\d*)d|\{(\d*)\}" would go (libstdc++'s
    // std::regex recursed once a character: a 40,000-digit "{000...}" overflowed the stack).
    // Each digit is read once: a run that is no number ends at a character that is no '%' or '{'.
    std::optional<FramePattern> found;
    bool printfStyle = false;
    size_t at = 0, end = 0;
    for (size_t i = 0; i < name.size();) {
        if (name.compare(i, 2, "%%") == 0) {
            i += 2;
            continue;
        }
        std::string digits;
        const size_t e = numberEndAt(name, i, digits);
        if (e == 0) {
            ++i;
            continue;
        }
        if (found) {
            error = "one frame number a name, not two";
            return std::nullopt;
        }
        printfStyle = name[i] == '%';
        // More than 2 digits is a width over 9 whatever they say ("{0004}" included).
        if (digits.size() > 2 || (!digits.empty() && std::stoi(digits) > kMaxNumberWidth)) {
            error = "the number's width must be at most 9 digits ({09}, %09d)";
            return std::nullopt;
        }
        found = FramePattern{{}, {}, digits.empty() ? 0 : std::stoi(digits)};
        at = i;
        end = i = e;
    }
    if (!found) return std::nullopt;
    found->prefix = name.substr(0, at);
    found->suffix = name.substr(end);
    if (printfStyle)
        for (std::string* part : {&found->prefix, &found->suffix})
            for (size_t i = part->find("%%"); i != std::string::npos; i = part->find("%%", i + 1))
                part->erase(i, 1);
    return found;
}

} // namespace slerpviz
