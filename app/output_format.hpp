// What an output's name says it holds: the format follows the extension, case-insensitive
// (.png, .jpg/.jpeg, .gif, .mp4, .webm); any other extension, or none, is refused with the list
// (exit 64), so that `x.jpg` never gets PNG bytes. For render's --out, its frame patterns and the
// window's --screenshot.
#pragma once

#include "output/image_file.hpp"

#include <string>

namespace slerpviz {

enum class OutputFormat { Png, Jpeg, Gif, Mp4, Webm };

bool isVideo(OutputFormat f);
ImageFormat imageFormat(OutputFormat f); // Png or Jpeg (precondition: not a video)

// The format of `path` (the flag names it in the message): by its extension; `-` (standard
// output) and an existing device, FIFO or socket whose name has no extension are PNG (a stream
// has no name to follow). Returns an error message, empty on success: "--out 'x.bmp': the
// format follows the extension: .png, .jpg (.jpeg), .gif, .mp4 or .webm". videos: whether
// the video formats may be named (render's --out) or not (a screenshot, a frame pattern).
std::string outputFormatOf(const char* flag, const std::string& path, bool videos,
                           OutputFormat& out);

// The formats' extensions for a help text: ".png, .jpg/.jpeg, .gif, .mp4 or .webm".
std::string outputFormatList(bool videos);

} // namespace slerpviz
