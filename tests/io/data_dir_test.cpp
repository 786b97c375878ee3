// locateDataDirs: an installed copy finds its data beside its executable wherever its prefix is,
// a build that was never installed finds the source tree's, and nothing else ever does.
#include "scratch_dir.hpp"

#include "io/data_dir.hpp"

#include <cstdlib>

namespace slerpviz::test {
namespace {

namespace fs = std::filesystem;

class DataDirTest : public ScratchDir {
protected:
    // prefix/bin/slerpviz and prefix/share/slerpviz/shaders, as `cmake --install` lays them out.
    fs::path install(const std::string& prefix) {
        const fs::path p = dir / prefix;
        fs::create_directories(p / "bin");
        fs::create_directories(p / "share/slerpviz/shaders");
        put((p / "bin/slerpviz").string(), "");
        return p;
    }
    BuildTree build() const {
        fs::create_directories(dir / "build/app");
        return {(dir / "build").string(), "/src/shaders", "/src/assets"};
    }
};

TEST_F(DataDirTest, TheInstalledLayoutIsBinBesideShare) {
    EXPECT_STREQ(kDataDirFromExe, "../share/slerpviz"); // GNUInstallDirs' bin/ and share/
}

TEST_F(DataDirTest, AnInstalledCopyFindsItsDataBesideItsExecutable) {
    const fs::path p = install("prefix");
    const DataDirs d = locateDataDirs((p / "bin/slerpviz").string(), build());
    EXPECT_EQ(d.shaders, (p / "share/slerpviz/shaders").string());
    EXPECT_EQ(d.assets, (p / "share/slerpviz").string());
}

TEST_F(DataDirTest, AMovedPrefixFindsItsDataWhereItIsNow) {
    const fs::path p = install("prefix");
    fs::rename(p, dir / "moved");
    const DataDirs d = locateDataDirs((dir / "moved/bin/slerpviz").string(), build());
    EXPECT_EQ(d.shaders, (dir / "moved/share/slerpviz/shaders").string());
}

TEST_F(DataDirTest, AnExecutableInsideTheBuildFolderUsesTheSourceTree) {
    const BuildTree b = build();
    put((dir / "build/app/slerpviz").string(), "");
    const DataDirs d = locateDataDirs((dir / "build/app/slerpviz").string(), b);
    EXPECT_EQ(d.shaders, "/src/shaders");
    EXPECT_EQ(d.assets, "/src/assets");
    // Through a symbolic link to the build folder too (/proc/self/exe has links resolved).
    fs::create_directory_symlink(dir / "build", dir / "link");
    const DataDirs viaLink =
        locateDataDirs((dir / "build/app/slerpviz").string(),
                       {(dir / "link").string(), "/src/shaders", "/src/assets"});
    EXPECT_EQ(viaLink.shaders, "/src/shaders");
}

// A copy outside the build folder whose data is gone is told where its data should be: it never
// falls back to the source tree (a folder beside the build folder's name does not count either).
TEST_F(DataDirTest, ACopyWithoutDataNeverReachesTheSourceTree) {
    const fs::path p = install("build-copy");
    fs::remove_all(p / "share");
    const DataDirs d = locateDataDirs((p / "bin/slerpviz").string(), build());
    EXPECT_EQ(d.shaders, (p / "share/slerpviz/shaders").string());
    EXPECT_EQ(d.assets, (p / "share/slerpviz").string());
    // The build folder gone: its executables are no longer inside it.
    const BuildTree b = build();
    fs::remove_all(dir / "build");
    EXPECT_NE(locateDataDirs((dir / "build/app/slerpviz").string(), b).shaders, "/src/shaders");
}

TEST_F(DataDirTest, AnInstalledLayoutWinsEvenInsideTheBuildFolder) {
    const BuildTree b = build();
    const fs::path p = install("build/stage");
    EXPECT_EQ(locateDataDirs((p / "bin/slerpviz").string(), b).shaders,
              (p / "share/slerpviz/shaders").string());
}

// The build folder is found by its marker, written at its root by the build: from an executable
// in it or up to kBuildTreeMarkerLevels folders below; never from one further down, nor from a
// marker that is not one absolute path.
TEST_F(DataDirTest, TheBuildFolderIsFoundByItsMarkerNotByACompiledInPath) {
    fs::create_directories(dir / "b/tests/render");
    fs::create_directories(dir / "b/a/b/c/d/e");
    put((dir / "b" / kBuildTreeMarker).string(), "/src/tree\n");
    for (const char* exe : {"b/slerpviz", "b/app/slerpviz", "b/tests/render/render_gl_tests", "b/a/b/c/x"}) {
        const BuildTree t = buildTreeOf((dir / exe).string());
        EXPECT_EQ(t.binaryDir, (dir / "b").string()) << exe;
        EXPECT_EQ(t.shaders, "/src/tree/shaders") << exe;
        EXPECT_EQ(t.assets, "/src/tree/assets") << exe;
    }
    // Five folders below the root: past the levels looked at.
    EXPECT_EQ(buildTreeOf((dir / "b/a/b/c/d/e/x").string()).binaryDir, "");
    for (const char* bad : {"", "\n", "relative/path\n", "/two\n/lines\n"}) {
        put((dir / "b" / kBuildTreeMarker).string(), bad);
        EXPECT_EQ(buildTreeOf((dir / "b/app/slerpviz").string()).binaryDir, "") << "marker '" << bad << "'";
    }
    EXPECT_EQ(buildTreeOf("").binaryDir, "");
    EXPECT_EQ(buildTreeOf("/slerpviz").binaryDir, "");
}

// This test executable lives in the build folder: it gets the source tree's folders, which hold
// the real files; the environment overrides each folder on its own.
TEST_F(DataDirTest, ThisProcessUsesTheSourceTreeUnlessTheEnvironmentSaysOtherwise) {
    ::unsetenv("SLERPVIZ_SHADER_DIR");
    ::unsetenv("SLERPVIZ_ASSET_DIR");
    EXPECT_TRUE(fs::is_regular_file(fs::path(shaderDir()) / "mesh.vert")) << shaderDir();
    EXPECT_TRUE(fs::is_regular_file(fs::path(assetDir()) / "airplane.obj")) << assetDir();
    ::setenv("SLERPVIZ_SHADER_DIR", "/elsewhere/shaders", 1);
    EXPECT_EQ(shaderDir(), "/elsewhere/shaders");
    EXPECT_TRUE(fs::is_regular_file(fs::path(assetDir()) / "airplane.obj"));
    ::setenv("SLERPVIZ_ASSET_DIR", "/elsewhere/assets", 1);
    EXPECT_EQ(assetDir(), "/elsewhere/assets");
    ::unsetenv("SLERPVIZ_SHADER_DIR");
    ::unsetenv("SLERPVIZ_ASSET_DIR");
}

} // namespace
} // namespace slerpviz::test
