// Yardstick for `slerpviz render`: the same EGL context and offscreen target, one clear, readback
// and PNG of 1280x720, nothing drawn. A cold render minus this is the cost of the scene itself.
// Usage: bench_minimal_egl OUT.png
#include "context/context.hpp"
#include "render/offscreen.hpp"
#include "output/png.hpp"

#include <cstdio>

int main(int argc, char** argv) {
    using namespace slerpviz;
    if (argc != 2) {
        std::fprintf(stderr, "usage: bench_minimal_egl OUT.png\n");
        return 64;
    }
    ContextResult c = createHeadlessContext(HeadlessBackend::Egl);
    if (!c.context) {
        std::fprintf(stderr, "bench_minimal_egl: %s\n", c.error.c_str());
        return 69;
    }
    OffscreenTarget target(1280, 720, 4);
    target.bind();
    glClearColor(0.11f, 0.12f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const std::string err = writePngAtomic(argv[1], target.readback());
    if (!err.empty()) {
        std::fprintf(stderr, "bench_minimal_egl: %s\n", err.c_str());
        return 73;
    }
    return 0;
}
