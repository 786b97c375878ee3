// The table of readouts and the band's rows (see number_band.hpp).
#include "number_band.hpp"

#include "readout_numbers.hpp"

#include <cmath>
#include <cstdio>

namespace slerpviz {

namespace {

// UTF-8 signs (the renderer's font bakes Latin-1 and Greek; the math signs are in DejaVu Sans).
#define OMEGA_UC "\xCE\xA9"
#define OMEGA_LC "\xCF\x89"
#define KAPPA "\xCE\xBA"
#define THETA "\xCE\xB8"
#define DEG "\xC2\xB0"
#define MIDDOT "\xC2\xB7"
#define MINUS "\xE2\x88\x92"
#define NOT_EQUAL "\xE2\x89\xA0"
#define PI "\xCF\x80"
#define INFINITY_SIGN "\xE2\x88\x9E"
#define HALF "\xC2\xBD"

constexpr double kRadToDeg = 180.0 / M_PI;

std::string printed(const char* fmt, double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

// "%.2f" that would read "-0.00" reads "0.00".
std::string fixed(double v, int decimals) {
    if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

BandPiece label(std::string text) { return {std::move(text), BandPiece::Label, std::nullopt}; }
BandPiece value(std::string text, std::optional<Method> m = std::nullopt) {
    return {std::move(text), BandPiece::Value, m};
}

// A label and one value a method, "SLERP 2.97", a dot between them. A SQUAD sequence draws one
// curve: its one value is named so.
BandRow perMethod(const SceneState& s, const ReadoutNumbers& n, std::string name,
                  std::string (*print)(const SceneState&, const MethodNumbers&)) {
    BandRow row{label(std::move(name))};
    const bool squad = isSquad(s);
    for (const MethodNumbers& m : n.methods) {
        if (row.size() > 1) row.push_back({MIDDOT, BandPiece::Separator, std::nullopt});
        row.push_back(value(std::string(squad ? "SQUAD" : shortMethodLabel(m.method)) + " " +
                                print(s, m),
                            m.method));
        if (squad) break;
    }
    return row;
}

std::string speed(const SceneState& s, const MethodNumbers& m) {
    return fixed(m.omega * speedUnit(s).perRad, speedUnit(s).perRad == 1.0 ? 2 : 1);
}
std::string speedRatio(const SceneState&, const MethodNumbers& m) {
    if (!m.omegaMaxOverMin) return "at rest";
    return std::isinf(*m.omegaMaxOverMin) ? std::string(INFINITY_SIGN) : fixed(*m.omegaMaxOverMin, 2);
}
// At rest a curve has no curvature (curvatureS3): a dash, as the Live tab shows it.
std::string kappa(const SceneState&, const MethodNumbers& m) {
    return m.curvature ? fixed(*m.curvature, 2) : std::string("\xE2\x80\x94");
}
std::string norm(const SceneState&, const MethodNumbers& m) { return fixed(m.norm, 3); }

const char* form5Verdict(Form5Verdict v) {
    switch (v) {
    case Form5Verdict::Agrees: return "= SLERP";
    case Form5Verdict::AxesDiffer: return NOT_EQUAL " SLERP: pq " NOT_EQUAL " qp";
    case Form5Verdict::PrincipalBranch: return NOT_EQUAL " SLERP: the angles add past " PI;
    case Form5Verdict::LogOfMinusOne: return NOT_EQUAL " SLERP: log(" MINUS "1) has no axis";
    }
    return "";
}

BandRow twoKeyRow(Readout r, const SceneState& s, const ReadoutNumbers& n) {
    const TwoKeyNumbers& t = *n.twoKey;
    const EquivalenceReport& e = *n.equivalence;
    switch (r) {
    case Readout::CosArc: return {label("cos " OMEGA_UC " = p" MIDDOT "q"), value(fixed(t.cosOmega, 3))};
    case Readout::Arc: return {label(OMEGA_UC), value(fixed(t.omega * kRadToDeg, 1) + DEG)};
    case Readout::Theta:
        return {label(THETA " = 2" OMEGA_UC), value(fixed(2.0 * t.omega * kRadToDeg, 1) + DEG)};
    case Readout::Weights:
        return {label("sin weights"), value("p " + fixed(t.weightP, 3)),
                {MIDDOT, BandPiece::Separator, std::nullopt}, value("q " + fixed(t.weightQ, 3))};
    case Readout::SpeedRatio: return perMethod(s, n, OMEGA_LC " max/min", speedRatio);
    case Readout::Kappa: return perMethod(s, n, KAPPA, kappa);
    case Readout::Symmetry: return {label("symmetry residual"), value(printed("%.1e", e.symmetryResidual))};
    case Readout::NormError:
        return {label("max ||Slerp| " MINUS " 1|"), value(printed("%.1e", e.sinFormulaNormError))};
    case Readout::Form5: return {label("form 5"), value(form5Verdict(e.form5.verdict))};
    case Readout::Form5Kappa:
        return {label(KAPPA " of form 5 at h = " HALF),
                value(e.form5CurvatureMid ? fixed(*e.form5CurvatureMid, 2) : std::string("\xE2\x80\x94"))};    case Readout::Arcs: {
        // From p on S^3, sign-sensitive: q as given and -q, the two arcs of the q and -q slide.
        const Quatd q = s.q(), minusQ(-q.w, -q.x, -q.y, -q.z);
        return {label("S\xC2\xB3 angle from p"), value("to q " + fixed(quatAngle(s.p(), q) * kRadToDeg, 1) + DEG),
                {MIDDOT, BandPiece::Separator, std::nullopt},
                value("to " MINUS "q " + fixed(quatAngle(s.p(), minusQ) * kRadToDeg, 1) + DEG)};
    }
    case Readout::H:
    case Readout::Speed:
    case Readout::Norm: break;
    }
    return {};
}

} // namespace

const std::vector<ReadoutInfo>& readoutTable() {
    static const std::vector<ReadoutInfo> table{
        {Readout::H, "h", "h (t in seconds for a sequence)", false},
        {Readout::CosArc, "cos_Omega", "cos \xCE\xA9 = p.q (q after the path choice)", true},
        {Readout::Arc, "Omega", "\xCE\xA9, the S^3 angle from p to q, in degrees", true},
        {Readout::Theta, "theta", "the rotation's angle \xCE\xB8 = 2\xCE\xA9, in degrees", true},
        {Readout::Weights, "weights", "the two sin weights at h", true},
        {Readout::Speed, "omega", "each shown method's angular speed \xCF\x89 at h", false},
        {Readout::SpeedRatio, "omega_ratio", "each shown method's fastest over slowest \xCF\x89", true},
        {Readout::Kappa, "kappa", "each shown method's curvature \xCE\xBA on S^3 at h", true},
        {Readout::Norm, "norm", "each shown method's |q(h)|", false},
        {Readout::Symmetry, "symmetry", "the symmetry residual max |Slerp(p,q,h) - Slerp(q,p,1-h)|", true},
        {Readout::NormError, "norm_error", "max ||Slerp(h)| - 1| of the sin formula", true},
        {Readout::Form5, "form5", "whether form 5 is SLERP here, and why not", true},
        {Readout::Form5Kappa, "form5_kappa", "form 5's curvature \xCE\xBA at h = 1/2", true},
        {Readout::Arcs, "arcs", "the S^3 angles from p to q and to -q", true},
    };
    return table;
}

const ReadoutInfo& readoutInfo(Readout r) {
    for (const ReadoutInfo& i : readoutTable())
        if (i.readout == r) return i;
    return readoutTable().front(); // every enumerator is in the table (number_band_test)
}

std::optional<Readout> readoutNamed(const std::string& name) {
    for (const ReadoutInfo& i : readoutTable())
        if (name == i.name) return i.readout;
    return std::nullopt;
}

std::string readoutNameList() {
    std::string out;
    for (const ReadoutInfo& i : readoutTable())
        out += std::string(out.empty() ? "" : ", ") + i.name;
    return out;
}

std::optional<std::vector<Readout>> readoutsFromList(const std::string& commaList,
                                                     std::string& error) {
    std::vector<Readout> out;
    for (const std::string& name : commaSeparated(commaList)) {
        const std::optional<Readout> r = readoutNamed(name);
        if (!r) {
            error = (name.empty() ? std::string("an empty name") : "unknown readout \"" + name + "\"") +
                    " (expected " + readoutNameList() + ")";
            return std::nullopt;
        }
        out.push_back(*r);
    }
    return out;
}

std::vector<Readout> defaultBand(const SceneState& s) {
    if (!s.isTwoKey()) return {Readout::Speed};
    return {Readout::Speed, Readout::SpeedRatio, Readout::Kappa};
}

std::vector<BandRow> bandRows(const SceneState& s) {
    std::vector<BandRow> rows;
    if (s.band.empty() || s.sequence.keys.size() < 2) return rows;
    const ReadoutNumbers n = readoutNumbers(s);
    for (Readout r : s.band) {
        if (readoutInfo(r).twoKeys && !n.twoKey) continue;
        switch (r) {
        case Readout::H:
            rows.push_back({label(s.isTwoKey() ? "h" : "t"),
                            value(s.isTwoKey() ? fixed(s.h, 2) : fixed(s.h, 2) + " s")});
            break;
        case Readout::Speed: {
            const std::string unit = speedUnit(s).perRad == 1.0 ? "" : std::string(" [") + speedUnit(s).name + "]";
            rows.push_back(perMethod(s, n, OMEGA_LC + unit, speed));
            break;
        }
        case Readout::Norm: rows.push_back(perMethod(s, n, "|q(h)|", norm)); break;
        default: rows.push_back(twoKeyRow(r, s, n)); break;
        }
    }
    return rows;
}

} // namespace slerpviz
