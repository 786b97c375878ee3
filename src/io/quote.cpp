#include "quote.hpp"

#include <cstdio>

namespace slerpviz {

namespace {

// U+0080..U+009F in UTF-8 (C2 80..C2 9F): the C1 controls, CSI (U+009B) among them, which some
// terminals obey like ESC [.
bool isC1At(std::string_view t, size_t i) {
    return i + 1 < t.size() && static_cast<unsigned char>(t[i]) == 0xC2 &&
           static_cast<unsigned char>(t[i + 1]) >= 0x80 && static_cast<unsigned char>(t[i + 1]) <= 0x9F;
}

} // namespace

std::string clipped(std::string_view text, size_t max) {
    std::string out;
    size_t shown = 0;
    for (; shown < text.size() && shown < max; ++shown) {
        const unsigned char c = static_cast<unsigned char>(text[shown]);
        if (isC1At(text, shown)) { // both bytes shown escaped
            out += "\\xc2\\x";
            char buf[4];
            std::snprintf(buf, sizeof buf, "%02x", static_cast<unsigned char>(text[++shown]));
            out += buf;
        } else if (c < 0x20 || c == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        } else {
            out += char(c);
        }
    }
    // Do not end inside a UTF-8 sequence: drop continuation bytes left without their lead.
    if (shown < text.size()) {
        while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
        if (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0xC0) out.pop_back();
        out += "... (" + std::to_string(text.size()) + " bytes)";
    }
    return out;
}

std::string shownPath(std::string_view path) {
    bool plain = path.size() <= 2 * kQuoteMax && !path.empty();
    for (size_t i = 0; i < path.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(path[i]);
        if (c < 0x20 || c == 0x7f || isC1At(path, i)) plain = false;
    }
    return plain ? std::string(path) : quotedValue(path);
}

std::string quotedValue(std::string_view text, size_t max) {
    // Built by appending (GCC 12 warns falsely about "'" + std::string under -O2).
    std::string c = clipped(text, max);
    std::string out;
    out.reserve(c.size() + 4);
    out += '\'';
    if (text.size() <= max) {
        out += c;
        out += '\'';
        return out;
    }
    const size_t at = c.rfind("... (");
    out.append(c, 0, at);
    out += "...' ";
    out.append(c, at + 4, std::string::npos);
    return out;
}

} // namespace slerpviz
