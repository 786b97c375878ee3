// Yardstick for `slerpviz render`: the same EGL context and offscreen target, one clear, readback
// and PNG of 1280x720, nothing drawn. A cold render minus this is the cost of the scene itself.
// Usage: bench_minimal_egl OUT.png [SAMPLES]   (SAMPLES: the target's, 4 as slerpviz render's;
// 0 shows what the multisampled target itself costs). tests/bench/render/cold_bench.py runs it
// in turn with slerpviz render.
#include "context/context.hpp"
#include "render/offscreen.hpp"
#include "output/png.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
    using namespace slerpviz;
    if (argc != 2 && argc != 3) {
        std::fprintf(stderr, "usage: bench_minimal_egl OUT.png [SAMPLES]\n");
        return 64;
    }
    int samples = 4;
    if (argc == 3) {
        char* end = nullptr;
        const long n = std::strtol(argv[2], &end, 10);
        if (end == argv[2] || *end != '\0' || n < 0 || n > 64) {
            std::fprintf(stderr, "bench_minimal_egl: SAMPLES %s: expected a count from 0 to 64\n", argv[2]);
            return 64;
        }
        samples = int(n);
    }
    ContextResult c = createHeadlessContext(HeadlessBackend::Egl);
    if (!c.context) {
        std::fprintf(stderr, "bench_minimal_egl: %s\n", c.error.c_str());
        return 69;
    }
    OffscreenTarget target(1280, 720, samples);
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
