// The quaternion sphere S^3 seen in R^3: stereographic projection from a pole, the frame it is
// taken in, and the rotations of R^4 (x -> l x r) that turn the view. Templates, GLM only, so
// that the tests run them in double and long double.
//
// Projection from the pole n onto the hyperplane through the origin orthogonal to n, with axes
// e1, e2, e3: x -> (<x,e1>, <x,e2>, <x,e3>) / (1 - <x,n>). It is a bijection from S^3 minus n
// onto R^3, conformal, and takes every circle of S^3 to a circle (a line when the circle passes
// through n). The great 2-sphere orthogonal to n goes to the unit sphere; x and -x go to points
// inverse in it (|P(x)| |P(-x)| = 1, opposite directions). For a point off S^3 (raw LERP's) the
// same formula is the central projection from n onto that hyperplane, which takes straight lines
// of R^4 to straight lines: LERP's chord stays a chord.
#pragma once

#include "interpolate.hpp"
#include "quat.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace slerpviz {

// An orthonormal basis of R^4 (quaternions as 4-vectors): the pole and the three axes of the
// projected space. Right-handed: (pole, e1, e2, e3) has determinant +1.
template <class T> struct S3Frame {
    Quat<T> pole{T(-1), T(0), T(0), T(0)};
    std::array<Quat<T>, 3> axes{Quat<T>(T(0), T(1), T(0), T(0)), Quat<T>(T(0), T(0), T(1), T(0)),
                                Quat<T>(T(0), T(0), T(0), T(1))};
};

// Stereographic projection of x from f.pole; for a point that is not unit, the central
// projection from the pole (see above). Precondition: <x, pole> != 1 (not the pole itself);
// near it the result is large but finite until the denominator underflows.
template <class T> Vec3<T> stereographic(const S3Frame<T>& f, const Quat<T>& x) {
    const T d = T(1) - dot4(x, f.pole);
    return Vec3<T>(dot4(x, f.axes[0]), dot4(x, f.axes[1]), dot4(x, f.axes[2])) / d;
}

// The inverse: the point of S^3 (not the pole) that projects to y.
template <class T> Quat<T> inverseStereographic(const S3Frame<T>& f, const Vec3<T>& y) {
    const T r2 = y.x * y.x + y.y * y.y + y.z * y.z;
    const T k = T(2) / (r2 + T(1));
    const T np = (r2 - T(1)) / (r2 + T(1));
    auto comp = [&](int c) {
        auto at = [c](const Quat<T>& q) { return c == 0 ? q.w : c == 1 ? q.x : c == 2 ? q.y : q.z; };
        return k * (y.x * at(f.axes[0]) + y.y * at(f.axes[1]) + y.z * at(f.axes[2])) + np * at(f.pole);
    };
    return Quat<T>(comp(0), comp(1), comp(2), comp(3));
}

// Determinant of four quaternions as the columns of a 4x4 matrix (w, x, y, z rows).
template <class T> T det4(const Quat<T>& a, const Quat<T>& b, const Quat<T>& c, const Quat<T>& d) {
    const T m[4][4] = {{a.w, b.w, c.w, d.w}, {a.x, b.x, c.x, d.x}, {a.y, b.y, c.y, d.y}, {a.z, b.z, c.z, d.z}};
    auto det3 = [&](int r0, int r1, int r2, int c0, int c1, int c2) {
        return m[r0][c0] * (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) -
               m[r0][c1] * (m[r1][c0] * m[r2][c2] - m[r1][c2] * m[r2][c0]) +
               m[r0][c2] * (m[r1][c0] * m[r2][c1] - m[r1][c1] * m[r2][c0]);
    };
    return m[0][0] * det3(1, 2, 3, 1, 2, 3) - m[0][1] * det3(1, 2, 3, 0, 2, 3) +
           m[0][2] * det3(1, 2, 3, 0, 1, 3) - m[0][3] * det3(1, 2, 3, 0, 1, 2);
}

// v minus its parts along the unit vectors `basis`, normalised; the zero quaternion when
// nothing is left (|rest| <= tiny).
template <class T> Quat<T> orthonormalised(Quat<T> v, const std::vector<Quat<T>>& basis, T tiny = T(1e-9)) {
    for (int pass = 0; pass < 2; ++pass) // twice: classical Gram-Schmidt loses orthogonality once
        for (const Quat<T>& b : basis) {
            const T k = dot4(v, b);
            v = Quat<T>(v.w - k * b.w, v.x - k * b.x, v.y - k * b.y, v.z - k * b.z);
        }
    const T n = norm4(v);
    if (!(n > tiny)) return Quat<T>(T(0), T(0), T(0), T(0));
    return Quat<T>(v.w / n, v.x / n, v.y / n, v.z / n);
}

// The frame the S^3 view starts from for keys (unit, at least one): e1 = the first key, e2 the
// unit part of the second orthogonal to it (orthogonalTo(e1) when they are parallel, as SLERP's
// antipodal path takes), so the great circle through them projects to the unit circle of the
// xy plane with the first key at (1, 0, 0). The pole is taken in the plane orthogonal to both,
// where it is farthest from every key and its negative (least max |<pole, key>|, 720 steps round
// that circle): for two keys every key, its negative and the whole SLERP circle then land on the
// unit sphere, and for a sequence the other keys stay as far from infinity as that plane allows.
template <class T> S3Frame<T> s3FrameFor(const std::vector<Quat<T>>& keys) {
    S3Frame<T> f;
    if (keys.empty()) return f;
    const Quat<T> e1 = keys[0] / norm4(keys[0]);
    Quat<T> e2 = keys.size() > 1 ? orthonormalised(keys[1], {e1}) : Quat<T>(T(0), T(0), T(0), T(0));
    if (norm4(e2) == T(0)) e2 = orthogonalTo(e1);
    // The two unit vectors orthogonal to e1 and e2: from the basis vectors that leave most.
    std::vector<Quat<T>> basis{e1, e2};
    const std::array<Quat<T>, 4> units{Quat<T>(1, 0, 0, 0), Quat<T>(0, 1, 0, 0), Quat<T>(0, 0, 1, 0),
                                       Quat<T>(0, 0, 0, 1)};
    for (int k = 0; k < 2; ++k) {
        Quat<T> best(T(0), T(0), T(0), T(0));
        T bestLeft = T(-1);
        for (const Quat<T>& u : units) {
            const Quat<T> c = orthonormalised(u, basis, T(0));
            T left = T(0);
            for (const Quat<T>& b : basis) left += dot4(u, b) * dot4(u, b);
            if (T(1) - left > bestLeft && norm4(c) > T(0)) bestLeft = T(1) - left, best = c;
        }
        basis.push_back(best);
    }
    const Quat<T> c1 = basis[2], c2 = basis[3];
    T bestAngle = T(0), bestWorst = T(2);
    constexpr int kSteps = 720;
    for (int i = 0; i < kSteps / 2; ++i) { // n and -n are equally far from the keys and negatives
        const T a = T(M_PI) * T(i) / T(kSteps / 2);
        const Quat<T> n = c1 * std::cos(a) + c2 * std::sin(a);
        T worst = T(0);
        for (const Quat<T>& k : keys) worst = std::max(worst, std::abs(dot4(n, k)) / norm4(k));
        if (worst < bestWorst - T(1e-12)) bestWorst = worst, bestAngle = a;
    }
    f.pole = c1 * std::cos(bestAngle) + c2 * std::sin(bestAngle);
    Quat<T> e3 = orthonormalised(c1 * -std::sin(bestAngle) + c2 * std::cos(bestAngle), {e1, e2, f.pole});
    if (det4(f.pole, e1, e2, e3) < T(0)) e3 = -e3;
    f.axes = {e1, e2, e3};
    return f;
}

// A rotation of R^4 as a pair of unit quaternions: x -> l x r. Every rotation of R^4 is one.
template <class T> struct Rotation4 {
    Quat<T> left{T(1), T(0), T(0), T(0)}, right{T(1), T(0), T(0), T(0)};
    Quat<T> apply(const Quat<T>& x) const { return left * x * right; }
    // This rotation, then `after`.
    Rotation4 then(const Rotation4& after) const { return {after.left * left, right * after.right}; }
    // The inverse: x -> conj(l) x conj(r).
    Rotation4 inverse() const { return {glm::conjugate(left), glm::conjugate(right)}; }
    bool operator==(const Rotation4&) const = default;
};

// The rotation by angle phi in the plane of the orthonormal a and b (a towards b), fixing the
// plane orthogonal to both. With u = conj(a) b (pure and unit): x -> a e^(u phi/2) conj(a) x e^(u phi/2),
// which is the rotation of the plane (1, u) moved to (a, b) by the isometry x -> a x.
template <class T> Rotation4<T> planeRotation(const Quat<T>& a, const Quat<T>& b, T phi) {
    const Quat<T> u = glm::conjugate(a) * b;
    const T c = std::cos(phi / T(2)), s = std::sin(phi / T(2));
    const Quat<T> half(c, u.x * s, u.y * s, u.z * s);
    return {a * half * glm::conjugate(a), half};
}

// The frame f seen after the view rotation v: projecting v.apply(x) in f is projecting x in the
// returned frame (<l x r, e> = <x, conj(l) e conj(r)> for unit l and r).
template <class T> S3Frame<T> rotatedFrame(const S3Frame<T>& f, const Rotation4<T>& v) {
    const Rotation4<T> inv = v.inverse();
    return {inv.apply(f.pole), {inv.apply(f.axes[0]), inv.apply(f.axes[1]), inv.apply(f.axes[2])}};
}

// Renormalises a rotation's two quaternions (a long drag multiplies thousands of them).
template <class T> Rotation4<T> normalisedRotation(const Rotation4<T>& v) {
    auto unit = [](const Quat<T>& q) {
        const T n = norm4(q);
        return n > T(0) && std::isfinite(n) ? q / n : Quat<T>(T(1), T(0), T(0), T(0));
    };
    return {unit(v.left), unit(v.right)};
}

} // namespace slerpviz
