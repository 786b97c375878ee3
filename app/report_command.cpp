// `slerpviz report`: every number the Readouts panel shows, as aligned text or as JSON (schema
// "slerpviz-report", version 1, in README), from the same readoutNumbers() the panel draws, so
// that course staff can check students' answers in their own test suites.
#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "motion_command.hpp"
#include "scene_flags.hpp"

#include "io/files.hpp"
#include "io/output_file.hpp"
#include "scene/readout_numbers.hpp"
#include "scene/scene_io.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace slerpviz {

namespace {

constexpr const char* kCmd = "report";
constexpr double kDeg = 180.0 / M_PI;

using nlohmann::json;

json quatJson(const Quatd& q) { return json::array({q.w, q.x, q.y, q.z}); }
json vecJson(const Vec3d& v) { return json::array({v.x, v.y, v.z}); }

const char* causeName(Form5Verdict v) {
    switch (v) {
    case Form5Verdict::Agrees: return "agrees";
    case Form5Verdict::AxesDiffer: return "axes-differ";
    case Form5Verdict::PrincipalBranch: return "principal-branch";
    case Form5Verdict::LogOfMinusOne: return "log-of-minus-one";
    }
    return "";
}

// The rows the report prints: every method's, or one named "squad" for a SQUAD sequence, which
// draws one curve whatever the methods (the panel's table, `sample`'s CSV and the legend alike).
std::vector<std::pair<std::string, const MethodNumbers*>> methodRows(const SceneState& s, const ReadoutNumbers& n) {
    std::vector<std::pair<std::string, const MethodNumbers*>> rows;
    for (const MethodNumbers& m : n.methods) {
        rows.emplace_back(isSquad(s) ? "squad" : methodName(m.method), &m);
        if (isSquad(s)) break;
    }
    return rows;
}

json reportJson(const SceneState& s, const ReadoutNumbers& n) {
    json j;
    j["format"] = "slerpviz-report";
    j["version"] = 1;
    j["h"] = n.h;
    j["keys"] = json::array();
    for (const Keyframe& k : s.sequence.keys) j["keys"].push_back({{"time", k.time}, {"quat", quatJson(k.q)}});
    j["path"] = s.path == Path::Shortest ? "shortest" : "as-given";
    // The scene file's names: "piecewise" (two keys are one piece) or "squad".
    j["sequence"] = isSquad(s) ? "squad" : "piecewise";
    if (n.twoKey) {
        const TwoKeyNumbers& t = *n.twoKey;
        j["q_used"] = quatJson(t.q);
        j["flipped"] = t.flipped;
        j["cos_omega"] = t.cosOmega;
        j["omega_rad"] = t.omega;
        j["omega_deg"] = t.omega * kDeg;
        j["theta_deg"] = 2.0 * t.omega * kDeg;
        j["sin_omega_zero"] = t.sinOmegaZero;
        j["sin_weights"] = json::array({t.weightP, t.weightQ}); // antipodal: of p and of r
        j["antipodal"] = t.antipodal;
        if (t.antipodal) {
            // q = -p as given: the great circle drawn (through r) and each form's own.
            json forms = json::array();
            for (const AntipodalForm& a : n.antipodalForms)
                forms.push_back({{"through", quatJson(a.through)}, {"residual_rad", a.residual}, {"valid", a.valid()},
                                 {"same_circle_as_slerp", a.sameCircle}});
            j["great_circle_through"] = quatJson(t.circleThrough);
            j["antipodal_forms"] = forms;
        }
        j["raw_lerp_norm"] = t.rawLerpNorm;
    }
    j["methods"] = json::array();
    for (const auto& [name, mp] : methodRows(s, n)) {
        const MethodNumbers& m = *mp;
        json row{{"method", name}, {"q", quatJson(m.q)}, {"norm", m.norm},
                 {n.twoKey ? "omega_rad_per_h" : "omega_rad_per_s", m.omega}};
        if (n.twoKey) {
            // null: at rest (no ratio) or stopping somewhere (unbounded); "omega_at_rest" tells.
            row["omega_max_over_min"] =
                m.omegaMaxOverMin && std::isfinite(*m.omegaMaxOverMin) ? json(*m.omegaMaxOverMin) : json(nullptr);
            row["omega_at_rest"] = !m.omegaMaxOverMin.has_value();
            row["curvature_s3"] = m.curvature ? json(*m.curvature) : json(nullptr); // at rest: none
        }
        j["methods"].push_back(row);
    }
    if (n.equivalence) {
        const EquivalenceReport& e = *n.equivalence;
        const Form5Condition& f = e.form5;
        j["equivalence"] = {
            {"steps", e.steps},
            {"form_residuals_rad", json::array({e.formResidual[0], e.formResidual[1], e.formResidual[2],
                                                e.formResidual[3], e.formResidual[4]})},
            {"tolerance", kEquivalenceTolerance},
            {"sin_formula_residual_rad", e.sinFormulaResidual},
            {"sin_formula_norm_error", e.sinFormulaNormError},
            {"symmetry_residual_rad", e.symmetryResidual},
            {"nlerp_residual_rad", e.nlerpResidual},
            {"nlerp_retimed_residual_rad", e.nlerpRetimedResidual},
            {"commutator_norm", e.commutatorNorm},
            {"p_q_commute", e.pqCommute},
            {"form5", {{"agrees", f.agrees()}, {"cause", causeName(f.verdict)}, {"explanation", form5VerdictText(f.verdict)},
                       {"log_p", vecJson(f.logP)}, {"log_q", vecJson(f.logQ)}, {"log_distance", f.logDistance},
                       {"log_cross", f.logCross}, {"turn_deg", 2 * f.logDistance * kDeg}, {"curvature_s3_mid", e.form5CurvatureMid ? json(*e.form5CurvatureMid) : json(nullptr)}}}};
    }
    if (n.homework) {
        const HomeworkNumbers& hw = *n.homework;
        j["homework"] = {{"r", quatJson(hw.r)},
                         {"h", hw.h},
                         {"closed_form", quatJson(hw.closedForm)},
                         {"via_exp", quatJson(hw.viaExp)},
                         {"difference", hw.difference},
                         {"answer", quatJson(n.homeworkAnswer)},
                         {"answer_vs_sin_formula", n.homeworkAnswerDifference}};
    }
    return j;
}

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, a, b, c, d);
    return buf;
}
std::string q4(const Quatd& q) { return fmt("(%+.6f, %+.6f, %+.6f, %+.6f)", q.w, q.x, q.y, q.z); }

std::string reportText(const SceneState& s, const ReadoutNumbers& n) {
    std::string t;
    auto line = [&](const std::string& label, const std::string& value) {
        std::string l = label;
        if (l.size() < 26) l.resize(26, ' ');
        t += l + value + "\n";
    };
    line("h", fmt("%.6g", n.h));
    if (n.twoKey) {
        const TwoKeyNumbers& k = *n.twoKey;
        line("p", q4(k.p));
        line(k.flipped ? "q used (-q, short arc)" : "q used", q4(k.q));
        line("cos Omega = p.q", fmt("%+.6f", k.cosOmega));
        line("Omega, theta = 2 Omega", fmt("%.6f deg, %.6f deg", k.omega * kDeg, 2 * k.omega * kDeg));
        if (k.antipodal) {
            line("q = -p as given", "SLERP is not defined: every great circle through p and -p is one");
            line("great circle through r", q4(k.circleThrough) + " (r = p i)");
            line("weights of p and r", fmt("%.6f, %.6f (cos(h pi), sin(h pi))", k.weightP, k.weightQ));
        } else {
            line(k.sinOmegaZero ? "weights (limits 1-h, h)" : "sin weights", fmt("%.6f, %.6f", k.weightP, k.weightQ));
        }
        line("|raw LERP(h)|", fmt("%.6f", k.rawLerpNorm));
    }
    t += "\n";
    if (!n.twoKey) line("sequence", isSquad(s) ? "squad" : "piecewise");
    for (const auto& [name, mp] : methodRows(s, n)) {
        const MethodNumbers& m = *mp;
        std::string v = q4(m.q) + fmt("  |q| %.6f  omega %.6f ", m.norm, m.omega) +
                        (n.twoKey ? "rad per unit h" : "rad/s");
        if (n.twoKey) {
            if (!m.omegaMaxOverMin) v += "  max/min (at rest)";
            else if (std::isinf(*m.omegaMaxOverMin)) v += "  max/min inf";
            else v += fmt("  max/min %.4f", *m.omegaMaxOverMin);
            v += m.curvature ? fmt("  curvature %.4f", *m.curvature) : std::string("  curvature \xE2\x80\x94 (at rest)");
        }
        line(name, v);
    }
    if (n.equivalence) {
        const EquivalenceReport& e = *n.equivalence;
        t += "\n";
        const bool antipodal = n.twoKey && n.twoKey->antipodal;
        for (int i = 0; i < 5; ++i) {
            const std::string label = "form " + std::to_string(i + 1) + " residual";
            if (!antipodal) {
                line(label, fmt("%.3e rad  ", e.formResidual[size_t(i)]) +
                     (e.formResidual[size_t(i)] < kEquivalenceTolerance ? "agrees" : "departs"));
                continue;
            }
            // q = -p: against the form's own great circle; another circle is another SLERP.
            const AntipodalForm& a = n.antipodalForms[size_t(i)];
            line(label, fmt("%.3e rad  ", a.residual) +
                 (!a.valid() ? "departs" : a.sameWay ? "SLERP's circle" : a.sameCircle ? "its other half" : "another great circle") +
                 " through " + q4(a.through));
        }
        line("sin formula residual", fmt("%.3e rad", e.sinFormulaResidual));
        line("sin formula ||q| - 1|", fmt("%.3e", e.sinFormulaNormError));
        if (antipodal)
            line("symmetry", "q = -p: Slerp(q, p, 1-h) takes the other half of the same great circle");
        else
            line("symmetry residual", fmt("%.3e", e.symmetryResidual));
        line("NLERP, re-timed NLERP", fmt("%.3e rad, %.3e rad from SLERP", e.nlerpResidual, e.nlerpRetimedResidual));
        line("|pq - qp|", fmt("%.3e", e.commutatorNorm));
        line("form 5 condition", fmt("|log p x log q'| = %.3e, |log p - log q'| = %.6f (pi = 3.141593)", e.form5.logCross,
                                     e.form5.logDistance));
        line("form 5 verdict", std::string(causeName(e.form5.verdict)) + ": " + form5VerdictText(e.form5.verdict));
        // The rotation form 5 turns through, 2 |log p - log q'|, beside SLERP's 2 Omega.
        line("form 5 turns", fmt("%.6f deg (SLERP: %.6f deg)", 2 * e.form5.logDistance * kDeg, 2 * n.twoKey->omega * kDeg));
        line("form 5 curvature, h = 1/2", e.form5CurvatureMid ? fmt("%.6f", *e.form5CurvatureMid) : "\xE2\x80\x94 (at rest)");
    }
    if (n.homework) {
        const HomeworkNumbers& hw = *n.homework;
        t += "\n";
        line("r = p^-1 q", q4(hw.r));
        line("r^h closed form", q4(hw.closedForm));
        line("r^h = exp(h log r)", q4(hw.viaExp));
        line("|difference|", fmt("%.3e", hw.difference));
        line("p r^h", q4(n.homeworkAnswer));
        line("|p r^h - sin formula|", fmt("%.3e", n.homeworkAnswerDifference));
    }
    return t;
}

} // namespace

int runReportCommand(int argc, char** argv) {
    if (motionFlagGiven(argc, argv)) return runMotionReportCommand(argc, argv); // keyframe reduction
    CLI::App app{
        std::string(
            "Print every number the Readouts panel shows (Live, Equivalence, Homework) for the "
            "keys at h, as aligned text or JSON (--json); omega in rad per unit h (rad/s for a "
            "sequence). With --motion FILE: keyframe reduction of a BVH or glTF motion (see "
            "'slerpviz report --motion FILE --help').\n") +
            kRotationFormsHelp,
        "slerpviz report"};
    SceneFlags f;
    addSceneFlags(app, f, {.h = true, .size = nullptr, .methodsDefault = "all ten"});
    std::string out = "-";
    bool asJson = false;
    app.add_flag("--json", asJson, "JSON (format slerpviz-report, version 1) instead of text");
    app.add_option("--out", out, "output file, or - for standard output (default)");
    if (int rc = parseCli(app, argc, argv); rc >= 0) return rc;
    if (int rc = checkSceneFlags(kCmd, app, f); rc >= 0) return rc;

    SceneState scene;
    // Every method, unless the scene file or --method says which: the report is all the numbers.
    scene.methods.assign(kMethods.begin(), kMethods.end());
    if (int rc = buildScene(kCmd, app, f, scene); rc >= 0) return rc;
    if (std::string e = outputClobbersInput(out, {f.scenePath}); !e.empty())
        return fail(kCmd, kExitUsage, e);
    if (scene.motion) return reportSceneMotion(*scene.motion, asJson, out); // the scene's motion

    setActivity("computing the report");
    const ReadoutNumbers n = readoutNumbers(scene);
    const std::string text = asJson ? reportJson(scene, n).dump(2) + "\n" : reportText(scene, n);
    if (std::string e = writeFileAtomic(out, text); !e.empty()) return fail(kCmd, kExitCantCreate, e);
    return kExitOk;
}

} // namespace slerpviz
