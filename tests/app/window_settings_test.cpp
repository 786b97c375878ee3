// Where the S key's screenshots go (app/window_settings.hpp): XDG's pictures folder, read as
// xdg-user-dirs writes it, else the working directory. GLFW-free: no display needed.
#include "window_settings.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

class ScreenshotFolder : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("slerpviz-xdg-" + std::to_string(::getpid()));
        fs::create_directories(dir / "config");
        for (const char* v : {"XDG_PICTURES_DIR", "XDG_CONFIG_HOME", "HOME"})
            if (const char* old = std::getenv(v)) saved.emplace_back(v, old);
        ::unsetenv("XDG_PICTURES_DIR");
        ::setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
        ::setenv("HOME", (dir / "home").c_str(), 1);
    }
    void TearDown() override {
        for (const char* v : {"XDG_PICTURES_DIR", "XDG_CONFIG_HOME", "HOME"})
            ::unsetenv(v);
        for (const auto& [k, v] : saved)
            ::setenv(k.c_str(), v.c_str(), 1);
        fs::remove_all(dir);
    }
    void userDirs(const std::string& text) {
        std::ofstream(dir / "config" / "user-dirs.dirs") << text;
    }
    fs::path dir;
    std::vector<std::pair<std::string, std::string>> saved;
};

TEST_F(ScreenshotFolder, NothingSaysSoTheWorkingDirectory) {
    EXPECT_EQ(slerpviz::screenshotFolder(), ".");
}

TEST_F(ScreenshotFolder, UserDirsWithHomeAndAbsolutePaths) {
    userDirs("# written by "
             "xdg-user-dirs-update\nXDG_DESKTOP_DIR=\"$HOME/Desktop\"\nXDG_PICTURES_DIR=\"$HOME/"
             "Bilder\"\n");
    EXPECT_EQ(slerpviz::screenshotFolder(), (dir / "home" / "Bilder" / "slerpviz").string());
    userDirs("XDG_PICTURES_DIR=\"/srv/class pictures\"\n");
    EXPECT_EQ(slerpviz::screenshotFolder(), "/srv/class pictures/slerpviz");
    userDirs("XDG_PICTURES_DIR=\"relative/not/allowed\"\n"); // the spec's two forms only
    EXPECT_EQ(slerpviz::screenshotFolder(), ".");
    // Without XDG_CONFIG_HOME: ~/.config/user-dirs.dirs.
    ::unsetenv("XDG_CONFIG_HOME");
    fs::create_directories(dir / "home" / ".config");
    std::ofstream(dir / "home" / ".config" / "user-dirs.dirs")
        << "XDG_PICTURES_DIR=\"$HOME/Pics\"\n";
    EXPECT_EQ(slerpviz::screenshotFolder(), (dir / "home" / "Pics" / "slerpviz").string());
}

TEST_F(ScreenshotFolder, TheEnvironmentVariableComesFirst) {
    userDirs("XDG_PICTURES_DIR=\"$HOME/Bilder\"\n");
    ::setenv("XDG_PICTURES_DIR", "/data/pictures", 1);
    EXPECT_EQ(slerpviz::screenshotFolder(), "/data/pictures/slerpviz");
}

TEST_F(ScreenshotFolder, NamesDoNotOverwriteEachOther) {
    const std::string a = slerpviz::timestampedScreenshotName(dir.string());
    EXPECT_EQ(fs::path(a).parent_path(), dir);
    EXPECT_EQ(fs::path(a).filename().string().rfind("slerpviz-", 0), 0u) << a;
    EXPECT_EQ(fs::path(a).extension(), ".png");
    std::ofstream(a) << "taken";
    const std::string b = slerpviz::timestampedScreenshotName(dir.string());
    EXPECT_NE(a, b);
    EXPECT_FALSE(fs::exists(b));
}

} // namespace

namespace {

using ConfigFolder = ScreenshotFolder;

// XDG: "a relative path ... should be considered invalid and ignored": $HOME/.config then, and
// nothing is made in the working folder (it was: ./rel/slerpviz).
TEST_F(ConfigFolder, ARelativeXdgConfigHomeIsIgnored) {
    const fs::path cwd = fs::current_path();
    fs::create_directories(dir / "work");
    fs::current_path(dir / "work");
    ::setenv("XDG_CONFIG_HOME", "rel", 1);
    std::string problem;
    const std::string got = slerpviz::configDir(&problem);
    fs::current_path(cwd);
    EXPECT_EQ(got, (dir / "home" / ".config" / "slerpviz").string()) << problem;
    EXPECT_FALSE(fs::exists(dir / "work" / "rel"));
    // Both relative: nowhere, and the reason is given.
    ::setenv("HOME", "home", 1);
    EXPECT_EQ(slerpviz::configDir(&problem), "");
    EXPECT_NE(problem.find("absolute"), std::string::npos) << problem;
}

// A file where the folder should be: no folder, and a reason naming it for the closing note
// (the settings were dropped silently).
TEST_F(ConfigFolder, AFileInTheWayIsSaid) {
    std::ofstream(dir / "afile") << "x";
    ::setenv("XDG_CONFIG_HOME", (dir / "afile").c_str(), 1);
    std::string problem;
    EXPECT_EQ(slerpviz::configDir(&problem), "");
    EXPECT_NE(problem.find("cannot make the folder " + (dir / "afile" / "slerpviz").string()),
              std::string::npos)
        << problem;
}

} // namespace
