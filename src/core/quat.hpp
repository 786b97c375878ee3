// Quaternion vocabulary shared by the whole project: the type, component order, and the
// small measures (norm, distance) that every other core file uses.
//
// Component order: everywhere in text (CLI, CSV, JSON, UI) a quaternion is written w,x,y,z.
// Mind that glm::qua<T>(w, x, y, z) takes that order in its constructor but stores x,y,z,w,
// so never index a glm quaternion with [] when you mean "w first": use .w/.x/.y/.z.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace slerpviz {

template <class T> using Quat = glm::qua<T, glm::defaultp>;
template <class T> using Vec3 = glm::vec<3, T, glm::defaultp>;
using Quatd = Quat<double>;
using Quatf = Quat<float>;
using Vec3d = Vec3<double>;

template <class T> T dot4(const Quat<T>& a, const Quat<T>& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class T> T norm4(const Quat<T>& a) { return std::sqrt(dot4(a, a)); }

// Euclidean length of a - b and a + b; their ratio gives the S^3 angle without acos, which
// loses half the digits near dot = +-1 (acos'(x) is unbounded there).
template <class T> T diffNorm(const Quat<T>& a, const Quat<T>& b) {
    const T dw = a.w - b.w, dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
    return std::sqrt(dw * dw + dx * dx + dy * dy + dz * dz);
}
template <class T> T sumNorm(const Quat<T>& a, const Quat<T>& b) {
    const T sw = a.w + b.w, sx = a.x + b.x, sy = a.y + b.y, sz = a.z + b.z;
    return std::sqrt(sw * sw + sx * sx + sy * sy + sz * sz);
}

// Angle between two unit quaternions as points of S^3 (sign-sensitive: q and -q are pi apart).
// This is Omega of the lecture when applied to p and q.
template <class T> T quatAngle(const Quat<T>& a, const Quat<T>& b) {
    return T(2) * std::atan2(diffNorm(a, b), sumNorm(a, b));
}

// Angle of the rotation that takes a to b (sign-blind: q and -q are the same rotation).
// Equals 2 * min(quatAngle(a, b), pi - quatAngle(a, b)).
template <class T> T rotationAngleBetween(const Quat<T>& a, const Quat<T>& b) {
    const T s = quatAngle(a, b);
    return T(2) * std::min(s, T(M_PI) - s);
}

template <class T> bool isFinite(const Quat<T>& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

template <class U, class T> Quat<U> quatCast(const Quat<T>& q) {
    return Quat<U>(U(q.w), U(q.x), U(q.y), U(q.z));
}

} // namespace slerpviz
