// The presets and lessons promise what they show. Every number in a preset's name and hint is
// read from the text and compared with what the core computes for that preset (so a changed
// preset or a changed hint fails here), numbers that are part of a formula are named as such;
// the first method's traced tip moves; and each camera faces the midpoint of that trace. GL-free.
#include "core/measures.hpp"
#include "core/quat_functions.hpp"
#include "scene/deck.hpp"
#include "scene/presets.hpp"
#include "scene/scene_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace slerpviz::test {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

double angleDeg(const Vec3d& a, const Vec3d& b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) *
           kRadToDeg;
}

// The unit eye direction of an orbit camera: yaw about +z, pitch above the xy plane. Written
// here from the definition in scene.hpp, not taken from render/camera.hpp, so that the two are
// checked against each other.
Vec3d eyeDirection(const CameraState& c) {
    const double yaw = c.yawDeg / kRadToDeg, pitch = c.pitchDeg / kRadToDeg;
    return {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
}

Vec3d tipAt(const SceneState& s, Method m, double h) {
    return rotateVector(orientationAt(s, m, h), s.traceAxis);
}

// 0.5: the midpoint lies within 60 deg of the eye direction, well on the near side. The renderer
// fades ticks as behind the sphere below 1/distance (the horizon seen from the eye: 0.17 at 6).
constexpr double kMinFacing = 0.5;

void expectCameraFacesFirstTrace(const SceneState& s) {
    double lo = 0.0, hi = 1.0;
    hRange(s, lo, hi);
    const Vec3d mid = tipAt(s, s.methods.front(), 0.5 * (lo + hi));
    EXPECT_GT(glm::dot(mid, eyeDirection(s.camera)), kMinFacing)
        << "camera yaw " << s.camera.yawDeg << " pitch " << s.camera.pitchDeg;
    EXPECT_GE(s.camera.pitchDeg, -89.0);
    EXPECT_LE(s.camera.pitchDeg, 89.0);
}

// Tip motion between the ends of h; 20 deg is a few tick spacings at the default 20 ticks on a
// unit sphere drawn ~300 px across: clearly an arc, not a dot.
double tipTravelDeg(const SceneState& s) {
    double lo = 0.0, hi = 1.0;
    hRange(s, lo, hi);
    return angleDeg(tipAt(s, s.methods.front(), lo), tipAt(s, s.methods.front(), hi));
}

// NLERP's fastest/slowest ratio (raw LERP has its direction, so the same), sampled as the
// readouts do: 64 steps include h = 0 and h = 1/2, where the extremes of the closed form lie.
double speedRatio(const SceneState& s, Method m) {
    const std::vector<Sample> smp = sampleMethod(m, s.p(), s.q(), 64, s.interpOptions());
    double lo = 1e300, hi = 0.0;
    for (const Sample& x : smp)
        lo = std::min(lo, x.omega), hi = std::max(hi, x.omega);
    return hi / lo;
}

double minNorm(const SceneState& s, Method m) {
    double n = 1e300;
    for (const Sample& x : sampleMethod(m, s.p(), s.q(), 64, s.interpOptions()))
        n = std::min(n, norm4(x.q));
    return n;
}

// How far method m's tip leaves the first method's trace: max over h of the angle to the nearest
// point of that trace (4000 steps: under 0.03 deg apart on these arcs, far below the 0.05 deg a
// hint's one decimal claims).
double tipStrayDeg(const SceneState& s, Method m) {
    std::vector<Vec3d> ref;
    for (int i = 0; i <= 4000; ++i)
        ref.push_back(tipAt(s, s.methods.front(), i / 4000.0));
    double worst = 0.0;
    for (int i = 0; i <= 200; ++i) {
        const Vec3d t = tipAt(s, m, i / 200.0);
        double best = -1.0;
        for (const Vec3d& r : ref)
            best = std::max(best, glm::dot(t, r));
        worst = std::max(worst, std::acos(std::clamp(best, -1.0, 1.0)) * kRadToDeg);
    }
    return worst;
}

// Max over h of the rotation angle between method m and the first method, degrees.
double maxGapDeg(const SceneState& s, Method m) {
    double g = 0.0;
    for (int i = 0; i <= 100; ++i)
        g = std::max(g, rotationAngleBetween(orientationAt(s, m, i / 100.0),
                                             orientationAt(s, s.methods.front(), i / 100.0)));
    return g * kRadToDeg;
}

// A number the text states right after `label`, and the computed value it must equal. Written
// with decimals it claims its rounding (1.84: within 0.005); without, it claims exactly.
struct Claim {
    std::string label;
    double computed;
};

// Parts of a text whose digits are formula, not a claim about this preset (p^-1, theta/2).
const std::vector<std::string> kFormulaParts = {"p^-1",   "p^(1-h)", "theta/2",        "1/sqrt 2",
                                                "sqrt 2", "p.q < 0", "within 180 deg", "form 5",
                                                "h = 1/2"};

bool isNumberStart(const std::string& t, size_t i) {
    if (!std::isdigit(static_cast<unsigned char>(t[i]))) return false;
    return i == 0 || !(std::isalnum(static_cast<unsigned char>(t[i - 1])) || t[i - 1] == '.');
}

void expectClaims(int index, const std::vector<Claim>& claims) {
    const std::string text = std::string(presetName(index)) + "\n" + presetHint(index);
    SCOPED_TRACE("preset " + std::to_string(index + 1) + ": " + text);
    std::vector<bool> covered(text.size(), false);
    for (const Claim& c : claims) {
        const size_t at = text.find(c.label);
        ASSERT_NE(at, std::string::npos) << "no '" << c.label << "' in the text";
        const size_t start = at + c.label.size();
        ASSERT_TRUE(start < text.size() && isNumberStart(text, start))
            << "no number after '" << c.label << "'";
        char* end = nullptr;
        const double stated = std::strtod(text.c_str() + start, &end);
        const std::string token = text.substr(start, size_t(end - (text.c_str() + start)));
        const size_t e = token.find_first_of("eE");
        const std::string mantissa = token.substr(0, e);
        const int exp10 = e == std::string::npos ? 0 : std::atoi(token.c_str() + e + 1);
        const size_t point = mantissa.find('.');
        const double tol =
            point == std::string::npos
                ? 1e-9 * std::max(1.0, std::abs(stated))
                : 0.5 * std::pow(10.0, exp10 - int(mantissa.size() - point - 1)) * (1 + 1e-9);
        EXPECT_NEAR(stated, c.computed, tol) << "'" << c.label << token << "'";
        std::fill(covered.begin() + long(start), covered.begin() + long(start + token.size()),
                  true);
    }
    for (const std::string& f : kFormulaParts)
        for (size_t at = text.find(f); at != std::string::npos; at = text.find(f, at + 1))
            std::fill(covered.begin() + long(at), covered.begin() + long(at + f.size()), true);
    for (size_t i = 0; i < text.size(); ++i)
        EXPECT_FALSE(isNumberStart(text, i) && !covered[i])
            << "a number no claim checks, at '" << text.substr(i, 12) << "'";
}

double rotationDeg(const SceneState& s) {
    return rotationAngleBetween(s.p(), s.q()) * kRadToDeg;
}

TEST(Presets, HintNumbersAreTheComputedOnes) {
    {
        const SceneState s = presetScene(0);
        EXPECT_NEAR(speedRatio(s, Method::Slerp), 1.0, 1e-6); // "evenly spaced"
        expectClaims(0, {{"SLERP, ", rotationDeg(s)},
                         {"; at ", rotationDeg(s)},
                         {"fastest/slowest = ", speedRatio(s, Method::Lerp)}});
    }
    {
        const SceneState s = presetScene(1);
        const double omegaDeg = quatAngle(s.p(), s.q()) * kRadToDeg; // 85: half the rotation
        // The raw LERP's norm is cos(Omega/2) at h = 1/2, and Omega <= 90 deg on the short arc.
        EXPECT_NEAR(minNorm(s, Method::Lerp), std::cos(omegaDeg / 2.0 / kRadToDeg), 1e-12);
        expectClaims(1, {{"SLERP, ", rotationDeg(s)},
                         {"At ", rotationDeg(s)},
                         {"fastest/slowest = ", speedRatio(s, Method::Lerp)},
                         {"norm dips to ", minNorm(s, Method::Lerp)},
                         {"(cos ", omegaDeg / 2.0},
                         {"never below ", std::cos(M_PI / 4.0)}});
    }
    {
        const SceneState s = presetScene(2);
        expectClaims(2, {{"keys ", rotationDeg(s)},
                         {"close: at ", rotationDeg(s)},
                         {"within ", maxGapDeg(s, Method::Nlerp)}});
    }
    {
        const SceneState s = presetScene(3);
        EXPECT_LT(dot4(s.p(), s.q()), 0.0);
        EXPECT_EQ(s.path, Path::AsGiven);
        // The turn SLERP makes as given: its constant speed times the unit of h.
        const double turnRad =
            sampleMethod(Method::Slerp, s.p(), s.q(), 4, s.interpOptions())[2].omega;
        expectClaims(3, {{"given: a ", turnRad * kRadToDeg},
                         {"instead of the ", rotationDeg(s)},
                         {"fastest/slowest = ", speedRatio(s, Method::Nlerp)}});
    }
    {
        const SceneState s = presetScene(4);
        EXPECT_NEAR(minNorm(s, Method::Lerp), 1.0 / std::sqrt(2.0), 1e-12);
        EXPECT_LT(glm::length(s.traceAxis - glm::normalize(Vec3d(1, 1, 0))), 1e-15);
        expectClaims(4, {{"p.q = ", dot4(s.p(), s.q())},
                         {"0 (", rotationDeg(s)},
                         {"cos Omega = ", dot4(s.p(), s.q())},
                         {"0: Omega = ", quatAngle(s.p(), s.q()) * kRadToDeg},
                         {"deg, a ", rotationDeg(s)},
                         {"1/sqrt 2 = ", minNorm(s, Method::Lerp)},
                         {"fastest/slowest = ", speedRatio(s, Method::Lerp)},
                         {"(x+y)/sqrt 2, ", angleDeg(s.traceAxis, toAxisAngle(s.q()).axis)}});
    }
    {
        const SceneState s = presetScene(5);
        const EquivalenceReport r = equivalenceReport(s.p(), s.q());
        EXPECT_GT(r.commutatorNorm, 1e-3);
        EXPECT_GT(r.formResidual[4], 1e-3);
        // The lesson's "curvature 1" and what departs from it (the ω graph cannot show form 5
        // here: its speed is constant too).
        expectClaims(5, {{"by up to ", tipStrayDeg(s, Method::Form5)},
                         {"curvature ", *curvatureS3(Method::Form5, s.p(), s.q(), 0.5)},
                         {"(SLERP's: ", *curvatureS3(Method::Slerp, s.p(), s.q(), 0.5)}});
    }
    {
        const SceneState s = presetScene(6);
        const AxisAngle p = toAxisAngle(s.p()), q = toAxisAngle(s.q());
        EXPECT_LT(glm::length(p.axis - Vec3d(0, 0, 1)), 1e-12);
        EXPECT_LT(glm::length(q.axis - Vec3d(0, 0, 1)), 1e-12);
        EXPECT_LE(std::max(p.angleRad, q.angleRad), M_PI); // "angles within 180 deg"
        EXPECT_TRUE(form5Condition(s.p(), s.q()).agrees());
        EXPECT_LT(equivalenceReport(s.p(), s.q()).formResidual[4], kEquivalenceTolerance);
        expectClaims(6, {{"\n", p.angleRad * kRadToDeg}, {" and ", q.angleRad * kRadToDeg}});
    }
    {
        const SceneState s = presetScene(7);
        const Quatd r = glm::conjugate(s.p()) * s.q();
        EXPECT_GE(r.w, 0.0); // the short arc: SLERP takes q as given
        const AxisAngle ra = toAxisAngle(r);
        for (int i = 0; i <= 20; ++i) {
            const double h = i / 20.0;
            // The closed form as the hint writes it, and SLERP = p r^h.
            const Quatd rh(std::cos(h * ra.angleRad / 2), ra.axis.x * std::sin(h * ra.angleRad / 2),
                           ra.axis.y * std::sin(h * ra.angleRad / 2),
                           ra.axis.z * std::sin(h * ra.angleRad / 2));
            EXPECT_LT(diffNorm(rh, powClosedForm(r, h)), 1e-14) << h;
            EXPECT_LT(diffNorm(s.p() * rh, slerpReference(s.p(), s.q(), h)), 1e-14) << h;
        }
        const EquivalenceReport rep = equivalenceReport(s.p(), s.q());
        EXPECT_LT(rep.formResidual[0], kEquivalenceTolerance); // form 1: p (p^-1 q)^h
        EXPECT_LT(rep.formResidual[2], kEquivalenceTolerance); // form 3, also shown
        expectClaims(7, {{"theta = ", ra.angleRad * kRadToDeg}});
    }
    {
        const SceneState s = presetScene(8);
        EXPECT_EQ(s.eulerOrder, EulerOrder::XYZ);
        expectClaims(8, {{"strays up to ", tipStrayDeg(s, Method::EulerLerp)},
                         {"fastest/slowest = ", speedRatio(s, Method::EulerLerp)}});
    }
}

TEST(Presets, FirstTraceMovesVisibly) {
    for (int i = 0; i < kPresetCount; ++i) {
        const double travel = tipTravelDeg(presetScene(i));
        if (i == 2) {
            // "keys 1 deg apart" is about keys close together: its trace is 1 deg long on purpose.
            EXPECT_NEAR(travel, 1.0, 1e-9);
            continue;
        }
        EXPECT_GT(travel, 20.0) << "preset " << i + 1;
    }
}

TEST(Presets, CameraFacesTheFirstTrace) {
    for (int i = 0; i < kPresetCount; ++i) {
        SCOPED_TRACE("preset " + std::to_string(i + 1));
        expectCameraFacesFirstTrace(presetScene(i));
    }
}

TEST(Lessons, CameraFacesTheFirstTraceAndItMoves) {
    const std::filesystem::path dir = std::filesystem::path(SLERPVIZ_SOURCE_DIR) / "assets/lessons";
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    ASSERT_GE(files.size(), 6u) << dir;
    for (const std::filesystem::path& f : files) {
        SCOPED_TRACE(f.filename().string());
        // A lesson deck (lecture.json) is checked scene by scene: each step's, inline or a file.
        std::vector<SceneState> scenes;
        if (const DeckLoad deck = loadDeckFile(f.string()); deck.ok) {
            for (const DeckStep& step : deck.deck.steps) scenes.push_back(step.scene);
        } else {
            const SceneLoad l = loadSceneFile(f.string());
            ASSERT_TRUE(l.ok) << l.error;
            scenes.push_back(l.state);
        }
        for (size_t i = 0; i < scenes.size(); ++i) {
            SCOPED_TRACE("scene " + std::to_string(i + 1));
            expectCameraFacesFirstTrace(scenes[i]);
            EXPECT_GT(tipTravelDeg(scenes[i]), 20.0);
        }
    }
}

} // namespace
} // namespace slerpviz::test
