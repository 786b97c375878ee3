// Every number the Readouts panel shows, computed once from the scene: the Live tab (cos Omega,
// Omega, theta, the sin weights, each method's q(h), |q|, omega, max/min and curvature), the
// Equivalence tab (the lecture's five forms, the sin formula, symmetry, form 5's condition) and
// the Homework tab (r^h by the closed form and by exp(h log r)). The panels draw these numbers and
// `slerpviz report` prints them, so course staff check exactly what students see. No GL, no UI.
#pragma once

#include "scene.hpp"

#include "core/measures.hpp"

#include <optional>
#include <vector>

namespace slerpviz {

struct MethodNumbers {
    Method method = Method::Slerp;
    Quatd q;                // q(h) as the method returns it (raw LERP: not unit)
    double norm = 1.0;      // |q(h)|
    double omega = 0.0;     // angular speed at h, rad per unit h (two keys) or rad/s (sequences)
    // Fastest over slowest omega over h in [0, 1] (64 intervals); nullopt: at rest; infinity:
    // it stops somewhere. Two keys only.
    std::optional<double> omegaMaxOverMin;
    // Of the S^3 curve at h (two keys only): a great circle has 1; nullopt at rest (shown "—").
    std::optional<double> curvature;
};

struct TwoKeyNumbers {
    Quatd p, q;             // q after the path choice
    bool flipped = false;   // the short arc used -q (p.q < 0 as given)
    double cosOmega = 1.0;  // p.q'
    double omega = 0.0;     // S^3 angle between p and q', rad; the rotation is theta = 2 Omega
    bool sinOmegaZero = false;
    double weightP = 1.0, weightQ = 0.0; // the sin weights at h (their limits 1-h, h at Omega = 0)
    double rawLerpNorm = 1.0;            // |(1-h) p + h q'|: cos(Omega/2) at h = 1/2
    // q' = -p (q = -p used as given, Omega = pi): SLERP is not defined there, every great circle
    // through p and -p is a SLERP path. slerpSin takes the one through r = orthogonalTo(p) = p i,
    // q(h) = cos(h pi) p + sin(h pi) r, and weightP, weightQ are then the weights of p and of r
    // (the limits 1-h, h belong to Omega = 0 only).
    bool antipodal = false;
    Quatd circleThrough{0, 1, 0, 0}; // r
};

// q' = -p: the great circle each lecture form takes through p and -p (forms pick their own:
// p(-1)^h turns p by log(-1) = pi x on the right, (-1)^h p on the left), and whether it runs on
// it at SLERP's speed, pi per unit h: then it is a SLERP of p and -p, not a departure.
struct AntipodalForm {
    Quatd through;          // where it is at h = 1/2 (on its circle, orthogonal to p)
    double residual = 0.0;  // max over h of its S^3 angle to cos(h pi) p + sin(h pi) through, rad
    bool sameCircle = false; // its circle is the program's (through +-r)
    bool sameWay = false;    // ... and it goes the same way (through +r)
    bool valid() const { return residual < kEquivalenceTolerance; }
};

struct HomeworkNumbers {
    Quatd r;                  // the rotation whose power is taken
    double h = 0.0;
    Quatd closedForm, viaExp; // (cos(h theta/2), u sin(h theta/2)) and exp(h log r)
    double difference = 0.0;  // |closedForm - viaExp|
};
// r^h both ways for any unit r.
HomeworkNumbers homeworkNumbers(const Quatd& r, double h);

struct ReadoutNumbers {
    double h = 0.0;
    std::optional<TwoKeyNumbers> twoKey;      // two keys only
    std::vector<MethodNumbers> methods;       // the scene's shown methods, in order
    std::optional<EquivalenceReport> equivalence; // two keys only
    std::array<AntipodalForm, 5> antipodalForms{};  // forms 1..5, when twoKey->antipodal
    // Two keys: r = p^-1 q' at the scene's h, and the homework's answer p r^h against SLERP.
    std::optional<HomeworkNumbers> homework;
    Quatd homeworkAnswer{1, 0, 0, 0};
    double homeworkAnswerDifference = 0.0;    // |p r^h - sin formula|
};

// equivalenceSteps: h samples of the Equivalence tab (the panels' Live summary uses fewer).
ReadoutNumbers readoutNumbers(const SceneState& s, int equivalenceSteps = 100);

} // namespace slerpviz
