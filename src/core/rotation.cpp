// Conversions and the rotation text parser.
#include "rotation.hpp"

#include "io/quote.hpp"
#include "parse_number.hpp"

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

namespace slerpviz {

Quatd fromAxisAngleRad(const Vec3d& axis, double angleRad) {
    const double n = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    const double s = std::sin(angleRad * 0.5) / n;
    return Quatd(std::cos(angleRad * 0.5), axis.x * s, axis.y * s, axis.z * s);
}

Quatd fromAxisAngleDeg(const Vec3d& axis, double angleDeg) {
    return fromAxisAngleRad(axis, angleDeg * (M_PI / 180.0));
}

AxisAngle toAxisAngle(const Quatd& q) {
    const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    AxisAngle out;
    out.angleRad = 2.0 * std::atan2(s, q.w);
    if (s > 0.0) out.axis = Vec3d(q.x / s, q.y / s, q.z / s);
    return out;
}

const char* eulerOrderName(EulerOrder order) {
    switch (order) {
    case EulerOrder::XYZ: return "XYZ";
    case EulerOrder::XZY: return "XZY";
    case EulerOrder::YXZ: return "YXZ";
    case EulerOrder::YZX: return "YZX";
    case EulerOrder::ZXY: return "ZXY";
    case EulerOrder::ZYX: return "ZYX";
    }
    return "XYZ";
}

std::optional<EulerOrder> parseEulerOrder(std::string_view name) {
    for (EulerOrder o : kEulerOrders) {
        std::string_view n = eulerOrderName(o);
        if (name.size() == 3 && std::toupper(name[0]) == n[0] && std::toupper(name[1]) == n[1] &&
            std::toupper(name[2]) == n[2])
            return o;
    }
    return std::nullopt;
}

namespace {

// Axis index of each letter of an order, e.g. ZXY -> {2, 0, 1}.
std::array<int, 3> axesOf(EulerOrder order) {
    const char* n = eulerOrderName(order);
    return {n[0] - 'X', n[1] - 'X', n[2] - 'X'};
}

Quatd axisQuat(int axis, double angle) {
    Vec3d a(0.0);
    a[axis] = 1.0;
    return fromAxisAngleRad(a, angle);
}

} // namespace

Quatd fromEulerAxes(const std::array<int, 3>& axes, const Vec3d& anglesRad) {
    // Intrinsic: R = R_a0 * R_a1 * R_a2.
    return axisQuat(axes[0], anglesRad[0]) * axisQuat(axes[1], anglesRad[1]) *
           axisQuat(axes[2], anglesRad[2]);
}

Quatd fromEuler(const Vec3d& anglesRad, EulerOrder order) {
    return fromEulerAxes(axesOf(order), anglesRad);
}

Vec3d toEuler(const Quatd& q, EulerOrder order) {
    // Tait-Bryan decomposition of R = R_i(a) R_j(b) R_k(c) with (i, j, k) a permutation.
    // For an even permutation (XYZ, YZX, ZXY) the sign e = +1, else -1. Then
    // R[i][k] (row i, col k) = e * sin(b), and a, c follow from the other entries of row i and
    // column k. glm matrices are column-major: m[col][row].
    const auto ax = axesOf(order);
    const int i = ax[0], j = ax[1], k = ax[2];
    const double e = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    const glm::dmat3 m = glm::mat3_cast(glm::normalize(q));
    auto at = [&](int row, int col) { return m[col][row]; };
    const double sb = std::clamp(e * at(i, k), -1.0, 1.0);
    double a, b, c;
    b = std::asin(sb);
    const double cb = std::sqrt(at(i, i) * at(i, i) + at(i, j) * at(i, j));
    // Switch at sqrt(eps) ~ 1.5e-8: above it the atan2s lose eps/cb (<= 1.5e-8 rad); below it the
    // lock formula ignores a rotation of about cb (< 1.5e-8 rad). Both errors then stay <= 1.5e-8.
    if (cb > 1.5e-8) {
        a = std::atan2(-e * at(j, k), at(k, k));
        c = std::atan2(-e * at(i, j), at(i, i));
    } else {
        // Gimbal lock: only a +- c is determined; put it all in a.
        b = sb > 0 ? M_PI / 2 : -M_PI / 2;
        c = 0.0;
        a = std::atan2(e * at(k, j), at(j, j));
    }
    return Vec3d(a, b, c);
}

glm::dmat3 toMatrix(const Quatd& q) { return glm::mat3_cast(q); }

Quatd fromMatrix(const glm::dmat3& m) {
    Quatd q = glm::quat_cast(m);
    return q.w < 0.0 ? -q : q;
}

std::optional<Quatd> safeNormalize(const Quatd& q) {
    if (!isFinite(q)) return std::nullopt;
    // Scale first so that |q|^2 neither overflows nor underflows.
    const double m = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    if (!(m > 0.0)) return std::nullopt;
    const Quatd s(q.w / m, q.x / m, q.y / m, q.z / m);
    const double n = norm4(s);
    return Quatd(s.w / n, s.x / n, s.y / n, s.z / n);
}

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

// The items of a comma-separated list, each trimmed (empty items kept, for the message).
std::vector<std::string_view> splitCommas(std::string_view text) {
    std::vector<std::string_view> items;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        items.push_back(trim(text.substr(start, comma == text.npos ? text.npos : comma - start)));
        if (comma == text.npos) return items;
        start = comma + 1;
    }
}

// A number at the start of s (an optional '+' or '-', then from_chars' general format: no hex,
// no "inf" or "nan" accepted as finite); rest is what follows it. Returns an error or empty.
std::string leadingNumber(std::string_view s, double& v, std::string_view& rest) {
    std::string_view digits = s;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    const auto [ptr, ec] = parseDouble(digits.data(), digits.data() + digits.size(), v);
    if (ec == std::errc::result_out_of_range) return "number out of range: " + quotedValue(s);
    if (ec != std::errc()) return "not a number: " + quotedValue(s);
    if (!std::isfinite(v)) return "not a finite number: " + quotedValue(s);
    rest = trim(std::string_view(ptr, size_t(digits.data() + digits.size() - ptr)));
    return {};
}

std::string wholeNumber(std::string_view item, double& v) {
    if (item.empty()) return "empty number";
    std::string_view rest;
    if (std::string e = leadingNumber(item, v, rest); !e.empty()) return e;
    if (!rest.empty()) return "not a number: " + quotedValue(item);
    return {};
}

// Comma-separated numbers; returns an error message or empty.
std::string parseNumbers(std::string_view text, std::vector<double>& out) {
    out.clear();
    for (std::string_view item : splitCommas(text)) {
        double v = 0.0;
        std::string e = wholeNumber(item, v);
        if (e == "empty number") return "empty number in " + quotedValue(text);
        if (!e.empty()) return e;
        out.push_back(v);
    }
    return {};
}

enum class AngleUnit { None, Deg, Rad };
struct Angle {
    double rad = 0.0;
    AngleUnit unit = AngleUnit::None; // None: a bare number, in degrees
};

constexpr std::string_view kDegreeSign = "\xC2\xB0", kPiSign = "\xCF\x80";

// The closed angle grammar: NUMBER [deg | ° | rad], or [+|-][NUMBER[*]](pi | π)[/NUMBER] [rad].
std::string parseAngle(std::string_view item, Angle& out) {
    if (item.empty()) return "empty number";
    // "pi" in any case (PI, Pi: how calculators and code write it).
    std::string lower(item);
    for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    size_t pi = lower.find("pi");
    size_t piLen = 2;
    if (pi == item.npos) {
        pi = item.find(kPiSign);
        piLen = kPiSign.size();
    }
    if (pi != item.npos) {
        std::string_view coefText = trim(item.substr(0, pi));
        if (!coefText.empty() && coefText.back() == '*')
            coefText = trim(coefText.substr(0, coefText.size() - 1));
        double coef = 1.0;
        if (coefText == "-") coef = -1.0;
        else if (!coefText.empty() && coefText != "+") {
            if (std::string e = wholeNumber(coefText, coef); !e.empty())
                return "before pi: " + e + " in " + quotedValue(item);
        }
        std::string_view rest = trim(item.substr(pi + piLen));
        double denom = 1.0;
        if (!rest.empty() && rest.front() == '/') {
            rest = trim(rest.substr(1));
            // Unsigned: the sign goes in front ("-pi/4"), so "pi/-4" is refused.
            const unsigned char c = rest.empty() ? 0 : static_cast<unsigned char>(rest.front());
            const bool digit = std::isdigit(c) || c == '.';
            if (!digit)
                return "expected a number after '/' in " + quotedValue(item);
            if (std::string e = leadingNumber(rest, denom, rest); !e.empty())
                return "after '/': " + e + " in " + quotedValue(item);
            if (denom == 0.0) return "division by zero in " + quotedValue(item);
        }
        if (rest == "deg" || rest == kDegreeSign)
            return "an angle in pi is in radians, not degrees: " + quotedValue(item);
        if (!rest.empty() && rest != "rad")
            return "unexpected " + quotedValue(rest) + " after pi in " + quotedValue(item);
        out.rad = coef * M_PI / denom;
        if (!std::isfinite(out.rad)) return "angle out of range: " + quotedValue(item);
        out.unit = AngleUnit::Rad;
        return {};
    }
    double v = 0.0;
    std::string_view rest;
    if (std::string e = leadingNumber(item, v, rest); !e.empty()) return e;
    if (rest.empty() || rest == "deg" || rest == kDegreeSign) {
        out.rad = v * (M_PI / 180.0); // as fromAxisAngleDeg: "0,0,1@90" gives the same bits
        out.unit = rest.empty() ? AngleUnit::None : AngleUnit::Deg;
    } else if (rest == "rad") {
        out.rad = v;
        out.unit = AngleUnit::Rad;
    } else {
        return "unknown angle unit " + quotedValue(rest) + " in " + quotedValue(item) +
               " (deg, rad, or none for degrees; pi/2 for radians in pi)";
    }
    return {};
}

// "x", "-y", "+Z": a coordinate axis. Returns false when text is not a lone word; fills error
// for a word that names no axis.
bool letterAxis(std::string_view text, std::string_view whole, Vec3d& axis, std::string& error) {
    std::string_view word = text;
    double sign = 1.0;
    if (!word.empty() && (word.front() == '-' || word.front() == '+')) {
        sign = word.front() == '-' ? -1.0 : 1.0;
        word.remove_prefix(1);
    }
    if (word.empty() || !std::all_of(word.begin(), word.end(), [](char c) {
            return std::isalpha(static_cast<unsigned char>(c)) != 0;
        }))
        return false;
    const char c = char(std::tolower(static_cast<unsigned char>(word.front())));
    if (word.size() != 1 || c < 'x') {
        error = "unknown axis " + quotedValue(word) + " in " + quotedValue(whole) +
                " (x, y, z, or three numbers ax,ay,az)";
        return true;
    }
    axis = Vec3d(0.0);
    axis[c - 'x'] = sign;
    return true;
}

// Intrinsic order letters: three of X, Y, Z in capitals, each unlike the one before.
std::string parseEulerAxes(std::string_view name, std::array<int, 3>& axes) {
    const std::string shownName = "Euler order " + quotedValue(name);
    const bool anyLower = std::any_of(name.begin(), name.end(), [](char c) {
        return c == 'x' || c == 'y' || c == 'z';
    });
    for (char c : name)
        if (c != 'X' && c != 'Y' && c != 'Z' && c != 'x' && c != 'y' && c != 'z')
            return shownName + ": " + quotedValue(std::string_view(&c, 1)) +
                   " is no axis (orders are 3 of X, Y, Z, e.g. XYZ or ZXZ)";
    if (name.size() != 3)
        return shownName + ": needs 3 axis letters, got " + std::to_string(name.size());
    if (anyLower)
        return shownName + ": write it in capitals (intrinsic); in SciPy lower case means " +
               "extrinsic, and extrinsic xyz by a,b,c is euler:ZYX:c,b,a";
    for (int i = 0; i < 3; ++i) axes[size_t(i)] = name[size_t(i)] - 'X';
    if (axes[0] == axes[1] || axes[1] == axes[2])
        return shownName + ": an axis repeats the one before it (the Tait-Bryan orders XYZ XZY " +
               "YXZ YZX ZXY ZYX, or proper Euler orders such as ZXZ)";
    return {};
}

// The four numbers of a quaternion form, normalised, with the note when they were not unit.
void takeQuaternion(const Quatd& raw, const char* order, ParsedRotation& r) {
    const auto unit = safeNormalize(raw);
    if (!unit) {
        r.error = "zero-length quaternion";
        return;
    }
    const double m = std::max({std::abs(raw.w), std::abs(raw.x), std::abs(raw.y), std::abs(raw.z)});
    r.q = *unit;
    r.inputNorm = m * norm4(Quatd(raw.w / m, raw.x / m, raw.y / m, raw.z / m)); // no overflow
    r.ok = true;
    if (std::abs(r.inputNorm - 1.0) > 1e-9) {
        r.normalised = true;
        char buf[200];
        std::snprintf(buf, sizeof buf, "quaternion had norm %.9g and was normalised to %s (w,x,y,z); %s",
                      r.inputNorm, formatQuat(r.q).c_str(), order);
        r.note = buf;
    }
}

void parseAxisAngle(std::string_view text, size_t at, ParsedRotation& r) {
    const std::string_view axisText = trim(text.substr(0, at));
    Vec3d axis(0.0);
    if (!letterAxis(axisText, text, axis, r.error)) {
        std::vector<double> nums;
        if (std::string e = parseNumbers(axisText, nums); !e.empty()) {
            r.error = "axis: " + e;
            return;
        }
        if (nums.size() != 3) {
            r.error = "axis needs 3 numbers (ax,ay,az@deg) or a letter (z@90), got " +
                      std::to_string(nums.size()) + " numbers";
            return;
        }
        axis = Vec3d(nums[0], nums[1], nums[2]);
    } else if (!r.error.empty()) {
        return;
    }
    const std::vector<std::string_view> items = splitCommas(text.substr(at + 1));
    if (items.size() != 1) {
        r.error = "angle needs 1 number after '@', got " + std::to_string(items.size());
        return;
    }
    Angle angle;
    if (std::string e = parseAngle(items[0], angle); !e.empty()) {
        r.error = "angle: " + e;
        return;
    }
    // Scaled by the largest component before normalising: |a|^2 of [1e-300, 0, 0] underflows.
    const double m = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
    if (!(m > 0.0)) {
        r.error = "zero-length rotation axis";
        return;
    }
    const Vec3d unitAxis = axis / m / glm::length(axis / m);
    r.q = fromAxisAngleRad(unitAxis, angle.rad);
    r.ok = true;
}

void parseEulerForm(std::string_view body, ParsedRotation& r) {
    const size_t colon = body.find(':');
    if (colon == body.npos) {
        r.error = "euler: expected euler:ORDER:a,b,c (e.g. euler:XYZ:30,40,50), got " +
                  quotedValue(body);
        return;
    }
    std::array<int, 3> axes{};
    if (std::string e = parseEulerAxes(trim(body.substr(0, colon)), axes); !e.empty()) {
        r.error = e;
        return;
    }
    const std::string_view anglesText = body.substr(colon + 1);
    const std::vector<std::string_view> items = splitCommas(anglesText);
    if (items.size() != 3) {
        r.error = "Euler angles: needs 3 angles a,b,c, got " + std::to_string(items.size());
        return;
    }
    Vec3d rad(0.0);
    std::string_view bare, inRad; // an angle in (default) degrees and one in radians, if any
    for (size_t i = 0; i < 3; ++i) {
        Angle a;
        if (std::string e = parseAngle(items[i], a); !e.empty()) {
            r.error = "Euler angle " + std::to_string(i + 1) + ": " + e;
            return;
        }
        rad[int(i)] = a.rad;
        // A zero is the same in either unit: "pi/2,0,0" mixes nothing.
        std::string_view& first = a.unit == AngleUnit::Rad ? inRad : bare;
        if (a.rad != 0.0 && first.empty()) first = items[i];
    }
    if (!bare.empty() && !inRad.empty()) {
        r.error = "Euler angles mix degrees and radians: " + quotedValue(bare) +
                  " is in degrees, " + quotedValue(inRad) +
                  " in radians (a unit on each, or none for degrees: " + quotedValue(anglesText) +
                  ")";
        return;
    }
    r.q = fromEulerAxes(axes, rad);
    r.ok = true;
}

// "z90", "z 90", "z,90", "-x,pi/2": an axis letter and an angle without the '@' between them.
// Returns the rotation as it was probably meant ("z@90"), or empty when text is not that.
std::string axisAngleWithoutAt(std::string_view text) {
    size_t i = 0;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (i >= text.size()) return {};
    const char c = char(std::tolower(static_cast<unsigned char>(text[i])));
    if (c != 'x' && c != 'y' && c != 'z') return {};
    const std::string_view axis = text.substr(0, i + 1);
    std::string_view rest = trim(text.substr(i + 1));
    if (!rest.empty() && (rest.front() == ',' || rest.front() == '=')) rest = trim(rest.substr(1));
    Angle a;
    if (rest.empty() || !parseAngle(rest, a).empty()) return {};
    return std::string(axis) + "@" + std::string(rest);
}

} // namespace

ParsedRotation parseRotation(std::string_view textIn) {
    ParsedRotation r;
    const std::string_view text = trim(textIn);
    if (text.empty()) {
        r.error = "empty rotation (expected w,x,y,z, ax,ay,az@deg, z@90, euler:XYZ:a,b,c or "
                  "xyzw:x,y,z,w)";
        return r;
    }
    // A named form: a word and a colon in front ("euler:", "xyzw:", "wxyz:").
    if (const size_t colon = text.find(':'); colon != text.npos) {
        std::string head(trim(text.substr(0, colon)));
        if (!head.empty() && std::all_of(head.begin(), head.end(), [](char c) {
                return std::isalpha(static_cast<unsigned char>(c)) != 0;
            })) {
            for (char& c : head) c = char(std::tolower(static_cast<unsigned char>(c)));
            const std::string_view body = text.substr(colon + 1);
            if (head == "euler") {
                parseEulerForm(body, r);
                return r;
            }
            if (head == "xyzw" || head == "wxyz") {
                std::vector<double> n;
                if (std::string e = parseNumbers(body, n); !e.empty()) {
                    r.error = head + ": " + e;
                } else if (n.size() != 4) {
                    r.error = head + ": needs 4 numbers " +
                              (head == "xyzw" ? "x,y,z,w" : "w,x,y,z") + ", got " +
                              std::to_string(n.size());
                } else if (head == "xyzw") {
                    takeQuaternion(Quatd(n[3], n[0], n[1], n[2]), "read as x,y,z,w (xyzw:)", r);
                } else {
                    takeQuaternion(Quatd(n[0], n[1], n[2], n[3]), "read as w,x,y,z (wxyz:)", r);
                }
                return r;
            }
            r.error = "unknown form " + quotedValue(head + ":") +
                      " (euler:ORDER:a,b,c, xyzw:x,y,z,w or wxyz:w,x,y,z)";
            return r;
        }
    }
    if (const size_t at = text.find('@'); at != text.npos) {
        parseAxisAngle(text, at, r);
        return r;
    }
    if (std::string fix = axisAngleWithoutAt(text); !fix.empty()) {
        r.error = "not a rotation: " + quotedValue(text) + ": did you mean " + fix + "?";
        return r;
    }
    std::vector<double> nums;
    if (std::string e = parseNumbers(text, nums); !e.empty()) {
        r.error = e;
        return r;
    }
    if (nums.size() != 4) {
        r.error = "quaternion needs 4 numbers w,x,y,z (or ax,ay,az@deg), got " +
                  std::to_string(nums.size());
        return r;
    }
    // Scalar first, as documented; the note says so, for a scalar-last quaternion typed bare.
    takeQuaternion(Quatd(nums[0], nums[1], nums[2], nums[3]), "read as w,x,y,z: for x,y,z,w write xyzw:x,y,z,w", r);
    return r;
}

std::string formatQuat(const Quatd& q) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g", q.w, q.x, q.y, q.z);
    return buf;
}

} // namespace slerpviz
