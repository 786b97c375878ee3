// The motion module at capture scale: a 10,000-frame, 60-joint BVH (written here once, 6 channels
// on the root and 3 elsewhere, smooth sines as a capture is) read from disk, then reduced over
// every joint and all five methods, by --every 4 and by --tolerance 0.5 deg: the work of
// `slerpviz report --motion` less its JSON. Figures in README (Speed and scale).
// Run: build/release/tests/bench/bench_motion --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include "motion/motion.hpp"
#include "motion/reduction.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace {

using namespace slerpviz;

constexpr int kFrames = 10000, kJoints = 60;

const std::string& bvhPath() {
    static const std::string path = [] {
        char name[] = "/tmp/slerpviz-bench-XXXXXX.bvh";
        const int fd = mkstemps(name, 4);
        std::FILE* f = fdopen(fd, "w");
        std::fputs("HIERARCHY\n", f);
        for (int j = 0; j < kJoints; ++j) {
            // A spine of 10, then 5 limbs of 10 each hanging off it.
            std::fprintf(f, "%s j%d\n{\n  OFFSET 0 1 0\n  CHANNELS %s\n", j ? "JOINT" : "ROOT", j,
                         j ? "3 Zrotation Xrotation Yrotation" : "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation");
            if (j % 10 == 9) {
                std::fputs("  End Site\n  {\n    OFFSET 0 1 0\n  }\n", f);
                for (int k = 0; k < (j == 9 ? 0 : 10); ++k) std::fputs("}\n", f);
            }
        }
        for (int k = 0; k < 10; ++k) std::fputs("}\n", f);
        std::fprintf(f, "MOTION\nFrames: %d\nFrame Time: 0.0083333\n", kFrames);
        for (int fr = 0; fr < kFrames; ++fr) {
            std::fputs("0 90 0 ", f);
            for (int j = 0; j < kJoints; ++j)
                for (int c = 0; c < 3; ++c)
                    std::fprintf(f, "%.6f ", 40.0 * std::sin(0.004 * (1 + j % 7) * fr + j + 2 * c) +
                                                  8.0 * std::sin(0.031 * fr + c));
            std::fputs("\n", f);
        }
        std::fclose(f);
        return std::string(name);
    }();
    return path;
}

const Motion& motion() {
    static const Motion m = readMotionFile(bvhPath()).motion;
    return m;
}

void BM_ReadBvh(benchmark::State& state) {
    for (auto _ : state) {
        MotionRead r = readMotionFile(bvhPath());
        if (!r.ok) state.SkipWithError(r.error.c_str());
        benchmark::DoNotOptimize(r.motion.joints.data());
    }
    state.counters["frames"] = kFrames;
    state.counters["joints"] = kJoints;
}

void reduceAll(benchmark::State& state, const ReductionRule& rule) {
    const Motion& m = motion();
    size_t keys = 0;
    for (auto _ : state) {
        keys = 0;
        for (int j = 0; j < kJoints; ++j)
            for (MotionMethod mm : kMotionMethods) {
                const JointReduction r = reduceJoint(m, j, mm, rule);
                keys += r.keys.size();
                benchmark::DoNotOptimize(r.stats.maxDeg);
            }
    }
    state.counters["keys"] = double(keys);
}

void BM_ReduceEvery4(benchmark::State& state) { reduceAll(state, {.every = 4}); }
void BM_ReduceTolerance05Deg(benchmark::State& state) { reduceAll(state, {.toleranceDeg = 0.5}); }

BENCHMARK(BM_ReadBvh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReduceEvery4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReduceTolerance05Deg)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    unlink(bvhPath().c_str());
    return 0;
}
