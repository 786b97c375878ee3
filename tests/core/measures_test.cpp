// Angular speed, curvature and the equivalence report: the measurements the lesson's graphs show.
#include "test_support.hpp"

#include "core/measures.hpp"

namespace slerpviz::test {
namespace {

// Random double pairs (shortest path) whose S^3 angle is at least minOmega.
std::vector<Pair<double>> spreadPairs(int n, double minOmega, std::uint64_t salt) {
    std::vector<Pair<double>> out;
    for (const auto& pr : randomPairs<double>(4 * n, salt)) {
        const Quatd q = alignForPath(pr.p, pr.q, Path::Shortest);
        if (quatAngle(pr.p, q) >= minOmega && int(out.size()) < n) out.push_back({pr.p, q});
    }
    return out;
}

TEST(AngularSpeed, SlerpIsConstantFromFloatSamples) {
    // N = 100 intervals of the float curve; the speed of each is the rotation angle between
    // neighbouring samples over their h step, both measured in double from the float values.
    // Each float sample is off by <= ~3e-7 rad (see SlerpAccuracy), so an interval of rotation
    // 2 Omega / 100 is measured within 2 * 3e-7 * 100 / (2 Omega) relative; for Omega >= 0.3 that
    // is <= 2e-4, well inside the 1e-3, while a non-constant speed (NLERP: up to 1 /
    // cos^2(Omega/2)) departs by far more. Smaller Omega would measure rounding, not speed.
    constexpr int kN = 100;
    double worst = 1.0;
    for (const auto& [pd, qd] : spreadPairs(500, 0.3, 21)) {
        const Quatf p = quatCast<float>(pd), q = quatCast<float>(qd);
        double lo = 1e300, hi = 0;
        for (int i = 0; i < kN; ++i) {
            const float h0 = float(i) / kN, h1 = float(i + 1) / kN;
            const Quatd a = *safeNormalize(quatCast<double>(interpolate(Method::Slerp, p, q, h0)));
            const Quatd b = *safeNormalize(quatCast<double>(interpolate(Method::Slerp, p, q, h1)));
            const double w = rotationAngleBetween(a, b) / (double(h1) - double(h0));
            lo = std::min(lo, w);
            hi = std::max(hi, w);
        }
        worst = std::max(worst, hi / lo);
        EXPECT_NEAR(0.5 * (lo + hi), 2 * quatAngle(pd, qd), 1e-3 * 2 * quatAngle(pd, qd));
    }
    std::printf("[float] SLERP speed max/min over 100 intervals: %.7f\n", worst);
    EXPECT_LE(worst, 1 + 1e-3);
}

TEST(AngularSpeed, SlerpSampledSpeedMatchesClosedFormInDouble) {
    for (const auto& [p, q] : spreadPairs(200, 1e-3, 22)) {
        const double w = slerpSpeedClosedForm(p, q);
        for (const Sample& s : sampleMethod(Method::Slerp, p, q, 100))
            EXPECT_NEAR(s.omega, w, 1e-8 * w + 1e-10) << s.h;
    }
}

TEST(AngularSpeed, NlerpMatchesItsClosedFormAndIsNotConstant) {
    double maxRel = 0, maxRatio = 1;
    int negative = 0;
    // Every other pair is given with q negated (p.q < 0): the closed form must take the same
    // short-arc flip as the interpolation it describes.
    std::vector<Pair<double>> pairs = spreadPairs(500, 1e-3, 23);
    for (size_t i = 0; i < pairs.size(); i += 2) pairs[i].q = -pairs[i].q;
    for (const auto& [p, q] : pairs) {
        negative += dot4(p, q) < 0;
        double lo = 1e300, hi = 0;
        for (double h : hGrid<double>(41)) {
            const double fd = angularSpeed(Method::Nlerp, p, q, h);
            const double cf = nlerpSpeedClosedForm(p, q, h);
            maxRel = std::max(maxRel, std::abs(fd - cf) / cf);
            lo = std::min(lo, fd);
            hi = std::max(hi, fd);
            // Raw LERP has NLERP's direction, hence its speed.
            EXPECT_NEAR(angularSpeed(Method::Lerp, p, q, h), fd, 1e-9 * fd);
        }
        // Fastest in the middle by 1 / cos^2(Omega/2) (the closed form at h = 1/2 over h = 0).
        const double c = std::cos(quatAngle(p, alignForPath(p, q, Path::Shortest)) / 2);
        EXPECT_NEAR(hi / lo, 1 / (c * c), 1e-6 / (c * c));
        maxRatio = std::max(maxRatio, hi / lo);
    }
    std::printf("NLERP: max relative gap to closed form %.3g, max speed ratio %.4f\n", maxRel,
                maxRatio);
    EXPECT_LE(maxRel, 1e-4);
    EXPECT_GT(maxRatio, 1.9); // Omega near pi/2: 1 / cos^2(pi/4) = 2
    EXPECT_GE(negative, 200);
}

TEST(AngularSpeed, ClosedFormsByMethod) {
    // Each method's closed form against that method's measured speed (central differences of its
    // own curve, angularSpeed), not against the function it dispatches to. SLERP and forms 1-4
    // turn at 2 Omega = 2.2831 rad per unit h here, NLERP at 2.4093 (h = 0.3) and 2.2363 (h =
    // 0.8): a method sent to the other formula misses by >= 0.047; the differences err by ~1e-10
    // (|omega''| d^2 / 6 with d = 1e-5).
    const Quatd p = fromAxisAngleDeg({1, 0, 0}, 20), q = fromAxisAngleDeg({0, 1, 1}, 130);
    for (const double h : {0.3, 0.8})
        for (Method m : {Method::Slerp, Method::Form1, Method::Form2, Method::Form3, Method::Form4, Method::Nlerp,
                         Method::Lerp}) {
            const std::optional<double> w = speedClosedForm(m, p, q, h);
            ASSERT_TRUE(w.has_value()) << methodName(m);
            EXPECT_NEAR(*w, angularSpeed(m, p, q, h), 1e-8) << methodName(m) << " h " << h;
        }
    EXPECT_GT(std::abs(*speedClosedForm(Method::Nlerp, p, q, 0.3) - *speedClosedForm(Method::Slerp, p, q, 0.3)), 0.1);
    // Euler LERP and form 5 have none (their speed is measured).
    EXPECT_FALSE(speedClosedForm(Method::EulerLerp, p, q, 0.3).has_value());
    EXPECT_FALSE(speedClosedForm(Method::Form5, p, q, 0.3).has_value());
}

TEST(Curvature, SlerpAndNlerpOnTheGreatCircleAreOneLerpIsZero) {
    // curvatureS3 differences with step 1e-4: c'' ~ Omega^2 is found to ~1e-8 absolute, so
    // Omega >= 0.05 keeps the relative error <= ~1e-5 against the 1e-3.
    double worst = 0;
    for (const auto& [p, q] : spreadPairs(300, 0.05, 24))
        for (double h : hGrid<double>(11)) {
            worst = std::max(worst, std::abs(*curvatureS3(Method::Slerp, p, q, h) - 1));
            EXPECT_NEAR(*curvatureS3(Method::Nlerp, p, q, h), 1.0, 1e-3); // same path, other speed
            EXPECT_LT(*curvatureS3(Method::Lerp, p, q, h), 1e-3);         // a straight chord
        }
    std::printf("SLERP curvature: max |kappa - 1| %.3g\n", worst);
    EXPECT_LE(worst, 1e-3);
}

TEST(RawLerp, MidpointNormIsCosHalfOmega) {
    for (const auto& [p, q] : spreadPairs(500, 0.0, 25)) {
        const double omega = quatAngle(p, q);
        const Quatd mid = interpolate(Method::Lerp, p, q, 0.5);
        EXPECT_NEAR(norm4(mid), std::cos(omega / 2), 1e-15);
        // and the sampled curve reports it unnormalised
        EXPECT_NEAR(norm4(sampleMethod(Method::Lerp, p, q, 2)[1].q), std::cos(omega / 2), 1e-15);
    }
}

TEST(Sampling, SamplesSpanHAndTraceStartsAtP) {
    const Quatd p = fromAxisAngleDeg({0, 0, 1}, 30), q = fromAxisAngleDeg({0, 0, 1}, 120);
    const auto s = sampleMethod(Method::Slerp, p, q, 9);
    ASSERT_EQ(s.size(), 10u);
    EXPECT_EQ(s.front().h, 0.0);
    EXPECT_EQ(s.back().h, 1.0);
    for (size_t i = 0; i < s.size(); ++i)
        EXPECT_NEAR(s[i].angleFromP, M_PI / 2 * s[i].h, 1e-14) << i; // 90 deg in all
    EXPECT_EQ(sampleMethod(Method::Slerp, p, q, 0).size(), 2u);       // steps clamped to >= 1
    const auto ext = sampleMethod(Method::Slerp, p, q, 4, {}, -0.5, 1.5);
    EXPECT_EQ(ext.front().h, -0.5);
    EXPECT_EQ(ext.back().h, 1.5);
    const auto trace = traceAxis(s, {2, 0, 0}); // normalised body axis
    ASSERT_EQ(trace.size(), s.size());
    EXPECT_NEAR(trace.front().x, std::cos(M_PI / 6), 1e-15);
    EXPECT_NEAR(trace.front().y, std::sin(M_PI / 6), 1e-15);
    EXPECT_NEAR(trace.back().x, std::cos(2 * M_PI / 3), 1e-15);
    for (const Vec3d& v : trace) EXPECT_NEAR(glm::length(v), 1.0, 1e-15);
}

// Form 5, p^(1-h) q^h: the lecture lists it among SLERP's equal forms. It is equal only when p
// and q commute, and even then only when their principal logs do not straddle the branch cut.
TEST(Form5, AgreesWhenPAndQShareAnAxis) {
    const Quatd p = fromAxisAngleDeg({1, 2, 3}, 60), q = fromAxisAngleDeg({1, 2, 3}, 150);
    for (double h : hGrid<double>(21))
        EXPECT_LE(quatAngle(interpolate(Method::Form5, p, q, h), slerpReference(p, q, h)), 1e-14);
    const EquivalenceReport r = equivalenceReport(p, q);
    EXPECT_TRUE(r.pqCommute);
    EXPECT_LT(r.commutatorNorm, 1e-15);
    for (double f : r.formResidual) EXPECT_LT(f, kEquivalenceTolerance);
    EXPECT_LT(r.sinFormulaResidual, kEquivalenceTolerance);
    EXPECT_LT(r.symmetryResidual, kEquivalenceTolerance);
    EXPECT_EQ(r.steps, 100);
}

TEST(Form5, DepartsWhenAxesDiffer) {
    const Quatd p = fromAxisAngleDeg({1, 0, 0}, 90), q = fromAxisAngleDeg({0, 1, 0}, 90);
    // Midpoints by hand: form 5 gives (cos^2 a, sin a cos a, sin a cos a, sin^2 a) with a = 22.5
    // deg; SLERP gives (p + q) / |p + q| = (2, 1, 1, 0) / sqrt(6). Their S^3 angle is
    // acos(cos^2 a sqrt(2/3) + sin 2a / sqrt 6) = 0.169918 rad (0.34 rad of rotation).
    const double a = M_PI / 8;
    const double truth = std::acos(std::cos(a) * std::cos(a) * std::sqrt(2.0 / 3.0) +
                                   std::sin(2 * a) / std::sqrt(6.0));
    const double mid = quatAngle(interpolate(Method::Form5, p, q, 0.5), slerpReference(p, q, 0.5));
    EXPECT_NEAR(mid, truth, 1e-12);
    EXPECT_GT(mid, 0.1);
    // The midpoint itself: q^(1/2) p^(1/2) has the same angle to SLERP's (its z is -sin^2 a, and
    // SLERP's z is 0), so only the components tell the order of the product.
    const double c = std::cos(a), sn = std::sin(a);
    EXPECT_LE(maxComponentDiff(interpolate(Method::Form5, p, q, 0.5), Quatd(c * c, sn * c, sn * c, sn * sn)), 1e-15);
    const EquivalenceReport r = equivalenceReport(p, q);
    EXPECT_FALSE(r.pqCommute);
    EXPECT_NEAR(r.commutatorNorm, 1.0, 1e-15); // |pq - qp| = 2 |sin45 x  sin45 y| = 1
    EXPECT_GE(r.formResidual[4], mid);
    EXPECT_GT(r.formResidual[4], 0.1);
    for (int f = 0; f < 4; ++f) EXPECT_LT(r.formResidual[size_t(f)], kEquivalenceTolerance) << f;
    EXPECT_LT(r.sinFormulaResidual, kEquivalenceTolerance);
    EXPECT_LT(r.symmetryResidual, kEquivalenceTolerance);
}

TEST(Form5, DepartsForCommutingKeysAcrossTheLogBranchCut) {
    // Same axis, quaternion angles 150 and 190 deg (dot = cos 40 deg > 0, no flip): log q is
    // taken as 170 deg about -x, so form 5 runs 150 -> -170 deg instead of 150 -> 190 deg.
    const auto about = [](double deg) {
        return Quatd(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180), 0, 0);
    };
    const Quatd p = about(150), q = about(190);
    const EquivalenceReport r = equivalenceReport(p, q);
    EXPECT_TRUE(r.pqCommute);
    EXPECT_NEAR(r.formResidual[4], M_PI, 1e-9);
    // A different rotation, not just the other sign: at h = 1/4 they are half a turn apart.
    EXPECT_NEAR(rotationAngleBetween(interpolate(Method::Form5, p, q, 0.25), slerpReference(p, q, 0.25)),
                M_PI, 1e-9);
    for (int f = 0; f < 4; ++f) EXPECT_LT(r.formResidual[size_t(f)], kEquivalenceTolerance) << f;
}

// form5Condition is the exact condition: over random families of each case its verdict says
// "agrees" exactly when the measured residual (against the long-double great circle) is below
// the tolerance, and names the right cause when it is not.
void expectVerdictMatchesResidual(const Quatd& p, const Quatd& q, Path path, const std::string& what) {
    const EquivalenceReport r = equivalenceReport(p, q, 40, path);
    const bool agrees = r.formResidual[4] < kEquivalenceTolerance;
    EXPECT_EQ(r.form5.agrees(), agrees) << what << ": residual " << r.formResidual[4] << ", verdict "
                                        << form5VerdictText(r.form5.verdict) << ", |log p - log q'| "
                                        << r.form5.logDistance;
    if (!agrees) {
        EXPECT_GT(r.formResidual[4], 1e-3) << what << ": departures are never marginal";
    }
}

TEST(Form5Condition, RandomAxesDiffer) {
    std::mt19937_64 rng = makeRng(501);
    for (int i = 0; i < 300; ++i) {
        const Quatd p = randomUnitQuat<double>(rng), q = randomUnitQuat<double>(rng);
        for (Path path : {Path::Shortest, Path::AsGiven}) {
            const Form5Condition c = form5Condition(p, q, path);
            EXPECT_EQ(c.verdict, Form5Verdict::AxesDiffer) << i;
            expectVerdictMatchesResidual(p, q, path, "random " + std::to_string(i));
        }
    }
}

TEST(Form5Condition, OneAxisAgreesUnlessTheAnglesAddPastPi) {
    std::mt19937_64 rng = makeRng(502);
    std::uniform_real_distribution<double> angle(0.0, 360.0);
    int branch = 0, agree = 0;
    for (int i = 0; i < 400; ++i) {
        const Vec3d u = randomUnitVec<double>(rng);
        const double a = angle(rng), b = angle(rng);
        // q about u or about -u: both commute with p.
        const Quatd p = fromAxisAngleDeg(u, a), q = fromAxisAngleDeg(i % 2 ? u : -u, b);
        for (Path path : {Path::Shortest, Path::AsGiven}) {
            const Form5Condition c = form5Condition(p, q, path);
            EXPECT_TRUE(c.verdict == Form5Verdict::Agrees || c.verdict == Form5Verdict::PrincipalBranch)
                << form5VerdictText(c.verdict);
            // The rule by hand: signed half-angles along u after the path choice.
            const Quatd qa = alignForPath(p, q, path);
            auto signedHalf = [&](const Quatd& r) {
                const double s = glm::dot(Vec3d(r.x, r.y, r.z), u);
                return std::atan2(std::abs(s), r.w) * (s < 0 ? -1.0 : 1.0);
            };
            const bool byHand = std::abs(signedHalf(p) - signedHalf(qa)) <= M_PI;
            EXPECT_EQ(c.agrees(), byHand) << a << " " << b;
            (c.agrees() ? agree : branch) += 1;
            expectVerdictMatchesResidual(p, q, path, "axis " + std::to_string(i));
        }
    }
    EXPECT_GT(branch, 50);
    EXPECT_GT(agree, 50);
}

TEST(Form5Condition, MinusOneHasNoAxis) {
    std::mt19937_64 rng = makeRng(503);
    std::uniform_real_distribution<double> angle(190.0, 350.0); // p.1 < 0: the short arc flips q
    for (int i = 0; i < 200; ++i) {
        const Vec3d u = randomUnitVec<double>(rng);
        const Quatd p = fromAxisAngleDeg(u, angle(rng)), id(1, 0, 0, 0);
        const Form5Condition c = form5Condition(p, id, Path::Shortest);
        EXPECT_EQ(c.verdict, Form5Verdict::LogOfMinusOne) << i;
        expectVerdictMatchesResidual(p, id, Path::Shortest, "identity " + std::to_string(i));
        // As given, q = 1 has log 0: form 5 is SLERP.
        EXPECT_TRUE(form5Condition(p, id, Path::AsGiven).agrees());
        expectVerdictMatchesResidual(p, id, Path::AsGiven, "identity as given " + std::to_string(i));
    }
}

// The two cases, by the numbers.
TEST(Form5Condition, TheLecturesCommutingCounterexamples) {
    const Quatd p288 = fromAxisAngleDeg({0, 0, 1}, 288), q72 = fromAxisAngleDeg({0, 0, 1}, 72);
    const EquivalenceReport a = equivalenceReport(p288, q72);
    EXPECT_TRUE(a.pqCommute);
    EXPECT_EQ(a.form5.verdict, Form5Verdict::PrincipalBranch);
    EXPECT_NEAR(a.formResidual[4], M_PI, 1e-6);
    EXPECT_NEAR(a.form5.logDistance, 288.0 * M_PI / 180.0, 1e-12); // 144 deg + 144 deg

    const Quatd p270 = fromAxisAngleDeg({0, 0, 1}, 270), id(1, 0, 0, 0);
    const EquivalenceReport b = equivalenceReport(p270, id);
    EXPECT_EQ(b.form5.verdict, Form5Verdict::LogOfMinusOne);
    const Quatd mid = interpolate(Method::Form5, p270, id, 0.5);
    EXPECT_NEAR(mid.w, 0.0, 1e-12);
    EXPECT_NEAR(mid.x, 0.383, 1e-3);
    EXPECT_NEAR(mid.y, 0.924, 1e-3);
    EXPECT_NEAR(mid.z, 0.0, 1e-12);
}

// What flags form 5 when its speed is constant: its distance from SLERP's path and its
// curvature (x90 / y90: sqrt 2 at h = 1/2, SLERP's 1). And the sin formula is unit already.
TEST(Form5Condition, CurvatureAndSinFormulaNorm) {
    const EquivalenceReport r = equivalenceReport(fromAxisAngleDeg({1, 0, 0}, 90), fromAxisAngleDeg({0, 1, 0}, 90));
    EXPECT_NEAR(*r.form5CurvatureMid, std::sqrt(2.0), 1e-4);
    EXPECT_GT(r.formResidual[4], 0.1);
    EXPECT_LT(r.sinFormulaNormError, 1e-15);
    for (const auto& pr : spreadPairs(200, 1e-3, 504))
        EXPECT_LT(equivalenceReport(pr.p, pr.q, 20).sinFormulaNormError, 1e-14);
}

} // namespace
} // namespace slerpviz::test
