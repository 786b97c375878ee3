// The readouts window: live numbers of the lesson (cos Omega, Omega, theta, the sin weights, each
// method's q(h), |q|, omega and its max/min ratio), the equivalence of the lecture's five forms
// with SLERP, and the homework r^h by the closed form against exp(h log r).
#include "panels.hpp"
#include "ui_common.hpp"

#include "core/measures.hpp"
#include "scene/readout_numbers.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace slerpviz::uidetail {

namespace {

// Greek letters and signs in UTF-8 (the font atlas bakes them, see style.cpp).
#define OMEGA_UC "\xCE\xA9"
#define PI_LC "\xCF\x80"
#define OMEGA_LC "\xCF\x89"
#define THETA "\xCE\xB8"
#define CDOT "\xC2\xB7"
#define DEG "\xC2\xB0"

// A value printed with 3 decimals that would read "-0.000" reads "+0.000".
double shownZero(double v) { return std::abs(v) < 5e-4 ? 0.0 : v; }

// Angular speed in the graph's unit (speedUnit: rad per unit h, or deg/s).
double speedInUnit(const SceneState& s, double omega) { return omega * speedUnit(s).perRad; }

void twoKeyReadouts(const ReadoutNumbers& n, const SceneState& s) {
    const TwoKeyNumbers& t = *n.twoKey;
    panelText("cos " OMEGA_UC " = p" CDOT "q = %+.4f%s", t.cosOmega, t.flipped ? "  (with -q: the short arc)" : "");
    panelText(OMEGA_UC " = %.2f" DEG "   rotation " THETA " = 2" OMEGA_UC " = %.2f" DEG,
                t.omega * kRadToDeg, 2.0 * t.omega * kRadToDeg);
    if (t.antipodal) {
        // q = -p as given: no one SLERP; say which great circle is drawn, and its weights.
        const Quatd& r = t.circleThrough;
        panelTextWrapped("q = -p as given: SLERP is not defined (every great circle through p and -p is one). "
                         "Drawn: the one through r = p i = (%+.3f, %+.3f, %+.3f, %+.3f), q(h) = cos(h" PI_LC ") p + "
                         "sin(h" PI_LC ") r: at h = %.3f, %.4f p + %.4f r. The forms may take other circles "
                         "(Equivalence).",
                         r.w, r.x, r.y, r.z, s.h, t.weightP, t.weightQ);
    } else if (!t.sinOmegaZero) {
        panelText("weights at h = %.3f:  sin((1-h)" OMEGA_UC ")/sin " OMEGA_UC " = %.4f,  sin(h" OMEGA_UC
                    ")/sin " OMEGA_UC " = %.4f",
                    s.h, t.weightP, t.weightQ);
    } else {
        panelText("sin weights at h = %.3f: sin " OMEGA_UC " = 0, limits (1-h, h) = (%.4f, %.4f)",
                    s.h, t.weightP, t.weightQ);
    }
    // One wrapped line: the sphere view is S^2 (a body axis's tip), where q v q* with |q| < 1
    // scales v by |q|^2.
    ImGui::PushStyleColor(ImGuiCol_Text, methodImColor(Method::Lerp));
    if (t.rawLerpNorm < 0.999)
        panelTextWrapped("|raw LERP(h)| = %.4f: not unit (it cuts through S^3); its trace lies at radius "
                           "|q|^2 = %.4f", t.rawLerpNorm, t.rawLerpNorm * t.rawLerpNorm);
    else
        panelText("|raw LERP(h)| = %.4f", t.rawLerpNorm);
    ImGui::PopStyleColor();
}

// A table of text cells when its columns fit the panel; else (a narrow panel at a large UI
// scale) one wrapped line a row, "header value" after the row's first cell, so that nothing is
// cut off or broken inside a number.
struct TextCell {
    std::string text;
    std::optional<ImVec4> color;
    std::string tooltip;
};
void fittedTable(const char* id, const std::vector<std::string>& headers, const std::vector<std::vector<TextCell>>& rows) {
    const ImGuiStyle& st = ImGui::GetStyle();
    float need = 0.0f;
    for (size_t c = 0; c < headers.size(); ++c) {
        float w = ImGui::CalcTextSize(headers[c].c_str()).x;
        for (const auto& r : rows)
            if (c < r.size()) w = std::max(w, ImGui::CalcTextSize(r[c].text.c_str()).x);
        need += w + 2.0f * st.CellPadding.x + 1.0f;
    }
    auto cell = [](const TextCell& t) {
        if (t.color)
            panelTextColored(*t.color, "%s", t.text.c_str());
        else
            panelTextUnformatted(t.text.c_str());
        if (!t.tooltip.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", t.tooltip.c_str());
    };
    if (need <= ImGui::GetContentRegionAvail().x) {
        const ImGuiTableFlags flags = ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
        // Unwrapped: the columns take their text's width (they fit, measured above); wrapped
        // text would take the column's width and never let it grow.
        ImGui::PushTextWrapPos(-1.0f);
        if (!ImGui::BeginTable(id, int(headers.size()), flags)) {
            ImGui::PopTextWrapPos();
            return;
        }
        for (const std::string& h : headers) ImGui::TableSetupColumn(h.c_str());
        ImGui::TableHeadersRow();
        for (const auto& r : rows) {
            ImGui::TableNextRow();
            for (const TextCell& t : r) {
                ImGui::TableNextColumn();
                cell(t);
            }
        }
        ImGui::EndTable();
        ImGui::PopTextWrapPos();
        return;
    }
    for (const auto& r : rows) {
        if (r.empty()) continue;
        cell(r[0]);
        ImGui::Indent();
        for (size_t c = 1; c < r.size(); ++c) {
            const std::string text = (c < headers.size() && !headers[c].empty() ? headers[c] + " " : "") + r[c].text;
            if (c > 1) sameLineIfFits(ImGui::CalcTextSize(text.c_str()).x);
            TextCell t = r[c];
            t.text = text;
            cell(t);
        }
        ImGui::Unindent();
    }
}

void methodsTable(const ReadoutNumbers& n, const SceneState& s) {
    const bool two = s.isTwoKey();
    const bool squad = !two && s.sequenceKind == SequenceMethod::Squad;
    // The unit goes on a line of its own below: "rad per unit h" would widen the column.
    const char* omegaHeader = OMEGA_LC "(h)";
    // Headers: omega's max/min and the curvature kappa of the path on S^3.
    const std::vector<std::string> headers = two
        ? std::vector<std::string>{"method", "q(h) = (w, x, y, z)", "|q|", omegaHeader, "max/min", "\xCE\xBA"}
        : std::vector<std::string>{"method", "q(h) = (w, x, y, z)", "|q|"};
    auto format = [](const char* fmt, auto... v) {
        char buf[96];
        std::snprintf(buf, sizeof buf, fmt, v...);
        return std::string(buf);
    };
    std::vector<std::vector<TextCell>> rows;
    for (const MethodNumbers& m : n.methods) {
        const Quatd& qh = m.q;
        // A SQUAD sequence draws one curve whatever the methods: name it so.
        std::vector<TextCell> r{
            {squad ? "SQUAD" : shortMethodLabel(m.method), methodImColor(m.method), squad ? "SQUAD through the keys" : methodLabel(m.method)},
            {format("%+.3f %+.3f %+.3f %+.3f", shownZero(qh.w), shownZero(qh.x), shownZero(qh.y), shownZero(qh.z)), std::nullopt, formatQuat(qh)},
            {format("%.4f", m.norm), std::nullopt, ""}};
        if (two) {
            r.push_back({format("%.3f", speedInUnit(s, m.omega)), std::nullopt, ""});
            if (!m.omegaMaxOverMin)
                r.push_back({"(at rest)", ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled), ""});
            else
                r.push_back({std::isinf(*m.omegaMaxOverMin) ? std::string("\xE2\x88\x9E") : format("%.3f", *m.omegaMaxOverMin), std::nullopt, ""});
            // At rest a curve has no curvature: a dash, not 0 or a difference's 1e16.
            if (m.curvature)
                r.push_back({format("%.3f", *m.curvature), std::nullopt, ""});
            else
                r.push_back({"\xE2\x80\x94", ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled), "at rest: no curvature"});
        }
        rows.push_back(std::move(r));
        if (squad) break;
    }
    fittedTable("methods", headers, rows);
    if (two) {
        panelTextDisabled(OMEGA_LC " in %s", speedUnit(s).name);
        const auto has = [&](Method m) {
            return std::any_of(n.methods.begin(), n.methods.end(), [m](const MethodNumbers& x) { return x.method == m; });
        };
        ImGui::PushTextWrapPos(0.0f);
        if (has(Method::Slerp) && has(Method::Nlerp))
            panelTextDisabled("SLERP and NLERP run on the same great circle (\xCE\xBA = 1), NLERP at a "
                                "speed that changes with h; raw LERP's chord is straight (\xCE\xBA = 0).");
        ImGui::PopTextWrapPos();
    }
}

void sequenceReadouts(const SceneState& s) {
    const SegmentAt seg = segmentAt(s.sequence.keys, s.h);
    panelText("%d keys, t = %.3f s: segment %d-%d, local h = %.3f", int(s.sequence.keys.size()),
                s.h, seg.index, seg.index + 1, seg.h);
    panelText("%s%s", s.sequenceKind == SequenceMethod::Squad ? "SQUAD (C1 through the keys)" : "piecewise",
                s.signAlign ? ", keys sign-aligned" : "");
}

// Why form 5 departs, in a few words for the Live tab's summary line.
const char* form5CauseShort(Form5Verdict v) {
    switch (v) {
    case Form5Verdict::AxesDiffer: return "; form 5 departs: pq \xE2\x89\xA0 qp";
    case Form5Verdict::PrincipalBranch: return "; form 5 departs: the logs' angles add past \xCF\x80";
    case Form5Verdict::LogOfMinusOne: return "; form 5 departs: log(-1) has no axis";
    case Form5Verdict::Agrees: break;
    }
    return "";
}

// One line of the Equivalence tab for the Live tab: do the five forms agree with SLERP here?
void equivalenceSummary(const ReadoutNumbers& n) {
    const EquivalenceReport& r = *n.equivalence;
    int agree = 0;
    const bool antipodal = n.twoKey && n.twoKey->antipodal;
    for (int f = 0; f < 5; ++f)
        agree += antipodal ? n.antipodalForms[size_t(f)].valid() : r.formResidual[size_t(f)] < kEquivalenceTolerance;
    ImGui::Spacing();
    ImGui::PushTextWrapPos(0.0f);
    if (agree == 5)
        panelTextColored(okColor(), "all five lecture forms agree with SLERP here");
    else
        panelTextColored(warnColor(), "%d of the five forms agree with SLERP%s (see Equivalence)", agree,
                           r.form5.agrees() ? "" : form5CauseShort(r.form5.verdict));
    ImGui::PopTextWrapPos();
}

void equivalenceTab(const ReadoutNumbers& n, const SceneState& s) {
    if (!s.isTwoKey()) {
        panelTextWrapped("The equivalence of the five forms is about two keys p and q: load a "
                           "two-key preset (1-9).");
        return;
    }
    const EquivalenceReport& r = *n.equivalence;
    panelTextWrapped("Max over h of the S^3 angle to a long-double great-circle SLERP (%d steps):",
                       r.steps);
    std::vector<std::vector<TextCell>> rows;
    auto row = [&](Method m, double residual, const char* label, const char* verdict = nullptr) {
        char res[32];
        std::snprintf(res, sizeof res, "%.2e rad", residual);
        const bool agrees = residual < kEquivalenceTolerance;
        rows.push_back({{label, methodImColor(m), ""}, {res, std::nullopt, ""},
                        {verdict ? verdict : agrees ? "agrees" : "departs", agrees ? okColor() : errorColor(), ""}});
    };
    const Method forms[5] = {Method::Form1, Method::Form2, Method::Form3, Method::Form4, Method::Form5};
    const bool antipodal = n.twoKey && n.twoKey->antipodal;
    if (antipodal)
        panelTextWrapped("q = -p as given: every great circle through p and -p is a SLERP path. Each form is "
                         "measured against its own circle: on another circle it is another SLERP, not a departure.");
    for (int i = 0; i < 5; ++i) {
        if (!antipodal) {
            row(forms[i], r.formResidual[size_t(i)], methodLabel(forms[i]));
            continue;
        }
        const AntipodalForm& a = n.antipodalForms[size_t(i)];
        row(forms[i], a.residual, methodLabel(forms[i]),
            !a.valid() ? "departs" : a.sameWay ? "SLERP's circle" : a.sameCircle ? "its other half" : "another circle");
    }
    row(Method::Slerp, r.sinFormulaResidual, "sin formula");
    fittedTable("equiv", {"expression", "max residual", ""}, rows);
    ImGui::PushTextWrapPos(0.0f);
    panelText("sin formula: max ||Slerp(h)| - 1| = %.1e: for unit keys it is unit already "
                "(rounding only); only non-unit keys would need normalising.",
                r.sinFormulaNormError);
    panelText("NLERP re-timed (NLERP at a corrected h): up to %.4f rad from SLERP (NLERP: %.4f): the "
                "path was right, only the timing was wrong.",
                r.nlerpRetimedResidual, r.nlerpResidual);
    if (antipodal)
        panelTextWrapped("symmetry: q = -p, Slerp(q, p, 1-h) takes the other half of the same great circle "
                         "(through -r): no one SLERP to compare with.");
    else
        panelText("symmetry: max |Slerp(p,q,h) - Slerp(q,p,1-h)| = %.2e", r.symmetryResidual);
    if (dot4(s.p(), s.q()) < 0.0 && s.path == Path::Shortest)
        panelTextDisabled("(p.q < 0: each side flips its second key, so the two sides differ by -1: "
                            "the same rotation)");
    // Form 5's exact condition (core/measures.hpp), with q' = q after the path choice.
    panelText("form 5 is SLERP iff log p || log q' and |log p - log q'| <= \xCF\x80:");
    panelText("  |log p x log q'| = %.2e, |log p - log q'| = %.4f (\xCF\x80 = 3.1416), |pq - qp| = %.2e",
                r.form5.logCross, r.form5.logDistance, r.commutatorNorm);
    panelTextColored(r.form5.agrees() ? okColor() : warnColor(), "%s.", form5VerdictText(r.form5.verdict));
    if (!r.form5.agrees())
        panelText("What shows it (its speed may be constant): its path on S^3 is up to %.3f rad of S^3 "
                    "angle from SLERP's at the same h; curvature on S^3: %.3f (SLERP: 1).",
                    r.formResidual[4], r.form5CurvatureMid.value_or(0.0));
    // The branch case: how far it turns (2 |log p - log q'|), not only that it goes round.
    if (r.form5.verdict == Form5Verdict::PrincipalBranch && n.twoKey)
        panelText("Form 5 turns %.0f" DEG " (%.2f turns) where SLERP turns %.0f" DEG ".",
                  2.0 * r.form5.logDistance * kRadToDeg, r.form5.logDistance / M_PI,
                  2.0 * n.twoKey->omega * kRadToDeg);
    ImGui::PopTextWrapPos();
    panelTextDisabled("agrees: residual < %.0e (double rounding through exp/log ~1e-15)",
                        kEquivalenceTolerance);
}

void homeworkTab(const ReadoutNumbers& n, SceneState& s, UiState& ui) {
    // The prompt asks; it does not tell (the closed form is the answer, behind "show answer").
    panelTextWrapped("Homework: for r = (cos(" THETA "/2), u sin(" THETA "/2)), work out r^h in closed form, "
                       "and show that SLERP = p (p^-1 q)^h. Show the answer to check it against exp(h log r).");
    fitField("axis u", 9.0f);
    ImGui::InputScalarN("axis u", ImGuiDataType_Double, ui.hwAxis, 3, nullptr, nullptr, "%.3f");
    fitField("angle " THETA " (deg)");
    ImGui::DragScalar("angle " THETA " (deg)", ImGuiDataType_Double, &ui.hwAngleDeg, 0.5f, nullptr,
                      nullptr, "%.2f");
    fitField("h##hw");
    const double h0 = -1.0, h1 = 2.0;
    ImGui::SliderScalar("h##hw", ImGuiDataType_Double, &ui.hwH, &h0, &h1, "%.3f");
    if (s.isTwoKey() && ImGui::Button("use r = p^-1 q and h of the scene")) {
        const AxisAngle aa = toAxisAngle(inverseUnit(s.p()) * alignForPath(s.p(), s.q(), s.path));
        for (int i = 0; i < 3; ++i) ui.hwAxis[i] = aa.axis[i];
        ui.hwAngleDeg = aa.angleRad * kRadToDeg;
        ui.hwH = s.h;
    }
    const Vec3d axis(ui.hwAxis[0], ui.hwAxis[1], ui.hwAxis[2]);
    const double len = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    if (!(len > 1e-12) || !std::isfinite(len) || !std::isfinite(ui.hwAngleDeg)) {
        panelTextColored(errorColor(), "the axis must be a non-zero vector");
        return;
    }
    const HomeworkNumbers hw = homeworkNumbers(fromAxisAngleDeg(axis, ui.hwAngleDeg), ui.hwH);
    const Quatd& r = hw.r;
    panelText("r            = (%+.6f, %+.6f, %+.6f, %+.6f)", r.w, r.x, r.y, r.z);
    // An angle outside [0, 360] deg names the same r as a principal one, and both r^h below take
    // that one (log's angle is in [0, pi]); the typed angle in the formula would give another.
    const bool outside = ui.hwAngleDeg < 0.0 || ui.hwAngleDeg > 360.0;
    const AxisAngle principal = toAxisAngle(r);
    if (outside)
        panelTextWrapped(THETA " = %.2f" DEG " is outside [0" DEG ", 360" DEG "]: r is %.2f" DEG " about "
                         "(%.3f, %.3f, %.3f), and r^h below is that principal one's", ui.hwAngleDeg,
                         principal.angleRad * kRadToDeg, principal.axis.x, principal.axis.y, principal.axis.z);
    const bool shown = ui.homeworkAnswerShown || ui.teacherMode;
    if (!ui.teacherMode) {
        if (ImGui::Button(shown ? "hide answer" : "show answer")) ui.homeworkAnswerShown = !shown;
        noteRect(ui, "show answer");
    }
    if (!shown) return; // exp(h log r) equals the closed form: it is the answer too
    panelText("exp(h log r) = (%+.6f, %+.6f, %+.6f, %+.6f)", hw.viaExp.w, hw.viaExp.x, hw.viaExp.y, hw.viaExp.z);
    panelText("%s = (%+.6f, %+.6f, %+.6f, %+.6f)", outside ? "principal    " : "closed form  ", hw.closedForm.w,
              hw.closedForm.x, hw.closedForm.y, hw.closedForm.z);
    panelTextColored(hw.difference < 1e-12 ? okColor() : warnColor(), "|difference| = %.2e", hw.difference);
    if (s.isTwoKey()) {
        // The homework's answer: Slerp(p, q, h) = p r^h with r = p^-1 q.
        const Quatd& answer = n.homeworkAnswer;
        ImGui::Separator();
        panelText("p (p^-1 q)^h at the scene's h = %.3f: (%+.4f, %+.4f, %+.4f, %+.4f)", s.h,
                    answer.w, answer.x, answer.y, answer.z);
        panelText("vs the sin formula: |difference| = %.2e", n.homeworkAnswerDifference);
    }
}

} // namespace

void drawReadoutsWindow(SceneState& s, UiState& ui, const RectPx& r) {
    if (r.empty()) return; // hidden, or too small to hold anything (frameLayout: kMinPanelEm)
    ImGui::SetNextWindowPos(ImVec2(r.x0, r.y0));
    ImGui::SetNextWindowSize(ImVec2(r.x1 - r.x0, r.y1 - r.y0));
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
    if (ImGui::Begin("Readouts###readouts", nullptr, fixed)) {
        ImGui::PushTextWrapPos(0.0f); // every text line wraps at the panel's edge
        if (ImGui::BeginTabBar("tabs")) {
            auto flag = [&](int tab) { return ui.selectTab == tab ? ImGuiTabItemFlags_SetSelected : 0; };
            // The numbers `slerpviz report` prints, computed once a frame.
            const ReadoutNumbers n = readoutNumbers(s);
            if (ImGui::BeginTabItem("Live", nullptr, flag(0))) {
                if (s.isTwoKey())
                    twoKeyReadouts(n, s);
                else
                    sequenceReadouts(s);
                methodsTable(n, s);
                if (s.isTwoKey()) equivalenceSummary(n);
                ImGui::EndTabItem();
            }
            if (ImGui::BeginTabItem("Equivalence", nullptr, flag(1))) {
                equivalenceTab(n, s);
                ImGui::EndTabItem();
            }
            if (ImGui::BeginTabItem("Homework", nullptr, flag(2))) {
                homeworkTab(n, s, ui);
                ImGui::EndTabItem();
            }
            ImGui::EndTabBar();
            ui.selectTab = -1;
        }
        ImGui::PopTextWrapPos();
    }
    ImGui::End();
}

} // namespace slerpviz::uidetail
