// SLERP over arrays of keys at once: playing or reducing a motion is frames x joints of them.
// Float, along the shorter arc (q taken as -q where p.q < 0, as glm::slerp and glTF's LINEAR
// do), within 3e-7 rad of a long double reference for h in [0, 1]. The construction is
// slerpSin's (the S^3 angle from the chords |p - q| and |p + q|, sin(Omega) = |p - q||p + q| / 2),
// with asin and sin by polynomials, so that a block of keys runs as vector code: no libm call
// and no branch per key. Inputs are unit quaternions.
#pragma once

#include "core/quat.hpp"

#include <span>

namespace slerpviz {

// out[i] = SLERP of p[i] and q[i] at h[i], along the shorter arc. An h outside [0, 1]
// (extrapolation) or not finite takes slerpSin's path for that key. All four spans the same
// length (else std::invalid_argument); out may be p or q itself.
void slerpShortestBatch(std::span<const Quatf> p, std::span<const Quatf> q,
                        std::span<const float> h, std::span<Quatf> out);

// One key, the same arithmetic as the batch (bit for bit).
Quatf slerpShortestFast(const Quatf& p, const Quatf& q, float h);

} // namespace slerpviz
