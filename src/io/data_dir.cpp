// Finding the data folder from /proc/self/exe (see data_dir.hpp for the order).
#include "io/data_dir.hpp"

#include "io/files.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#if !defined(SLERPVIZ_DATA_FROM_EXE)
#error "the build defines SLERPVIZ_DATA_FROM_EXE"
#endif

namespace slerpviz {

const char* const kDataDirFromExe = SLERPVIZ_DATA_FROM_EXE;

namespace {

namespace fs = std::filesystem;

// Both canonical (links resolved, as /proc/self/exe is), so a build folder reached through a
// symbolic link still counts; a folder that no longer exists holds nothing.
bool isInside(const fs::path& file, const std::string& dir) {
    if (dir.empty()) return false;
    std::error_code ec;
    const fs::path d = fs::canonical(dir, ec);
    if (ec) return false;
    const fs::path f = fs::weakly_canonical(file, ec);
    if (ec) return false;
    const fs::path rel = f.lexically_relative(d);
    return !rel.empty() && *rel.begin() != "..";
}

const DataDirs& located() {
    static const DataDirs dirs = [] {
        std::error_code ec;
        const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
        const std::string path = ec ? std::string() : exe.string();
        return locateDataDirs(path, buildTreeOf(path));
    }();
    return dirs;
}

std::string fromEnv(const char* name, const std::string& otherwise) {
    const char* v = std::getenv(name);
    return v && *v ? std::string(v) : otherwise;
}

} // namespace

DataDirs locateDataDirs(const std::string& exePath, const BuildTree& build) {
    const fs::path data = (fs::path(exePath).parent_path() / kDataDirFromExe).lexically_normal();
    const DataDirs installed{(data / "shaders").string(), data.string()};
    std::error_code ec;
    if (fs::is_directory(data / "shaders", ec)) return installed;
    if (isInside(exePath, build.binaryDir)) return {build.shaders, build.assets};
    return installed;
}

BuildTree buildTreeOf(const std::string& exePath) {
    if (exePath.empty()) return {};
    fs::path dir = fs::path(exePath).parent_path();
    for (int level = 0; level <= kBuildTreeMarkerLevels && !dir.empty(); ++level) {
        const fs::path marker = dir / kBuildTreeMarker;
        std::error_code ec;
        if (fs::is_regular_file(marker, ec)) {
            // A path and a newline: 4 KiB is PATH_MAX; anything else is not the build's marker.
            const InputFile f = readInputFile(marker.string(), 4096);
            std::string source = f.ok ? f.bytes : std::string();
            if (!source.empty() && source.back() == '\n') source.pop_back();
            if (source.empty() || source.front() != '/' || source.find('\n') != std::string::npos) return {};
            return {dir.string(), source + "/shaders", source + "/assets"};
        }
        if (dir == dir.root_path()) break;
        dir = dir.parent_path();
    }
    return {};
}

std::string shaderDir() {
    return fromEnv("SLERPVIZ_SHADER_DIR", located().shaders);
}
std::string assetDir() {
    return fromEnv("SLERPVIZ_ASSET_DIR", located().assets);
}

} // namespace slerpviz
