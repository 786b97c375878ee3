// `slerpviz report` as course staff call it: the JSON's numbers against closed forms worked out
// here, the form-5 verdicts of the lecture's three kinds of keys, and the very numbers the
// Readouts panel computes (readoutNumbers, the same function), bit for bit.
#include "run_process.hpp"

#include "core/rotation.hpp"
#include "scene/readout_numbers.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using nlohmann::json;
using slerpviz::test::runProcess;

json report(const std::vector<std::string>& args) {
    std::vector<std::string> argv{SLERPVIZ_EXE, "report", "--json"};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto r = runProcess(argv);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return json::parse(r.out);
}

const json& method(const json& j, const std::string& name) {
    for (const json& m : j["methods"])
        if (m["method"] == name) return m;
    static const json none;
    ADD_FAILURE() << "no method " << name;
    return none;
}

// 90 deg about x vs 90 deg about y: cos Omega = 1/2, Omega = 60 deg; SLERP's omega 2 Omega,
// form 5's constant pi / sqrt 2 with curvature sqrt 2; NLERP on the circle, raw LERP's chord flat.
TEST(ReportCommand, NumbersOfX90Y90AgainstClosedForms) {
    const json j = report({"--p", "1,0,0@90", "--q", "0,1,0@90", "--h", "0.5"});
    EXPECT_EQ(j["format"], "slerpviz-report");
    EXPECT_EQ(j["version"], 1);
    EXPECT_NEAR(j["cos_omega"].get<double>(), 0.5, 1e-15);
    EXPECT_NEAR(j["omega_deg"].get<double>(), 60.0, 1e-12);
    EXPECT_NEAR(j["theta_deg"].get<double>(), 120.0, 1e-12);
    EXPECT_NEAR(j["sin_weights"][0].get<double>(), std::sin(M_PI / 6) / std::sin(M_PI / 3), 1e-15);
    EXPECT_NEAR(j["raw_lerp_norm"].get<double>(), std::cos(M_PI / 6), 1e-15); // cos(Omega / 2)
    EXPECT_NEAR(method(j, "slerp")["omega_rad_per_h"].get<double>(), 2 * M_PI / 3, 1e-8);
    EXPECT_NEAR(method(j, "form5")["omega_rad_per_h"].get<double>(), M_PI / std::sqrt(2.0), 1e-8);
    EXPECT_NEAR(method(j, "form5")["curvature_s3"].get<double>(), std::sqrt(2.0), 1e-4);
    EXPECT_NEAR(method(j, "nlerp")["curvature_s3"].get<double>(), 1.0, 1e-4);
    EXPECT_NEAR(method(j, "lerp")["curvature_s3"].get<double>(), 0.0, 1e-4);
    EXPECT_NEAR(method(j, "slerp")["omega_max_over_min"].get<double>(), 1.0, 1e-6);
    // NLERP's speed 2 sin Omega / (1 - 2h(1-h)(1 - cos Omega)): fastest at h = 1/2, slowest at the ends.
    EXPECT_NEAR(method(j, "nlerp")["omega_max_over_min"].get<double>(), 1.0 / (1.0 - 0.5 * 0.5), 1e-3);
    const json& e = j["equivalence"];
    EXPECT_EQ(e["form5"]["cause"], "axes-differ");
    EXPECT_FALSE(e["form5"]["agrees"].get<bool>());
    const double a = M_PI / 8; // the midpoint distance worked out by hand (measures_test)
    EXPECT_GE(e["form_residuals_rad"][4].get<double>(),
              std::acos(std::cos(a) * std::cos(a) * std::sqrt(2.0 / 3.0) + std::sin(2 * a) / std::sqrt(6.0)) - 1e-12);
    for (int i = 0; i < 4; ++i) EXPECT_LT(e["form_residuals_rad"][i].get<double>(), 1e-9);
    EXPECT_LT(j["homework"]["difference"].get<double>(), 1e-15);
    EXPECT_LT(j["homework"]["answer_vs_sin_formula"].get<double>(), 1e-15);
}

TEST(ReportCommand, FormFiveVerdictsOfTheThreeCauses) {
    EXPECT_EQ(report({"--p", "0,0,1@30", "--q", "0,0,1@150"})["equivalence"]["form5"]["cause"], "agrees");
    const json b = report({"--p", "0,0,1@288", "--q", "0,0,1@72"});
    EXPECT_EQ(b["equivalence"]["form5"]["cause"], "principal-branch");
    EXPECT_TRUE(b["flipped"].get<bool>());
    EXPECT_TRUE(b["equivalence"]["p_q_commute"].get<bool>());
    EXPECT_NEAR(b["equivalence"]["form_residuals_rad"][4].get<double>(), M_PI, 1e-6);
    EXPECT_EQ(report({"--p", "0,0,1@270", "--q", "1,0,0,0"})["equivalence"]["form5"]["cause"], "log-of-minus-one");
    EXPECT_EQ(report({"--p", "0,0,1@270", "--q", "1,0,0,0", "--as-given"})["equivalence"]["form5"]["cause"], "agrees");
}

// The report prints what the panel computes: the same numbers, to the last bit (JSON's doubles
// round-trip).
TEST(ReportCommand, TheSameNumbersAsThePanel) {
    slerpviz::SceneState s;
    // The keys as the command parses them (the same parser), so that both start from the same bits.
    s.sequence.keys = {{0.0, slerpviz::parseRotation("1,2,3@40").q}, {1.0, slerpviz::parseRotation("-1,0,2@200").q}};
    s.methods = {slerpviz::Method::Nlerp, slerpviz::Method::Form5};
    s.h = 0.3;
    const slerpviz::ReadoutNumbers n = slerpviz::readoutNumbers(s);
    const json j = report({"--p", "1,2,3@40", "--q", "-1,0,2@200", "--h", "0.3", "--method", "nlerp", "--method", "form5"});
    EXPECT_EQ(j["cos_omega"].get<double>(), n.twoKey->cosOmega);
    EXPECT_EQ(j["sin_weights"][1].get<double>(), n.twoKey->weightQ);
    ASSERT_EQ(j["methods"].size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(j["methods"][i]["omega_rad_per_h"].get<double>(), n.methods[i].omega);
        EXPECT_EQ(j["methods"][i]["curvature_s3"].get<double>(), *n.methods[i].curvature);
        EXPECT_EQ(j["methods"][i]["q"][3].get<double>(), n.methods[i].q.z);
    }
    EXPECT_EQ(j["equivalence"]["form_residuals_rad"][4].get<double>(), n.equivalence->formResidual[4]);
    EXPECT_EQ(j["homework"]["closed_form"][0].get<double>(), n.homework->closedForm.w);
}

TEST(ReportCommand, TextAndBadInput) {
    const auto t = runProcess({SLERPVIZ_EXE, "report", "--p", "1,0,0@90", "--q", "0,1,0@90"});
    ASSERT_EQ(t.exitCode, 0) << t.err;
    EXPECT_NE(t.out.find("cos Omega = p.q           +0.500000"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("form 5 verdict            axes-differ"), std::string::npos) << t.out;
    const auto z = runProcess({SLERPVIZ_EXE, "report", "--p", "0,0,0,0"});
    EXPECT_EQ(z.exitCode, 65);
    EXPECT_NE(z.err.find("zero-length quaternion"), std::string::npos) << z.err;
    const auto h = runProcess({SLERPVIZ_EXE, "report", "--h", "nan"});
    EXPECT_EQ(h.exitCode, 64) << h.err; // a flag value: usage
}

// The text names the unit of omega: rad per unit h (never "rad/h", which reads as per hour);
// a sequence's omega is per second. Help texts say the same.
TEST(ReportCommand, TextNamesOmegasUnit) {
    auto r = runProcess({SLERPVIZ_EXE, "report", "--p", "x@90", "--q", "y@90", "--method", "slerp"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("omega 2.094395 rad per unit h"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("rad/h"), std::string::npos) << r.out;
    r = runProcess({SLERPVIZ_EXE, "report", "--scene", SLERPVIZ_SOURCE_DIR "/assets/lessons/squad_sequence.json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(" rad/s"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("per unit h"), std::string::npos) << r.out;
    for (const char* command : {"report", "sample", "render"}) {
        if (!SLERPVIZ_TEST_WITH_GL && std::string(command) == "render") continue;
        r = runProcess({SLERPVIZ_EXE, command, "--help"});
        EXPECT_EQ(r.exitCode, 0) << command;
        EXPECT_EQ(r.out.find("rad/h"), std::string::npos) << command;
        EXPECT_NE(r.out.find("euler:XYZ"), std::string::npos) << command << " --help names the forms";
    }
}


// SQUAD is one curve whatever the methods: the report names it "squad", as `sample` and the panel
// do, once, and the JSON says the sequence kind (it said "slerp", with nothing saying SQUAD).
TEST(ReportCommand, SquadIsNamedSquadOnce) {
    const std::string squad = SLERPVIZ_SOURCE_DIR "/assets/lessons/squad_sequence.json";
    const json j = report({"--scene", squad, "--method", "slerp", "--method", "nlerp"});
    EXPECT_EQ(j["sequence"], "squad");
    ASSERT_EQ(j["methods"].size(), 1u);
    EXPECT_EQ(j["methods"][0]["method"], "squad");
    const auto csv = runProcess({SLERPVIZ_EXE, "sample", "--scene", squad, "--steps", "2", "--out", "-"});
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    EXPECT_NE(csv.out.find(",squad,"), std::string::npos) << csv.out;
    const auto t = runProcess({SLERPVIZ_EXE, "report", "--scene", squad});
    ASSERT_EQ(t.exitCode, 0) << t.err;
    EXPECT_NE(t.out.find("\nsquad "), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("sequence                  squad"), std::string::npos) << t.out;
    EXPECT_EQ(t.out.find("\nslerp "), std::string::npos) << t.out;
    EXPECT_EQ(report({"--p", "x@90", "--q", "y@90"})["sequence"], "piecewise");
    EXPECT_EQ(report({"--scene", SLERPVIZ_SOURCE_DIR "/assets/lessons/piecewise_slerp_jumps.json"})["sequence"],
              "piecewise");
}

// A curve at rest has no curvature: null and a dash, not 0 or a difference's 1e16.
TEST(ReportCommand, ACurveAtRestHasNoCurvature) {
    const json j = report({"--p", "z@30", "--q", "z@30"});
    for (const json& m : j["methods"]) EXPECT_TRUE(m["curvature_s3"].is_null()) << m["method"];
    EXPECT_TRUE(j["equivalence"]["form5"]["curvature_s3_mid"].is_null());
    const auto t = runProcess({SLERPVIZ_EXE, "report", "--p", "z@30", "--q", "z@30", "--method", "slerp"});
    EXPECT_NE(t.out.find("curvature \xE2\x80\x94 (at rest)"), std::string::npos) << t.out;
    // Keys a millionth of a degree apart: SLERP 1, raw LERP 0, Euler LERP and form 5 numbers.
    const json n = report({"--p", "z@30", "--q", "z@30.000001"});
    EXPECT_EQ(method(n, "slerp")["curvature_s3"].get<double>(), 1.0);
    EXPECT_EQ(method(n, "lerp")["curvature_s3"].get<double>(), 0.0);
    EXPECT_NEAR(method(n, "form5")["curvature_s3"].get<double>(), 1.0, 1e-9); // one axis
    EXPECT_NEAR(method(n, "euler")["curvature_s3"].get<double>(), 1.0, 1e-6); // one axis: one angle moves
}


// q = -p as given: the report says SLERP is not defined there and which circle is drawn, gives
// the weights of p and r, and calls no form on a valid great circle "departs" (forms 2 and 4 did,
// by pi; p = (1/2, 1/2, 1/2, 1/2) had "form 5 is SLERP" beside "form 5 ... departs").
TEST(ReportCommand, AntipodalKeysSayWhichCircle) {
    for (const char* p : {"0.5,0.5,0.5,0.5", "z@40", "1,2,3@100"}) {
        // -p to the last bit: p as the program reads it, negated, in 17 digits.
        const json key = report({"--p", p, "--q", p})["keys"][0]["quat"];
        char minus[160];
        std::snprintf(minus, sizeof minus, "%.17g,%.17g,%.17g,%.17g", -key[0].get<double>(), -key[1].get<double>(),
                      -key[2].get<double>(), -key[3].get<double>());
        const auto t = runProcess({SLERPVIZ_EXE, "report", "--p", p, std::string("--q=") + minus, "--as-given", "--h", "0.3"});
        ASSERT_EQ(t.exitCode, 0) << t.err;
        EXPECT_NE(t.out.find("SLERP is not defined"), std::string::npos) << t.out;
        EXPECT_NE(t.out.find("weights of p and r"), std::string::npos) << t.out;
        EXPECT_EQ(t.out.find("departs"), std::string::npos) << t.out;
        EXPECT_EQ(t.out.find("limits 1-h, h"), std::string::npos) << t.out;
        const json j = report({"--p", p, std::string("--q=") + minus, "--as-given", "--h", "0.3"});
        EXPECT_TRUE(j["antipodal"].get<bool>());
        for (const json& f : j["antipodal_forms"]) EXPECT_TRUE(f["valid"].get<bool>()) << f.dump();
        EXPECT_NEAR(j["sin_weights"][0].get<double>(), std::cos(0.3 * M_PI), 1e-15);
    }
}

} // namespace
