// ns per interpolation: the core's slerpSin and nlerp against glm::slerp, float and double, over
// 2^16 pre-generated random unit pairs and random h (fixed seed), so that the loop measures the
// function and not the generator, and branch prediction sees real data.
#include "core/interpolate.hpp"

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

BENCHMARK(BM_CoreSlerp<float>);
BENCHMARK(BM_GlmSlerp<float>);
BENCHMARK(BM_CoreNlerp<float>);
BENCHMARK(BM_CoreInterpolateSlerp<float>);
BENCHMARK(BM_CoreSlerp<double>);
BENCHMARK(BM_GlmSlerp<double>);
BENCHMARK(BM_CoreNlerp<double>);
BENCHMARK(BM_CoreInterpolateSlerp<double>);

} // namespace

BENCHMARK_MAIN();
