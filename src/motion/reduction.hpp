// Keyframe reduction measured against the captured frames: which frames to keep (every N-th, or
// as few as a tolerance in degrees allows), the motion rebuilt from those keys with one method,
// and its error at every frame, 2 acos |q1 . q2| in degrees (the angle of captured^-1 rebuilt).
#pragma once

#include "motion.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace slerpviz {

// The methods between kept keys. Lerp is the raw component lerp (not normalised: its norm dips,
// and the CSV shows it); as a rotation q v q^-1 it is Nlerp's, so their errors agree. Squad is
// core's time-aware SQUAD over all the kept keys. Euler lerps the file's own rotation channels
// (BVH only) as written, no wrapping, and composes them in the file's order.
enum class MotionMethod { Lerp, Nlerp, Slerp, Squad, Euler };
inline constexpr std::array<MotionMethod, 5> kMotionMethods{
    MotionMethod::Lerp, MotionMethod::Nlerp, MotionMethod::Slerp, MotionMethod::Squad, MotionMethod::Euler};
const char* motionMethodName(MotionMethod m); // "lerp", "nlerp", "slerp", "squad", "euler"
std::optional<MotionMethod> parseMotionMethod(std::string_view name);
// Euler needs the file's Euler channels: BVH only.
bool methodApplies(const Motion& motion, MotionMethod m);

// The angle between two rotations in degrees, 2 acos |a . b| of a and b normalised (computed
// by atan2 of chords, accurate near 0 where acos is not). Sign-blind: q and -q are 0 apart.
double rotationErrorDeg(const Quatd& captured, const Quatd& rebuilt);

// Frames 0, n, 2n, ... and the last. Precondition: frames >= 2, n >= 1.
std::vector<int> keysEvery(int frames, int n);

// Joint j's rotation at every frame rebuilt from the keys (frame indices, increasing, first 0
// and last frames - 1) with method m.
std::vector<Quatd> rebuildJoint(const Motion& motion, int joint, const std::vector<int>& keys, MotionMethod m);

struct ErrorStats {
    double maxDeg = 0.0;
    double rmsDeg = 0.0;
    int worstFrame = 0; // the first frame with the largest error
};
ErrorStats measureJoint(const Motion& motion, int joint, const std::vector<Quatd>& rebuilt);

// Tolerances taken: a key frame itself is rebuilt within ~1e-12 deg (rounding), so a tolerance
// below 1e-6 deg could not be met by keeping every frame; 180 deg is every rotation.
inline constexpr double kMinToleranceDeg = 1e-6, kMaxToleranceDeg = 180.0;

// Keys such that every frame's error is at most toleranceDeg, for joint j and method m. Greedy,
// as Unity's keyframe reduction: from each key, the farthest next key whose segment keeps every
// frame between within tolerance, found by doubling the reach then bisecting; for SQUAD, whose
// segment depends on the keys beside it, the next key is guessed one segment further on, then a
// check of the whole curve adds each over-tolerance segment's worst frame until none is left.
// Every frame ends within tolerance; the count is not guaranteed minimal.
std::vector<int> keysWithinTolerance(const Motion& motion, int joint, MotionMethod m, double toleranceDeg);

struct ReductionRule {
    int every = 0;            // > 0: keysEvery
    double toleranceDeg = 0;  // otherwise: keysWithinTolerance
};

struct JointReduction {
    int joint = 0;
    MotionMethod method = MotionMethod::Slerp;
    std::vector<int> keys;
    std::vector<Quatd> rebuilt; // per frame
    ErrorStats stats;
};
JointReduction reduceJoint(const Motion& motion, int joint, MotionMethod m, const ReductionRule& rule);

} // namespace slerpviz
