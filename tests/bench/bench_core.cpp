// ns per interpolation: the core's slerpSin and nlerp against glm::slerp, float and double, over
// 2^16 pre-generated random unit pairs and random h (fixed seed), so that the loop measures the
// function and not the generator, and branch prediction sees real data. Then sampling a long
// keyframe sequence, which must cost O(keys + samples log keys), not O(keys samples).
#include "core/interpolate.hpp"
#include "core/sequence.hpp"
#include "core/slerp_batch.hpp"

#include <benchmark/benchmark.h>
#include <glm/gtc/quaternion.hpp>

#include <random>
#include <vector>

namespace {

using namespace slerpviz;

constexpr size_t kCount = size_t(1) << 16;

template <class T> struct Inputs {
    std::vector<Quat<T>> p, q;
    std::vector<T> h;
};

template <class T> const Inputs<T>& inputs() {
    static const Inputs<T> in = [] {
        Inputs<T> r;
        std::mt19937_64 rng(0x51e77u);
        std::normal_distribution<double> n;
        std::uniform_real_distribution<double> u(0.0, 1.0);
        auto unit = [&] {
            Quatd v(n(rng), n(rng), n(rng), n(rng));
            return quatCast<T>(v * (1.0 / norm4(v)));
        };
        for (size_t i = 0; i < kCount; ++i) {
            r.p.push_back(unit());
            // The core's slerpSin takes q as it will be used (interpolate() aligns first); glm
            // aligns inside. Give both the same short-arc pairs so the work compared is the same.
            r.q.push_back(alignForPath(r.p.back(), unit(), Path::Shortest));
            r.h.push_back(T(u(rng)));
        }
        return r;
    }();
    return in;
}

template <class T, class F> void run(benchmark::State& state, F f) {
    const Inputs<T>& in = inputs<T>();
    size_t i = 0;
    for (auto _ : state) {
        Quat<T> r = f(in.p[i], in.q[i], in.h[i]);
        benchmark::DoNotOptimize(r);
        i = (i + 1) & (kCount - 1);
    }
    state.SetItemsProcessed(int64_t(state.iterations()));
}

template <class T> void BM_CoreSlerp(benchmark::State& s) {
    run<T>(s, [](const Quat<T>& p, const Quat<T>& q, T h) { return slerpSin(p, q, h); });
}
template <class T> void BM_CoreNlerp(benchmark::State& s) {
    run<T>(s, [](const Quat<T>& p, const Quat<T>& q, T h) { return nlerp(p, q, h); });
}
template <class T> void BM_GlmSlerp(benchmark::State& s) {
    run<T>(s, [](const Quat<T>& p, const Quat<T>& q, T h) { return glm::slerp(p, q, h); });
}
// The full dispatch a caller uses: alignment + switch on the method.
template <class T> void BM_CoreInterpolateSlerp(benchmark::State& s) {
    run<T>(s, [](const Quat<T>& p, const Quat<T>& q, T h) {
        return interpolate(Method::Slerp, p, q, h);
    });
}

// The batch SLERP (core/slerp_batch.hpp), one key at a time and over the 2^16 keys at once (items
// are keys, so its figure is ns a quaternion); the inputs are glm::slerp's (q not aligned).
void BM_FastSlerpOneKey(benchmark::State& s) {
    run<float>(s, [](const Quatf& p, const Quatf& q, float h) { return slerpShortestFast(p, q, h); });
}
void BM_BatchSlerp(benchmark::State& state) {
    const Inputs<float>& in = inputs<float>();
    std::vector<Quatf> out(kCount);
    for (auto _ : state) {
        slerpShortestBatch(in.p, in.q, in.h, out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kCount));
}
// glm::slerp over the same arrays in a loop, for the batch's yardstick.
void BM_GlmSlerpLoop(benchmark::State& state) {
    const Inputs<float>& in = inputs<float>();
    std::vector<Quatf> out(kCount);
    for (auto _ : state) {
        for (size_t i = 0; i < kCount; ++i) out[i] = glm::slerp(in.p[i], in.q[i], in.h[i]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kCount));
}

// 10^5 random keys at random increasing times, sampled in 100000 steps as `slerpviz sample` does:
// each sample is one evaluation and two more for its speed. Before sequences were prepared once,
// each of those copied and sign-aligned all 10^5 keys (~3 10^10 key copies a run).
constexpr int kSequenceKeys = 100000;
constexpr int kSequenceSteps = 100000;

const Sequence& longSequence() {
    static const Sequence s = [] {
        std::mt19937_64 rng(0x51e77u);
        std::normal_distribution<double> n;
        std::uniform_real_distribution<double> gap(0.01, 0.06);
        Sequence r;
        double t = 0.0;
        for (int i = 0; i < kSequenceKeys; ++i) {
            const Quatd v(n(rng), n(rng), n(rng), n(rng));
            r.keys.push_back({t, v * (1.0 / norm4(v))});
            t += gap(rng);
        }
        return r;
    }();
    return s;
}

void sampleLongSequence(benchmark::State& state, SequenceMethod kind) {
    const Sequence& s = longSequence();
    SequenceOptions opt;
    opt.kind = kind; // piecewise: SLERP, the default method
    for (auto _ : state) {
        std::vector<SequenceSample> samples = sampleSequence(s, opt, kSequenceSteps);
        benchmark::DoNotOptimize(samples.data());
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * (kSequenceSteps + 1)); // samples
}
void BM_SampleSequencePiecewiseSlerp(benchmark::State& s) {
    sampleLongSequence(s, SequenceMethod::Piecewise);
}
void BM_SampleSequenceSquad(benchmark::State& s) { sampleLongSequence(s, SequenceMethod::Squad); }

BENCHMARK(BM_CoreSlerp<float>);
BENCHMARK(BM_GlmSlerp<float>);
BENCHMARK(BM_CoreNlerp<float>);
BENCHMARK(BM_CoreInterpolateSlerp<float>);
BENCHMARK(BM_FastSlerpOneKey);
BENCHMARK(BM_BatchSlerp);
BENCHMARK(BM_GlmSlerpLoop);
BENCHMARK(BM_CoreSlerp<double>);
BENCHMARK(BM_GlmSlerp<double>);
BENCHMARK(BM_CoreNlerp<double>);
BENCHMARK(BM_CoreInterpolateSlerp<double>);
BENCHMARK(BM_SampleSequencePiecewiseSlerp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleSequenceSquad)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
