// The glTF 2.0 reader (.gltf with external or data-URI buffers, .glb) on Debian's tinygltf: the
// node hierarchy, and the first animation's rotation channels sampled at a chosen rate, read as
// the specification defines them (Appendix C): STEP holds the key before; LINEAR is SLERP along
// the shortest arc; CUBICSPLINE is the Hermite spline of the components with the file's tangents
// scaled by the key interval, then normalised. Refusals name the file and the JSON path
// ("run.gltf: animations[0].samplers[1].input: time 0.5 at [3] is not after 0.5 at [2]").
#pragma once

#include "motion.hpp"

#include <string>
#include <string_view>

namespace slerpviz {

// frames x joints above this is refused (65): each sample holds a quaternion (32 bytes), so this
// bounds the motion at 320 MB whatever the file's times say (a 10 000-frame, 60-joint capture is
// 600 000).
inline constexpr double kMaxMotionSamples = 1e7;
// Sampling rates taken: 1 to 1000 Hz.
inline constexpr double kMinSampleRateHz = 1.0, kMaxSampleRateHz = 1000.0;

// bytes: the .gltf's JSON or the .glb's bytes; external buffers are read beside path, through
// the same bounded reader as every input.
MotionRead parseGltf(std::string_view bytes, const std::string& path, bool binary,
                     double sampleRateHz);

} // namespace slerpviz
