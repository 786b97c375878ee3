// A reduced motion written back out: glTF 2.0 (.gltf with its buffer as a data URI, or .glb)
// holding only the kept keys, or BVH re-sampled at every frame of the original. The bytes are
// returned, for the caller to write through io's atomic writer.
#pragma once

#include "motion.hpp"
#include "reduction.hpp"

#include <optional>
#include <string>
#include <vector>

namespace slerpviz {

enum class ExportFormat { Gltf, Glb, Bvh };
// By the name's extension, case-blind: .gltf, .glb, .bvh; nullopt for any other.
std::optional<ExportFormat> exportFormatFor(const std::string& path);

// reductions[j] is joint j's, all with one method, Slerp or Squad. SLERP becomes LINEAR samplers
// on the kept keys (LINEAR is SLERP in glTF, shortest arc, as the reduction's). SQUAD becomes
// CUBICSPLINE on the same keys, each key's in- and out-tangent the SQUAD curve's own derivative
// there (one-sided, per unit time): the Hermite spline then matches SQUAD's value and velocity
// at every key, the closest a glTF sampler comes to it without keys of its own between. Nodes:
// the joints, with their offsets as translations, in the motion's hierarchy.
std::string exportGltf(const Motion& motion, const std::vector<JointReduction>& reductions, bool binary);

// Every frame of the rebuilt motion (JointReduction::rebuilt) as BVH at the motion's frame time:
// a BVH keeps its own hierarchy, channels and positions (a joint with exactly two rotation
// channels gets the third, since two cannot hold every rebuilt rotation); a glTF's joints get
// Z X Y rotation channels, the root its translation as constant positions. Angles are unwrapped
// frame to frame, so that a file's Euler LERP does not meet a 360 degree jump.
std::string exportBvh(const Motion& motion, const std::vector<JointReduction>& reductions);

} // namespace slerpviz
