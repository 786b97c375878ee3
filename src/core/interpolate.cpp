// Method names and the long double great-circle reference.
#include "interpolate.hpp"

#include <cctype>
#include <string>

namespace slerpviz {

const char* methodName(Method m) {
    switch (m) {
    case Method::Lerp: return "lerp";
    case Method::Nlerp: return "nlerp";
    case Method::Slerp: return "slerp";
    case Method::EulerLerp: return "euler";
    case Method::Form1: return "form1";
    case Method::Form2: return "form2";
    case Method::Form3: return "form3";
    case Method::Form4: return "form4";
    case Method::Form5: return "form5";
    case Method::NlerpRetimed: return "nlerp-retimed";
    }
    return "slerp";
}

const char* methodLabel(Method m) {
    switch (m) {
    case Method::Lerp: return "raw LERP";
    case Method::Nlerp: return "NLERP";
    case Method::Slerp: return "SLERP";
    case Method::EulerLerp: return "Euler LERP";
    case Method::Form1: return "form 1: p(p^-1 q)^h";
    case Method::Form2: return "form 2: (p q^-1)^(1-h) q";
    case Method::Form3: return "form 3: (q p^-1)^h p";
    case Method::Form4: return "form 4: q(q^-1 p)^(1-h)";
    case Method::Form5: return "form 5: p^(1-h) q^h";
    case Method::NlerpRetimed: return "NLERP, re-timed";
    }
    return "SLERP";
}

const char* shortMethodLabel(Method m) {
    switch (m) {
    case Method::Form1: return "form 1";
    case Method::Form2: return "form 2";
    case Method::Form3: return "form 3";
    case Method::Form4: return "form 4";
    case Method::Form5: return "form 5";
    case Method::NlerpRetimed: return "NLERP re-timed";
    default: return methodLabel(m);
    }
}

std::optional<Method> parseMethod(std::string_view name) {
    std::string lower(name);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (Method m : kMethods)
        if (lower == methodName(m)) return m;
    return std::nullopt;
}

Quat<long double> slerpReferenceLd(const Quat<long double>& p, const Quat<long double>& q,
                                   long double h) {
    using L = long double;
    const L c = dot4(p, q);
    // r: unit part of q orthogonal to p.
    Quat<L> r(q.w - c * p.w, q.x - c * p.x, q.y - c * p.y, q.z - c * p.z);
    const L rn = norm4(r);
    const L omega = std::atan2(rn, c);
    if (rn == 0.0L) {
        if (c > 0) return p;
        r = orthogonalTo(p); // antipodal: same choice as slerpSin
    } else {
        r = Quat<L>(r.w / rn, r.x / rn, r.y / rn, r.z / rn);
    }
    const L a = std::cos(h * omega), b = std::sin(h * omega);
    return Quat<L>(a * p.w + b * r.w, a * p.x + b * r.x, a * p.y + b * r.y, a * p.z + b * r.z);
}

Quatd slerpReference(const Quatd& p, const Quatd& q, double h, Path path) {
    const Quatd qq = alignForPath(p, q, path);
    return quatCast<double>(
        slerpReferenceLd(quatCast<long double>(p), quatCast<long double>(qq), (long double)h));
}

} // namespace slerpviz
