// exp, log and pow of unit quaternions, and r^h by the lecture's homework closed form.
// Templates so that the tests can run them in float and double (and long double references).
#pragma once

#include "quat.hpp"

#include <cmath>
#include <limits>

namespace slerpviz {

// exp of a pure quaternion v = (0, u*phi): (cos phi, u sin phi). Only the vector part is read.
template <class T> Quat<T> quatExp(const Quat<T>& v) {
    const T phi = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    // sin(phi)/phi -> 1 as phi -> 0; the Taylor term keeps full precision below sqrt(eps).
    const T k = phi < T(1e-4) ? T(1) - phi * phi / T(6) : std::sin(phi) / phi;
    return Quat<T>(std::cos(phi), v.x * k, v.y * k, v.z * k);
}

// log of a unit quaternion q = (cos phi, u sin phi): the pure quaternion (0, u*phi), phi in [0, pi].
// phi comes from atan2(|v|, w), accurate at every angle (acos(w) is not, near w = +-1).
// At q = -1 (phi = pi) the axis is undefined; the x axis is chosen, so log(-1) = (0, pi, 0, 0).
template <class T> Quat<T> quatLog(const Quat<T>& q) {
    const T s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    const T phi = std::atan2(s, q.w);
    if (s == T(0)) {
        if (q.w >= T(0)) return Quat<T>(T(0), T(0), T(0), T(0));
        return Quat<T>(T(0), phi, T(0), T(0));
    }
    const T k = phi / s;
    return Quat<T>(T(0), q.x * k, q.y * k, q.z * k);
}

// q^h = exp(h log q) for a unit quaternion q.
template <class T> Quat<T> quatPow(const Quat<T>& q, T h) {
    const Quat<T> l = quatLog(q);
    return quatExp(Quat<T>(T(0), l.x * h, l.y * h, l.z * h));
}

// The lecture's homework: for r = (cos(theta/2), u sin(theta/2)),
// r^h = (cos(h theta/2), u sin(h theta/2)). theta is taken in [0, 2pi] from atan2; theta -> 0
// gives the identity for every h, and at theta = 2pi (r = -1) the axis is the x axis, as in log.
template <class T> Quat<T> powClosedForm(const Quat<T>& r, T h) {
    const T s = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
    const T halfTheta = std::atan2(s, r.w); // theta / 2 in [0, pi]
    const T a = h * halfTheta;
    if (s == T(0)) {
        if (r.w >= T(0)) return Quat<T>(T(1), T(0), T(0), T(0));
        return Quat<T>(std::cos(a), std::sin(a), T(0), T(0));
    }
    const T k = std::sin(a) / s;
    return Quat<T>(std::cos(a), r.x * k, r.y * k, r.z * k);
}

} // namespace slerpviz
