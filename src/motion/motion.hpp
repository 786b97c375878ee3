// A motion read from a file (BVH or glTF 2.0): the joints of its hierarchy and, for each joint,
// its local rotation at every frame, the "truth" that keyframe reduction is measured against.
// Math and plain data only (core's quaternions): no GL, no UI, no JSON.
#pragma once

#include "core/quat.hpp"

#include <array>
#include <string>
#include <vector>

namespace slerpviz {

enum class MotionFormat { Bvh, Gltf };

struct Joint {
    std::string name;   // as the file writes it ("mixamorig:LeftArm"); unique within the motion
    int parent = -1;    // index into Motion::joints, -1 for a root
    Vec3d offset{0.0};  // BVH OFFSET, glTF node translation: the bone from the parent
    bool hasEndSite = false;
    Vec3d endSite{0.0}; // BVH End Site offset (the bone's tip), when hasEndSite
    // BVH: the rotation channels in the order written, as axes (0 x, 1 y, 2 z); the joint's
    // rotation is R = R_axes[0] R_axes[1] ... (intrinsic, BVH's definition). Empty for glTF.
    std::vector<int> rotationAxes;
    // BVH: the rotation channels' values in degrees as written, frame-major: value c of frame f
    // is eulerDeg[f * rotationAxes.size() + c]. What Euler LERP interpolates.
    std::vector<double> eulerDeg;
    // BVH: every channel in the order written, 0 1 2 for X Y Z position, 3 4 5 for X Y Z
    // rotation; and the position channels' values, frame-major as eulerDeg. Empty for glTF.
    std::vector<int> channels;
    std::vector<double> positions;
    // The local rotation at every frame, unit, sign-continuous (each frame's dot with the one
    // before is >= 0: the same rotations as the file's, on one side of S^3 so that keys taken
    // from it need no flip).
    std::vector<Quatd> rotations;
};

struct Motion {
    MotionFormat format = MotionFormat::Bvh;
    std::string path;         // the file, for messages
    int frames = 0;           // >= 2
    double frameTime = 0.0;   // seconds, > 0 (glTF: 1 / the sampling rate)
    std::vector<Joint> joints; // parents before children
    std::string animation;    // glTF: the animation sampled (its name, else "animations[i]")

    double timeOf(int frame) const { return frame * frameTime; }
    // Index of the joint with that name, -1 if none.
    int jointIndex(const std::string& name) const;
};

// R = R_axes[0](deg[0]) R_axes[1](deg[1]) ...: BVH's rotation channels composed in the order
// written (intrinsic), angles in degrees. The identity for no channels.
Quatd composeChannels(const std::vector<int>& axes, const double* deg);

// The result of reading a motion: ok, or a one-line error naming the file and where in it (the
// line for BVH, the JSON path for glTF) with the exit code (65 bad content, 66 unreadable);
// notes for what was read but repaired (a non-unit rotation normalised).
struct MotionRead {
    bool ok = false;
    Motion motion;
    std::string error;
    int exitCode = 0;
    std::vector<std::string> notes;
};

// Reads a .bvh, .gltf or .glb file (chosen by the name's extension, case-blind) through the
// bounded reader of io/files.hpp; glTF animations are sampled at sampleRateHz.
inline constexpr double kDefaultSampleRateHz = 60.0;
MotionRead readMotionFile(const std::string& path, double sampleRateHz = kDefaultSampleRateHz);

} // namespace slerpviz
