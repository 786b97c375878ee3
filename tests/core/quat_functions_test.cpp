// exp, log, pow: the homework closed form r^h against exp(h log r), including theta -> 0 and
// theta near 2 pi, in float and double.
#include "test_support.hpp"

namespace slerpviz::test {
namespace {

template <class T> class PowClosedForm : public ::testing::Test {};
TYPED_TEST_SUITE(PowClosedForm, Scalars, ScalarName);

// r = (cos(theta/2), u sin(theta/2)).
template <class T> Quat<T> rotationQuat(const Vec3d& u, double theta) {
    const double s = std::sin(theta / 2);
    return quatCast<T>(Quatd(std::cos(theta / 2), u.x * s, u.y * s, u.z * s));
}

// The 1e-6 for |h| <= 1. Beyond, both forms turn by h theta/2, a number up to 3 pi whose
// own rounding (ulp(9.4) = 9.5e-7 in float) enters sin and cos: the gap grows with |h|.
template <class T> double powTolerance(T h) {
    return (std::is_same_v<T, float> ? 1e-6 : 1e-14) * std::max(1.0, std::abs(double(h)));
}

template <class T> void expectPowAgrees(const Quat<T>& r, const char* what) {
    for (int i = -10; i <= 30; ++i) {
        const T h = T(i) / T(10); // -1 .. 3
        const Quat<T> a = powClosedForm(r, h), b = quatPow(r, h);
        EXPECT_LE(maxComponentDiff(a, b), powTolerance(h)) << what << " h " << h;
        EXPECT_NEAR(double(norm4(a)), 1.0, 1e-6) << what;
    }
}

TYPED_TEST(PowClosedForm, AgreesWithExpHLogR) {
    using T = TypeParam;
    std::mt19937_64 rng = makeRng(31);
    for (int i = 0; i < 2000; ++i) expectPowAgrees(randomUnitQuat<T>(rng), "random");
    // theta -> 0: the axis is ill-defined, the result must tend to the identity, not NaN.
    for (double theta : {1e-3, 1e-5, 1e-8, 1e-12, 1e-20, 0.0})
        expectPowAgrees(rotationQuat<T>(randomUnitVec<double>(rng), theta), "theta -> 0");
    // theta near 2 pi: r near -1, log r of length near pi; r = -1 exactly picks the x axis in both.
    for (double d : {1e-3, 1e-5, 1e-8, 1e-12, 0.0})
        expectPowAgrees(rotationQuat<T>(randomUnitVec<double>(rng), 2 * M_PI - d), "theta -> 2pi");
    expectPowAgrees(Quat<T>(T(-1), T(0), T(0), T(0)), "r = -1");
    expectPowAgrees(Quat<T>(T(1), T(0), T(0), T(0)), "r = 1");
}

TYPED_TEST(PowClosedForm, MatchesTheDefinition) {
    using T = TypeParam;
    const Vec3d u = glm::normalize(Vec3d(1, -2, 2));
    // r^h rotates by h theta about u; r^1 = r, r^0 = 1, r^2 = r r, r^-1 = conj(r).
    const Quat<T> r = rotationQuat<T>(u, 1.2);
    EXPECT_LE(maxComponentDiff(powClosedForm(r, T(0.25)), rotationQuat<T>(u, 0.3)), 3e-7);
    EXPECT_LE(maxComponentDiff(powClosedForm(r, T(1)), r), 3e-7);
    EXPECT_LE(maxComponentDiff(powClosedForm(r, T(0)), Quat<T>(1, 0, 0, 0)), 0.0);
    EXPECT_LE(maxComponentDiff(powClosedForm(r, T(2)), r * r), 3e-7);
    EXPECT_LE(maxComponentDiff(powClosedForm(r, T(-1)), glm::conjugate(r)), 3e-7);
    // r = -1: theta = 2 pi about x (the documented choice), so r^(1/2) = (0, 1, 0, 0).
    EXPECT_LE(maxComponentDiff(powClosedForm(Quat<T>(-1, 0, 0, 0), T(0.5)), Quat<T>(0, 1, 0, 0)),
              1e-7);
}

TEST(ExpLog, AreInverseAndExactAtTheSpecialPoints) {
    std::mt19937_64 rng = makeRng(32);
    for (int i = 0; i < 2000; ++i) {
        const Quatd q = randomUnitQuat<double>(rng);
        const Quatd l = quatLog(q);
        EXPECT_EQ(l.w, 0.0);
        EXPECT_LE(std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z), M_PI);
        EXPECT_LE(maxComponentDiff(quatExp(l), q), 1e-15);
    }
    // Below the Taylor switch (phi < 1e-4) and above it, sin(phi)/phi stays exact to 1 ulp.
    for (double phi : {1e-300, 1e-10, 9.9e-5, 1.01e-4, 1e-2}) {
        const Quatd e = quatExp(Quatd(0, phi, 0, 0));
        EXPECT_DOUBLE_EQ(e.x, std::sin(phi)) << phi;
        EXPECT_DOUBLE_EQ(e.w, std::cos(phi)) << phi;
    }
    EXPECT_EQ(quatLog(Quatd(1, 0, 0, 0)), Quatd(0, 0, 0, 0));
    EXPECT_EQ(quatLog(Quatd(-1, 0, 0, 0)), Quatd(0, M_PI, 0, 0));
    // acos(w) would give 0 here; atan2 keeps the tiny angle.
    const Quatd tiny(1, 1e-12, 0, 0);
    EXPECT_DOUBLE_EQ(quatLog(tiny).x, 1e-12);
}

} // namespace
} // namespace slerpviz::test
