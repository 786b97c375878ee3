// What the three views of the lesson need: sampled curves, the trace of a body axis on S^2,
// angular speed (finite differences and closed forms), curvature of the S^3 curve, and the
// equivalence report that checks the lecture's five forms against a reference.
//
// Measures are computed in double whatever the scalar of the curve; omega is in radians of
// rotation per unit h (SLERP: 2 Omega, because a quaternion angle Omega is a rotation by 2 Omega).
#pragma once

#include "interpolate.hpp"

#include <vector>

namespace slerpviz {

struct Sample {
    double h = 0.0;
    Quatd q;                  // as the method returns it (raw LERP: not unit)
    double angleFromP = 0.0;  // rotation angle from p to q(h), rad, in [0, pi]
    double omega = 0.0;       // angular speed at h, rad per unit h (finite differences)
};

// Angular speed of method m at h by a central difference of the relative rotation:
// angle(q(h-d)^-1 q(h+d)) / 2d with d = 1e-5 (truncation O(d^2) ~ 1e-10 relative, rounding
// ~1e-16/1e-5 ~ 1e-11). Raw LERP is normalised first: only its direction is a rotation.
double angularSpeed(Method m, const Quatd& p, const Quatd& q, double h,
                    const InterpOptions& opt = {});

// Closed forms, with cos Omega = |p.q| (shortest) or p.q (as given).
// SLERP: 2 Omega, constant. NLERP (and raw LERP, same direction):
// 2 sin Omega / ((1-h)^2 + 2h(1-h) cos Omega + h^2).
double slerpSpeedClosedForm(const Quatd& p, const Quatd& q, Path path = Path::Shortest);
double nlerpSpeedClosedForm(const Quatd& p, const Quatd& q, double h, Path path = Path::Shortest);
// The closed form of method m, when it has one (LERP, NLERP, SLERP and forms 1-4); nullopt else.
std::optional<double> speedClosedForm(Method m, const Quatd& p, const Quatd& q, double h,
                                      const InterpOptions& opt = {});

// A quaternion curve as it is drawn: q and -q are one rotation, so a method (Euler LERP from Euler
// angles) or a sequence (keys not sign-aligned, each segment's short-arc flip) may hand over -q
// where the sample before it was near +q: a jump across S^3 in the picture, though the rotation is
// smooth. continueSigns negates each sample whose dot with the (already chosen) sample before it
// is negative, so that consecutive samples are on one side. Samples shorter than 1/2 keep their
// sign and are not compared: raw LERP's chord from p to -p as given passes through 0, where the
// chord itself is the continuous path (unit samples, and raw LERP's on the short arc, |q| >=
// cos 45 deg, are always compared).
void continueSigns(std::vector<Quatd>& xs);
// x negated when it is on the other side of ref (both at least 1/2 long): a point (a tick, the
// current dot) put on a path drawn by continueSigns, ref the drawn sample nearest it.
Quatd signedLike(const Quatd& x, const Quatd& ref);

// steps intervals: steps + 1 samples at h = h0 + i (h1 - h0) / steps. steps >= 1.
std::vector<Sample> sampleMethod(Method m, const Quatd& p, const Quatd& q, int steps,
                                 const InterpOptions& opt = {}, double h0 = 0.0, double h1 = 1.0);

// The tip of a body-fixed unit vector, rotated by each sample's (normalised) quaternion.
std::vector<Vec3d> traceAxis(const std::vector<Sample>& samples, const Vec3d& bodyAxis);
Vec3d rotateVector(const Quatd& q, const Vec3d& v); // q normalised first

// Curvature of the curve h -> q(h) as a space curve in R^4: the lecture's "curvature 1" (a great
// circle of the unit sphere S^3 is a unit circle). By closed forms, so that it holds from keys
// 1e-6 deg apart to 180 deg (differences with a fixed step read 1.4e5 for SLERP with keys 4e-7
// rad apart): SLERP, NLERP, its re-timing and forms 1-4 run on a great circle, 1; raw LERP runs
// on the chord, 0; form 5 and Euler LERP by their analytic derivatives (form5Curvature,
// eulerLerpCurvature). nullopt where the curve is at rest and has no curvature: q' = p (the
// keys one rotation, q' within kRestAngle of p), or NLERP from p to q = -p as given (+-p, one
// rotation; the chord passes through 0 there).
std::optional<double> curvatureS3(Method m, const Quatd& p, const Quatd& q, double h,
                                  const InterpOptions& opt = {});
// Form 5, c(h) = P Q with P = exp((1-h) A), Q = exp(h B), A = log p, B = log q': A commutes with
// P, so c' = P D Q and c'' = P E Q with D = B - A, E = A^2 - 2AB + B^2 = D^2 - (AB - BA) =
// -|D|^2 - 2 A x D (pure quaternions: D^2 = -|D|^2, AB - BA = 2 A x B = 2 A x D). Products with
// unit P, Q keep lengths and dot products, and D.E = 0 (E's real part against D's vector part,
// D.(A x D) = 0), so kappa is the same at every h:
//     kappa = |E| / |D|^2 = sqrt(1 + 4 |A x D|^2 / |D|^4),
// 1 when the logs are parallel (the great circle), sqrt 2 for x90 and y90. Written so, it has
// no difference of near values: E summed as A^2 - 2AB + B^2 loses everything for keys 1e-8 rad
// apart (|E| ~ 1e-8 from terms ~ 1). Keys near one another whose logs are not parallel give a
// tiny curve that still turns by ~2 |A| rad: kappa ~ 2 |A x D| / |D|^2, large. nullopt when
// |D| < kRestAngle (at rest).
std::optional<double> form5Curvature(const Quatd& p, const Quatd& q, Path path = Path::Shortest);
// Euler LERP, c(h) = +-R0(a0 + h d0) R1(a1 + h d1) R2(a2 + h d2), each R_k a rotation about one
// axis: R_k' = U_k R_k with U_k = (d_k / 2) e_k (e_k the axis as a pure quaternion), R_k'' =
// U_k^2 R_k, and c', c'' by the product rule: c' is linear in d and c'' quadratic, so kappa is a
// ratio of like powers of d, with no difference of near values for keys however near. nullopt
// when d = 0 (at rest).
std::optional<double> eulerLerpCurvature(const Quatd& p, const Quatd& q, double h,
                                         const InterpOptions& opt = {});
// Keys whose S^3 angle is below this are one rotation for the curvature: the rounding of a unit
// quaternion's components (~1.1e-16 each) puts distinct-looking copies of one key ~2e-16 apart.
inline constexpr double kRestAngle = 1e-15;

// When form 5 is SLERP. Let q' be q after the path choice (-q for the short arc when p.q < 0)
// and log the principal logarithm (log r = a u with a in [0, pi]; log(-1) has no axis, and
// quatLog takes pi x). Then p^(1-h) q'^h = SLERP(p, q', h) for every h in [0, 1] if and only if
//     log p and log q' are parallel (p and q' commute)  and  |log p - log q'| <= pi.
// Why: parallel logs a n and b n give p^(1-h) q'^h = exp(((1-h) a + h b) n) = p exp(h (b - a) n),
// and SLERP = p (p^-1 q')^h = p exp(h w n) with w = b - a brought into [-pi, pi] by the principal
// log of p^-1 q' = exp((b - a) n): the two agree exactly when |b - a| <= pi (else they differ by
// exp(2 pi h n), -1 at h = 1/2: another rotation everywhere but there). Non-parallel logs make
// the two exponentials not multiply into one exponential: form 5 leaves the great circle.
// With the short arc p.q' >= 0, so |b - a| <= pi/2 or >= 3 pi/2: the angles add past pi only
// when the axes point opposite ways (e.g. 288 and 72 deg about z: q' = -q is 144 deg about -z).
enum class Form5Verdict {
    Agrees,          // the condition holds: form 5 is SLERP
    AxesDiffer,      // p and q' do not commute: p^(1-h) q'^h is not a great circle
    PrincipalBranch, // one axis, but |log p - log q'| > pi: the logs' angles add past pi
    LogOfMinusOne,   // p or q' is -1, whose log has no axis (taken as pi x): form 5 leaves the axis
};
struct Form5Condition {
    Form5Verdict verdict = Form5Verdict::Agrees;
    Vec3d logP{0, 0, 0}, logQ{0, 0, 0}; // principal logs of p and q' (vector parts)
    double logDistance = 0.0;           // |log p - log q'|, compared with pi
    double logCross = 0.0;              // |log p x log q'|: 0 when p and q' commute
    bool agrees() const { return verdict == Form5Verdict::Agrees; }
};
Form5Condition form5Condition(const Quatd& p, const Quatd& q, Path path = Path::Shortest);
// One sentence for the verdict, for the panels and the README ("the logs' angles add past pi").
const char* form5VerdictText(Form5Verdict v);

// Max over h of the S^3 distance (quatAngle) between each method and the reference
// (slerpReference, long double great circle), and the symmetry residual
// max_h |Slerp(p,q,h) - Slerp(q',p,1-h)| where q' is q after the path choice.
struct EquivalenceReport {
    std::array<double, 5> formResidual{}; // forms 1..5
    double sinFormulaResidual = 0.0;      // Method::Slerp (the sin-weighted formula)
    double symmetryResidual = 0.0;
    // |p q - q p| < 1e-9. Necessary for form 5 to agree, not sufficient: log() takes angles in
    // [0, pi], so keys on one axis whose logs point opposite ways (e.g. 150 deg about u and
    // 170 deg about -u, short arc) commute while p^(1-h) q^h runs the other way round.
    bool pqCommute = false;
    double commutatorNorm = 0.0;          // |p q - q p|
    Form5Condition form5;                 // the exact condition and why form 5 departs
    // max_h | |Slerp(h)| - 1 | of the sin formula: for unit keys it is already unit (rounding
    // only); only non-unit input would need the normalising the lecture asks for.
    double sinFormulaNormError = 0.0;
    std::optional<double> form5CurvatureMid; // curvature on S^3 at h = 1/2 (SLERP's is 1); at rest: none
    // NLERP's and the re-timed NLERP's distance from SLERP: the same path, the timing corrected.
    double nlerpResidual = 0.0, nlerpRetimedResidual = 0.0;
    int steps = 0;
};
EquivalenceReport equivalenceReport(const Quatd& p, const Quatd& q, int steps = 100,
                                    Path path = Path::Shortest);
// Tolerance below which the report calls a residual "agrees" (double rounding through exp/log
// of products is ~1e-15; 1e-9 leaves room for user-typed keys).
inline constexpr double kEquivalenceTolerance = 1e-9;

} // namespace slerpviz
