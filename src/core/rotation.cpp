// Conversions and the rotation text parser.
#include "rotation.hpp"

#include "io/quote.hpp"

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

namespace slerpviz {

Quatd fromAxisAngleRad(const Vec3d& axis, double angleRad) {
    const double n = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    const double s = std::sin(angleRad * 0.5) / n;
    return Quatd(std::cos(angleRad * 0.5), axis.x * s, axis.y * s, axis.z * s);
}

Quatd fromAxisAngleDeg(const Vec3d& axis, double angleDeg) {
    return fromAxisAngleRad(axis, angleDeg * (M_PI / 180.0));
}

AxisAngle toAxisAngle(const Quatd& q) {
    const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    AxisAngle out;
    out.angleRad = 2.0 * std::atan2(s, q.w);
    if (s > 0.0) out.axis = Vec3d(q.x / s, q.y / s, q.z / s);
    return out;
}

const char* eulerOrderName(EulerOrder order) {
    switch (order) {
    case EulerOrder::XYZ: return "XYZ";
    case EulerOrder::XZY: return "XZY";
    case EulerOrder::YXZ: return "YXZ";
    case EulerOrder::YZX: return "YZX";
    case EulerOrder::ZXY: return "ZXY";
    case EulerOrder::ZYX: return "ZYX";
    }
    return "XYZ";
}

std::optional<EulerOrder> parseEulerOrder(std::string_view name) {
    for (EulerOrder o : kEulerOrders) {
        std::string_view n = eulerOrderName(o);
        if (name.size() == 3 && std::toupper(name[0]) == n[0] && std::toupper(name[1]) == n[1] &&
            std::toupper(name[2]) == n[2])
            return o;
    }
    return std::nullopt;
}

namespace {

// Axis index of each letter of an order, e.g. ZXY -> {2, 0, 1}.
std::array<int, 3> axesOf(EulerOrder order) {
    const char* n = eulerOrderName(order);
    return {n[0] - 'X', n[1] - 'X', n[2] - 'X'};
}

Quatd axisQuat(int axis, double angle) {
    Vec3d a(0.0);
    a[axis] = 1.0;
    return fromAxisAngleRad(a, angle);
}

} // namespace

Quatd fromEuler(const Vec3d& anglesRad, EulerOrder order) {
    const auto ax = axesOf(order);
    // Intrinsic: R = R_a0 * R_a1 * R_a2.
    return axisQuat(ax[0], anglesRad[0]) * axisQuat(ax[1], anglesRad[1]) *
           axisQuat(ax[2], anglesRad[2]);
}

Vec3d toEuler(const Quatd& q, EulerOrder order) {
    // Tait-Bryan decomposition of R = R_i(a) R_j(b) R_k(c) with (i, j, k) a permutation.
    // For an even permutation (XYZ, YZX, ZXY) the sign e = +1, else -1. Then
    // R[i][k] (row i, col k) = e * sin(b), and a, c follow from the other entries of row i and
    // column k. glm matrices are column-major: m[col][row].
    const auto ax = axesOf(order);
    const int i = ax[0], j = ax[1], k = ax[2];
    const double e = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    const glm::dmat3 m = glm::mat3_cast(glm::normalize(q));
    auto at = [&](int row, int col) { return m[col][row]; };
    const double sb = std::clamp(e * at(i, k), -1.0, 1.0);
    double a, b, c;
    b = std::asin(sb);
    const double cb = std::sqrt(at(i, i) * at(i, i) + at(i, j) * at(i, j));
    // Switch at sqrt(eps) ~ 1.5e-8: above it the atan2s lose eps/cb (<= 1.5e-8 rad); below it the
    // lock formula ignores a rotation of about cb (< 1.5e-8 rad). Both errors then stay <= 1.5e-8.
    if (cb > 1.5e-8) {
        a = std::atan2(-e * at(j, k), at(k, k));
        c = std::atan2(-e * at(i, j), at(i, i));
    } else {
        // Gimbal lock: only a +- c is determined; put it all in a.
        b = sb > 0 ? M_PI / 2 : -M_PI / 2;
        c = 0.0;
        a = std::atan2(e * at(k, j), at(j, j));
    }
    return Vec3d(a, b, c);
}

glm::dmat3 toMatrix(const Quatd& q) { return glm::mat3_cast(q); }

Quatd fromMatrix(const glm::dmat3& m) {
    Quatd q = glm::quat_cast(m);
    return q.w < 0.0 ? -q : q;
}

std::optional<Quatd> safeNormalize(const Quatd& q) {
    if (!isFinite(q)) return std::nullopt;
    // Scale first so that |q|^2 neither overflows nor underflows.
    const double m = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    if (!(m > 0.0)) return std::nullopt;
    const Quatd s(q.w / m, q.x / m, q.y / m, q.z / m);
    const double n = norm4(s);
    return Quatd(s.w / n, s.x / n, s.y / n, s.z / n);
}

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

// Parses comma-separated numbers; returns an error message or empty.
std::string parseNumbers(std::string_view text, std::vector<double>& out) {
    out.clear();
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        std::string_view item =
            trim(text.substr(start, comma == std::string_view::npos ? text.npos : comma - start));
        if (item.empty()) return "empty number in " + quotedValue(text);
        if (item.front() == '+') item.remove_prefix(1);
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
        if (ec == std::errc::result_out_of_range)
            return "number out of range: " + quotedValue(item);
        if (ec != std::errc() || ptr != item.data() + item.size())
            return "not a number: " + quotedValue(item);
        if (!std::isfinite(v)) return "not a finite number: " + quotedValue(item);
        out.push_back(v);
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return {};
}

} // namespace

ParsedRotation parseRotation(std::string_view textIn) {
    ParsedRotation r;
    const std::string_view text = trim(textIn);
    if (text.empty()) {
        r.error = "empty rotation (expected w,x,y,z or ax,ay,az@deg)";
        return r;
    }
    std::vector<double> nums;
    const size_t at = text.find('@');
    if (at != std::string_view::npos) {
        if (std::string e = parseNumbers(text.substr(0, at), nums); !e.empty()) {
            r.error = "axis: " + e;
            return r;
        }
        if (nums.size() != 3) {
            r.error = "axis needs 3 numbers (ax,ay,az@deg), got " + std::to_string(nums.size());
            return r;
        }
        std::vector<double> angle;
        if (std::string e = parseNumbers(text.substr(at + 1), angle); !e.empty()) {
            r.error = "angle: " + e;
            return r;
        }
        if (angle.size() != 1) {
            r.error = "angle needs 1 number after '@'";
            return r;
        }
        const Vec3d axis(nums[0], nums[1], nums[2]);
        const double m = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
        if (!(m > 0.0)) {
            r.error = "zero-length rotation axis";
            return r;
        }
        const Vec3d unitAxis = axis / m / glm::length(axis / m);
        r.q = fromAxisAngleDeg(unitAxis, angle[0]);
        r.ok = true;
        return r;
    }
    if (std::string e = parseNumbers(text, nums); !e.empty()) {
        r.error = e;
        return r;
    }
    if (nums.size() != 4) {
        r.error = "quaternion needs 4 numbers w,x,y,z (or ax,ay,az@deg), got " +
                  std::to_string(nums.size());
        return r;
    }
    const Quatd raw(nums[0], nums[1], nums[2], nums[3]);
    const auto unit = safeNormalize(raw);
    if (!unit) {
        r.error = "zero-length quaternion";
        return r;
    }
    r.q = *unit;
    r.inputNorm = norm4(raw);
    r.ok = true;
    if (std::abs(r.inputNorm - 1.0) > 1e-9) {
        r.normalised = true;
        char buf[160];
        std::snprintf(buf, sizeof buf, "quaternion had norm %.9g and was normalised to %s",
                      r.inputNorm, formatQuat(r.q).c_str());
        r.note = buf;
    }
    return r;
}

std::string formatQuat(const Quatd& q) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g", q.w, q.x, q.y, q.z);
    return buf;
}

} // namespace slerpviz
