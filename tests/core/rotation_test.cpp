// Conversions (axis-angle, Euler angles in all six orders, matrices), safeNormalize and the text
// parser the CLI and scene files use.
#include "test_support.hpp"

#include <glm/mat3x3.hpp>

namespace slerpviz::test {
namespace {

TEST(AxisAngle, DegreesAndRadiansRoundTrip) {
    std::mt19937_64 rng = makeRng(41);
    std::uniform_real_distribution<double> angle(0.0, 2 * M_PI);
    for (int i = 0; i < 2000; ++i) {
        const Vec3d u = randomUnitVec<double>(rng);
        const double a = angle(rng);
        const Quatd q = fromAxisAngleRad(u, a);
        EXPECT_LE(maxComponentDiff(fromAxisAngleDeg(u, a * 180 / M_PI), q), 1e-15); // deg -> rad rounds
        EXPECT_LE(maxComponentDiff(fromAxisAngleRad(3.5 * u, a), q), 4e-16); // axis normalised
        const AxisAngle back = toAxisAngle(q);
        EXPECT_NEAR(back.angleRad, a, 1e-14);
        EXPECT_NEAR(glm::length(back.axis), 1.0, 1e-15);
        EXPECT_LE(maxComponentDiff(fromAxisAngleRad(back.axis, back.angleRad), q), 1e-15);
    }
    EXPECT_LE(maxComponentDiff(fromAxisAngleDeg({0, 0, 1}, 90),
                               Quatd(std::sqrt(0.5), 0, 0, std::sqrt(0.5))),
              2e-16);
    const AxisAngle id = toAxisAngle(Quatd(1, 0, 0, 0));
    EXPECT_EQ(id.angleRad, 0.0);
    EXPECT_EQ(id.axis, Vec3d(1, 0, 0));
    EXPECT_NEAR(toAxisAngle(Quatd(-1, 0, 0, 0)).angleRad, 2 * M_PI, 1e-15);
}

// Independent of the core: elementary rotation matrices (column vectors, R v) multiplied in order.
glm::dmat3 elementary(int axis, double a) {
    const double c = std::cos(a), s = std::sin(a);
    glm::dmat3 m(1.0); // m[col][row]
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m[i][i] = c;
    m[j][i] = -s;
    m[i][j] = s;
    m[j][j] = c;
    return m;
}

glm::dmat3 eulerMatrix(const Vec3d& a, EulerOrder order) {
    const char* n = eulerOrderName(order);
    return elementary(n[0] - 'X', a[0]) * elementary(n[1] - 'X', a[1]) * elementary(n[2] - 'X', a[2]);
}

double maxMatrixDiff(const glm::dmat3& a, const glm::dmat3& b) {
    double d = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    return d;
}

TEST(Euler, AllSixOrdersMatchElementaryCompositionAndRoundTrip) {
    std::mt19937_64 rng = makeRng(42);
    std::uniform_real_distribution<double> outer(-M_PI + 1e-9, M_PI);
    std::uniform_real_distribution<double> middle(-M_PI / 2 + 0.01, M_PI / 2 - 0.01);
    for (EulerOrder order : kEulerOrders) {
        EXPECT_EQ(parseEulerOrder(eulerOrderName(order)), order);
        for (int i = 0; i < 1000; ++i) {
            const Vec3d a(outer(rng), middle(rng), outer(rng));
            const Quatd q = fromEuler(a, order);
            EXPECT_LE(maxMatrixDiff(toMatrix(q), eulerMatrix(a, order)), 3e-15) << eulerOrderName(order);
            const Vec3d b = toEuler(q, order);
            // |a1| <= pi/2 - 0.01 keeps cos(a1) >= 0.01, so atan2 loses at most ~1e-14.
            EXPECT_NEAR(b[0], a[0], 1e-13) << eulerOrderName(order);
            EXPECT_NEAR(b[1], a[1], 1e-13) << eulerOrderName(order);
            EXPECT_NEAR(b[2], a[2], 1e-13) << eulerOrderName(order);
            // From the quaternion side: any rotation comes back as the same rotation.
            const Quatd r = randomUnitQuat<double>(rng);
            EXPECT_LT(rotationAngleBetween(fromEuler(toEuler(r, order), order), r), 1e-13);
        }
    }
    EXPECT_EQ(parseEulerOrder("zyx"), EulerOrder::ZYX);
    EXPECT_FALSE(parseEulerOrder("XYX").has_value()); // proper Euler orders are not offered
    EXPECT_FALSE(parseEulerOrder("XY").has_value());
}

TEST(Euler, IntrinsicOrderMeansBodyAxes) {
    // XYZ = Rx(90) Ry(90): applied to x, Ry(90) x = -z first, then Rx(90) (-z) = y. (Extrinsic
    // order would give Ry(90) Rx(90) x = -z.)
    const Quatd q = fromEuler({M_PI / 2, M_PI / 2, 0}, EulerOrder::XYZ);
    const Vec3d x = toMatrix(q) * Vec3d(1, 0, 0);
    EXPECT_NEAR(x.y, 1.0, 1e-15);
}

TEST(Euler, GimbalLockPutsTheFreeAngleInTheFirst) {
    std::mt19937_64 rng = makeRng(43);
    std::uniform_real_distribution<double> outer(-M_PI + 1e-9, M_PI);
    for (EulerOrder order : kEulerOrders)
        for (double mid : {M_PI / 2, -M_PI / 2})
            for (int i = 0; i < 100; ++i) {
                const Vec3d a(outer(rng), mid, outer(rng));
                const Quatd q = fromEuler(a, order);
                const Vec3d b = toEuler(q, order);
                EXPECT_EQ(b[1], mid) << eulerOrderName(order);
                EXPECT_EQ(b[2], 0.0) << eulerOrderName(order);
                EXPECT_LT(rotationAngleBetween(fromEuler(b, order), q), 1e-12) << eulerOrderName(order);
                // Just outside the lock branch (cos a1 = 1.6e-9 > the 1e-9 switch) a0 and a2 come
                // from atan2 of entries ~cos a1 that carry ~eps absolute error: the round trip
                // loses ~eps / cos a1 (measured up to 3.3e-7 rad here), so we bound it by
                // 2e-15 / cos a1. A switch near sqrt(eps) ~ 1.5e-8 would cap this at ~1.5e-8.
                const Vec3d near(a[0], mid * (1 - 1e-9), a[2]);
                const Quatd qn = fromEuler(near, order);
                EXPECT_LT(rotationAngleBetween(fromEuler(toEuler(qn, order), order), qn),
                          2e-15 / std::cos(near[1]));
            }
}

TEST(Matrix, RoundTripAndOrthonormal) {
    std::mt19937_64 rng = makeRng(44);
    for (int i = 0; i < 2000; ++i) {
        const Quatd q = randomUnitQuat<double>(rng);
        const glm::dmat3 m = toMatrix(q);
        EXPECT_NEAR(glm::determinant(m), 1.0, 1e-14);
        EXPECT_LE(maxMatrixDiff(glm::transpose(m) * m, glm::dmat3(1.0)), 4e-15); // 3-term dots of ~eps entries
        const Quatd back = fromMatrix(m);
        EXPECT_GE(back.w, 0.0);
        EXPECT_LE(maxComponentDiff(back, q.w < 0 ? -q : q), 1e-15);
        const Vec3d v = randomUnitVec<double>(rng);
        const Vec3d rv = q * v;
        const Vec3d mv = m * v;
        EXPECT_LE(glm::length(rv - mv), 1e-15);
    }
    // The four branches of the matrix-to-quaternion conversion: half turns about x, y, z.
    for (const Quatd& q : {Quatd(0, 1, 0, 0), Quatd(0, 0, 1, 0), Quatd(0, 0, 0, 1), Quatd(1, 0, 0, 0)})
        EXPECT_LT(rotationAngleBetween(fromMatrix(toMatrix(q)), q), 1e-15);
}

TEST(SafeNormalize, ScalesAndRejects) {
    EXPECT_FALSE(safeNormalize(Quatd(0, 0, 0, 0)).has_value());
    EXPECT_FALSE(safeNormalize(Quatd(NAN, 0, 0, 0)).has_value());
    EXPECT_FALSE(safeNormalize(Quatd(INFINITY, 1, 0, 0)).has_value());
    EXPECT_FALSE(safeNormalize(Quatd(1, -INFINITY, 0, 0)).has_value());
    for (double scale : {1e-300, 1e-160, 1e-5, 2.0, 1e160, 1e300}) {
        const auto n = safeNormalize(Quatd(scale, scale, -scale, scale)); // |.|^2 under/overflows
        ASSERT_TRUE(n.has_value()) << scale;
        EXPECT_LE(maxComponentDiff(*n, Quatd(0.5, 0.5, -0.5, 0.5)), 1e-16) << scale;
    }
    EXPECT_EQ(*safeNormalize(Quatd(4.9e-324, 0, 0, 0)), Quatd(1, 0, 0, 0)); // denormal
}

TEST(ParseRotation, QuaternionForm) {
    ParsedRotation r = parseRotation("0.5,0.5,0.5,0.5");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.normalised);
    EXPECT_EQ(r.q, Quatd(0.5, 0.5, 0.5, 0.5));
    r = parseRotation("  1 , 0,\t0 ,0  "); // white space around numbers
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.q, Quatd(1, 0, 0, 0));
    r = parseRotation("+1,-0,0,1e-12"); // a leading '+' and exponents
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.normalised); // |q| - 1 = 5e-25, within 1e-9
    // Not unit: normalised, and the note says from what norm.
    r = parseRotation("2,0,0,0");
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE(r.normalised);
    EXPECT_DOUBLE_EQ(r.inputNorm, 2.0);
    EXPECT_EQ(r.q, Quatd(1, 0, 0, 0));
    EXPECT_NE(r.note.find("norm 2"), std::string::npos) << r.note;
    EXPECT_NE(r.note.find("normalised"), std::string::npos) << r.note;
    r = parseRotation("1,1,1,1");
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE(r.normalised);
    EXPECT_LE(maxComponentDiff(r.q, Quatd(0.5, 0.5, 0.5, 0.5)), 1e-16);
    r = parseRotation("1e-300,0,0,0"); // tiny but not zero: a direction
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.q, Quatd(1, 0, 0, 0));
    // formatQuat round trips a double exactly.
    const Quatd q = *safeNormalize(Quatd(0.1, -0.2, 0.3, 0.7));
    r = parseRotation(formatQuat(q));
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.q, q);
}

TEST(ParseRotation, AxisAngleForm) {
    ParsedRotation r = parseRotation("0,0,1@90");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.normalised);
    EXPECT_EQ(r.inputNorm, 1.0);
    EXPECT_LE(maxComponentDiff(r.q, fromAxisAngleDeg({0, 0, 1}, 90)), 0.0);
    r = parseRotation(" 0 , 0 , 5 @ -45 "); // axis normalised, negative angle, spaces
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LE(maxComponentDiff(r.q, fromAxisAngleDeg({0, 0, 1}, -45)), 1e-16);
    r = parseRotation("1e-300,0,0@30"); // tiny axis is still a direction (scaled first)
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LE(maxComponentDiff(r.q, fromAxisAngleDeg({1, 0, 0}, 30)), 1e-16);
    r = parseRotation("1,1,0@720");
    ASSERT_TRUE(r.ok);
    EXPECT_NEAR(norm4(r.q), 1.0, 1e-15);
}

TEST(ParseRotation, ErrorsNameTheProblem) {
    struct Bad {
        const char* text;
        const char* message; // a substring of the error
    };
    const Bad bad[] = {
        {"", "empty rotation"},
        {"   ", "empty rotation"},
        {"1,2,3", "needs 4 numbers"},
        {"1,2,3,4,5", "needs 4 numbers"},
        {"a,b,c,d", "not a number: 'a'"},
        {"1,0,0,x", "not a number: 'x'"},
        {"1,,0,0", "empty number"},
        {"1,0,0,0,", "empty number"},
        {"nan,0,0,0", "not a finite number"},
        {"1,0,inf,0", "not a finite number"},
        {"-inf,0,0,0", "not a finite number"},
        {"1e999,0,0,0", "out of range"},
        {"0,0,0,0", "zero-length quaternion"},
        {"0,0,0@90", "zero-length rotation axis"},
        {"1,2,3@", "angle: empty number"},
        {"@90", "axis: empty number"},
        {"1,2@90", "axis needs 3 numbers"},
        {"1,2,3,4@90", "axis needs 3 numbers"},
        {"1,2,3@90,1", "angle needs 1 number"},
        {"1,2,3@nan", "angle: not a finite number"},
        {"1,2,3@1e999", "angle: number out of range"},
        {"1,2,3@@90", "angle: not a number"},
        {"1 2 3 4", "not a number"},
        {"0x1,0,0,0", "not a number"},
    };
    for (const Bad& b : bad) {
        const ParsedRotation r = parseRotation(b.text);
        EXPECT_FALSE(r.ok) << "\"" << b.text << "\" was accepted";
        EXPECT_NE(r.error.find(b.message), std::string::npos)
            << "\"" << b.text << "\" gave \"" << r.error << "\", expected \"" << b.message << "\"";
        EXPECT_TRUE(isFinite(r.q)); // never a NaN, even on failure
    }
}

} // namespace
} // namespace slerpviz::test
