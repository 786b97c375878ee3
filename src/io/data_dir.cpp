// Finding the data folder from /proc/self/exe (see data_dir.hpp for the order).
#include "io/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#if !defined(SLERPVIZ_DATA_FROM_EXE) || !defined(SLERPVIZ_TREE_BINARY) ||                          \
    !defined(SLERPVIZ_TREE_SOURCE)
#error "the build defines SLERPVIZ_DATA_FROM_EXE, SLERPVIZ_TREE_BINARY and SLERPVIZ_TREE_SOURCE"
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
        return locateDataDirs(ec ? std::string() : exe.string(),
                              {SLERPVIZ_TREE_BINARY, SLERPVIZ_TREE_SOURCE "/shaders",
                               SLERPVIZ_TREE_SOURCE "/assets"});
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

std::string shaderDir() {
    return fromEnv("SLERPVIZ_SHADER_DIR", located().shaders);
}
std::string assetDir() {
    return fromEnv("SLERPVIZ_ASSET_DIR", located().assets);
}

} // namespace slerpviz
