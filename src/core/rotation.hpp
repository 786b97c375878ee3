// Conversions between unit quaternions and the forms people type or read: axis-angle (degrees or
// radians), Euler angles with an explicit axis order, rotation matrices, and the text forms the
// CLI and scene files take: "w,x,y,z" and "ax,ay,az@deg".
#pragma once

#include "quat.hpp"

#include <glm/mat3x3.hpp>

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace slerpviz {

struct AxisAngle {
    Vec3d axis{1.0, 0.0, 0.0}; // unit length
    double angleRad = 0.0;     // in [0, 2*pi]
};

// Precondition: axis non-zero and finite (checked by the parser, not here); it is normalised.
Quatd fromAxisAngleRad(const Vec3d& axis, double angleRad);
Quatd fromAxisAngleDeg(const Vec3d& axis, double angleDeg);
// For q = (cos(theta/2), u sin(theta/2)) returns u and theta in [0, 2pi]; for the identity
// (and -identity) the axis is the x axis by convention.
AxisAngle toAxisAngle(const Quatd& q);

// Intrinsic Euler angles: order XYZ means R = Rx(a0) * Ry(a1) * Rz(a2), i.e. rotate about body x,
// then the new y, then the new z. Angles are in radians, a0 applies to the first letter.
enum class EulerOrder { XYZ, XZY, YXZ, YZX, ZXY, ZYX };
inline constexpr std::array<EulerOrder, 6> kEulerOrders{EulerOrder::XYZ, EulerOrder::XZY,
                                                        EulerOrder::YXZ, EulerOrder::YZX,
                                                        EulerOrder::ZXY, EulerOrder::ZYX};
const char* eulerOrderName(EulerOrder order);
std::optional<EulerOrder> parseEulerOrder(std::string_view name);

Quatd fromEuler(const Vec3d& anglesRad, EulerOrder order);
// Inverse of fromEuler: a0, a2 in (-pi, pi], a1 in [-pi/2, pi/2]. At gimbal lock (|a1| = pi/2)
// a2 is set to 0 and a0 absorbs the remaining rotation.
Vec3d toEuler(const Quatd& q, EulerOrder order);

glm::dmat3 toMatrix(const Quatd& q);
// Precondition: m is a rotation matrix (orthonormal, det +1). Returns the quaternion with w >= 0.
Quatd fromMatrix(const glm::dmat3& m);

// Result of parsing a rotation typed by a user.
struct ParsedRotation {
    Quatd q{1, 0, 0, 0};     // unit quaternion, valid when ok
    bool ok = false;
    std::string error;       // when !ok: names the problem, e.g. "zero-length quaternion"
    bool normalised = false; // input quaternion was not unit and was normalised
    double inputNorm = 1.0;  // |input| for the w,x,y,z form (1 for axis-angle)
    std::string note;        // when normalised: a human-readable notice
};

// Accepts "w,x,y,z" (four finite numbers, not all zero; normalised if |q| differs from 1 by more
// than 1e-9) and "ax,ay,az@deg" (finite non-zero axis, finite angle in degrees). White space
// around numbers is allowed. Anything else is an error with a message, never a NaN.
ParsedRotation parseRotation(std::string_view text);

// Normalise with a check: returns nullopt for zero-length or non-finite input.
std::optional<Quatd> safeNormalize(const Quatd& q);

// Text form "w,x,y,z" with enough digits to round-trip a double.
std::string formatQuat(const Quatd& q);

} // namespace slerpviz
