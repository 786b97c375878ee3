// The editor of one key (axis-angle, Euler angles, raw w,x,y,z or typed text in the command
// line's forms): p and q use it, and so does
// the selected key of a sequence. The arcball drag of the object (app/window_input.cpp) edits
// the same key, s.selectedKey. Typed text lives in a KeyEditBuffer, so a half-typed entry never
// puts a NaN in the scene.
#include "ui_common.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

namespace slerpviz::uidetail {

namespace {

// Rounding noise (|v| < 1e-12, e.g. -1e-17 from a conversion) shown as 0, not "-0.000"; larger
// values are kept exactly, since editing one field applies the others as they stand.
double clean(double v) { return std::abs(v) < 1e-12 ? 0.0 : v; }

void fillBuffer(KeyEditBuffer& b, int key, const Quatd& q, EulerOrder order) {
    const AxisAngle aa = toAxisAngle(q);
    b.key = key;
    for (int i = 0; i < 3; ++i) b.axis[i] = clean(aa.axis[i]);
    b.angleDeg = clean(aa.angleRad * kRadToDeg);
    const Vec3d e = toEuler(q, order);
    for (int i = 0; i < 3; ++i) b.eulerDeg[i] = clean(e[i] * kRadToDeg);
    b.raw[0] = clean(q.w);
    b.raw[1] = clean(q.x);
    b.raw[2] = clean(q.y);
    b.raw[3] = clean(q.z);
    // The text form shows the key as axis@angle, itself a form the field takes.
    std::snprintf(b.text, sizeof b.text, "%.4g,%.4g,%.4g@%.4g", clean(aa.axis.x), clean(aa.axis.y),
                  clean(aa.axis.z), clean(aa.angleRad * kRadToDeg));
    b.error.clear();
    b.synced = q;
    b.syncedOrder = order;
}

bool sameQuat(const Quatd& a, const Quatd& b) {
    return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}

} // namespace

// One key's editor. Returns true when the key changed.
bool keyEditor(const char* label, const char* name, SceneState& s, UiState& ui, KeyEditBuffer& b,
               int key) {
    Quatd& q = s.sequence.keys[size_t(key)].q;
    if (b.key != key || !sameQuat(b.synced, q) || b.syncedOrder != ui.editEulerOrder)
        fillBuffer(b, key, q, ui.editEulerOrder);

    ImGui::PushID(label);
    panelTextUnformatted(label);
    bool changed = false;
    std::optional<Quatd> next;
    switch (ui.editMode) {
    case KeyEditMode::AxisAngle: {
        fitField("axis", 9.0f);
        const bool a = ImGui::InputScalarN("axis", ImGuiDataType_Double, b.axis, 3, nullptr,
                                           nullptr, "%.3f");
        noteRect(ui, std::string(name) + " axis");
        fitField("angle (deg)");
        const bool g = ImGui::DragScalar("angle (deg)", ImGuiDataType_Double, &b.angleDeg, 0.5f,
                                         nullptr, nullptr, "%.2f");
        noteRect(ui, std::string(name) + " angle");
        if (a || g) {
            const Vec3d axis(b.axis[0], b.axis[1], b.axis[2]);
            const double len = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
            if (!(len > 1e-12) || !std::isfinite(len) || !std::isfinite(b.angleDeg))
                b.error = "zero-length axis: not applied (key unchanged)";
            else
                next = fromAxisAngleDeg(axis, b.angleDeg);
        }
        break;
    }
    case KeyEditMode::Euler: {
        char lbl[32];
        std::snprintf(lbl, sizeof lbl, "%s (deg)", eulerOrderName(ui.editEulerOrder));
        fitField(lbl, 9.0f);
        const bool edited = ImGui::DragScalarN(lbl, ImGuiDataType_Double, b.eulerDeg, 3, 0.5f,
                                               nullptr, nullptr, "%.1f");
        noteRect(ui, std::string(name) + " euler");
        if (edited) {
            const Vec3d e(b.eulerDeg[0] * kDegToRad, b.eulerDeg[1] * kDegToRad,
                          b.eulerDeg[2] * kDegToRad);
            if (std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.z))
                next = fromEuler(e, ui.editEulerOrder);
            else
                b.error = "angles must be finite numbers";
        }
        break;
    }
    case KeyEditMode::Raw: {
        fitField("w,x,y,z", 12.0f);
        const bool edited = ImGui::InputScalarN("w,x,y,z", ImGuiDataType_Double, b.raw, 4,
                                                nullptr, nullptr, "%.4f");
        noteRect(ui, std::string(name) + " raw");
        if (edited) {
            const auto unit = safeNormalize(Quatd(b.raw[0], b.raw[1], b.raw[2], b.raw[3]));
            if (!unit)
                b.error = "zero-length quaternion: not applied (key unchanged)";
            else
                next = *unit;
        }
        const double n = std::sqrt(b.raw[0] * b.raw[0] + b.raw[1] * b.raw[1] +
                                   b.raw[2] * b.raw[2] + b.raw[3] * b.raw[3]);
        const bool normalise = ImGui::Button("normalise");
        noteRect(ui, std::string(name) + " normalise");
        if (normalise) {
            if (auto unit = safeNormalize(Quatd(b.raw[0], b.raw[1], b.raw[2], b.raw[3]))) {
                b.raw[0] = unit->w;
                b.raw[1] = unit->x;
                b.raw[2] = unit->y;
                b.raw[3] = unit->z;
                next = *unit;
            } else {
                b.error = "zero-length quaternion: cannot normalise";
            }
        }
        ImGui::SameLine();
        // |input| - 1 beyond 1e-9 is what parseRotation also calls "not unit".
        if (std::isfinite(n) && std::fabs(n - 1.0) > 1e-9 && n > 0.0)
            panelTextColored(warnColor(), "|input| = %.4f, used normalised", n);
        else if (n > 0.0)
            panelTextDisabled("|input| = 1");
        break;
    }
    case KeyEditMode::Text: {
        fitField("text", 12.0f);
        const bool entered = ImGui::InputTextWithHint("text", "z@90, euler:XYZ:30,40,50, xyzw:...",
                                                      b.text, sizeof b.text,
                                                      ImGuiInputTextFlags_EnterReturnsTrue);
        noteRect(ui, std::string(name) + " text");
        // Applied on Enter, not as typed: "z@9" on the way to "z@90" is no rotation to show.
        if (entered) {
            const ParsedRotation r = parseRotation(b.text);
            if (r.ok)
                next = r.q;
            else
                b.error = r.error + " (key unchanged)";
        }
        break;
    }
    }
    if (next) {
        q = *next;
        b.synced = q;
        b.error.clear();
        changed = true;
    }
    if (!b.error.empty()) panelTextColored(errorColor(), "%s", b.error.c_str());
    panelTextDisabled("= (%.4f, %.4f, %.4f, %.4f)", q.w, q.x, q.y, q.z);
    ImGui::PopID();
    return changed;
}

} // namespace slerpviz::uidetail
