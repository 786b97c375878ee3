// The batch SLERP: keys are copied a block at a time into arrays of components (w[], x[], ...)
// so that the loop over a block is plain arithmetic on arrays, which the compiler turns into
// vector code (SSE2 everywhere; AVX2 too where the processor has it, picked at run time on
// x86-64). This file is compiled with -fno-math-errno (sqrt is then one instruction, no errno
// branch), -fno-trapping-math (a select may compute both of its sides) and -ffp-contract=off (no
// fused multiply-add in either variant: the same bits on every machine, and slerpShortestFast
// equal to the batch).
#include "core/slerp_batch.hpp"

#include "core/interpolate.hpp"

#include <cmath>
#include <stdexcept>

namespace slerpviz {
namespace {

constexpr size_t kBlock = 64;

// asin(x) = x + x z P(z), z = x^2, for x in [0, 1/sqrt(2)] (Omega/2 <= pi/4 on the short arc):
// P of degree 6 fitted to minimax (iteratively reweighted least squares over 400 Chebyshev
// nodes): relative error 1.6e-8, so Omega is off by at most 2.4e-8 rad before rounding.
inline float asinHalfRange(float x) {
    const float z = x * x;
    float p = 0.1113475564f;
    p = p * z - 0.09266706375f;
    p = p * z + 0.07700074069f;
    p = p * z + 0.01638106739f;
    p = p * z + 0.0465034277f;
    p = p * z + 0.07488476473f;
    p = p * z + 0.1666690576f;
    return x + x * z * p;
}

// sin(x) = x + x z Q(z), z = x^2, for x in [0, pi/2] (h Omega with h in [0, 1]): Q of degree 3,
// fitted the same way: relative error 6.1e-9.
inline float sinQuarterRange(float x) {
    const float z = x * x;
    float q = 2.605759937e-06f;
    q = q * z - 0.0001980959356f;
    q = q * z + 0.008333066117f;
    q = q * z - 0.1666665955f;
    return x + x * z * q;
}

// One key: every step is a select, never a branch (so that the block's loop over it is vector
// code): the flip to the short arc is the sign of q, and below sin(Omega) = 16 FLT_MIN (p = q to
// the last bit) the weights are their limits 1 - h, h.
struct Key {
    float w, x, y, z;
};
inline Key slerpKey(Key p, Key qIn, float h) {
    const float d = p.w * qIn.w + p.x * qIn.x + p.y * qIn.y + p.z * qIn.z;
    const float sign = d < 0.0f ? -1.0f : 1.0f;
    const Key q{sign * qIn.w, sign * qIn.x, sign * qIn.y, sign * qIn.z};
    const float dw = p.w - q.w, dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
    const float sw = p.w + q.w, sx = p.x + q.x, sy = p.y + q.y, sz = p.z + q.z;
    const float a = std::sqrt(dw * dw + dx * dx + dy * dy + dz * dz);
    const float c = std::sqrt(sw * sw + sx * sx + sy * sy + sz * sz);
    const float omega = 2.0f * asinHalfRange(std::min(0.5f * a, 0.70710678f));
    const float sinOmega = 0.5f * a * c;
    const bool atRest = !(sinOmega > 16.0f * 1.17549435e-38f);
    const float inv = 1.0f / (atRest ? 1.0f : sinOmega);
    const float w0 = atRest ? 1.0f - h : sinQuarterRange((1.0f - h) * omega) * inv;
    const float w1 = atRest ? h : sinQuarterRange(h * omega) * inv;
    return {w0 * p.w + w1 * q.w, w0 * p.x + w1 * q.x, w0 * p.y + w1 * q.y, w0 * p.z + w1 * q.z};
}

// A block of keys as arrays of components (copies: out may be p or q itself).
struct Block {
    float pw[kBlock], px[kBlock], py[kBlock], pz[kBlock];
    float qw[kBlock], qx[kBlock], qy[kBlock], qz[kBlock];
    float h[kBlock];
    float ow[kBlock], ox[kBlock], oy[kBlock], oz[kBlock];
};

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__EMSCRIPTEN__)
__attribute__((target_clones("avx2", "default")))
#endif
void slerpBlock(Block& b, size_t n) {
    for (size_t i = 0; i < n; ++i) {
        const Key r = slerpKey({b.pw[i], b.px[i], b.py[i], b.pz[i]}, {b.qw[i], b.qx[i], b.qy[i], b.qz[i]}, b.h[i]);
        b.ow[i] = r.w, b.ox[i] = r.x, b.oy[i] = r.y, b.oz[i] = r.z;
    }
}

bool inUnitRange(float h) { return h >= 0.0f && h <= 1.0f; }

Quatf extrapolate(const Quatf& p, const Quatf& q, float h) {
    return slerpSin(p, alignForPath(p, q, Path::Shortest), h);
}

void run(const Quatf* p, const Quatf* q, const float* h, Quatf* out, size_t count) {
    Block b;
    for (size_t start = 0; start < count; start += kBlock) {
        const size_t n = std::min(kBlock, count - start);
        for (size_t j = 0; j < n; ++j) {
            const Quatf& pj = p[start + j];
            const Quatf& qj = q[start + j];
            b.pw[j] = pj.w, b.px[j] = pj.x, b.py[j] = pj.y, b.pz[j] = pj.z;
            b.qw[j] = qj.w, b.qx[j] = qj.x, b.qy[j] = qj.y, b.qz[j] = qj.z;
            b.h[j] = h[start + j];
        }
        slerpBlock(b, n);
        bool extrapolated = false;
        for (size_t j = 0; j < n; ++j) {
            extrapolated |= !inUnitRange(b.h[j]);
            out[start + j] = Quatf(b.ow[j], b.ox[j], b.oy[j], b.oz[j]);
        }
        if (!extrapolated) continue;
        // Extrapolation leaves the polynomials' range: the scalar formula, for those keys only.
        for (size_t j = 0; j < n; ++j)
            if (!inUnitRange(b.h[j]))
                out[start + j] = extrapolate(Quatf(b.pw[j], b.px[j], b.py[j], b.pz[j]),
                                             Quatf(b.qw[j], b.qx[j], b.qy[j], b.qz[j]), b.h[j]);
    }
}

} // namespace

void slerpShortestBatch(std::span<const Quatf> p, std::span<const Quatf> q, std::span<const float> h,
                        std::span<Quatf> out) {
    if (q.size() != p.size() || h.size() != p.size() || out.size() != p.size())
        throw std::invalid_argument("slerpShortestBatch: p, q, h and out must have the same length");
    run(p.data(), q.data(), h.data(), out.data(), p.size());
}

Quatf slerpShortestFast(const Quatf& p, const Quatf& q, float h) {
    if (!inUnitRange(h)) return extrapolate(p, q, h);
    const Key r = slerpKey({p.w, p.x, p.y, p.z}, {q.w, q.x, q.y, q.z}, h);
    return Quatf(r.w, r.x, r.y, r.z);
}

} // namespace slerpviz
