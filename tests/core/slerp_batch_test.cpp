// The batch SLERP against the long double reference (random, near-identical and near-antipodal
// pairs, h on a grid and at random), against itself one key at a time (bit for bit, so a block's
// remainder and the run-time variant change nothing), and at its edges: extrapolated h, p = q,
// q = -p, aliasing, and mismatched lengths.
#include "core/slerp_batch.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

namespace slerpviz::test {
namespace {

struct Arrays {
    std::vector<Quatf> p, q;
    std::vector<float> h;
};

// Every pair at every h of an 11-step grid, and again at random h: one long array (12 keys a
// pair; 3001 pairs leave a partial block of 44 keys at the end).
Arrays expand(const std::vector<Pair<float>>& pairs, std::uint64_t salt) {
    Arrays a;
    std::mt19937_64 rng = makeRng(salt);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (const auto& [p, q] : pairs) {
        for (float h : hGrid<float>(11)) a.p.push_back(p), a.q.push_back(q), a.h.push_back(h);
        a.p.push_back(p), a.q.push_back(q), a.h.push_back(u(rng));
    }
    return a;
}

// The largest rotation error of the batch against the reference on the short arc.
double batchError(const std::vector<Pair<float>>& pairs, std::uint64_t salt) {
    const Arrays a = expand(pairs, salt);
    std::vector<Quatf> out(a.p.size());
    slerpShortestBatch(a.p, a.q, a.h, out);
    double worst = 0.0;
    for (size_t i = 0; i < out.size(); ++i) {
        const Quatf q = alignForPath(a.p[i], a.q[i], Path::Shortest);
        worst = std::max(worst, rotationError(out[i], referenceLd(a.p[i], q, a.h[i])));
    }
    return worst;
}

// The bound is 3e-7 rad, what glm::slerp and the core's slerpSin reach in float
// (interpolate_test.cpp). The polynomials add 2.4e-8 rad at most (asin's 1.6e-8 relative on
// Omega <= pi/2); the rest is the rounding of a float computation, as in slerpSin.
TEST(SlerpBatch, RandomPairsWithinTheFloatBound) {
    const double e = batchError(randomPairs<float>(20000, 41), 1);
    std::printf("batch SLERP, random pairs: max rotation error %.3g rad\n", e);
    EXPECT_LE(e, 3e-7);
}

TEST(SlerpBatch, NearIdenticalAndNearAntipodalPairsWithinTheFloatBound) {
    // S^3 angles 5e-7 .. 5e-4 rad: keys 1e-6 deg to 0.06 deg apart; antipodal: q near -p, which
    // the short arc turns into the near-identical case.
    const double near = batchError(closePairs<float>(4000, 5e-7, 5e-4, false, 42), 2);
    const double anti = batchError(closePairs<float>(4000, 5e-7, 5e-4, true, 43), 3);
    std::printf("batch SLERP: near-identical %.3g rad, near-antipodal %.3g rad\n", near, anti);
    EXPECT_LE(near, 3e-7);
    EXPECT_LE(anti, 3e-7);
}

TEST(SlerpBatch, OneKeyAtATimeGivesTheSameBits) {
    const Arrays a = expand(randomPairs<float>(3001, 44), 4);
    std::vector<Quatf> out(a.p.size());
    slerpShortestBatch(a.p, a.q, a.h, out);
    for (size_t i = 0; i < out.size(); ++i) {
        const Quatf one = slerpShortestFast(a.p[i], a.q[i], a.h[i]);
        ASSERT_EQ(std::memcmp(&one, &out[i], sizeof one), 0) << "key " << i << " h " << a.h[i];
    }
}

TEST(SlerpBatch, EndsAreTheKeysAndTheArcIsTheShorterOne) {
    for (const auto& [p, q] : randomPairs<float>(2000, 45)) {
        const Quatf qs = alignForPath(p, q, Path::Shortest);
        EXPECT_LE(maxComponentDiff(slerpShortestFast(p, q, 0.0f), p), 4e-7);
        EXPECT_LE(maxComponentDiff(slerpShortestFast(p, q, 1.0f), qs), 4e-7);
        // Taking -q as q changes nothing: the same rotation, the same arc.
        const Quatf m = slerpShortestFast(p, q, 0.5f), mNeg = slerpShortestFast(p, -q, 0.5f);
        EXPECT_LE(maxComponentDiff(m, mNeg), 1e-7);
        EXPECT_GE(dot4(m, p), 0.7f) << "the midpoint of the shorter arc is within 45 deg of p in S^3";
    }
}

TEST(SlerpBatch, EqualKeysAndExtrapolatedHFallBackToTheScalarFormula) {
    std::mt19937_64 rng = makeRng(46);
    for (int i = 0; i < 500; ++i) {
        const Quatf p = randomUnitQuat<float>(rng);
        // p = q and q = -p: at rest (the weights' limits), no NaN.
        for (const Quatf& q : {p, -p}) {
            const Quatf r = slerpShortestFast(p, q, 0.3f);
            EXPECT_LE(maxComponentDiff(r, p), 2e-7) << "at rest the result is p";
        }
        // Extrapolated h: slerpSin's value on the aligned pair, exactly.
        const Quatf q = randomUnitQuat<float>(rng);
        for (float h : {-0.5f, 1.5f, 2.9f}) {
            const Quatf want = slerpSin(p, alignForPath(p, q, Path::Shortest), h);
            const Quatf got = slerpShortestFast(p, q, h);
            EXPECT_EQ(std::memcmp(&want, &got, sizeof got), 0) << "h " << h;
        }
    }
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Quatf r = slerpShortestFast(Quatf(1, 0, 0, 0), Quatf(0, 1, 0, 0), nan);
    EXPECT_TRUE(std::isnan(r.w)) << "a NaN h is not hidden";
}

TEST(SlerpBatch, OutMayBeAnInputAndLengthsMustAgree) {
    Arrays a = expand(randomPairs<float>(100, 47), 5);
    for (size_t i = 0; i < a.h.size(); i += 7) a.h[i] = 1.0f + a.h[i]; // some keys extrapolated
    std::vector<Quatf> separate(a.p.size());
    slerpShortestBatch(a.p, a.q, a.h, separate);
    std::vector<Quatf> inPlace = a.p;
    slerpShortestBatch(inPlace, a.q, a.h, inPlace);
    EXPECT_EQ(std::memcmp(inPlace.data(), separate.data(), separate.size() * sizeof(Quatf)), 0);
    std::vector<Quatf> shortOut(a.p.size() - 1);
    EXPECT_THROW(slerpShortestBatch(a.p, a.q, a.h, shortOut), std::invalid_argument);
    EXPECT_THROW(slerpShortestBatch(a.p, std::span<const Quatf>(a.q).first(3), a.h, separate),
                 std::invalid_argument);
    slerpShortestBatch({}, {}, {}, {}); // nothing to do is not an error
}

} // namespace
} // namespace slerpviz::test
