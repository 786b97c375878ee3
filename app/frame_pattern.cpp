// Frame patterns (see frame_pattern.hpp).
#include "frame_pattern.hpp"

#include <regex>

namespace slerpviz {

std::string FramePattern::at(long long i) const {
    std::string num = std::to_string(i);
    if (int(num.size()) < width) num.insert(0, size_t(width) - num.size(), '0');
    return prefix + num + suffix;
}

std::optional<FramePattern> parseFramePattern(const std::string& name, std::string& error) {
    error.clear();
    // "%%", a printf number "%d" / "%04d" / "%4d" (ffmpeg pads both with zeros), or "{}" / "{04}".
    static const std::regex re(R"(%%|%(\d*)d|\{(\d*)\})");
    std::optional<FramePattern> found;
    bool printfStyle = false;
    size_t at = 0, end = 0;
    for (auto it = std::sregex_iterator(name.begin(), name.end(), re); it != std::sregex_iterator();
         ++it) {
        const std::smatch& m = *it;
        if (m.str() == "%%") continue;
        if (found) {
            error = "one frame number a name, not two";
            return std::nullopt;
        }
        printfStyle = m[1].matched;
        const std::string digits = printfStyle ? m[1].str() : m[2].str();
        // More than 2 digits is a width over 9 whatever they say ("{0004}" included).
        if (digits.size() > 2 || (!digits.empty() && std::stoi(digits) > kMaxNumberWidth)) {
            error = "the number's width must be at most 9 digits ({09}, %09d)";
            return std::nullopt;
        }
        found = FramePattern{{}, {}, digits.empty() ? 0 : std::stoi(digits)};
        at = size_t(m.position());
        end = at + size_t(m.length());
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
