// Where the program's read-only data lives (shaders, the default model, lessons): found once,
// relative to the running executable, so that an installed copy works wherever its prefix is put
// and never reads the source tree it was built from.
#pragma once

#include <string>

namespace slerpviz {

// The installed layout, relative to the executable's folder (GNUInstallDirs: bin/ beside
// share/slerpviz/), set by the build.
extern const char* const kDataDirFromExe;

struct DataDirs {
    std::string shaders; // the GLSL files
    std::string assets;  // airplane.obj (+ .mtl), lessons/
};

// What the build tree offers when the executable is one of its own files.
struct BuildTree {
    std::string binaryDir;       // the build folder
    std::string shaders, assets; // the source tree's shaders/ and assets/
};

// The decision, for an executable at exePath:
//   1. <exe folder>/kDataDirFromExe when it holds shaders/ (an installed copy, moved or not);
//   2. else, when the executable lies inside build.binaryDir, the source tree's folders (a build
//      that was never installed: the shaders can be edited without a rebuild);
//   3. else 1's paths, so that a missing file is reported where it was expected.
// An installed copy outside the build folder can therefore never reach the source tree.
DataDirs locateDataDirs(const std::string& exePath, const BuildTree& build);

// The build folder an executable lies in, from the marker file the build writes at its root
// (kBuildTreeMarker: the source tree's absolute path, one line), looked for in the executable's
// folder and up to kBuildTreeMarkerLevels folders above it; empty when there is none. So no path
// of the build machine is compiled into the program (two build folders give the same executable).
inline constexpr const char* kBuildTreeMarker = "slerpviz-source-tree";
inline constexpr int kBuildTreeMarkerLevels = 4; // build/tests/<dir>/<exe> is 3 below the root
BuildTree buildTreeOf(const std::string& exePath);

// locateDataDirs for /proc/self/exe and this build, decided once per process. The environment
// overrides it: $SLERPVIZ_SHADER_DIR the shader folder, $SLERPVIZ_ASSET_DIR the asset folder.
std::string shaderDir();
std::string assetDir();

} // namespace slerpviz
