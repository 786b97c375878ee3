// Shared helpers of the core tests: seeded generators of unit quaternions and pairs, the long double
// reference of a float or double pair, and the error measures every accuracy test uses.
#pragma once

#include "core/interpolate.hpp"

#include <glm/mat3x3.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace slerpviz::test {

using Ld = long double;
using QuatLd = Quat<Ld>;

// One seed for every sweep, so that a failure is reproducible; change it only on purpose.
inline constexpr std::uint64_t kSeed = 0x51e77u;

inline std::mt19937_64 makeRng(std::uint64_t salt = 0) { return std::mt19937_64(kSeed + salt); }

// Uniform on S^3 (normalised 4D Gaussian), drawn in double and rounded to T: a float quaternion is
// then unit only to ~1e-7, which is what real float inputs are.
template <class T> Quat<T> randomUnitQuat(std::mt19937_64& rng) {
    std::normal_distribution<double> n;
    Quatd q;
    double m = 0.0;
    do {
        q = Quatd(n(rng), n(rng), n(rng), n(rng));
        m = norm4(q);
    } while (m < 1e-3);
    return quatCast<T>(Quatd(q.w / m, q.x / m, q.y / m, q.z / m));
}

template <class T> Vec3<T> randomUnitVec(std::mt19937_64& rng) {
    std::normal_distribution<double> n;
    Vec3d v;
    do v = Vec3d(n(rng), n(rng), n(rng));
    while (glm::length(v) < 1e-3);
    v = glm::normalize(v);
    return Vec3<T>(T(v.x), T(v.y), T(v.z));
}

// q rotated (on the right) by quaternion angle `angle` (rotation 2*angle) about a random axis:
// quatAngle(q, result) == angle before rounding to T.
template <class T> Quat<T> perturb(std::mt19937_64& rng, const Quat<T>& q, double angle) {
    const Vec3d a = randomUnitVec<double>(rng);
    const Quatd d(std::cos(angle), a.x * std::sin(angle), a.y * std::sin(angle), a.z * std::sin(angle));
    return quatCast<T>(quatCast<double>(q) * d);
}

template <class T> struct Pair {
    Quat<T> p, q;
};

template <class T> std::vector<Pair<T>> randomPairs(int n, std::uint64_t salt) {
    std::mt19937_64 rng = makeRng(salt);
    std::vector<Pair<T>> out;
    out.reserve(size_t(n));
    for (int i = 0; i < n; ++i) {
        const Quat<T> p = randomUnitQuat<T>(rng);
        out.push_back({p, randomUnitQuat<T>(rng)});
    }
    return out;
}

// Pairs whose S^3 angle is log-uniform in [lo, hi]; antipodal = true negates q (dot near -1).
template <class T>
std::vector<Pair<T>> closePairs(int n, double lo, double hi, bool antipodal, std::uint64_t salt) {
    std::mt19937_64 rng = makeRng(salt);
    std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
    std::vector<Pair<T>> out;
    for (int i = 0; i < n; ++i) {
        const Quat<T> p = randomUnitQuat<T>(rng);
        const Quat<T> q = perturb(rng, p, std::exp(u(rng)));
        out.push_back({p, antipodal ? -q : q});
    }
    return out;
}

// h = i / (n - 1), i = 0..n-1, exactly 0 and 1 at the ends.
template <class T> std::vector<T> hGrid(int n) {
    std::vector<T> out;
    for (int i = 0; i < n; ++i) out.push_back(T(i) / T(n - 1));
    return out;
}

inline QuatLd unitLd(const QuatLd& q) {
    const Ld n = std::sqrt(dot4(q, q));
    return QuatLd(q.w / n, q.x / n, q.y / n, q.z / n);
}

// The SLERP of exactly the inputs given (normalised in long double: a float input is not quite
// unit, and the reference must not charge the method for that).
template <class T> QuatLd referenceLd(const Quat<T>& p, const Quat<T>& q, T h) {
    return slerpReferenceLd(unitLd(quatCast<Ld>(p)), unitLd(quatCast<Ld>(q)), Ld(h));
}

// Rotation error in radians of a (normalised) result against a unit reference: twice the S^3
// angle, sign-sensitive, so a result on the wrong sheet counts as a full turn off.
template <class T> double rotationError(const Quat<T>& got, const QuatLd& ref) {
    return double(2 * quatAngle(unitLd(quatCast<Ld>(got)), ref));
}

template <class T> double normError(const Quat<T>& q) {
    return std::abs(double(norm4(quatCast<Ld>(q))) - 1.0);
}

// Largest |a_i - b_i|; NaN when any component of either is NaN, so that every comparison with
// it fails (std::max({...}) would drop a NaN that is not first and report the other components).
template <class T> double maxComponentDiff(const Quat<T>& a, const Quat<T>& b) {
    double m = 0.0;
    for (const double d : {double(a.w) - double(b.w), double(a.x) - double(b.x),
                           double(a.y) - double(b.y), double(a.z) - double(b.z)}) {
        if (std::isnan(d)) return std::numeric_limits<double>::quiet_NaN();
        m = std::max(m, std::abs(d));
    }
    return m;
}

// Tolerances of the issue, per scalar: angle agreement with the reference (rad) and unit norm.
template <class T> struct Tol;
template <> struct Tol<float> {
    static constexpr double angle = 1e-6;
    // ~8 roundings of 6e-8 in the weights and the sum; the 1e-6 for float.
    static constexpr double norm = 1e-6;
};
template <> struct Tol<double> {
    static constexpr double angle = 1e-12;
    static constexpr double norm = 1e-14; // the same ~8 roundings at 1.1e-16, with room
};

using Scalars = ::testing::Types<float, double>;

// Names the scalar in typed test output.
struct ScalarName {
    template <class T> static std::string GetName(int) {
        return std::is_same_v<T, float> ? "float" : "double";
    }
};

// Independent of the core: elementary rotation matrices (column vectors, R v) multiplied in
// order, and their largest entry difference.
inline glm::dmat3 elementary(int axis, double a) {
    const double c = std::cos(a), s = std::sin(a);
    glm::dmat3 m(1.0); // m[col][row]
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m[i][i] = c;
    m[j][i] = -s;
    m[i][j] = s;
    m[j][j] = c;
    return m;
}

inline double maxMatrixDiff(const glm::dmat3& a, const glm::dmat3& b) {
    double d = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    return d;
}

} // namespace slerpviz::test
