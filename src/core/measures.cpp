// Sampling, angular speed, curvature and the equivalence report.
#include "measures.hpp"

#include <algorithm>
#include <cmath>

namespace slerpviz {

namespace {

Quatd unitOrSelf(const Quatd& q) {
    const auto n = safeNormalize(q);
    return n ? *n : q;
}

} // namespace

Vec3d rotateVector(const Quatd& q, const Vec3d& v) { return unitOrSelf(q) * v; }

double angularSpeed(Method m, const Quatd& p, const Quatd& q, double h, const InterpOptions& opt) {
    constexpr double d = 1e-5;
    const Quatd a = unitOrSelf(interpolate(m, p, q, h - d, opt));
    const Quatd b = unitOrSelf(interpolate(m, p, q, h + d, opt));
    return rotationAngleBetween(a, b) / (2.0 * d);
}

namespace {
double cosOmega(const Quatd& p, const Quatd& q, Path path) {
    const double c = dot4(p, q);
    return std::clamp(path == Path::Shortest ? std::abs(c) : c, -1.0, 1.0);
}
} // namespace

double slerpSpeedClosedForm(const Quatd& p, const Quatd& q, Path path) {
    // Omega = quatAngle to the path-aligned q; the rotation turns at 2 Omega. As given with
    // Omega > pi/2 the quaternion goes the long way: the rotation angle runs past pi, still at
    // 2 Omega per unit h.
    return 2.0 * quatAngle(p, alignForPath(p, q, path));
}

double nlerpSpeedClosedForm(const Quatd& p, const Quatd& q, double h, Path path) {
    const double c = cosOmega(p, q, path);
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const double den = (1 - h) * (1 - h) + 2 * h * (1 - h) * c + h * h;
    return 2.0 * s / den;
}

std::optional<double> speedClosedForm(Method m, const Quatd& p, const Quatd& q, double h,
                                      const InterpOptions& opt) {
    switch (m) {
    case Method::Lerp:
    case Method::Nlerp: return nlerpSpeedClosedForm(p, q, h, opt.path);
    case Method::Slerp:
    case Method::Form1:
    case Method::Form2:
    case Method::Form3:
    case Method::Form4: return slerpSpeedClosedForm(p, q, opt.path);
    default: return std::nullopt;
    }
}

Quatd signedLike(const Quatd& x, const Quatd& ref) {
    const bool comparable = norm4(x) >= 0.5 && norm4(ref) >= 0.5;
    return comparable && dot4(x, ref) < 0.0 ? -x : x;
}

void continueSigns(std::vector<Quatd>& xs) {
    for (size_t i = 1; i < xs.size(); ++i) xs[i] = signedLike(xs[i], xs[i - 1]);
}

std::vector<Sample> sampleMethod(Method m, const Quatd& p, const Quatd& q, int steps,
                                 const InterpOptions& opt, double h0, double h1) {
    steps = std::max(1, steps);
    std::vector<Sample> out;
    out.reserve(static_cast<size_t>(steps) + 1);
    for (int i = 0; i <= steps; ++i) {
        Sample s;
        s.h = h0 + (h1 - h0) * double(i) / double(steps);
        s.q = interpolate(m, p, q, s.h, opt);
        s.angleFromP = rotationAngleBetween(p, unitOrSelf(s.q));
        s.omega = angularSpeed(m, p, q, s.h, opt);
        out.push_back(s);
    }
    return out;
}

std::vector<Vec3d> traceAxis(const std::vector<Sample>& samples, const Vec3d& bodyAxis) {
    std::vector<Vec3d> out;
    out.reserve(samples.size());
    const Vec3d axis = glm::normalize(bodyAxis);
    for (const Sample& s : samples) out.push_back(rotateVector(s.q, axis));
    return out;
}

namespace {

// kappa of a space curve in R^4 from c' and c'': sqrt(|c'|^2 |c''|^2 - (c'.c'')^2) / |c'|^3.
// Scaled by |c'| first, so that tiny velocities (keys 1e-8 rad apart) do not underflow.
std::optional<double> curvatureOf(const Quatd& v, const Quatd& a) {
    const double n = norm4(v);
    if (!(n > 0.0) || !std::isfinite(n)) return std::nullopt;
    const Quatd u = v * (1.0 / n), b = a * (1.0 / (n * n));
    const double bb = dot4(b, b), ub = dot4(u, b);
    return std::sqrt(std::max(0.0, bb - ub * ub));
}

Quatd pure(const Vec3d& v) { return Quatd(0.0, v.x, v.y, v.z); }

} // namespace

std::optional<double> form5Curvature(const Quatd& p, const Quatd& q, Path path) {
    const Quatd la = quatLog(p), lb = quatLog(alignForPath(p, q, path));
    const Vec3d a(la.x, la.y, la.z), d(lb.x - la.x, lb.y - la.y, lb.z - la.z);
    const double n = glm::length(d);
    if (!(n >= kRestAngle)) return std::nullopt;
    const double bend = glm::length(glm::cross(a, d / n)) / n; // |A x D| / |D|^2, scaled first
    return std::sqrt(1.0 + 4.0 * bend * bend);
}

std::optional<double> eulerLerpCurvature(const Quatd& p, const Quatd& q, double h,
                                         const InterpOptions& opt) {
    // The angles as eulerLerp takes them (the same wrap of each difference).
    const Vec3d ep = toEuler(p, opt.eulerOrder), eq = toEuler(q, opt.eulerOrder);
    Vec3d d = eq - ep;
    if (opt.path == Path::Shortest)
        for (int i = 0; i < 3; ++i) d[i] = std::remainder(d[i], 2.0 * M_PI);
    const char* letters = eulerOrderName(opt.eulerOrder);
    Quatd r[3], u[3];
    for (int k = 0; k < 3; ++k) {
        Vec3d e(0.0);
        e[letters[k] - 'X'] = 1.0;
        r[k] = fromAxisAngleRad(e, ep[k] + h * d[k]);
        u[k] = pure(e * (0.5 * d[k]));
    }
    // c = R0 R1 R2 (the sign does not change kappa).
    const Quatd v = u[0] * r[0] * r[1] * r[2] + r[0] * u[1] * r[1] * r[2] + r[0] * r[1] * u[2] * r[2];
    const Quatd acc = u[0] * u[0] * r[0] * r[1] * r[2] + r[0] * u[1] * u[1] * r[1] * r[2] +
                      r[0] * r[1] * u[2] * u[2] * r[2] +
                      2.0 * (u[0] * r[0] * u[1] * r[1] * r[2] + u[0] * r[0] * r[1] * u[2] * r[2] +
                             r[0] * u[1] * r[1] * u[2] * r[2]);
    return curvatureOf(v, acc);
}

std::optional<double> curvatureS3(Method m, const Quatd& p, const Quatd& q, double h,
                                  const InterpOptions& opt) {
    const Quatd qa = alignForPath(p, q, opt.path);
    const double omega = quatAngle(p, qa);
    const bool rest = omega < kRestAngle;
    switch (m) {
    case Method::Lerp: return rest ? std::nullopt : std::optional<double>(0.0);
    case Method::Nlerp:
    case Method::NlerpRetimed:
        // q' = -p: the lerp (1 - 2h) p normalises to p, then -p: one rotation, no curve.
        return rest || omega > M_PI - kRestAngle ? std::nullopt : std::optional<double>(1.0);
    case Method::Slerp: // at Omega = pi slerpSin takes one great circle through p and -p
    case Method::Form1:
    case Method::Form2:
    case Method::Form3:
    case Method::Form4: return rest ? std::nullopt : std::optional<double>(1.0);
    case Method::Form5: return form5Curvature(p, q, opt.path);
    case Method::EulerLerp: return eulerLerpCurvature(p, q, h, opt);
    }
    return std::nullopt;
}

Form5Condition form5Condition(const Quatd& p, const Quatd& q, Path path) {
    Form5Condition c;
    const Quatd qa = alignForPath(p, q, path);
    const Quatd lp = quatLog(p), lq = quatLog(qa);
    c.logP = {lp.x, lp.y, lp.z};
    c.logQ = {lq.x, lq.y, lq.z};
    c.logDistance = glm::length(c.logP - c.logQ);
    c.logCross = glm::length(glm::cross(c.logP, c.logQ));
    // Tolerances: logs are at most pi long; 1e-9 as for the residuals. The branch test has
    // room either side (with the short arc the distance is <= pi/2 or >= 3 pi/2).
    const bool parallel = c.logCross < 1e-9;
    const bool within = c.logDistance <= M_PI + 1e-9;
    auto minusOne = [](const Quatd& r) { return r.w < 0 && std::abs(r.w + 1.0) < 1e-12; };
    if (parallel && within) c.verdict = Form5Verdict::Agrees;
    else if (minusOne(p) || minusOne(qa)) c.verdict = Form5Verdict::LogOfMinusOne;
    else if (!parallel) c.verdict = Form5Verdict::AxesDiffer;
    else c.verdict = Form5Verdict::PrincipalBranch;
    return c;
}

const char* form5VerdictText(Form5Verdict v) {
    switch (v) {
    case Form5Verdict::Agrees:
        return "log p and log q' are parallel and |log p - log q'| <= pi: form 5 is SLERP";
    case Form5Verdict::AxesDiffer:
        return "p and q' do not commute (their logs are not parallel): p^(1-h) q'^h leaves the "
               "great circle";
    case Form5Verdict::PrincipalBranch:
        return "p and q' share an axis, but their logs point opposite ways and their angles add past "
               "pi: p^(1-h) q'^h turns the long way round, by 2 |log p - log q'| where SLERP turns "
               "2 Omega (the principal log's branch; 288 and 72 deg about z: 576 deg against 144)";
    case Form5Verdict::LogOfMinusOne:
        return "p or q' is -1, whose log has no axis (taken as pi about x): form 5 leaves the "
               "other key's axis";
    }
    return "";
}

EquivalenceReport equivalenceReport(const Quatd& p, const Quatd& q, int steps, Path path) {
    EquivalenceReport rep;
    rep.steps = std::max(1, steps);
    const InterpOptions opt{path, EulerOrder::XYZ};
    const Quatd qa = alignForPath(p, q, path);
    const Quatd comm = p * qa - qa * p;
    rep.commutatorNorm = norm4(comm);
    rep.pqCommute = rep.commutatorNorm < kEquivalenceTolerance;
    for (int i = 0; i <= rep.steps; ++i) {
        const double h = double(i) / rep.steps;
        const Quatd ref = slerpReference(p, qa, h, Path::AsGiven);
        for (int f = 0; f < 5; ++f) {
            const Quatd v = interpolate(Method(int(Method::Form1) + f), p, q, h, opt);
            rep.formResidual[f] = std::max(rep.formResidual[f], quatAngle(ref, v));
        }
        const Quatd s = slerpSin(p, qa, h);
        rep.sinFormulaResidual = std::max(rep.sinFormulaResidual, quatAngle(ref, s));
        rep.sinFormulaNormError = std::max(rep.sinFormulaNormError, std::abs(norm4(s) - 1.0));
        rep.nlerpResidual = std::max(rep.nlerpResidual, quatAngle(ref, interpolate(Method::Nlerp, p, q, h, opt)));
        rep.nlerpRetimedResidual =
            std::max(rep.nlerpRetimedResidual, quatAngle(ref, interpolate(Method::NlerpRetimed, p, q, h, opt)));
        const Quatd back = slerpSin(qa, p, 1.0 - h);
        rep.symmetryResidual = std::max(rep.symmetryResidual, quatAngle(s, back));
    }
    rep.form5 = form5Condition(p, q, path);
    rep.form5CurvatureMid = curvatureS3(Method::Form5, p, q, 0.5, opt);
    return rep;
}

} // namespace slerpviz
