// The BVH reader (see bvh_reader.hpp): a tokenizer that keeps line numbers, an iterative parser
// of the hierarchy (no recursion: a hostile file nested a million deep must not overflow the
// stack), then the MOTION rows, checked one by one against the channels the hierarchy declared.
#include "bvh_reader.hpp"

#include "core/parse_number.hpp"
#include "io/quote.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

namespace slerpviz {
namespace {

struct Token {
    std::string_view text;
    int line = 0;
};

enum class Channel { Xpos, Ypos, Zpos, Xrot, Yrot, Zrot };

std::optional<Channel> parseChannel(std::string_view t) {
    // Case-blind: exporters agree on the names, not always on their case.
    static constexpr std::pair<const char*, Channel> kNames[] = {
        {"xposition", Channel::Xpos}, {"yposition", Channel::Ypos}, {"zposition", Channel::Zpos},
        {"xrotation", Channel::Xrot}, {"yrotation", Channel::Yrot}, {"zrotation", Channel::Zrot}};
    for (const auto& [name, c] : kNames) {
        std::string_view n(name);
        if (n.size() != t.size()) continue;
        bool same = true;
        for (size_t i = 0; i < n.size() && same; ++i)
            same = char(std::tolower(static_cast<unsigned char>(t[i]))) == n[i];
        if (same) return c;
    }
    return std::nullopt;
}

bool isRotation(Channel c) { return c == Channel::Xrot || c == Channel::Yrot || c == Channel::Zrot; }
int axisOf(Channel c) { return int(c) % 3; }

// The text split into lines (CR before LF dropped, a UTF-8 byte order mark skipped).
std::vector<std::string_view> splitLines(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    std::vector<std::string_view> lines;
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        if (start == text.size() && start > 0) break; // the text ends with its last line's LF
        std::string_view l = text.substr(start, end - start);
        if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
        lines.push_back(l);
        if (end == text.size()) break;
        start = end + 1;
    }
    return lines;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

// Calls f(token) for each white-space separated token of the line; stops when f returns false.
template <class F> void forTokens(std::string_view l, F f) {
    size_t i = 0;
    while (i < l.size()) {
        while (i < l.size() && isSpace(l[i])) ++i;
        const size_t s = i;
        while (i < l.size() && !isSpace(l[i])) ++i;
        if (i > s && !f(l.substr(s, i - s))) return;
    }
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return s;
}

bool parseNumber(std::string_view t, double& v) {
    const auto r = parseDouble(t.data(), t.data() + t.size(), v);
    return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

struct JointDraft {
    int line = 0;
    bool hasOffset = false, hasChannels = false;
    std::vector<Channel> channels;
    size_t firstChannel = 0; // index of its first value in a data row
};

class Parser {
public:
    Parser(std::string_view text, const std::string& path) : path_(path), lines_(splitLines(text)) {}

    MotionRead run() {
        if (!parseHierarchy() || !parseMotion()) {
            result_.ok = false;
            result_.exitCode = 65;
            result_.motion = {};
            return std::move(result_);
        }
        result_.ok = true;
        return std::move(result_);
    }

private:
    const std::string& path_;
    std::vector<std::string_view> lines_;
    MotionRead result_;
    std::vector<Token> tokens_; // the hierarchy's, up to and including MOTION
    size_t next_ = 0;
    std::vector<JointDraft> drafts_;
    size_t channelCount_ = 0;
    size_t motionLine_ = 0; // index of the line holding MOTION

    bool error(int line, const std::string& what) {
        result_.error = shownPath(path_) + ":" + std::to_string(line) + ": " + what;
        return false;
    }

    // Tokens of the hierarchy, up to the token MOTION (which must end its line), or all of them.
    bool tokenize() {
        for (size_t i = 0; i < lines_.size(); ++i) {
            bool motion = false, after = false;
            forTokens(lines_[i], [&](std::string_view t) {
                if (motion) {
                    after = true;
                    return false;
                }
                tokens_.push_back({t, int(i + 1)});
                motion = t == "MOTION";
                return true;
            });
            if (after) return error(int(i + 1), "MOTION must end its line");
            if (motion) {
                motionLine_ = i;
                return true;
            }
        }
        motionLine_ = lines_.size(); // no MOTION: the hierarchy's parse says where it went wrong
        return true;
    }

    const Token* peek() const { return next_ < tokens_.size() ? &tokens_[next_] : nullptr; }
    Token take() { return tokens_[next_++]; }

    // A joint's name: one token on the ROOT/JOINT line, then "{" there or on the next line.
    bool jointHeader(const Token& keyword, int parent) {
        const Token* n = peek();
        if (!n || n->line != keyword.line || n->text == "{" || n->text == "MOTION")
            return error(keyword.line, std::string(keyword.text) + " needs a name on its line");
        const Token name = take();
        const Token* b = peek();
        if (b && b->line == keyword.line && b->text != "{")
            return error(keyword.line, "joint name " + quotedValue(name.text) +
                                           " is followed by " + quotedValue(b->text) +
                                           " (names have no spaces; '{' expected)");
        if (!b || b->text != "{")
            return error(keyword.line, "'{' expected after " + std::string(keyword.text) + " " +
                                           quotedValue(name.text));
        take();
        const std::string nm(name.text);
        if (auto it = firstLine_.find(nm); it != firstLine_.end())
            return error(keyword.line, "joint " + quotedValue(nm) + " given twice (first at line " +
                                           std::to_string(it->second) + ")");
        firstLine_[nm] = keyword.line;
        Joint j;
        j.name = nm;
        j.parent = parent;
        result_.motion.joints.push_back(std::move(j));
        JointDraft d;
        d.line = keyword.line;
        drafts_.push_back(d);
        return true;
    }
    std::map<std::string, int> firstLine_;

    bool offset(const Token& keyword, Vec3d& out) {
        for (int i = 0; i < 3; ++i) {
            const Token* t = peek();
            double v = 0;
            if (!t || t->line != keyword.line || !parseNumber(t->text, v))
                return error(keyword.line, "OFFSET needs three numbers on its line");
            if (!std::isfinite(v) || std::abs(v) > kMaxBvhPosition)
                return error(keyword.line, "OFFSET " + quotedValue(t->text) + " is not a finite number of sensible size");
            out[i] = v;
            take();
        }
        if (const Token* t = peek(); t && t->line == keyword.line)
            return error(keyword.line, "OFFSET has more than three numbers (" + quotedValue(t->text) + ")");
        return true;
    }

    bool channels(const Token& keyword, JointDraft& d, Joint& j) {
        if (d.hasChannels) return error(keyword.line, "CHANNELS given twice for joint " + quotedValue(j.name));
        d.hasChannels = true;
        const Token* c = peek();
        long long n = -1;
        if (c && c->line == keyword.line) {
            const auto r = std::from_chars(c->text.data(), c->text.data() + c->text.size(), n);
            if (r.ec != std::errc() || r.ptr != c->text.data() + c->text.size()) n = -1;
        }
        if (n < 0 || n > 6)
            return error(keyword.line, "CHANNELS needs a count from 0 to 6 on its line");
        take();
        d.firstChannel = channelCount_;
        bool seen[6] = {};
        while (const Token* t = peek()) {
            if (t->line != keyword.line) break;
            const auto ch = parseChannel(t->text);
            if (!ch) return error(keyword.line, "unknown channel name " + quotedValue(t->text) +
                                                    " (expected Xposition, Yposition, Zposition, "
                                                    "Xrotation, Yrotation or Zrotation)");
            if (seen[int(*ch)]) return error(keyword.line, "channel " + quotedValue(t->text) + " listed twice");
            seen[int(*ch)] = true;
            d.channels.push_back(*ch);
            take();
        }
        if (static_cast<long long>(d.channels.size()) != n)
            return error(keyword.line, "CHANNELS says " + std::to_string(n) + " but the line lists " +
                                           std::to_string(d.channels.size()));
        for (Channel ch : d.channels) {
            j.channels.push_back(int(ch));
            if (isRotation(ch)) j.rotationAxes.push_back(axisOf(ch));
        }
        channelCount_ += d.channels.size();
        return true;
    }

    bool endSite(const Token& keyword, int joint) {
        const Token* s = peek();
        if (!s || s->text != "Site" || s->line != keyword.line) return error(keyword.line, "'End Site' expected");
        take();
        const Token* b = peek();
        if (!b || b->text != "{") return error(keyword.line, "'{' expected after End Site");
        take();
        const Token* o = peek();
        if (!o || o->text != "OFFSET") return error(o ? o->line : keyword.line, "End Site needs an OFFSET");
        const Token ot = take();
        Joint& j = result_.motion.joints[size_t(joint)];
        if (j.hasEndSite) return error(keyword.line, "a second End Site in joint " + quotedValue(j.name));
        if (!offset(ot, j.endSite)) return false;
        j.hasEndSite = true;
        const Token* e = peek();
        if (!e || e->text != "}") return error(e ? e->line : ot.line, "'}' expected to close End Site");
        take();
        return true;
    }

    bool parseHierarchy() {
        if (!tokenize()) return false;
        if (tokens_.empty() || tokens_[0].text != "HIERARCHY")
            return error(tokens_.empty() ? 1 : tokens_[0].line, "the file must begin with HIERARCHY");
        take();
        std::vector<int> open; // the joints whose '{' is not closed yet, innermost last
        while (const Token* p = peek()) {
            const Token t = take();
            if (open.empty()) {
                if (t.text == "MOTION") {
                    if (result_.motion.joints.empty()) return error(t.line, "the hierarchy has no ROOT");
                    return true;
                }
                if (t.text != "ROOT") return error(t.line, "ROOT or MOTION expected, found " + quotedValue(t.text));
                if (!jointHeader(t, -1)) return false;
                open.push_back(int(result_.motion.joints.size()) - 1);
                continue;
            }
            (void)p;
            const int cur = open.back();
            JointDraft& d = drafts_[size_t(cur)];
            Joint& j = result_.motion.joints[size_t(cur)];
            if (t.text == "OFFSET") {
                if (d.hasOffset) return error(t.line, "OFFSET given twice for joint " + quotedValue(j.name));
                d.hasOffset = true;
                if (!offset(t, j.offset)) return false;
            } else if (t.text == "CHANNELS") {
                if (!channels(t, d, j)) return false;
            } else if (t.text == "JOINT") {
                if (!jointHeader(t, cur)) return false;
                open.push_back(int(result_.motion.joints.size()) - 1);
            } else if (t.text == "End") {
                if (!endSite(t, cur)) return false;
            } else if (t.text == "}") {
                if (!d.hasOffset) return error(t.line, "joint " + quotedValue(j.name) + " (line " + std::to_string(d.line) + ") has no OFFSET");
                open.pop_back();
            } else if (t.text == "MOTION") {
                return error(t.line, "MOTION inside joint " + quotedValue(j.name) + " (a '}' is missing)");
            } else {
                return error(t.line, "OFFSET, CHANNELS, JOINT, End Site or '}' expected, found " + quotedValue(t.text));
            }
        }
        return error(int(lines_.size()), "no MOTION section (the file ends in its hierarchy)");
    }

    // "Frames: N" or "Frame Time: T": the value after the label, on the next non-blank line.
    bool labelled(size_t& i, std::string_view label, std::string_view& value, int& line) {
        while (i < lines_.size() && trim(lines_[i]).empty()) ++i;
        if (i == lines_.size()) return error(int(lines_.size()), std::string(label) + " expected after MOTION");
        const std::string_view l = trim(lines_[i]);
        line = int(i + 1);
        if (l.substr(0, label.size()) != label)
            return error(line, std::string(label) + " expected, found " + quotedValue(l));
        value = trim(l.substr(label.size()));
        ++i;
        return true;
    }

    bool parseMotion() {
        Motion& m = result_.motion;
        size_t i = motionLine_ + 1;
        std::string_view v;
        int framesLine = 0, timeLine = 0;
        if (!labelled(i, "Frames:", v, framesLine)) return false;
        long long frames = 0;
        const auto r = std::from_chars(v.data(), v.data() + v.size(), frames);
        if (r.ec != std::errc() || r.ptr != v.data() + v.size() || frames < 0)
            return error(framesLine, "Frames: " + quotedValue(v) + " is not a whole number");
        if (frames < 2) return error(framesLine, "Frames: " + std::to_string(frames) + ": a motion needs at least 2 frames to interpolate between");
        if (!labelled(i, "Frame Time:", v, timeLine)) return false;
        double ft = 0;
        if (!parseNumber(v, ft) || !std::isfinite(ft))
            return error(timeLine, "Frame Time: " + quotedValue(v) + " is not a number");
        if (!(ft > 0.0)) return error(timeLine, "Frame Time: " + quotedValue(v) + " must be more than 0 seconds");
        m.frameTime = ft;

        // Each frame's rotations. Reserve by what the text can hold, never by what Frames: claims.
        const size_t remaining = lines_.size() - i;
        const size_t cap = std::min<size_t>(size_t(frames), remaining);
        for (Joint& j : m.joints) {
            j.rotations.reserve(cap);
            j.eulerDeg.reserve(cap * j.rotationAxes.size());
        }
        std::vector<double> row(channelCount_);
        long long count = 0;
        for (; i < lines_.size(); ++i) {
            const std::string_view l = lines_[i];
            if (trim(l).empty()) continue;
            const int line = int(i + 1);
            if (count == frames)
                return error(line, "more rows than Frames: " + std::to_string(frames) + " (line " + std::to_string(framesLine) + ") says");
            size_t n = 0;
            std::string bad;
            forTokens(l, [&](std::string_view t) {
                double x = 0;
                if (!parseNumber(t, x)) {
                    bad = "is not a number";
                } else if (!std::isfinite(x)) {
                    bad = "is not a finite number";
                }
                if (!bad.empty()) {
                    bad = "value " + std::to_string(n + 1) + " " + quotedValue(t) + " " + bad;
                    return false;
                }
                if (n < row.size()) row[n] = x;
                ++n;
                return true;
            });
            if (!bad.empty()) return error(line, "frame " + std::to_string(count) + ": " + bad);
            if (n != row.size())
                return error(line, "frame " + std::to_string(count) + " has " + std::to_string(n) +
                                       (n == 1 ? " number" : " numbers") + ", the hierarchy's CHANNELS add up to " +
                                       std::to_string(row.size()));
            if (!addFrame(row, line, count)) return false;
            ++count;
        }
        if (count != frames)
            return error(framesLine, "Frames: " + std::to_string(frames) + " but " + std::to_string(count) +
                                         (count == 1 ? " row follows" : " rows follow"));
        m.frames = int(frames);
        return true;
    }

    bool addFrame(const std::vector<double>& row, int line, long long frame) {
        for (size_t ji = 0; ji < drafts_.size(); ++ji) {
            const JointDraft& d = drafts_[ji];
            Joint& j = result_.motion.joints[ji];
            for (size_t c = 0; c < d.channels.size(); ++c) {
                const double v = row[d.firstChannel + c];
                if (!isRotation(d.channels[c])) {
                    if (std::abs(v) > kMaxBvhPosition)
                        return error(line, "frame " + std::to_string(frame) + ": joint " + quotedValue(j.name) +
                                               " position " + std::to_string(v) + " is absurd");
                    j.positions.push_back(v);
                    continue;
                }
                if (std::abs(v) > kMaxBvhAngleDeg) {
                    char buf[64];
                    std::snprintf(buf, sizeof buf, "%g", v);
                    return error(line, "frame " + std::to_string(frame) + ": joint " + quotedValue(j.name) +
                                           " angle " + buf + " deg is absurd (more than " +
                                           std::to_string(int(kMaxBvhAngleDeg)) + ")");
                }
                j.eulerDeg.push_back(v);
            }
            const size_t k = j.rotationAxes.size();
            Quatd q = composeChannels(j.rotationAxes, j.eulerDeg.data() + j.eulerDeg.size() - k);
            if (!j.rotations.empty() && dot4(j.rotations.back(), q) < 0.0) q = -q;
            j.rotations.push_back(q);
        }
        return true;
    }
};

} // namespace

MotionRead parseBvh(std::string_view text, const std::string& path) {
    MotionRead r = Parser(text, path).run();
    if (r.ok) r.motion.path = path;
    r.motion.format = MotionFormat::Bvh;
    return r;
}

} // namespace slerpviz
