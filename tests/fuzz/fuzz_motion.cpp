// libFuzzer target: the motion readers and the reduction. Any byte string is refused with a
// message and 65, or reads into a motion whose every frame is a unit quaternion, and which every
// method then reduces (every 3rd frame, and to a 5 degree tolerance) within what it promises.
#include "motion/bvh_reader.hpp"
#include "motion/gltf_reader.hpp"
#include "motion/reduction.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

void check(const slerpviz::MotionRead& r) {
    using namespace slerpviz;
    if (!r.ok) {
        if (r.error.empty() || r.exitCode != 65) std::abort();
        return;
    }
    const Motion& m = r.motion;
    if (m.frames < 2 || !(m.frameTime > 0) || m.joints.empty()) std::abort();
    for (const Joint& j : m.joints) {
        if (j.rotations.size() != size_t(m.frames)) std::abort();
        for (const Quatd& q : j.rotations)
            if (!(std::abs(norm4(q) - 1.0) < 1e-9)) std::abort();
    }
    // A few bytes of glTF may ask for 10^7 samples (its times, not its size, say how many): read,
    // but not reduced here, so that each input stays a fraction of a second.
    if (size_t(m.frames) * m.joints.size() > 100000) return;
    for (MotionMethod mm : kMotionMethods) {
        if (!methodApplies(m, mm)) continue;
        (void)reduceJoint(m, 0, mm, {.every = 3});
        if (reduceJoint(m, 0, mm, {.toleranceDeg = 5.0}).stats.maxDeg > 5.0) std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    check(slerpviz::parseBvh(text, "fuzz.bvh"));
    const bool glb = text.compare(0, 4, "glTF") == 0;
    check(slerpviz::parseGltf(text, "/nonexistent/fuzz.gltf", glb, 30.0));
    return 0;
}
