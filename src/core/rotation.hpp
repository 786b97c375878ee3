// Conversions between unit quaternions and the forms people type or read: axis-angle (degrees or
// radians), Euler angles with an explicit axis order, rotation matrices, and the text forms the
// CLI takes (parseRotation; README's "Rotations as text" lists them with examples).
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
// The same composition for any axes (0 = x, 1 = y, 2 = z), each unlike the one before:
// R = R_axes[0](a0) * R_axes[1](a1) * R_axes[2](a2). The six EulerOrders are the Tait-Bryan
// cases (three different axes); proper Euler orders such as ZXZ (first = last) exist only here,
// for the text form "euler:ZXZ:a,b,c" (toEuler and the euler method take EulerOrder alone).
Quatd fromEulerAxes(const std::array<int, 3>& axes, const Vec3d& anglesRad);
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
    double inputNorm = 1.0;  // |input| for the quaternion forms (1 for axis-angle and Euler)
    std::string note;        // when normalised: a human-readable notice
};

// The text forms, a closed grammar (no expression evaluator):
//   rotation := QUAT | "wxyz:" QUAT | "xyzw:" x,y,z,w | AXIS "@" ANGLE
//             | "euler:" ORDER ":" ANGLE "," ANGLE "," ANGLE
//   QUAT     := w,x,y,z: four finite numbers, not all zero; normalised (with a note) if |q|
//               differs from 1 by more than 1e-9
//   AXIS     := ax,ay,az (finite, non-zero, any length) | [+|-] x | y | z (either case)
//   ANGLE    := NUMBER [deg | ° | rad]  (a bare number is in degrees)
//             | [+|-][NUMBER[*]] (pi | π) [/ NUMBER] [rad]     e.g. pi/2, -pi/4, 2pi/3, pi
//   ORDER    := three of X Y Z in capitals, each unlike the one before, intrinsic, as
//               fromEulerAxes: the six Tait-Bryan orders (EulerOrder's) and the six proper
//               Euler orders (XYX, XZX, YXY, YZY, ZXZ, ZYZ). Lower case is refused: SciPy reads
//               it as extrinsic. The three angles may not mix degrees and radians (a zero is
//               either).
// The form names (euler, xyzw, wxyz) are case-blind. White space around items is allowed.
// Anything else is an error with a message naming the problem, never a NaN.
ParsedRotation parseRotation(std::string_view text);
// The forms in one paragraph, for every command's --help (README's table is the reference).
inline constexpr const char* kRotationFormsHelp =
    "Rotations: w,x,y,z (normalised if not unit); xyzw:x,y,z,w (scalar last: SciPy, glTF, Unity); "
    "ax,ay,az@ANGLE or z@ANGLE, ANGLE in degrees (90, 90deg), radians (1.5708rad) or pi (pi/2, "
    "-pi/4); euler:XYZ:a,b,c (intrinsic, any order of X, Y, Z, degrees unless said). See README, "
    "Rotations as text.";

// Normalise with a check: returns nullopt for zero-length or non-finite input.
std::optional<Quatd> safeNormalize(const Quatd& q);

// Text form "w,x,y,z" with enough digits to round-trip a double.
std::string formatQuat(const Quatd& q);

} // namespace slerpviz
