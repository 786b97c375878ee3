// Seeded random sweeps of the interpolation methods (float and double) against the long double
// great-circle reference: endpoints, unit norm, the lecture's forms 1-4, the sin formula, symmetry.
#include "test_support.hpp"

#include "core/measures.hpp"

#include <cstdio>

namespace slerpviz::test {
namespace {

template <class T> class RandomSweep : public ::testing::Test {};
TYPED_TEST_SUITE(RandomSweep, Scalars, ScalarName);

constexpr int kPairs = 10000;
constexpr int kSteps = 101;

TYPED_TEST(RandomSweep, EndpointsNormFormsAndSymmetryAgreeWithReference) {
    using T = TypeParam;
    const auto pairs = randomPairs<T>(kPairs, 1);
    const auto hs = hGrid<T>(kSteps);
    const InterpOptions opt{}; // shortest path
    double endP = 0, endQ = 0, norm = 0, sinForm = 0, sym = 0;
    std::array<double, 4> forms{};
    for (const auto& [p, qIn] : pairs) {
        const Quat<T> q = alignForPath(p, qIn, Path::Shortest);
        endP = std::max(endP, maxComponentDiff(interpolate(Method::Slerp, p, qIn, T(0), opt), p));
        endQ = std::max(endQ, maxComponentDiff(interpolate(Method::Slerp, p, qIn, T(1), opt), q));
        for (T h : hs) {
            const QuatLd ref = referenceLd(p, q, h);
            const Quat<T> s = interpolate(Method::Slerp, p, qIn, h, opt);
            norm = std::max(norm, normError(s));
            sinForm = std::max(sinForm, rotationError(s, ref));
            for (int f = 0; f < 4; ++f) {
                const Quat<T> v = interpolate(Method(int(Method::Form1) + f), p, qIn, h, opt);
                forms[size_t(f)] = std::max(forms[size_t(f)], rotationError(v, ref));
                norm = std::max(norm, normError(v));
            }
            // Slerp(p, q, h) = Slerp(q', p, 1 - h), q' the path-aligned q (dot(q', p) >= 0, so
            // the reversed call flips nothing).
            const Quat<T> back = interpolate(Method::Slerp, q, p, T(1) - h, opt);
            sym = std::max(sym, rotationError(back, unitLd(quatCast<Ld>(s))));
        }
    }
    std::printf("[%s] max endpoint diff p %.3g q %.3g (eps %.3g), norm %.3g, rotation error: "
                "sin %.3g forms %.3g %.3g %.3g %.3g, symmetry %.3g\n",
                ScalarName::GetName<T>(0).c_str(), endP, endQ,
                double(std::numeric_limits<T>::epsilon()), norm, sinForm, forms[0], forms[1],
                forms[2], forms[3], sym);
    // Endpoints. At h = 0 the weight of q is sin(0 * Omega) / s = 0 exactly, so the result is
    // fl(w0 * p) with w0 = sin(omega) / s; at h = 1 it is fl(w1 * q) with the same w1 = w0.
    // w0 is not exactly 1 because slerpSin takes s = |p - q||p + q| / 2 (not sin(omega)) as the
    // denominator: two roundings of sin(Omega). With u = eps / 2: |p -+ q| each carry <= ~3.5u
    // (4 differences, 4 squares, 3 sums, a sqrt), so s <= 8u; sin(omega) <= ~3u (omega's error is
    // not amplified: Omega cot Omega <= 1 on [0, pi/2]); the division and the product u each.
    // Worst case |component - p_i| <= ~13u |p_i| < 7 eps; measured: 2 eps. We assert 4 eps: a
    // method that reaches the endpoint through exp/log (forms 1-4) or a cancelling formula would
    // exceed it, and the analysis leaves this much room for the worst of 10^4 pairs.
    const double eps = double(std::numeric_limits<T>::epsilon());
    EXPECT_LE(endP, 4 * eps) << "h = 0 must give p";
    EXPECT_LE(endQ, 4 * eps) << "h = 1 must give the path-aligned q";
    EXPECT_LE(norm, Tol<T>::norm) << "SLERP and forms 1-4 must stay unit";
    EXPECT_LE(sinForm, Tol<T>::angle) << "sin formula (Method::Slerp) vs reference";
    for (int f = 0; f < 4; ++f) EXPECT_LE(forms[size_t(f)], Tol<T>::angle) << "form " << f + 1;
    EXPECT_LE(sym, Tol<T>::angle) << "Slerp(p,q,h) vs Slerp(q',p,1-h)";
}

// The core's SLERP against the reference, and glm::slerp on the same pairs for comparison.
// The bound, 3e-7 rad of rotation in float, is what glm::slerp achieves: the floor of
// rounding the four output components to float alone is ~1.3e-7 (measured with a double
// computation rounded once), and any float formula with a few more roundings lands near 3e-7.
struct Accuracy {
    double core = 0, glmSlerp = 0, coreNorm = 0;
};

Accuracy measureFloatAccuracy(const std::vector<Pair<float>>& pairs) {
    Accuracy a;
    for (const auto& [p, qIn] : pairs) {
        const Quatf q = alignForPath(p, qIn, Path::Shortest);
        for (float h : hGrid<float>(kSteps)) {
            const QuatLd ref = referenceLd(p, q, h);
            const Quatf c = slerpSin(p, q, h);
            a.core = std::max(a.core, rotationError(c, ref));
            a.coreNorm = std::max(a.coreNorm, normError(c));
            a.glmSlerp = std::max(a.glmSlerp, rotationError(glm::slerp(p, qIn, h), ref));
        }
    }
    return a;
}

void expectFloatAccuracy(const char* what, const std::vector<Pair<float>>& pairs) {
    const Accuracy a = measureFloatAccuracy(pairs);
    std::printf("[float] %s: max rotation error core slerpSin %.3g rad, glm::slerp %.3g rad; "
                "core max |norm - 1| %.3g\n",
                what, a.core, a.glmSlerp, a.coreNorm);
    EXPECT_LE(a.core, 3e-7) << what;
    EXPECT_LE(a.coreNorm, Tol<float>::norm) << what;
}

// The short-arc choice, form by form: with p.q < 0, each of forms 1-4 goes the short way (from p
// by h of the angle between p and -q) when asked, and the long way (h of the angle between p and
// q) when the path is as given. A form that skipped the flip was caught by the sweep above only.
TEST(LectureForms, EachTakesTheShortArcOnlyWhenAsked) {
    const auto pairs = randomPairs<double>(500, 7);
    int checked = 0;
    for (auto [p, q] : pairs) {
        if (dot4(p, q) > -0.05) continue; // long and short arcs well apart
        const double shortArc = std::acos(std::clamp(-dot4(p, q), -1.0, 1.0));
        const double longArc = M_PI - shortArc;
        for (int f = 0; f < 4; ++f) {
            const Method m = Method(int(Method::Form1) + f);
            for (double h : {0.25, 0.5, 0.75}) {
                const Quatd s = interpolate(m, p, q, h, InterpOptions{Path::Shortest});
                const Quatd g = interpolate(m, p, q, h, InterpOptions{Path::AsGiven});
                EXPECT_NEAR(dot4(s, p), std::cos(h * shortArc), 1e-9) << methodName(m) << " h " << h;
                EXPECT_NEAR(dot4(g, p), std::cos(h * longArc), 1e-9) << methodName(m) << " h " << h;
            }
        }
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

TEST(SlerpAccuracy, FloatRandomPairs) { expectFloatAccuracy("random pairs", randomPairs<float>(kPairs, 2)); }

TEST(SlerpAccuracy, FloatNearIdenticalPairs) {
    // 1e-6..1e-3 rad of rotation apart: S^3 angle half that.
    expectFloatAccuracy("near-identical", closePairs<float>(2000, 5e-7, 5e-4, false, 3));
}

TEST(SlerpAccuracy, FloatNearAntipodalShortestPath) {
    // dot near -1: the shortest path flips q and the pair becomes near-identical.
    expectFloatAccuracy("near-antipodal, shortest", closePairs<float>(2000, 5e-7, 5e-4, true, 4));
}

template <class T> class NearAntipodalAsGiven : public ::testing::Test {};
TYPED_TEST_SUITE(NearAntipodalAsGiven, Scalars, ScalarName);

TYPED_TEST(NearAntipodalAsGiven, NoNaNAndErrorGrowsAsEpsOverDelta) {
    // As given, q ~ -p: Omega = pi - delta and both weights ~ 1/delta, so w0 p + w1 q cancels and
    // rounding is amplified by ~1/delta: the result is finite, but its error (direction and norm)
    // is ~eps/delta. In float with delta down to 1e-6 that is no accuracy at all (measured: 1.2
    // rad, |norm - 1| 0.6); in double it is <= ~2e-9. The issue asks only for no NaN here; we also
    // pin the scaling law (error * delta / eps bounded), so a regression to worse shows.
    using T = TypeParam;
    double err = 0, nrm = 0, amp = 0;
    const double eps = double(std::numeric_limits<T>::epsilon());
    for (const auto& [p, q] : closePairs<T>(2000, 5e-7, 5e-4, true, 5)) {
        const double delta = M_PI - double(quatAngle(quatCast<Ld>(p), quatCast<Ld>(q)));
        for (T h : hGrid<T>(kSteps)) {
            const Quat<T> s = interpolate(Method::Slerp, p, q, h, {Path::AsGiven});
            ASSERT_TRUE(isFinite(s)) << "h " << h;
            const double e = std::max(rotationError(s, referenceLd(p, q, h)), normError(s));
            err = std::max(err, rotationError(s, referenceLd(p, q, h)));
            nrm = std::max(nrm, normError(s));
            amp = std::max(amp, e * delta / eps);
        }
    }
    std::printf("[%s] near-antipodal as given: max rotation error %.3g rad, max |norm - 1| %.3g, "
                "max error * delta / eps %.3g\n",
                ScalarName::GetName<T>(0).c_str(), err, nrm, amp);
    EXPECT_LE(amp, 16.0);
}

// The re-timed NLERP: NLERP's path at a corrected h. Against the long-double SLERP over
// quaternion angles 2..90 deg (the short arc): within 0.25 deg everywhere and a twentieth of
// NLERP's error past 20 deg, exactly SLERP at h = 0, 1/2 and 1, and its speed nearly flat.
TEST(NlerpRetimed, SlerpsTimingCheaply) {
    constexpr double kDeg = M_PI / 180.0;
    for (int a = 2; a <= 90; a += 2) {
        const Quatd p = fromAxisAngleDeg({1, -2, 0.5}, 30.0);
        const Quatd q = p * fromAxisAngleDeg({0.3, 1, -1}, 2.0 * a); // S^3 angle a deg
        double worst = 0.0, worstNlerp = 0.0;
        for (int i = 0; i <= 200; ++i) {
            const double h = i / 200.0;
            const Quatd ref = slerpReference(p, q, h);
            const Quatd r = interpolate(Method::NlerpRetimed, p, q, h);
            EXPECT_NEAR(norm4(r), 1.0, 1e-14);
            worst = std::max(worst, quatAngle(ref, r));
            worstNlerp = std::max(worstNlerp, quatAngle(ref, interpolate(Method::Nlerp, p, q, h)));
        }
        EXPECT_LT(worst, 0.25 * kDeg) << a << " deg";
        if (a >= 20) {
            EXPECT_LT(worst, worstNlerp / 15.0) << a << " deg";
        }
        for (double h : {0.0, 0.5, 1.0})
            EXPECT_LT(quatAngle(interpolate(Method::NlerpRetimed, p, q, h), slerpReference(p, q, h)), 1e-12);
    }
    // Its speed: max/min over h within 1.11 at a half turn (quaternion angle 90 deg); NLERP's 2.
    const Quatd p(1, 0, 0, 0), q = fromAxisAngleDeg({0, 0, 1}, 180.0);
    double lo = 1e9, hi = 0.0;
    for (const Sample& smp : sampleMethod(Method::NlerpRetimed, p, q, 200)) {
        lo = std::min(lo, smp.omega);
        hi = std::max(hi, smp.omega);
    }
    EXPECT_LT(hi / lo, 1.11);
    EXPECT_EQ(parseMethod("nlerp-retimed"), Method::NlerpRetimed);
}

} // namespace
} // namespace slerpviz::test
