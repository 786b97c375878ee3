// The numbered names of a sequence of images: "f_{04}.png" or printf's "f_%04d.png" (ffmpeg's
// image2 convention) give f_0000.png, f_0001.png, ...; "{}" and "%d" the plain number. One
// number a name, at most 9 digits wide; in a printf-style name "%%" is a '%'.
#pragma once

#include <optional>
#include <string>

namespace slerpviz {

struct FramePattern {
    std::string prefix, suffix;
    int width = 0; // zero-padded to this many digits
    std::string at(long long i) const;
};

inline constexpr int kMaxNumberWidth = 9;

// nullopt with error empty: the name has no number in it; with error set ("the number's width
// must be at most 9 digits ({09}, %09d)", "one number only"): a bad one.
std::optional<FramePattern> parseFramePattern(const std::string& name, std::string& error);

} // namespace slerpviz
