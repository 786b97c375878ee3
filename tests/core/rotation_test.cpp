// Conversions (axis-angle, Euler angles in all six orders, matrices), safeNormalize and the text
// parser the CLI uses (its README table is checked by readme_rotations_test.cpp).
#include "test_support.hpp"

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


glm::dmat3 eulerMatrix(const Vec3d& a, EulerOrder order) {
    const char* n = eulerOrderName(order);
    return elementary(n[0] - 'X', a[0]) * elementary(n[1] - 'X', a[1]) * elementary(n[2] - 'X', a[2]);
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
        {"w@90", "unknown axis 'w' in 'w@90'"},
        {"xy@90", "unknown axis 'xy'"},
        {"inf@90", "unknown axis 'inf'"},
        {"z@90degx", "unknown angle unit 'degx' in '90degx'"},
        {"z@90 grad", "unknown angle unit 'grad'"},
        {"z@", "angle: empty number"},
        {"z@90,0", "angle needs 1 number"},
        {"z@pi/0", "division by zero in 'pi/0'"},
        {"z@pi/-4", "expected a number after '/'"},
        {"z@pi/2deg", "an angle in pi is in radians"},
        {"z@pi/2x", "unexpected 'x' after pi"},
        {"z@1e308pi", "angle out of range"},
        {"z@pi/1e-308", "angle out of range"},
        {"z@2**pi", "before pi: not a number"},
        {"z@pi/1e999", "after '/': number out of range"},
        {"z@nan rad", "angle: not a finite number"},
        {"-@90", "axis: not a number: '-'"},
        {"0,0,0@pi", "zero-length rotation axis"},
        {"euler:XYY:1,2,3", "Euler order 'XYY': an axis repeats the one before it"},
        {"euler:ZZX:1,2,3", "an axis repeats"},
        {"euler:XY:1,2,3", "Euler order 'XY': needs 3 axis letters, got 2"},
        {"euler:XYZX:1,2,3", "needs 3 axis letters, got 4"},
        {"euler:XYW:1,2,3", "Euler order 'XYW': 'W' is no axis"},
        {"euler:xyz:1,2,3", "write it in capitals (intrinsic)"},
        {"euler:Xyz:1,2,3", "write it in capitals"},
        {"euler:XYZ", "expected euler:ORDER:a,b,c"},
        {"euler:XYZ:1,2", "needs 3 angles a,b,c, got 2"},
        {"euler:XYZ:1,2,3,4", "got 4"},
        {"euler:XYZ:1,,3", "Euler angle 2: empty number"},
        {"euler:XYZ:1,2,nan", "Euler angle 3: not a finite number"},
        {"euler:XYZ:30,40,50x", "Euler angle 3: unknown angle unit 'x'"},
        {"euler:XYZ:30,40,50:", "unknown angle unit ':'"},
        {"euler:XYZ:0.1,0.2,0.3rad", "mix degrees and radians: '0.1' is in degrees, '0.3rad'"},
        {"euler:ZXZ:pi/2,30,0", "mix degrees and radians"},
        {"eulr:XYZ:1,2,3", "unknown form 'eulr:'"},
        {"quat:1,0,0,0", "unknown form 'quat:'"},
        {"xyzw:0,0,0.7", "xyzw: needs 4 numbers x,y,z,w, got 3"},
        {"xyzw:0,0,0,0", "zero-length quaternion"},
        {"xyzw:0,0,nan,1", "xyzw: not a finite number"},
        {"xyzw:0,0,0,1 junk", "xyzw: not a number: '1 junk'"},
        {"wxyz:1,0,0", "wxyz: needs 4 numbers w,x,y,z, got 3"},
        {"1,0,0,0 junk", "not a number: '0 junk'"},
        {"0,0,1@90 junk", "unknown angle unit 'junk'"},
        {"1,2,3,4@90", "axis needs 3 numbers"},
        {"1,2,3@90deg@4", "angle: unknown angle unit 'deg@4'"},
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

// The forms as students write them, each against a quaternion worked out by hand (README's table
// is a second, data-driven check of the same forms).
// Typos that point at their fix: an axis and an angle without '@', "PI" as "pi", and the note of
// a normalised quaternion says which order it read (a scalar-last one typed bare is read w-first).
TEST(ParseRotation, TyposPointAtTheFix) {
    for (const auto& [text, fix] : std::vector<std::pair<const char*, const char*>>{
             {"z90", "did you mean z@90?"}, {"z,90", "did you mean z@90?"}, {"z 90", "did you mean z@90?"},
             {"-x,45deg", "did you mean -x@45deg?"}, {"Y=pi/2", "did you mean Y@pi/2?"}}) {
        const ParsedRotation r = parseRotation(text);
        EXPECT_FALSE(r.ok) << text;
        EXPECT_NE(r.error.find(fix), std::string::npos) << text << ": " << r.error;
    }
    EXPECT_EQ(parseRotation("z,0,0,1").error.find("did you mean"), std::string::npos); // not an angle
    for (const char* pi : {"z@PI", "z@Pi", "z@pI"}) {
        const ParsedRotation r = parseRotation(pi);
        ASSERT_TRUE(r.ok) << pi << ": " << r.error;
        EXPECT_EQ(maxComponentDiff(r.q, parseRotation("z@pi").q), 0.0) << pi;
    }
    EXPECT_EQ(maxComponentDiff(parseRotation("z@PI/2").q, parseRotation("z@pi/2").q), 0.0);
    const ParsedRotation bare = parseRotation("0,0,0.7,0.7"); // x,y,z,w of z@90 typed bare
    EXPECT_NE(bare.note.find("read as w,x,y,z: for x,y,z,w write xyzw:"), std::string::npos) << bare.note;
    const ParsedRotation last = parseRotation("xyzw:0,0,0.7,0.7");
    EXPECT_NE(last.note.find("read as x,y,z,w (xyzw:)"), std::string::npos) << last.note;
    EXPECT_NE(last.note.find("(w,x,y,z)"), std::string::npos) << last.note;
    EXPECT_NE(parseRotation("wxyz:2,0,0,0").note.find("read as w,x,y,z (wxyz:)"), std::string::npos);
}

TEST(ParseRotation, StudentForms) {
    const double h = std::sqrt(0.5);
    const double c22 = std::cos(M_PI / 8), s22 = std::sin(M_PI / 8); // half of 45 degrees
    struct Case {
        const char* text;
        Quatd q;
    };
    const Case cases[] = {
        {"z@90", {h, 0, 0, h}},
        {"Z@90", {h, 0, 0, h}},
        {"-z@90", {h, 0, 0, -h}},
        {"+y@90", {h, 0, h, 0}},
        {" x @ -45 ", {c22, -s22, 0, 0}},
        {"1,1,0@90deg", {h, 0.5, 0.5, 0}},
        {"1,1,0@90 deg", {h, 0.5, 0.5, 0}},
        {"z@90\xC2\xB0", {h, 0, 0, h}}, // 90°
        {"0,0,1@1.5707963267948966rad", {h, 0, 0, h}},
        {"0,0,1@pi/2", {h, 0, 0, h}},
        {"0,0,1@pi/2 rad", {h, 0, 0, h}},
        {"0,0,1@\xCF\x80/2", {h, 0, 0, h}}, // π/2
        {"x@-pi/4", {c22, -s22, 0, 0}},
        {"x@ - pi / 4", {c22, -s22, 0, 0}},
        {"z@2pi/3", {0.5, 0, 0, std::sqrt(0.75)}},
        {"z@2*pi/3", {0.5, 0, 0, std::sqrt(0.75)}},
        {"z@pi", {0, 0, 0, 1}},
        {"z@+pi", {0, 0, 0, 1}},
        {"z@0.5pi", {h, 0, 0, h}},
        {"z@pi/0.5", {-1, 0, 0, 0}},
        {"xyzw:0,0,0.7071067811865476,0.7071067811865476", {h, 0, 0, h}},
        {"XYZW: 1, 0, 0, 0", {0, 1, 0, 0}},
        {"wxyz:0.7071067811865476,0,0,0.7071067811865476", {h, 0, 0, h}},
        {"euler:ZYX:90,0,0", {h, 0, 0, h}},
        {"euler:XYZ:0,pi/2,0", {h, 0, h, 0}},
        {"euler:XYZ:0,90deg,0rad", {h, 0, h, 0}}, // a zero is either unit
        {"Euler:ZXZ:90,0,90", {0, 0, 0, 1}},
    };
    for (const Case& c : cases) {
        const ParsedRotation r = parseRotation(c.text);
        ASSERT_TRUE(r.ok) << c.text << ": " << r.error;
        EXPECT_LT(rotationAngleBetween(r.q, c.q), 1e-15) << c.text;
        EXPECT_NEAR(norm4(r.q), 1.0, 1e-15) << c.text;
    }
    // A bare angle is in degrees, exactly as before ("0,0,1@90" keeps its bits).
    EXPECT_EQ(parseRotation("0,0,1@90").q, fromAxisAngleDeg({0, 0, 1}, 90));
    EXPECT_EQ(parseRotation("z@90").q, parseRotation("0,0,1@90deg").q);
    // Scalar last: xyzw's fourth number is w, and a non-unit one is normalised with a note.
    ParsedRotation r = parseRotation("xyzw:0,0,0.707,0.707");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LE(maxComponentDiff(r.q, Quatd(h, 0, 0, h)), 1e-15);
    EXPECT_TRUE(r.normalised);
    EXPECT_NEAR(r.inputNorm, 0.707 * std::sqrt(2.0), 1e-15);
    EXPECT_NE(r.note.find("(w,x,y,z)"), std::string::npos) << r.note;
    // Overflow and underflow: scaled before normalising, in every form.
    for (const char* t : {"1e-300,0,0@30", "1e300,0,0@30", "4.9e-324,0,0@30deg"}) {
        r = parseRotation(t);
        ASSERT_TRUE(r.ok) << t << ": " << r.error;
        EXPECT_LE(maxComponentDiff(r.q, fromAxisAngleDeg({1, 0, 0}, 30)), 1e-16) << t;
    }
    r = parseRotation("xyzw:0,0,1e300,1e300");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_LE(maxComponentDiff(r.q, Quatd(h, 0, 0, h)), 2e-16);
    EXPECT_NEAR(r.inputNorm, 1e300 * std::sqrt(2.0), 1e286); // finite, not inf
    r = parseRotation("1e200,0,0,0");
    ASSERT_TRUE(r.ok);
    EXPECT_DOUBLE_EQ(r.inputNorm, 1e200);
}

// Elementary rotations composed by hand in long double, independent of the core: R(axis, a) for
// column vectors, multiplied in the order named (intrinsic: body axes).
using MatLd = std::array<std::array<Ld, 3>, 3>; // [row][col]

MatLd elementaryLd(int axis, Ld a) {
    MatLd m{};
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m[size_t(axis)][size_t(axis)] = 1;
    m[size_t(i)][size_t(i)] = std::cos(a);
    m[size_t(i)][size_t(j)] = -std::sin(a);
    m[size_t(j)][size_t(i)] = std::sin(a);
    m[size_t(j)][size_t(j)] = std::cos(a);
    return m;
}

MatLd mul(const MatLd& a, const MatLd& b) {
    MatLd m{};
    for (size_t r = 0; r < 3; ++r)
        for (size_t c = 0; c < 3; ++c)
            for (size_t k = 0; k < 3; ++k) m[r][c] += a[r][k] * b[k][c];
    return m;
}

TEST(ParseRotation, EulerTextMatchesLongDoubleCompositionInAllTwelveOrders) {
    const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                            "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
    std::mt19937_64 rng = makeRng(45);
    std::uniform_real_distribution<double> deg(-360.0, 360.0);
    for (const char* order : orders) {
        for (int i = 0; i < 200; ++i) {
            const double a[3] = {deg(rng), deg(rng), deg(rng)};
            char text[160];
            std::snprintf(text, sizeof text, "euler:%s:%.17g,%.17g,%.17g", order, a[0], a[1], a[2]);
            const ParsedRotation r = parseRotation(text);
            ASSERT_TRUE(r.ok) << text << ": " << r.error;
            MatLd ref = elementaryLd(order[0] - 'X', Ld(a[0]) * Ld(M_PI) / 180);
            ref = mul(ref, elementaryLd(order[1] - 'X', Ld(a[1]) * Ld(M_PI) / 180));
            ref = mul(ref, elementaryLd(order[2] - 'X', Ld(a[2]) * Ld(M_PI) / 180));
            const glm::dmat3 m = toMatrix(r.q); // m[col][row]
            double d = 0;
            for (int row = 0; row < 3; ++row)
                for (int col = 0; col < 3; ++col)
                    d = std::max(d, double(std::abs(Ld(m[col][row]) - ref[size_t(row)][size_t(col)])));
            EXPECT_LT(d, 2e-15) << text;
            // The Tait-Bryan orders are the core's EulerOrder, bit for bit: one convention.
            if (const auto o = parseEulerOrder(order); o && order[0] != order[2]) {
                const double k = M_PI / 180.0;
                EXPECT_EQ(r.q, fromEuler(Vec3d(a[0] * k, a[1] * k, a[2] * k), *o)) << text;
            }
        }
    }
}

// SciPy 1.10.1, Rotation.from_euler(seq, angles, degrees=True).as_quat() (scalar last, printed
// here as w,x,y,z): SciPy's capitals are intrinsic, as ours. Lower case (extrinsic) xyz by 30,40,50
// is intrinsic ZYX by 50,40,30, the hint the parser gives for lower case.
TEST(ParseRotation, EulerTextAgreesWithScipy) {
    struct Case {
        const char* text;
        Quatd q;
    };
    const Case cases[] = {
        {"euler:XYZ:30,40,50", {0.785220715094, 0.360042173698, 0.196628225529, 0.463826910250}},
        {"euler:XZY:30,40,50", {0.860042173698, 0.080804688691, 0.303371774471, 0.402198493534}},
        {"euler:YXZ:30,40,50", {0.860042173698, 0.402198493534, 0.080804688691, 0.303371774471}},
        {"euler:YZX:30,40,50", {0.785220715094, 0.463826910250, 0.360042173698, 0.196628225529}},
        {"euler:ZXY:30,40,50", {0.785220715094, 0.196628225529, 0.463826910250, 0.360042173698}},
        {"euler:ZYX:30,40,50", {0.860042173698, 0.303371774471, 0.402198493534, 0.080804688691}},
        {"euler:ZXZ:30,40,50", {0.719846310393, 0.336824088833, -0.059391174614, 0.604022773555}},
        {"euler:XYX:10,-70,200", {-0.212012149897, 0.791240115236, 0.049990480333, 0.571393804843}},
        {"euler:ZYX:50,40,30", {0.860042173698, 0.080804688691, 0.402198493534, 0.303371774471}},
    };
    for (const Case& c : cases) {
        const ParsedRotation r = parseRotation(c.text);
        ASSERT_TRUE(r.ok) << c.text << ": " << r.error;
        const Quatd q = dot4(r.q, c.q) < 0 ? -r.q : r.q; // q and -q are one rotation
        EXPECT_LE(maxComponentDiff(q, c.q), 1e-12) << c.text; // SciPy's printed 12 decimals
    }
}

} // namespace
} // namespace slerpviz::test
