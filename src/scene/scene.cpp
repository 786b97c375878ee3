// Orientation of the object for a scene: the two-key case and sequences share one path.
#include "scene.hpp"

#include "io/quote.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace slerpviz {

void hRange(const SceneState& s, double& hMin, double& hMax) {
    if (s.isTwoKey()) {
        hMin = s.extrapolate ? -0.5 : 0.0;
        hMax = s.extrapolate ? 1.5 : 1.0;
    } else {
        hMin = s.tMin();
        hMax = s.tMax();
    }
}

bool isSquad(const SceneState& s) { return !s.isTwoKey() && s.sequenceKind == SequenceMethod::Squad; }

std::vector<Method> shownMethods(const SceneState& s) {
    if (!isSquad(s)) return s.methods;
    if (s.methods.empty()) return {};
    return {s.methods.front()};
}

SpeedUnit speedUnit(const SceneState& s) {
    constexpr double kDeg = 180.0 / M_PI;
    if (!s.isTwoKey()) return {kDeg, "deg/s"};
    if (s.durationSec > 0.0) return {kDeg / s.durationSec, "deg/s"};
    return {};
}

Vec3d unitTraceAxis(const SceneState& s) {
    const double n = glm::length(s.traceAxis);
    if (!(n > 1e-12) || !std::isfinite(n)) return {1, 0, 0};
    return s.traceAxis / n;
}

SequenceOptions sequenceOptions(const SceneState& s, Method m) {
    SequenceOptions opt;
    opt.method = m;
    opt.kind = s.isTwoKey() ? SequenceMethod::Piecewise : s.sequenceKind;
    opt.signAlign = s.signAlign;
    opt.interp = s.interpOptions();
    return opt;
}

namespace {

// h is the lesson's parameter directly (times of p, q are 0 and 1 by construction); no sign
// alignment here: the path option alone decides the arc.
Quatd twoKeyAt(Method m, const Quatd& p, const Quatd& q, double t0, double t1, double h,
               const InterpOptions& interp) {
    return interpolate(m, p, q, (h - t0) / (t1 - t0), interp);
}

} // namespace

Quatd orientationAt(const SceneState& s, Method m, double h) {
    const SequenceOptions opt = sequenceOptions(s, m);
    if (s.isTwoKey()) return twoKeyAt(m, s.p(), s.q(), s.tMin(), s.tMax(), h, opt.interp);
    return evaluateSequence(s.sequence, h, opt);
}

PreparedOrientation::PreparedOrientation(const SceneState& s, Method m)
    : method_(m), interp_(s.interpOptions()), p_(s.p()), q_(s.q()), t0_(s.tMin()), t1_(s.tMax()) {
    if (!s.isTwoKey()) sequence_.emplace(s.sequence, sequenceOptions(s, m));
}

Quatd PreparedOrientation::at(double h) const {
    if (sequence_) return sequence_->evaluate(h);
    return twoKeyAt(method_, p_, q_, t0_, t1_, h, interp_);
}

DrawnPath drawnPath(const PreparedOrientation& at, std::vector<double> hs) {
    DrawnPath d;
    d.hs = std::move(hs);
    d.xs.reserve(d.hs.size());
    for (double h : d.hs) d.xs.push_back(at.at(h));
    continueSigns(d.xs);
    return d;
}

Quatd DrawnPath::onPath(double h, const Quatd& q) const {
    if (hs.empty()) return q;
    size_t i = size_t(std::lower_bound(hs.begin(), hs.end(), h) - hs.begin());
    if (i == hs.size() || (i > 0 && h - hs[i - 1] < hs[i] - h)) --i;
    return signedLike(q, xs[i]);
}

} // namespace slerpviz

namespace slerpviz {

const std::vector<ViewName>& viewNames() {
    static const std::vector<ViewName> names{
        {"scene", &ViewSet::object, &ViewSet::sphere, ViewName::Main},
        {"object", &ViewSet::object, nullptr, ViewName::Part},
        {"sphere", &ViewSet::sphere, nullptr, ViewName::Part},
        {"s3", &ViewSet::s3, nullptr, ViewName::Main},
        {"graph", &ViewSet::graph, nullptr, ViewName::Main},
        {"components", &ViewSet::components, nullptr, ViewName::Main},
        {"controls", &ViewSet::controls, nullptr, ViewName::Panel},
        {"readouts", &ViewSet::readouts, nullptr, ViewName::Panel},
    };
    return names;
}

std::string viewNameList(bool withPanels) {
    std::string out;
    for (const ViewName& n : viewNames())
        if (withPanels || !n.panel()) out += (out.empty() ? "" : ", ") + std::string(n.name);
    return out;
}

bool turnOnView(ViewSet& v, const std::string& name, bool withPanels) {
    for (const ViewName& n : viewNames()) {
        if (name != n.name || (n.panel() && !withPanels)) continue;
        v.*n.member = true;
        if (n.alsoMember) v.*n.alsoMember = true;
        return true;
    }
    return false;
}

void addViews(ViewSet& into, const ViewSet& more) {
    for (const ViewName& n : viewNames())
        if (more.*n.member) into.*n.member = true;
}

bool anyView(const ViewSet& v) {
    for (const ViewName& n : viewNames())
        if (v.*n.member) return true;
    return false;
}

std::vector<std::string> shownViewNames(const ViewSet& v) {
    std::vector<std::string> out;
    for (const ViewName& n : viewNames()) {
        if (n.panel() || !(v.*n.member) || (n.alsoMember && !(v.*n.alsoMember))) continue;
        // "object" and "sphere" only when "scene" did not already say both.
        if (n.kind == ViewName::Part && v.object && v.sphere) continue;
        out.push_back(n.name);
    }
    return out;
}

std::optional<ViewSet> viewsFromNames(const std::vector<std::string>& names, const ViewSet& base,
                                      std::string& error) {
    ViewSet v = base;
    for (const ViewName& n : viewNames())
        if (!n.panel()) v.*n.member = false;
    for (const std::string& name : names) {
        if (!turnOnView(v, name, false)) {
            error = "unknown view " + quotedValue(name) + " (expected " + viewNameList(false) + ")";
            return std::nullopt;
        }
    }
    if (names.empty()) {
        error = "no view named (expected a list of " + viewNameList(false) + ")";
        return std::nullopt;
    }
    return v;
}

std::vector<std::string> commaSeparated(const std::string& commaList) {
    std::vector<std::string> names;
    for (size_t a = 0; a <= commaList.size();) {
        const size_t b = std::min(commaList.find(',', a), commaList.size());
        std::string name = commaList.substr(a, b - a);
        const size_t first = name.find_first_not_of(" \t"), last = name.find_last_not_of(" \t");
        names.push_back(first == std::string::npos ? "" : name.substr(first, last - first + 1));
        a = b + 1;
    }
    return names;
}

std::optional<ViewSet> viewsFromList(const std::string& commaList, const ViewSet& base, std::string& error) {
    const std::vector<std::string> names = commaSeparated(commaList);
    for (const std::string& name : names)
        if (name.empty()) {
            error = "empty view name in " + quotedValue(commaList) + " (expected a comma-separated list of " +
                    viewNameList(false) + ")";
            return std::nullopt;
        }
    return viewsFromNames(names, base, error);
}

} // namespace slerpviz
