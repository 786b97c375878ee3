// The interpolation methods of the lesson, each under an honest name. Templates over the scalar
// so that tests run them in float and double.
//
// Preconditions: p and q are unit quaternions (the parsers normalise). h outside [0, 1]
// extrapolates. No method ever returns NaN for finite unit inputs.
#pragma once

#include "quat.hpp"
#include "quat_functions.hpp"
#include "rotation.hpp"

#include <array>
#include <optional>
#include <string_view>
#include <type_traits>

namespace slerpviz {

enum class Method {
    Lerp,      // raw component-wise (1-h)p + h q, NOT normalised: its norm dips, part of the lesson
    Nlerp,     // normalised lerp: right path on S^3, wrong (non-constant) speed
    Slerp,     // sin-weighted spherical lerp: constant angular speed
    EulerLerp, // component-wise lerp of Euler angles: what students try first
    Form1,     // p (p^-1 q)^h
    Form2,     // (p q^-1)^(1-h) q
    Form3,     // (q p^-1)^h p
    Form4,     // q (q^-1 p)^(1-h)
    Form5,     // p^(1-h) q^h: SLERP only under form5Condition (measures.hpp)
    NlerpRetimed, // NLERP at a corrected h (a cubic in h, as game engines do): SLERP's timing, cheaply
};
inline constexpr std::array<Method, 10> kMethods{
    Method::Lerp,  Method::Nlerp, Method::Slerp, Method::EulerLerp, Method::Form1,
    Method::Form2, Method::Form3, Method::Form4, Method::Form5,     Method::NlerpRetimed};

// CLI / file name: "lerp", "nlerp", "slerp", "euler", "form1".."form5".
const char* methodName(Method m);
// Longer label for legends and panels, e.g. "SLERP", "form 5: p^(1-h) q^h".
const char* methodLabel(Method m);
// The short name for narrow places (the panels' grid and tables, the graph's legend, the strip):
// "form 1", not its formula; methodLabel() has the formula.
const char* shortMethodLabel(Method m);
std::optional<Method> parseMethod(std::string_view name);

// Shortest: if p.q < 0, q is replaced by -q first (same rotation, short arc). AsGiven: the
// quaternions are used as they are, which takes the long way round when p.q < 0.
enum class Path { Shortest, AsGiven };

struct InterpOptions {
    Path path = Path::Shortest;
    EulerOrder eulerOrder = EulerOrder::XYZ; // for Method::EulerLerp only
};

// q as it will be used against p, after the path choice.
template <class T> Quat<T> alignForPath(const Quat<T>& p, const Quat<T>& q, Path path) {
    return (path == Path::Shortest && dot4(p, q) < T(0)) ? -q : q;
}

template <class T> Quat<T> lerpRaw(const Quat<T>& p, const Quat<T>& q, T h) {
    const T a = T(1) - h;
    return Quat<T>(a * p.w + h * q.w, a * p.x + h * q.x, a * p.y + h * q.y, a * p.z + h * q.z);
}

// Normalised lerp. Where the lerp passes through 0 (q = -p as given, at h = 1/2) the direction is
// undefined; the limit from below (p) is returned, so the result stays a unit quaternion.
template <class T> Quat<T> nlerp(const Quat<T>& p, const Quat<T>& q, T h) {
    const Quat<T> l = lerpRaw(p, q, h);
    const T n = norm4(l);
    if (!(n > std::numeric_limits<T>::min())) return p;
    return Quat<T>(l.w / n, l.x / n, l.y / n, l.z / n);
}

// A unit quaternion orthogonal to p (for the antipodal case, where every great circle through p
// and -p is a SLERP path; this picks one deterministically).
template <class T> Quat<T> orthogonalTo(const Quat<T>& p) {
    // (-x, w, -z, y) = p * i is orthogonal to p for every p.
    return Quat<T>(-p.x, p.w, -p.z, p.y);
}

// SLERP by the sin-weighted formula. Omega comes from the chord lengths a = |p - q| and
// b = |p + q| (a^2 + b^2 = 4 for unit p, q): Omega/2 = asin(a/2) = acos(b/2), and asin is taken of
// the smaller of a/2, b/2 (<= 1/sqrt(2), where asin is well conditioned: acos(p.q) would lose half
// the digits near p.q = +-1, and one asin costs less than the atan2 it replaces).
// sin(Omega) = a b / 2 exactly for unit p, q (one sin fewer). In float the weighted sum is formed
// in double: one rounding at the end instead of three, worth ~0.6e-7 rad of the 3e-7 budget.
// Exact at dot = 0; at Omega = 0 (p = q) the weights' limits (1-h, h) are used; at Omega = pi
// (q = -p as given) the path through orthogonalTo(p) is taken. No NaN anywhere.
template <class T> Quat<T> slerpSin(const Quat<T>& p, const Quat<T>& q, T h) {
    using Acc = std::conditional_t<std::is_same_v<T, float>, double, T>;
    const T a = diffNorm(p, q), b = sumNorm(p, q);
    const T omega = a <= b ? T(2) * std::asin(a * T(0.5)) : T(M_PI) - T(2) * std::asin(b * T(0.5));
    const T sinOmega = a * b * T(0.5);
    if (sinOmega > std::numeric_limits<T>::min() * T(16)) {
        const T inv = T(1) / sinOmega;
        const Acc w0 = Acc(std::sin((T(1) - h) * omega) * inv);
        const Acc w1 = Acc(std::sin(h * omega) * inv);
        return Quat<T>(T(w0 * p.w + w1 * q.w), T(w0 * p.x + w1 * q.x), T(w0 * p.y + w1 * q.y),
                       T(w0 * p.z + w1 * q.z));
    }
    if (b >= a) return lerpRaw(p, q, h); // p == q (to the last bit): any weights summing to 1
    const Quat<T> r = orthogonalTo(p);
    const T c = std::cos(h * T(M_PI)), s = std::sin(h * T(M_PI));
    return Quat<T>(c * p.w + s * r.w, c * p.x + s * r.x, c * p.y + s * r.y, c * p.z + s * r.z);
}

template <class T> Quat<T> inverseUnit(const Quat<T>& q) { return glm::conjugate(q); }

// The lecture's five forms, computed literally through products and quatPow.
template <class T> Quat<T> lectureForm(int form, const Quat<T>& p, const Quat<T>& q, T h) {
    switch (form) {
    case 1: return p * quatPow(inverseUnit(p) * q, h);
    case 2: return quatPow(p * inverseUnit(q), T(1) - h) * q;
    case 3: return quatPow(q * inverseUnit(p), h) * p;
    case 4: return q * quatPow(inverseUnit(q) * p, T(1) - h);
    default: return quatPow(p, T(1) - h) * quatPow(q, h);
    }
}

// NLERP's path is SLERP's great circle; only its timing is wrong (fast in the middle). Re-timed:
// NLERP at u = h + k h (h - 1/2)(h - 1), with k = a (1 - d) + b (1 - d)^2 and d = p.q (after the
// path choice), a and b fitted here by least squares to the k that minimises the worst angle to
// SLERP for quaternion angles 2..90 deg. The worst S^3 angle to SLERP is then 0.25 deg at 90 deg
// (NLERP's: 4.1 deg), 0.01 deg at 45 deg (0.46): tests/core/interpolate_test.cpp measures it.
inline constexpr double kRetimeA = 0.6275, kRetimeB = 0.3021;
template <class T> Quat<T> nlerpRetimed(const Quat<T>& p, const Quat<T>& q, T h) {
    const T e = T(1) - std::clamp(dot4(p, q), T(-1), T(1));
    const T k = T(kRetimeA) * e + T(kRetimeB) * e * e;
    return nlerp(p, q, h + k * h * (h - T(0.5)) * (h - T(1)));
}

// Naive Euler-angle lerp: convert both keys to Euler angles (order given), lerp the three angles,
// convert back. With Path::Shortest each angle difference is wrapped into (-pi, pi]; AsGiven lerps
// the raw angles. Either way the path is generally not a great circle and the speed not constant.
template <class T>
Quat<T> eulerLerp(const Quat<T>& p, const Quat<T>& q, T h, EulerOrder order, Path path) {
    const Vec3d ep = toEuler(quatCast<double>(p), order);
    const Vec3d eq = toEuler(quatCast<double>(q), order);
    Vec3d d = eq - ep;
    if (path == Path::Shortest) {
        for (int i = 0; i < 3; ++i) d[i] = std::remainder(d[i], 2.0 * M_PI);
    }
    const Quatd r = fromEuler(ep + double(h) * d, order);
    // Euler angles lose the quaternion's sign. fromEuler is continuous in the angles, so one sign
    // for every h, the one that makes the h = 0 end p itself, keeps the curve continuous; a sign
    // chosen per h against p (as before) jumped to -r wherever r's dot with p crossed 0.
    const bool flip = dot4(fromEuler(ep, order), quatCast<double>(p)) < 0.0;
    return quatCast<T>(flip ? -r : r);
}

template <class T>
Quat<T> interpolate(Method m, const Quat<T>& p, const Quat<T>& qIn, T h,
                    const InterpOptions& opt = {}) {
    const Quat<T> q = alignForPath(p, qIn, opt.path);
    switch (m) {
    case Method::Lerp: return lerpRaw(p, q, h);
    case Method::Nlerp: return nlerp(p, q, h);
    case Method::Slerp: return slerpSin(p, q, h);
    case Method::EulerLerp: return eulerLerp(p, qIn, h, opt.eulerOrder, opt.path);
    case Method::Form1: return lectureForm(1, p, q, h);
    case Method::Form2: return lectureForm(2, p, q, h);
    case Method::Form3: return lectureForm(3, p, q, h);
    case Method::Form4: return lectureForm(4, p, q, h);
    case Method::Form5: return lectureForm(5, p, q, h);
    case Method::NlerpRetimed: return nlerpRetimed(p, q, h);
    }
    return p;
}

// The great-circle construction in long double, an independent SLERP reference for reports and
// tests: c(h) = p cos(h Omega) + r sin(h Omega), r the unit part of q orthogonal to p.
Quat<long double> slerpReferenceLd(const Quat<long double>& p, const Quat<long double>& q,
                                   long double h);
Quatd slerpReference(const Quatd& p, const Quatd& q, double h, Path path = Path::Shortest);

} // namespace slerpviz
