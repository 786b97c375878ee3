// The inputs real libraries got wrong: dot < 0, dot = 0, dot within 1e-7 of +1 and -1, identical
// inputs, q vs -q, and extrapolation; plus method names and the Euler-angle LERP's endpoints.
#include "test_support.hpp"

#include "core/measures.hpp"

namespace slerpviz::test {
namespace {

const Quatd kIdentity(1, 0, 0, 0);

// Every method, both paths, a grid of h that extrapolates: no NaN, and a unit result for all but
// raw LERP (which is the point of raw LERP). As given near q = -p the sin formula loses
// ~eps / (pi - Omega) of its norm (see NearAntipodalAsGiven), so the norm is checked there only
// when the caller says the pair is not near-antipodal.
void expectAllMethodsFinite(const Quatd& p, const Quatd& q, const char* what,
                            bool checkAsGivenNorm = true) {
    for (Path path : {Path::Shortest, Path::AsGiven})
        for (Method m : kMethods)
            for (int i = -4; i <= 24; ++i) {
                const double h = i / 20.0;
                const Quatd r = interpolate(m, p, q, h, {path});
                ASSERT_TRUE(isFinite(r)) << what << ": " << methodName(m) << " h " << h;
                if (m != Method::Lerp && (path == Path::Shortest || checkAsGivenNorm)) {
                    EXPECT_NEAR(norm4(r), 1.0, 1e-12) << what << ": " << methodName(m) << " h " << h;
                }
            }
}

TEST(EdgeCases, NegativeDotTakesTheShortArcUnlessAsGiven) {
    const Quatd p = fromAxisAngleDeg({0, 0, 1}, 10);
    const Quatd q = -fromAxisAngleDeg({0, 0, 1}, 50); // same rotation as +50 deg, dot < 0
    ASSERT_LT(dot4(p, q), 0.0);
    for (double h : hGrid<double>(11)) {
        // Shortest: the rotation goes 10 -> 50 deg, 40 deg in all.
        const Quatd s = interpolate(Method::Slerp, p, q, h);
        EXPECT_LT(rotationAngleBetween(s, fromAxisAngleDeg({0, 0, 1}, 10 + 40 * h)), 1e-14) << h;
        // As given: the quaternion travels the long arc, the rotation goes 10 -> -310 deg.
        const Quatd g = interpolate(Method::Slerp, p, q, h, {Path::AsGiven});
        EXPECT_LT(rotationAngleBetween(g, fromAxisAngleDeg({0, 0, 1}, 10 - 320 * h)), 1e-14) << h;
    }
    EXPECT_NEAR(slerpSpeedClosedForm(p, q), 40 * M_PI / 180, 1e-14);
    EXPECT_NEAR(slerpSpeedClosedForm(p, q, Path::AsGiven), 320 * M_PI / 180, 1e-13);
    expectAllMethodsFinite(p, q, "dot < 0");
}

TEST(EdgeCases, DotExactlyZero) {
    const Quatd p = kIdentity, q(0, 1, 0, 0); // 0 and 180 deg about x
    ASSERT_EQ(dot4(p, q), 0.0);
    for (double h : hGrid<double>(11)) {
        const Quatd expect(std::cos(h * M_PI / 2), std::sin(h * M_PI / 2), 0, 0);
        for (Path path : {Path::Shortest, Path::AsGiven}) // dot = 0: nothing to flip
            EXPECT_LE(maxComponentDiff(interpolate(Method::Slerp, p, q, h, {path}), expect), 4e-16)
                << h;
    }
    EXPECT_NEAR(angularSpeed(Method::Slerp, p, q, 0.3), M_PI, 1e-9);
    expectAllMethodsFinite(p, q, "dot = 0");
}

// Pairs with 1 - |dot| from 1e-7 down to one ulp: the acos of a naive SLERP loses everything here.
std::vector<double> nearOneAngles() { return {4.4e-4, 1e-5, 1e-7, 1e-9, 1e-12, 1e-15}; }

TEST(EdgeCases, DotWithin1em7OfPlusOne) {
    std::mt19937_64 rng = makeRng(11);
    for (double angle : nearOneAngles()) {
        const Quatd p = randomUnitQuat<double>(rng);
        const Quatd q = perturb(rng, p, angle);
        ASSERT_GT(dot4(p, q), 1 - 1e-7);
        for (double h : hGrid<double>(11)) {
            const Quatd s = interpolate(Method::Slerp, p, q, h);
            // Error relative to the motion itself: the method must not just return p.
            EXPECT_LE(rotationError(s, referenceLd(p, q, h)), 1e-15 + 1e-9 * angle) << angle;
        }
        EXPECT_NEAR(slerpSpeedClosedForm(p, q), 2 * quatAngle(p, q), 1e-15);
        expectAllMethodsFinite(p, q, "dot near +1");
    }
}

TEST(EdgeCases, DotWithin1em7OfMinusOne) {
    std::mt19937_64 rng = makeRng(12);
    for (double angle : nearOneAngles()) {
        const Quatd p = randomUnitQuat<double>(rng);
        const Quatd q = -perturb(rng, p, angle);
        ASSERT_LT(dot4(p, q), -1 + 1e-7);
        for (double h : hGrid<double>(11)) {
            // Shortest: -q is next to p, the rotation barely moves.
            const Quatd s = interpolate(Method::Slerp, p, q, h);
            EXPECT_LE(rotationError(s, referenceLd(p, -q, h)), 1e-15 + 1e-9 * angle) << angle;
            // As given: nearly a full turn; the great circle through p and ~-p is determined by
            // p + q (exact in floating point), the method loses ~eps / angle of it (see the
            // as-given sweep), hence the bound.
            const Quatd g = interpolate(Method::Slerp, p, q, h, {Path::AsGiven});
            ASSERT_TRUE(isFinite(g));
            EXPECT_LE(rotationError(g, referenceLd(p, q, h)), 1e-15 / angle + 1e-14) << angle;
        }
        expectAllMethodsFinite(p, q, "dot near -1", false);
    }
}

// Euler angles near gimbal lock come from asin near +-1, which keeps only ~sqrt(eps) ~ 1e-8 of
// the middle angle; every other method works on the quaternion and keeps ~eps.
constexpr double kEulerRoundTrip = 1e-7;

TEST(EdgeCases, IdenticalInputsDoNotMove) {
    const double kTol[2] = {1e-14, kEulerRoundTrip};
    std::mt19937_64 rng = makeRng(13);
    for (int i = 0; i < 100; ++i) {
        const Quatd p = randomUnitQuat<double>(rng);
        for (Method m : kMethods)
            for (double h : {0.0, 0.25, 0.5, 1.0, 2.0})
                EXPECT_LE(rotationAngleBetween(interpolate(m, p, p, h), p), kTol[m == Method::EulerLerp])
                    << methodName(m);
        EXPECT_LE(maxComponentDiff(slerpSin(p, p, 0.5), p), 2.3e-16); // lerp branch, one ulp
        EXPECT_EQ(slerpSpeedClosedForm(p, p), 0.0);
        EXPECT_LT(angularSpeed(Method::Slerp, p, p, 0.5), 1e-6);
    }
}

TEST(EdgeCases, QAgainstMinusQ) {
    std::mt19937_64 rng = makeRng(14);
    for (int i = 0; i < 20; ++i) {
        const Quatd p = randomUnitQuat<double>(rng);
        const Quatd q = -p; // the same rotation
        for (double h : hGrid<double>(21)) {
            // Shortest path: no motion at all.
            EXPECT_LE(maxComponentDiff(interpolate(Method::Slerp, p, q, h), p), 2.3e-16);
            // As given: the quaternion goes half round S^3, the rotation a full 360 deg turn.
            const Quatd g = interpolate(Method::Slerp, p, q, h, {Path::AsGiven});
            EXPECT_NEAR(norm4(g), 1.0, 1e-15);
            EXPECT_NEAR(quatAngle(p, g), h * M_PI, 1e-14) << h;
            // Component by component: cos(h pi) p + sin(h pi) p i, p i = (-x, w, -z, y) being the
            // great circle the header promises (built from p; one from q = -p would give the
            // same angle to p and a mirrored path).
            const Quatd pi(-p.x, p.w, -p.z, p.y);
            const double c = std::cos(h * M_PI), sn = std::sin(h * M_PI);
            EXPECT_LE(maxComponentDiff(g, Quatd(c * p.w + sn * pi.w, c * p.x + sn * pi.x, c * p.y + sn * pi.y,
                                                c * p.z + sn * pi.z)),
                      4.5e-16) << h; // two roundings of the weights and the sum, ~1 ulp each
            EXPECT_NEAR(angularSpeed(Method::Slerp, p, q, h, {Path::AsGiven}), 2 * M_PI, 1e-8);
        }
        // The rotation at h = 1/2 is half a turn from p, and at h = 1 it is back.
        EXPECT_NEAR(rotationAngleBetween(p, interpolate(Method::Slerp, p, q, 0.5, {Path::AsGiven})),
                    M_PI, 1e-14);
        EXPECT_LT(rotationAngleBetween(p, interpolate(Method::Slerp, p, q, 1.0, {Path::AsGiven})),
                  1e-7);
        double turned = 0; // integrate the speed over h: 2 pi
        for (const Sample& s : sampleMethod(Method::Slerp, p, q, 100, {Path::AsGiven}))
            turned += s.omega / 101;
        EXPECT_NEAR(turned, 2 * M_PI, 1e-7);
        EXPECT_NEAR(slerpSpeedClosedForm(p, q, Path::AsGiven), 2 * M_PI, 1e-14);
        EXPECT_EQ(slerpSpeedClosedForm(p, q), 0.0);
        expectAllMethodsFinite(p, q, "q vs -q");
        // NLERP as given passes through 0 at h = 1/2: the defined limit p, not NaN.
        EXPECT_EQ(interpolate(Method::Nlerp, p, q, 0.5, {Path::AsGiven}), p);
    }
}

TEST(EdgeCases, ExtrapolationBeyondZeroAndOne) {
    std::mt19937_64 rng = makeRng(15);
    for (int i = 0; i < 1000; ++i) {
        const Quatd p = randomUnitQuat<double>(rng);
        const Quatd q = alignForPath(p, randomUnitQuat<double>(rng), Path::Shortest);
        const Quatd r = glm::conjugate(p) * q;
        // h = 2: p (p^-1 q)^2, the square by plain multiplication, not through pow.
        EXPECT_LE(rotationError(slerpSin(p, q, 2.0), quatCast<Ld>(p * r * r)), 1e-14);
        // h = -1: p (p^-1 q)^-1.
        EXPECT_LE(rotationError(slerpSin(p, q, -1.0), quatCast<Ld>(p * glm::conjugate(r))), 1e-14);
        for (double h : {-0.5, 1.5, 3.0})
            EXPECT_LE(rotationError(slerpSin(p, q, h), referenceLd(p, q, h)), 1e-14) << h;
    }
}

TEST(Methods, NamesRoundTrip) {
    for (Method m : kMethods) {
        EXPECT_EQ(parseMethod(methodName(m)), m);
        EXPECT_STRNE(methodLabel(m), "");
    }
    EXPECT_EQ(parseMethod("SLERP"), Method::Slerp); // case-insensitive
    EXPECT_EQ(parseMethod("Form5"), Method::Form5);
    for (const char* bad : {"", "slerp ", "form6", "form0", "squad", "lerpx"})
        EXPECT_FALSE(parseMethod(bad).has_value()) << bad;
    EXPECT_STREQ(methodName(Method::Lerp), "lerp");
    EXPECT_STREQ(methodName(Method::EulerLerp), "euler");
}

TEST(Methods, EulerLerpEndpointsAreTheKeysAsRotations) {
    std::mt19937_64 rng = makeRng(16);
    for (EulerOrder order : kEulerOrders)
        for (Path path : {Path::Shortest, Path::AsGiven})
            for (int i = 0; i < 200; ++i) {
                const Quatd p = randomUnitQuat<double>(rng), q = randomUnitQuat<double>(rng);
                const Quatd a = eulerLerp(p, q, 0.0, order, path), b = eulerLerp(p, q, 1.0, order, path);
                EXPECT_LT(rotationAngleBetween(a, p), kEulerRoundTrip) << eulerOrderName(order);
                EXPECT_LT(rotationAngleBetween(b, q), kEulerRoundTrip) << eulerOrderName(order);
                EXPECT_GE(dot4(a, p), 0.0); // on p's sheet, as documented
            }
}

TEST(Methods, LerpIsRawAndNlerpIsItsDirection) {
    std::mt19937_64 rng = makeRng(17);
    for (int i = 0; i < 200; ++i) {
        const Quatd p = randomUnitQuat<double>(rng);
        const Quatd q = alignForPath(p, randomUnitQuat<double>(rng), Path::Shortest);
        const Quatd l = interpolate(Method::Lerp, p, q, 0.5);
        // Raw LERP's midpoint is (p + q) / 2, of norm cos(Omega / 2): not normalised.
        EXPECT_NEAR(norm4(l), std::cos(quatAngle(p, q) / 2), 1e-15);
        const Quatd n = interpolate(Method::Nlerp, p, q, 0.5);
        EXPECT_NEAR(norm4(n), 1.0, 1e-15);
        EXPECT_LE(maxComponentDiff(n, l * (1.0 / norm4(l))), 1e-15);
    }
}

} // namespace
} // namespace slerpviz::test
