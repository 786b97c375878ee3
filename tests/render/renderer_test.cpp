// Renderer behaviour that is not a picture: broken shaders are reported with file, stage and
// log; a frame draws at any size; the graph panel and its labels are in the image.
#include "gl_env.hpp"

#include "io/data_dir.hpp"
#include "render/shader.hpp"

#include <filesystem>
#include <fstream>

namespace slerpviz::test {
namespace {

std::filesystem::path copyShadersWithFragment(const std::string& meshFrag) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "slerpviz-broken-shaders";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const auto& e : std::filesystem::directory_iterator(shaderDir()))
        std::filesystem::copy_file(e.path(), dir / e.path().filename());
    std::ofstream(dir / "mesh.frag") << meshFrag;
    return dir;
}

// The renderer's error for the shipped shaders with mesh.frag replaced by meshFrag; empty when
// it builds.
std::string rendererErrorWith(const std::string& meshFrag) {
    const std::filesystem::path dir = copyShadersWithFragment(meshFrag);
    const ModelLoad m = loadObjModel(defaultModelPath());
    EXPECT_TRUE(m.ok);
    std::string msg;
    try {
        Renderer r(RendererConfig{dir.string(), ""}, m.mesh);
    } catch (const RenderError& e) {
        msg = e.what();
    }
    std::filesystem::remove_all(dir);
    return msg;
}

TEST(Renderer, BrokenShaderIsReportedWithFileStageAndLog) {
    SLERPVIZ_REQUIRE_GL();
    const std::string msg = rendererErrorWith("out vec4 c;\nvoid main() { c = undefinedThing; }\n");
    ASSERT_FALSE(msg.empty()) << "a broken shader must not give a renderer";
    EXPECT_NE(msg.find("mesh.frag"), std::string::npos) << msg;
    EXPECT_NE(msg.find("fragment"), std::string::npos) << msg;
    EXPECT_NE(msg.find("undefinedThing"), std::string::npos) << "the GL info log: " << msg;
}

// One source for GL 3.3 core and WebGL 2: the program puts the #version in front of every file
// (gl_api.hpp), so a file with one of its own would have two, and is refused by name.
TEST(Renderer, AShaderFileWithItsOwnVersionLineIsRefused) {
    SLERPVIZ_REQUIRE_GL();
    const std::string msg =
        rendererErrorWith("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
    ASSERT_FALSE(msg.empty()) << "a shader file with a #version line must be refused";
    EXPECT_NE(msg.find("mesh.frag"), std::string::npos) << msg;
    EXPECT_NE(msg.find("#version"), std::string::npos) << msg;
}

// A line number in a compile log is the file's own, not the file's plus its header's.
TEST(Renderer, ShaderLogLinesAreTheFilesOwn) {
    SLERPVIZ_REQUIRE_GL();
    const std::string msg =
        rendererErrorWith("out vec4 c;\nvoid main() {\n  c = vec4(1.0);\n  c = undefinedThing;\n}\n");
    // Mesa's log says "0:4(...)": line 4 of the file.
    EXPECT_NE(msg.find("0:4("), std::string::npos) << msg;
}

TEST(Renderer, MissingShaderDirectoryIsAnError) {
    SLERPVIZ_REQUIRE_GL();
    const ModelLoad m = loadObjModel(defaultModelPath());
    EXPECT_THROW(Renderer(RendererConfig{"/nonexistent-shaders", ""}, m.mesh), RenderError);
}

TEST(Renderer, DrawsAtOddSizesAndShowsTheGraphPanel) {
    SLERPVIZ_REQUIRE_GL();
    SceneState s;
    s.showUi = false;
    for (auto [w, h] : {std::pair{17, 16}, std::pair{333, 197}, std::pair{800, 1000}}) {
        const FrameData f = buildFrame(s, w, h);
        const Image img = drawFrame(f);
        ASSERT_EQ(img.width, w);
        ASSERT_EQ(img.height, h);
        if (!f.graph.visible) continue;
        // The plot's box is there: darker than the window's background (28,31,38).
        const RGB bg = pixel(img, int(f.graph.plot.x0) + 3, int(f.graph.plot.y0) + 3);
        EXPECT_LT(bg.r + bg.g + bg.b, 60);
    }
}

TEST(ModelLoading, MissingAndInvalidFilesAreTold) {
    EXPECT_EQ(loadObjModel("/nonexistent.obj").failure, ModelFailure::Missing);
    const std::filesystem::path bad = std::filesystem::temp_directory_path() / "slerpviz-bad.obj";
    std::ofstream(bad) << "this is not an obj file\n";
    const ModelLoad r = loadObjModel(bad.string());
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.failure, ModelFailure::Invalid);
    EXPECT_NE(r.error.find("slerpviz-bad.obj"), std::string::npos);
    std::filesystem::remove(bad);
    const ModelLoad def = loadObjModel(defaultModelPath());
    ASSERT_TRUE(def.ok) << def.error;
    float rmax = 0;
    for (const MeshVertex& v : def.mesh.vertices) rmax = std::max(rmax, glm::length(v.pos));
    EXPECT_LE(rmax, kModelRadius * 1.0001f);
}

} // namespace
} // namespace slerpviz::test
