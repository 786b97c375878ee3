// The S^3 view's math: stereographic projection, its inverse, circles, inverse points, the
// frame chosen for the keys and the rotations of R^4. Seeded sweeps with closed-form checks.
#include "core/stereographic.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace slerpviz {
namespace {

using test::makeRng;
using test::randomUnitQuat;

Quatd scaled(const Quatd& q, double k) { return Quatd(q.w * k, q.x * k, q.y * k, q.z * k); }
Quatd plus(const Quatd& a, const Quatd& b) { return Quatd(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z); }

// A random orthonormal frame of R^4 (Gram-Schmidt of four random unit quaternions).
S3Frame<double> randomFrame(std::mt19937_64& rng) {
    std::vector<Quatd> b;
    while (b.size() < 4) {
        const Quatd c = orthonormalised(randomUnitQuat<double>(rng), b, 1e-3);
        if (norm4(c) > 0.0) b.push_back(c);
    }
    return {b[0], {b[1], b[2], b[3]}};
}

TEST(Stereographic, RoundTripsOverAHundredThousandRandomPoints) {
    std::mt19937_64 rng = makeRng(41);
    double worst = 0.0, worstBack = 0.0;
    for (int i = 0; i < 100000; ++i) {
        const S3Frame<double> f = randomFrame(rng);
        const Quatd x = randomUnitQuat<double>(rng);
        if (dot4(x, f.pole) > 0.999) continue; // near the pole the image is huge: 1e-12 is relative there
        const Vec3d y = stereographic(f, x);
        worst = std::max(worst, diffNorm(inverseStereographic(f, y), x));
        // And R^3 -> S^3 -> R^3 for a random point of R^3 (relative to its size).
        const Vec3d z = Vec3d(std::normal_distribution<double>(0.0, 3.0)(rng), std::normal_distribution<double>(0.0, 3.0)(rng),
                              std::normal_distribution<double>(0.0, 3.0)(rng));
        const Quatd back = inverseStereographic(f, z);
        EXPECT_NEAR(norm4(back), 1.0, 1e-12);
        worstBack = std::max(worstBack, glm::length(stereographic(f, back) - z) / std::max(1.0, glm::length(z)));
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_LT(worstBack, 1e-12);
}

TEST(Stereographic, ThePoleGoesToInfinityAndItsNegativeToTheOrigin) {
    const S3Frame<double> f; // pole -1: 1 -> origin, i, j, k -> the unit axes
    EXPECT_LT(glm::length(stereographic(f, Quatd(1, 0, 0, 0))), 1e-15);
    EXPECT_LT(glm::length(stereographic(f, Quatd(0, 1, 0, 0)) - Vec3d(1, 0, 0)), 1e-15);
    EXPECT_LT(glm::length(stereographic(f, Quatd(0, 0, 0, 1)) - Vec3d(0, 0, 1)), 1e-15);
    EXPECT_GT(glm::length(stereographic(f, Quatd(-std::sqrt(1 - 1e-16), 1e-8, 0, 0))), 1e7);
}

TEST(Stereographic, XAndMinusXAreInverseInTheUnitSphere) {
    std::mt19937_64 rng = makeRng(42);
    for (int i = 0; i < 10000; ++i) {
        const S3Frame<double> f = randomFrame(rng);
        const Quatd x = randomUnitQuat<double>(rng);
        if (std::abs(dot4(x, f.pole)) > 0.999) continue;
        const Vec3d a = stereographic(f, x), b = stereographic(f, -x);
        // Inverse points: b = -a / |a|^2, so |a| |b| = 1 and they point opposite ways.
        EXPECT_NEAR(glm::length(a) * glm::length(b), 1.0, 1e-11);
        EXPECT_LT(glm::length(b + a / glm::dot(a, a)), 1e-10 * std::max(1.0, glm::length(b)));
    }
}

// A circle of S^3: centre c, radius r, in the plane of orthonormal u, v (all orthogonal to c,
// |c|^2 + r^2 = 1). Its image: points on a plane and a sphere in R^3 at once, a circle; when it
// passes through the pole, a line.
TEST(Stereographic, CirclesGoToCirclesOrToLinesThroughThePole) {
    std::mt19937_64 rng = makeRng(43);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (int trial = 0; trial < 2000; ++trial) {
        const S3Frame<double> f = randomFrame(rng);
        std::vector<Quatd> b;
        while (b.size() < 3) {
            const Quatd c = orthonormalised(randomUnitQuat<double>(rng), b, 1e-3);
            if (norm4(c) > 0.0) b.push_back(c);
        }
        const bool throughPole = trial % 4 == 0;
        double r = 0.2 + 0.8 * uni(rng); // 1: a great circle
        Quatd centre = scaled(b[0], std::sqrt(std::max(0.0, 1 - r * r)));
        Quatd u = b[1], v = b[2];
        if (throughPole) {
            // Make the circle pass through the pole: put the pole at angle 0 of it.
            // Build u along the pole's part orthogonal to the centre direction.
            r = 0.7;
            const Quatd c0 = orthonormalised(f.pole, {}, 0.0);
            const Quatd w = orthonormalised(randomUnitQuat<double>(rng), {c0}, 1e-3);
            // centre direction d with <pole, d> = cos(alpha), so that cos(alpha)|c| + r<pole,u> = 1.
            const double cr = std::sqrt(1 - r * r);
            centre = scaled(plus(scaled(c0, cr), scaled(w, -r)), cr);
            u = plus(scaled(c0, r), scaled(w, cr)); // unit, orthogonal to centre
            v = orthonormalised(randomUnitQuat<double>(rng), {centre / norm4(centre), u}, 1e-3);
        }
        std::vector<Vec3d> pts;
        for (int k = 0; k < 48; ++k) {
            const double t = 2 * M_PI * (k + 0.37) / 48.0;
            const Quatd x = plus(centre, plus(scaled(u, r * std::cos(t)), scaled(v, r * std::sin(t))));
            ASSERT_NEAR(norm4(x), 1.0, 1e-12);
            if (1 - dot4(x, f.pole) < 1e-3) continue;
            const Vec3d y = stereographic(f, x);
            if (glm::length(y) < 1e4) pts.push_back(y);
        }
        ASSERT_GE(pts.size(), 6u);
        if (throughPole) {
            // A line: every point on the line through the first two, within 1e-9 relative.
            const Vec3d d = glm::normalize(pts[1] - pts[0]);
            for (const Vec3d& p : pts) {
                const Vec3d off = (p - pts[0]) - d * glm::dot(p - pts[0], d);
                EXPECT_LT(glm::length(off), 1e-9 * std::max(1.0, glm::length(p))) << "trial " << trial;
            }
            continue;
        }
        // A circle: the circumcircle of three well-spread points holds all the others.
        const Vec3d a = pts[0], bb = pts[pts.size() / 3], c = pts[2 * pts.size() / 3];
        const Vec3d ab = bb - a, ac = c - a, n = glm::cross(ab, ac);
        const Vec3d centreR3 = a + (glm::cross(n, ab) * glm::dot(ac, ac) + glm::cross(ac, n) * glm::dot(ab, ab)) /
                                       (2.0 * glm::dot(n, n));
        const double radius = glm::length(a - centreR3);
        const Vec3d nn = glm::normalize(n);
        for (const Vec3d& p : pts) {
            EXPECT_NEAR(glm::length(p - centreR3), radius, 1e-9 * std::max(1.0, radius)) << "trial " << trial;
            EXPECT_NEAR(glm::dot(p - a, nn), 0.0, 1e-9 * std::max(1.0, radius)) << "trial " << trial;
        }
    }
}

TEST(S3Frame, ForTwoKeysIsOrthonormalRightHandedAndPutsTheirCircleOnTheUnitCircle) {
    std::mt19937_64 rng = makeRng(44);
    for (int i = 0; i < 2000; ++i) {
        const Quatd p = randomUnitQuat<double>(rng);
        const Quatd q = i % 10 == 0 ? -p : randomUnitQuat<double>(rng); // antipodal keys too
        const S3Frame<double> f = s3FrameFor<double>({p, q});
        const std::array<Quatd, 4> e{f.pole, f.axes[0], f.axes[1], f.axes[2]};
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b) EXPECT_NEAR(dot4(e[size_t(a)], e[size_t(b)]), a == b ? 1.0 : 0.0, 1e-12);
        EXPECT_NEAR(det4(f.pole, f.axes[0], f.axes[1], f.axes[2]), 1.0, 1e-12);
        // p at (1, 0, 0); q, -p, -q on the unit circle of the xy plane.
        EXPECT_LT(glm::length(stereographic(f, p) - Vec3d(1, 0, 0)), 1e-12);
        for (const Quatd& x : {q, -p, -q}) {
            const Vec3d y = stereographic(f, x);
            EXPECT_NEAR(glm::length(y), 1.0, 1e-12);
            EXPECT_NEAR(y.z, 0.0, 1e-12);
        }
        // SLERP's whole path on that circle, and its equal-h ticks equal S^3 angles apart:
        // the projected ticks map back to points whose neighbours are all Omega/10 apart.
        const InterpOptions opt{};
        const Quatd qq = alignForPath(p, q, opt.path);
        const double step = quatAngle(p, qq) / 10.0;
        Quatd prev = p;
        for (int k = 1; k <= 10; ++k) {
            const Vec3d y = stereographic(f, interpolate(Method::Slerp, p, q, k / 10.0, opt));
            EXPECT_NEAR(glm::length(y), 1.0, 1e-12);
            EXPECT_NEAR(y.z, 0.0, 1e-12);
            const Quatd x = inverseStereographic(f, y);
            EXPECT_NEAR(quatAngle(prev, x), step, 1e-9);
            prev = x;
        }
    }
}

TEST(S3Frame, ForASequenceKeepsEveryKeyAndItsNegativeFinite) {
    std::mt19937_64 rng = makeRng(45);
    for (int i = 0; i < 300; ++i) {
        std::vector<Quatd> keys;
        for (int k = 0; k < 2 + i % 6; ++k) keys.push_back(randomUnitQuat<double>(rng));
        const S3Frame<double> f = s3FrameFor(keys);
        double worst = 0.0;
        for (const Quatd& k : keys) worst = std::max(worst, std::abs(dot4(k, f.pole)));
        // Three keys: a pole orthogonal to all three exists in the plane searched (to its step).
        if (keys.size() == 3) {
            EXPECT_LT(worst, 0.005);
        }
        EXPECT_LT(worst, 1.0 - 1e-6);
        for (const Quatd& k : keys) {
            EXPECT_TRUE(std::isfinite(glm::length(stereographic(f, k))));
            EXPECT_TRUE(std::isfinite(glm::length(stereographic(f, -k))));
        }
    }
}

TEST(Rotation4, PlaneRotationTurnsItsPlaneAndFixesTheOther) {
    std::mt19937_64 rng = makeRng(46);
    for (int i = 0; i < 2000; ++i) {
        const S3Frame<double> f = randomFrame(rng);
        const Quatd a = f.pole, b = f.axes[0], c = f.axes[1], d = f.axes[2];
        const double phi = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
        const Rotation4<double> r = planeRotation(a, b, phi);
        EXPECT_LT(diffNorm(r.apply(a), plus(scaled(a, std::cos(phi)), scaled(b, std::sin(phi)))), 1e-12);
        EXPECT_LT(diffNorm(r.apply(b), plus(scaled(a, -std::sin(phi)), scaled(b, std::cos(phi)))), 1e-12);
        EXPECT_LT(diffNorm(r.apply(c), c), 1e-12);
        EXPECT_LT(diffNorm(r.apply(d), d), 1e-12);
        // Composition and inverse.
        const Rotation4<double> s = planeRotation(c, d, 0.7);
        const Quatd x = randomUnitQuat<double>(rng);
        EXPECT_LT(diffNorm(r.then(s).apply(x), s.apply(r.apply(x))), 1e-12);
        EXPECT_LT(diffNorm(r.inverse().apply(r.apply(x)), x), 1e-12);
        // The rotated frame: projecting the rotated point in f is projecting x in it.
        const Vec3d y1 = stereographic(f, r.apply(x)), y2 = stereographic(rotatedFrame(f, r), x);
        if (glm::length(y1) < 1e3) {
            EXPECT_LT(glm::length(y1 - y2), 1e-9 * std::max(1.0, glm::length(y1)));
        }
    }
}

TEST(Stereographic, RawLerpsChordProjectsToTheStraightSegmentBetweenTheEnds) {
    // Central projection takes lines to lines: (1-h)p + hq lands on the segment P(p)P(q).
    std::mt19937_64 rng = makeRng(47);
    for (int i = 0; i < 1000; ++i) {
        const Quatd p = randomUnitQuat<double>(rng), q = randomUnitQuat<double>(rng);
        const S3Frame<double> f = randomFrame(rng);
        if (dot4(p, f.pole) > 0.99 || dot4(q, f.pole) > 0.99) continue;
        const Vec3d a = stereographic(f, p), b = stereographic(f, q);
        for (int k = 1; k < 10; ++k) {
            const double h = k / 10.0;
            const Vec3d y = stereographic(f, plus(scaled(p, 1 - h), scaled(q, h)));
            const Vec3d d = glm::normalize(b - a);
            EXPECT_LT(glm::length((y - a) - d * glm::dot(y - a, d)), 1e-9);
        }
    }
}

} // namespace
} // namespace slerpviz
