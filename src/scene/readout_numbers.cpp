#include "readout_numbers.hpp"

#include "core/quat_functions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slerpviz {

HomeworkNumbers homeworkNumbers(const Quatd& r, double h) {
    HomeworkNumbers n;
    n.r = r;
    n.h = h;
    n.closedForm = powClosedForm(r, h);
    n.viaExp = quatPow(r, h);
    n.difference = diffNorm(n.closedForm, n.viaExp);
    return n;
}

namespace {

std::array<AntipodalForm, 5> antipodalForms(const Quatd& p, const Quatd& q, const InterpOptions& opt,
                                            const Quatd& r, int steps) {
    std::array<AntipodalForm, 5> out{};
    steps = std::max(1, steps);
    for (int f = 0; f < 5; ++f) {
        const Method m = Method(int(Method::Form1) + f);
        AntipodalForm& a = out[size_t(f)];
        const Quatd mid = interpolate(m, p, q, 0.5, opt);
        const Quatd off = mid - dot4(mid, p) * p; // its part orthogonal to p
        a.through = safeNormalize(off).value_or(mid);
        for (int i = 0; i <= steps; ++i) {
            const double h = double(i) / steps;
            const Quatd circle = std::cos(h * M_PI) * p + std::sin(h * M_PI) * a.through;
            a.residual = std::max(a.residual, quatAngle(circle, interpolate(m, p, q, h, opt)));
        }
        const double d = dot4(a.through, r);
        a.sameCircle = std::abs(d) > 1.0 - 1e-9;
        a.sameWay = d > 1.0 - 1e-9;
    }
    return out;
}

} // namespace

ReadoutNumbers readoutNumbers(const SceneState& s, int equivalenceSteps) {
    ReadoutNumbers out;
    out.h = s.h;
    const bool two = s.isTwoKey();
    const InterpOptions opt = s.interpOptions();
    if (two) {
        TwoKeyNumbers t;
        t.p = s.p();
        t.q = alignForPath(t.p, s.q(), s.path);
        t.flipped = s.path == Path::Shortest && dot4(t.p, s.q()) < 0.0;
        t.cosOmega = dot4(t.p, t.q);
        t.omega = quatAngle(t.p, t.q);
        const double sinOmega = std::sin(t.omega);
        // sin(Omega) below ~1e-12: the weights' limits (1-h, h) are what slerpSin uses.
        t.sinOmegaZero = !(sinOmega > 1e-12);
        t.weightP = t.sinOmegaZero ? 1.0 - s.h : std::sin((1.0 - s.h) * t.omega) / sinOmega;
        t.weightQ = t.sinOmegaZero ? s.h : std::sin(s.h * t.omega) / sinOmega;
        t.rawLerpNorm = norm4(lerpRaw(t.p, t.q, s.h));
        // Omega = pi to rounding (q' = -p): the same 1e-12 as sin Omega's.
        t.antipodal = t.sinOmegaZero && t.cosOmega < 0.0;
        if (t.antipodal) {
            t.circleThrough = orthogonalTo(t.p);
            t.weightP = std::cos(s.h * M_PI);
            t.weightQ = std::sin(s.h * M_PI);
            out.antipodalForms = antipodalForms(t.p, s.q(), opt, t.circleThrough, equivalenceSteps);
        }
        out.twoKey = t;
        out.equivalence = equivalenceReport(s.p(), s.q(), equivalenceSteps, s.path);
        out.homework = homeworkNumbers(inverseUnit(t.p) * t.q, s.h);
        out.homeworkAnswer = t.p * out.homework->closedForm;
        out.homeworkAnswerDifference = diffNorm(out.homeworkAnswer, slerpSin(t.p, t.q, s.h));
    }
    for (Method m : s.methods) {
        MethodNumbers n;
        n.method = m;
        n.q = orientationAt(s, m, s.h);
        n.norm = norm4(n.q);
        if (two) {
            n.omega = angularSpeed(m, s.p(), s.q(), s.h, opt);
            n.curvature = curvatureS3(m, s.p(), s.q(), s.h, opt);
            // 64 intervals: the ratio of a smooth speed curve is resolved to well under 1 %.
            double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
            for (const Sample& smp : sampleMethod(m, s.p(), s.q(), 64, opt, 0.0, 1.0)) {
                lo = std::min(lo, smp.omega);
                hi = std::max(hi, smp.omega);
            }
            // Below 1e-9 rad per unit h the keys coincide (or the speed vanishes): no ratio.
            if (hi >= 1e-9)
                n.omegaMaxOverMin = lo < 1e-9 * hi ? std::numeric_limits<double>::infinity() : hi / lo;
        } else {
            n.omega = sequenceSpeed(s.sequence, sequenceOptions(s, m), s.h, +1);
        }
        out.methods.push_back(n);
    }
    return out;
}

} // namespace slerpviz
