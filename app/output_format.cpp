// The output formats, in one table.
#include "output_format.hpp"

#include "cli_common.hpp"

#include "io/quote.hpp"

#include <sys/stat.h>

#include <cctype>
#include <vector>

namespace slerpviz {
namespace {

struct FormatName {
    const char* ext;   // lower case, with the dot
    const char* alias; // a second spelling, or nullptr
    OutputFormat format;
};
constexpr FormatName kFormats[] = {
    {".png", nullptr, OutputFormat::Png},   {".jpg", ".jpeg", OutputFormat::Jpeg},
    {".gif", nullptr, OutputFormat::Gif},   {".mp4", nullptr, OutputFormat::Mp4},
    {".webm", nullptr, OutputFormat::Webm},
};

std::string lowerExtension(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
    std::string ext = path.substr(dot);
    for (char& c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

bool isStream(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 &&
           (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode));
}

} // namespace

bool isVideo(OutputFormat f) {
    return f == OutputFormat::Gif || f == OutputFormat::Mp4 || f == OutputFormat::Webm;
}

ImageFormat imageFormat(OutputFormat f) {
    return f == OutputFormat::Jpeg ? ImageFormat::Jpeg : ImageFormat::Png;
}

std::string outputFormatList(bool videos) {
    std::vector<std::string> names;
    for (const FormatName& f : kFormats)
        if (videos || !isVideo(f.format))
            names.push_back(std::string(f.ext) + (f.alias ? std::string("/") + f.alias : ""));
    return orList(names);
}

std::string outputFormatOf(const char* flag, const std::string& path, bool videos,
                           OutputFormat& out) {
    const std::string ext = lowerExtension(path);
    for (const FormatName& f : kFormats) {
        if (ext != f.ext && !(f.alias && ext == f.alias)) continue;
        if (isVideo(f.format) && !videos)
            return std::string(flag) + " " + quotedValue(path) + ": a video; " + flag +
                   " takes an image: " + outputFormatList(false);
        out = f.format;
        return {};
    }
    if (ext.empty() && (path == "-" || isStream(path))) {
        out = OutputFormat::Png;
        return {};
    }
    return std::string(flag) + " " + quotedValue(path) + ": " +
           (ext.empty() ? std::string("no extension") : "unknown extension " + quotedValue(ext)) +
           " (the format follows the extension: " + outputFormatList(videos) + ")";
}

} // namespace slerpviz
