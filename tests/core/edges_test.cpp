// True at the edges (issue 25): every drawn quaternion path continuous, every curvature by its
// closed form from keys 1e-6 deg apart to 180 deg, and the sweep over random, near, antipodal and
// commuting pairs and extrapolated h that checks them together.
#include "test_support.hpp"

#include "core/measures.hpp"
#include "scene/readout_numbers.hpp"
#include "scene/scene.hpp"

#include <functional>

namespace slerpviz::test {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

SceneState twoKeyScene(const Quatd& p, const Quatd& q, Method m, Path path, bool extrapolate = false) {
    SceneState s;
    s.sequence.keys = {{0.0, p}, {1.0, q}};
    s.methods = {m};
    s.path = path;
    s.extrapolate = extrapolate;
    return s;
}

// The path of m as drawn at n + 1 equal steps of the scene's h range.
DrawnPath drawnOver(const SceneState& s, Method m, int n) {
    double h0 = 0, h1 = 1;
    hRange(s, h0, h1);
    std::vector<double> hs;
    for (int i = 0; i <= n; ++i) hs.push_back(h0 + (h1 - h0) * i / n);
    return drawnPath(PreparedOrientation(s, m), hs);
}

// The largest step between consecutive drawn samples.
double largestStep(const SceneState& s, Method m, int n) {
    const DrawnPath d = drawnOver(s, m, n);
    double worst = 0;
    for (size_t i = 1; i < d.xs.size(); ++i) worst = std::max(worst, diffNorm(d.xs[i], d.xs[i - 1]));
    return worst;
}

// Whether each drawn step is the smaller of |a - b| and |a + b| (one rotation, two signs).
bool takesTheNearerSign(const SceneState& s, Method m, int n) {
    const DrawnPath d = drawnOver(s, m, n);
    for (size_t i = 1; i < d.xs.size(); ++i)
        if (diffNorm(d.xs[i], d.xs[i - 1]) > diffNorm(d.xs[i], -d.xs[i - 1]) + 1e-15) return false;
    return true;
}

// The issue's pair: Euler LERP's dot with p crosses 0 mid-path, where the sign chosen against p
// jumped from +0.95 to -0.95 in a component.
TEST(DrawnPath, EulerLerpOfTheIssuesPairIsContinuous) {
    const Quatd p = *safeNormalize(Quatd(0.340739, 0.743957, 0.124132, -0.561263));
    const Quatd q = *safeNormalize(Quatd(-0.375292, 0.626626, 0.079456, -0.678368));
    const SceneState s = twoKeyScene(p, q, Method::EulerLerp, Path::Shortest);
    // The method itself is continuous now, not only the drawing.
    double worst = 0;
    Quatd prev = interpolate(Method::EulerLerp, p, q, 0.0);
    EXPECT_LT(diffNorm(prev, p), 1e-12);
    for (int i = 1; i <= 1000; ++i) {
        const Quatd x = interpolate(Method::EulerLerp, p, q, i / 1000.0);
        worst = std::max(worst, diffNorm(x, prev));
        prev = x;
    }
    EXPECT_LT(worst, 0.02);
    EXPECT_LT(largestStep(s, Method::EulerLerp, 1000), 0.02);
}

// Every method, both path options, over fixed-seed random pairs; 1000 steps of h. The bound:
// with Omega <= 150 deg (as given) the fastest method, NLERP near h = 1/2, turns the quaternion at
// sin Omega / ((1 + cos Omega) / 2) <= 7.5 per unit h (Euler LERP at most 3 pi / 2, form 5 2 pi):
// 0.015 a step over the extrapolated range (2 units of h); a sign jump is a step of ~1 or more.
TEST(DrawnPath, EveryMethodsPathIsContinuousOverRandomPairs) {
    int pairs = 0;
    double worst = 0;
    for (const auto& [p, q] : randomPairs<double>(300, 2501)) {
        if (dot4(p, q) < std::cos(150 * kDegToRad)) continue; // Omega in [0, 150] deg as given
        ++pairs;
        for (Path path : {Path::Shortest, Path::AsGiven})
            for (Method m : kMethods)
                for (bool ex : {false, true}) {
                    const double step = largestStep(twoKeyScene(p, q, m, path, ex), m, 1000);
                    worst = std::max(worst, step);
                    EXPECT_LT(step, 0.02) << methodName(m) << " " << formatQuat(p) << " " << formatQuat(q);
                }
    }
    std::printf("two keys: %d pairs, largest step %.4f\n", pairs, worst);
    EXPECT_GT(pairs, 100);
}

// Sequences: keys not sign-aligned, each segment's short-arc flip hands over -k at the key where
// the next segment starts at +k; piecewise by every method and SQUAD, 200 steps a segment. Keys
// 0.6 rad apart on S^3: a step of at most ~0.6 / 200 (Euler LERP's detour a few times that).
// SQUAD through keys not aligned turns the other way round where its outer slerp flips (the
// lesson squad_sign_align_off shows it): a jump of the rotation itself, which no sign can mend;
// there each drawn step must be the nearer of the two signs.
TEST(DrawnPath, SequencesArePathsWithoutJumpsAtTheKeys) {
    auto rng = makeRng(2502);
    for (int trial = 0; trial < 20; ++trial) {
        SceneState s;
        s.sequence.keys.clear();
        Quatd k{1, 0, 0, 0};
        for (int i = 0; i < 6; ++i) {
            s.sequence.keys.push_back({double(i), (i % 2 ? -1.0 : 1.0) * k});
            k = perturb(rng, k, 0.6); // 0.6 rad of S^3 a key
        }
        for (bool align : {false, true})
            for (SequenceMethod kind : {SequenceMethod::Piecewise, SequenceMethod::Squad})
                for (Method m : kMethods) {
                    if (kind == SequenceMethod::Squad && m != Method::Slerp) continue;
                    s.signAlign = align;
                    s.sequenceKind = kind;
                    s.methods = {m};
                    if (kind == SequenceMethod::Squad && !align)
                        EXPECT_TRUE(takesTheNearerSign(s, m, 1000));
                    else
                        EXPECT_LT(largestStep(s, m, 1000), 0.05) << methodName(m) << " align " << align;
                }
    }
}

// A tick or dot at h takes the sign of the drawn sample nearest it: on the path.
TEST(DrawnPath, APointGoesOnTheDrawnPath) {
    SceneState s;
    s.sequence.keys = {{0, fromAxisAngleDeg({0, 0, 1}, 10)}, {1, -fromAxisAngleDeg({0, 0, 1}, 40)},
                       {2, fromAxisAngleDeg({0, 0, 1}, 80)}};
    s.signAlign = false;
    const PreparedOrientation at(s, Method::Slerp);
    const DrawnPath d = drawnPath(at, {0, 0.5, 1, 1.5, 2});
    for (double h : {0.1, 1.4, 1.9, 2.0}) {
        const Quatd x = d.onPath(h, at.at(h));
        EXPECT_LT(diffNorm(x, d.xs[size_t(std::lround(h * 2))]), 0.5) << h;
    }
}

// --- Curvature --------------------------------------------------------------------------------

// kappa of a long double curve by central differences with step d: the reference. d is chosen by
// the caller in proportion to 1 / |c'| (a step of 1e-4 rad along the curve), so that it holds for
// keys however near: truncation ~ (kappa 1e-4)^2 relative (< 1e-6 for kappa < 10), rounding
// ~ 1e-19 / (1e-4)^2 = 1e-11.
double curvatureLd(const std::function<QuatLd(long double)>& c, long double h, long double d) {
    const QuatLd a = c(h - d), b = c(h), e = c(h + d);
    const QuatLd v = (e - a) * (1.0L / (2 * d));
    const QuatLd acc = (e - 2.0L * b + a) * (1.0L / (d * d));
    const long double vv = dot4(v, v), aa = dot4(acc, acc), va = dot4(v, acc);
    return double(std::sqrt(std::max(0.0L, vv * aa - va * va)) / std::pow(vv, 1.5L));
}

QuatLd axisLd(int axis, long double angle) {
    QuatLd r(std::cos(angle / 2), 0, 0, 0);
    (axis == 0 ? r.x : axis == 1 ? r.y : r.z) = std::sin(angle / 2);
    return r;
}

// Form 5 in long double, its own composition: exp((1-h) log p) exp(h log q').
QuatLd form5Ld(const Quatd& p, const Quatd& qa, long double h) {
    const QuatLd a = quatLog(quatCast<long double>(p)), b = quatLog(quatCast<long double>(qa));
    return quatExp(a * (1.0L - h)) * quatExp(b * h);
}

std::vector<Pair<double>> edgePairs(std::uint64_t salt) {
    std::vector<Pair<double>> out = randomPairs<double>(60, salt);
    for (double deg : {1e-6, 1e-4, 0.01, 1.0, 90.0, 179.0, 179.999999})
        for (const auto& pr : closePairs<double>(8, deg * kDegToRad, deg * kDegToRad, false, salt + 1))
            out.push_back(pr);
    return out;
}

TEST(Curvature, GreatCirclesAreOneTheChordZeroFromAMillionthOfADegreeTo180) {
    for (const auto& [p, q0] : edgePairs(2510))
        for (const Quatd& q : {q0, -q0})
            for (Path path : {Path::Shortest, Path::AsGiven})
                for (double h : {-0.5, 0.0, 0.3, 0.5, 1.0, 1.5}) {
                    const InterpOptions opt{path, EulerOrder::XYZ};
                    for (Method m : {Method::Slerp, Method::Form1, Method::Form2, Method::Form3,
                                     Method::Form4, Method::Nlerp, Method::NlerpRetimed}) {
                        const auto k = curvatureS3(m, p, q, h, opt);
                        ASSERT_TRUE(k.has_value()) << methodName(m);
                        EXPECT_EQ(*k, 1.0) << methodName(m);
                    }
                    const auto k = curvatureS3(Method::Lerp, p, q, h, opt);
                    ASSERT_TRUE(k.has_value());
                    EXPECT_EQ(*k, 0.0);
                }
}

// Keys 4e-7 rad apart read 138070 for SLERP by differences of step 1e-4 (the issue): the closed
// form reads 1.
TEST(Curvature, TheIssuesNearKeysReadOne) {
    const Quatd p = fromAxisAngleDeg({1, 2, 3}, 40);
    const Quatd q = p * fromAxisAngleRad({0, 1, 0}, 8e-7); // S^3 angle 4e-7
    EXPECT_EQ(*curvatureS3(Method::Slerp, p, q, 0.5), 1.0);
    // Form 5 of two keys on one axis: on their great circle, 1 however near.
    const Quatd a = fromAxisAngleDeg({0, 0, 1}, 30), b = fromAxisAngleDeg({0, 0, 1}, 30 + 2e-6);
    EXPECT_NEAR(*curvatureS3(Method::Form5, a, b, 0.5), 1.0, 1e-12);
}

TEST(Curvature, ACurveAtRestHasNone) {
    const Quatd p = fromAxisAngleDeg({1, 2, 3}, 40);
    for (Method m : kMethods) {
        EXPECT_FALSE(curvatureS3(m, p, p, 0.4).has_value()) << methodName(m);
        EXPECT_FALSE(curvatureS3(m, p, -p, 0.4).has_value()) << methodName(m); // short arc: q' = p
    }
    // q = -p as given: SLERP and forms 1-4 take a great circle through p and -p; NLERP stays at
    // +-p; raw LERP runs the chord through 0.
    const InterpOptions given{Path::AsGiven, EulerOrder::XYZ};
    EXPECT_EQ(*curvatureS3(Method::Slerp, p, -p, 0.4, given), 1.0);
    EXPECT_EQ(*curvatureS3(Method::Form2, p, -p, 0.4, given), 1.0);
    EXPECT_FALSE(curvatureS3(Method::Nlerp, p, -p, 0.4, given).has_value());
    EXPECT_EQ(*curvatureS3(Method::Lerp, p, -p, 0.4, given), 0.0);
    EXPECT_FALSE(curvatureS3(Method::EulerLerp, p, -p, 0.4, given).has_value()); // same angles
}

// Form 5's closed form in long double, written the other way: |A x B| / |B - A|^2.
double form5CurvatureLd(const Quatd& p, const Quatd& qa) {
    const QuatLd a = quatLog(quatCast<long double>(p)), b = quatLog(quatCast<long double>(qa));
    const long double cx = a.y * b.z - a.z * b.y, cy = a.z * b.x - a.x * b.z, cz = a.x * b.y - a.y * b.x;
    const long double dd = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z);
    return double(std::sqrt(1.0L + 4.0L * (cx * cx + cy * cy + cz * cz) / (dd * dd)));
}

// Form 5's closed form against differences of its long double curve (a step of 1e-4 / kappa rad
// along it: truncation ~1e-8, rounding ~1e-19 kappa / 1e-8 < 1e-9 for kappa < 100) and against
// the long double closed form (everywhere: near keys whose logs are not parallel bend at 1e8).
TEST(Curvature, Form5MatchesALongDoubleReferenceAtEveryAngle) {
    double worst = 0;
    int byDifferences = 0;
    for (const auto& [p, q] : edgePairs(2520))
        for (Path path : {Path::Shortest, Path::AsGiven}) {
            const Quatd qa = alignForPath(p, q, path);
            const double speed = norm4(quatLog(qa) - quatLog(p));
            if (!(speed > 1e-12)) continue;
            const auto k = form5Curvature(p, q, path);
            ASSERT_TRUE(k.has_value());
            const double closed = form5CurvatureLd(p, qa);
            EXPECT_NEAR(*k, closed, 1e-6 * closed) << formatQuat(p) << " " << formatQuat(q);
            worst = std::max(worst, std::abs(*k - closed) / closed);
            if (closed > 100) continue;
            ++byDifferences;
            for (double h : {-0.5, 0.25, 0.5, 1.5}) {
                const double ref = curvatureLd([&](long double t) { return form5Ld(p, qa, t); }, h,
                                               1e-4L / (speed * closed));
                worst = std::max(worst, std::abs(*k - ref) / std::max(1.0, ref));
                EXPECT_NEAR(*k, ref, 1e-6 * std::max(1.0, ref)) << formatQuat(p) << " " << formatQuat(q);
                EXPECT_EQ(*curvatureS3(Method::Form5, p, q, h, {path, EulerOrder::XYZ}), *k);
            }
        }
    std::printf("form 5: worst relative gap to the long double references %.3g (%d pairs by differences)\n",
                worst, byDifferences);
    EXPECT_GT(byDifferences, 60);
    // x90 and y90: sqrt 2 (the lecture's deck step).
    EXPECT_NEAR(*form5Curvature(fromAxisAngleDeg({1, 0, 0}, 90), fromAxisAngleDeg({0, 1, 0}, 90)),
                std::sqrt(2.0), 1e-14);
}

// Euler LERP's analytic derivatives against differences of an independent long double Euler
// LERP (its own axis quaternions, the same angles), every order.
TEST(Curvature, EulerLerpMatchesALongDoubleReferenceAtEveryAngle) {
    double worst = 0;
    for (EulerOrder order : kEulerOrders)
        for (const auto& [p, q] : edgePairs(2530)) {
            const InterpOptions opt{Path::Shortest, order};
            const Vec3d ep = toEuler(p, order);
            Vec3d d = toEuler(q, order) - ep;
            for (int i = 0; i < 3; ++i) d[i] = std::remainder(d[i], 2.0 * M_PI);
            const double speed = glm::length(d) / 2;
            if (!(speed > 1e-12)) continue;
            const char* letters = eulerOrderName(order);
            auto curve = [&](long double t) {
                QuatLd r(1, 0, 0, 0);
                for (int k = 0; k < 3; ++k)
                    r = r * axisLd(letters[k] - 'X', (long double)ep[k] + t * (long double)d[k]);
                return r;
            };
            for (double h : {-0.5, 0.25, 0.5, 1.5}) {
                const auto k = curvatureS3(Method::EulerLerp, p, q, h, opt);
                ASSERT_TRUE(k.has_value());
                const double ref = curvatureLd(curve, h, 1e-4L / speed);
                worst = std::max(worst, std::abs(*k - ref) / std::max(1.0, ref));
                EXPECT_NEAR(*k, ref, 1e-6 * std::max(1.0, ref)) << eulerOrderName(order) << formatQuat(p) << formatQuat(q);
            }
        }
    std::printf("Euler LERP: worst relative gap to the long double reference %.3g\n", worst);
}


// --- q = -p as given ---------------------------------------------------------------------------

// Every great circle through p and -p is a SLERP path: the program takes the one through p i,
// the weights are those of p and r (not the Omega -> 0 limits 1-h, h), and each form runs on a
// circle of its own at SLERP's speed: valid, never "departs" (forms 2 and 4 did, by pi, and
// p = (1/2, 1/2, 1/2, 1/2) had "form 5 is SLERP" beside "form 5 departs").
TEST(Antipodal, TheProgramsCircleAndEachFormsOwn) {
    std::vector<Quatd> ps{Quatd(0.5, 0.5, 0.5, 0.5)};
    for (const auto& pr : randomPairs<double>(40, 2540)) ps.push_back(pr.p);
    for (const Quatd& p : ps) {
        SceneState s = twoKeyScene(p, -p, Method::Slerp, Path::AsGiven);
        s.h = 0.3;
        const ReadoutNumbers n = readoutNumbers(s);
        ASSERT_TRUE(n.twoKey->antipodal);
        const Quatd r = n.twoKey->circleThrough;
        EXPECT_NEAR(dot4(r, p), 0.0, 1e-15);
        EXPECT_LT(diffNorm(n.twoKey->weightP * p + n.twoKey->weightQ * r, slerpSin(p, -p, 0.3)), 1e-15);
        // Which circle a form takes is the rounding's: p^-1 q = -1 + ~1e-17 i..., whose log's axis
        // is that noise's direction. Each is a valid SLERP circle, through a point orthogonal to p.
        for (int f = 0; f < 5; ++f) {
            const AntipodalForm& a = n.antipodalForms[size_t(f)];
            EXPECT_TRUE(a.valid()) << "form " << f + 1 << " " << a.residual;
            EXPECT_NEAR(dot4(a.through, p), 0.0, 1e-9);
        }
        EXPECT_TRUE(n.equivalence->form5.agrees());
    }
}

// --- The sweep ---------------------------------------------------------------------------------

// Random pairs, near ones (1e-6 deg), antipodal ones (as given), commuting ones (one axis), at h
// in [-0.5, 1.5]: every drawn path continuous, every kappa its closed form (1, 0, form 5's, Euler
// LERP's against long double differences where it is not too bent to resolve), and no form on a
// valid SLERP circle called "departs".
TEST(EdgesSweep, RandomNearAntipodalAndCommutingPairs) {
    auto rng = makeRng(2550);
    std::vector<std::pair<Quatd, Quatd>> pairs;
    for (const auto& pr : randomPairs<double>(40, 2551)) pairs.push_back({pr.p, pr.q});
    for (const auto& pr : closePairs<double>(20, 1e-6 * kDegToRad, 1e-6 * kDegToRad, false, 2552)) pairs.push_back({pr.p, pr.q});
    for (const auto& pr : randomPairs<double>(20, 2553)) pairs.push_back({pr.p, -pr.p});
    for (int i = 0; i < 20; ++i) {
        const Vec3d u = randomUnitVec<double>(rng);
        std::uniform_real_distribution<double> deg(0.0, 360.0);
        pairs.push_back({fromAxisAngleDeg(u, deg(rng)), fromAxisAngleDeg(u, deg(rng))});
    }
    int kappas = 0;
    for (const auto& [p, q] : pairs)
        for (Path path : {Path::Shortest, Path::AsGiven}) {
            const InterpOptions opt{path, EulerOrder::XYZ};
            const Quatd qa = alignForPath(p, q, path);
            const bool rest = quatAngle(p, qa) < kRestAngle;
            const bool antipodal = quatAngle(p, qa) > M_PI - 1e-12;
            for (Method m : kMethods) {
                const SceneState s = twoKeyScene(p, q, m, path, true);
                // Near keys move ~1e-8 a step; others as in EveryMethodsPathIsContinuous (NLERP
                // through 0 at q = -p jumps from p to -p: one rotation, left as it is).
                if (!(antipodal && (m == Method::Nlerp || m == Method::NlerpRetimed))) {
                    EXPECT_LT(largestStep(s, m, 2000), 0.02) << methodName(m) << formatQuat(p) << formatQuat(q);
                }
                for (double h : {-0.5, 0.0, 0.37, 1.0, 1.5}) {
                    const auto k = curvatureS3(m, p, q, h, opt);
                    if (rest) {
                        EXPECT_FALSE(k.has_value()) << methodName(m);
                        continue;
                    }
                    if (m == Method::EulerLerp || (antipodal && (m == Method::Nlerp || m == Method::NlerpRetimed)))
                        continue; // Euler LERP: its own test; NLERP at rest at +-p
                    ASSERT_TRUE(k.has_value()) << methodName(m);
                    ++kappas;
                    const double want = m == Method::Lerp ? 0.0 : m == Method::Form5 ? form5CurvatureLd(p, qa) : 1.0;
                    EXPECT_NEAR(*k, want, 1e-6 * std::max(1.0, want)) << methodName(m) << formatQuat(p) << formatQuat(q);
                }
            }
            if (antipodal) {
                SceneState s = twoKeyScene(p, q, Method::Slerp, path);
                const ReadoutNumbers n = readoutNumbers(s);
                for (const AntipodalForm& a : n.antipodalForms) EXPECT_TRUE(a.valid());
            }
        }
    EXPECT_GT(kappas, 2000);
}

} // namespace
} // namespace slerpviz::test
