// The glTF reader (see gltf_reader.hpp): tinygltf parses the JSON, the GLB container and the
// buffers (data URIs included); its file callbacks go through io's bounded reader, and images are
// never decoded (a motion needs none). Everything after the parse is checked here, with the JSON
// path of what is wrong: accessors against their buffers, sampler times, rotation norms.
#include "gltf_reader.hpp"

#include "core/interpolate.hpp"
#include "core/rotation.hpp"
#include "io/files.hpp"
#include "io/quote.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>

#include <unistd.h>

namespace slerpviz {
namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}
std::string idx(const char* what, size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

// tinygltf's file callbacks: only regular files, read through readInputFile (64 MiB, no FIFO,
// no device, bounded in time); no "~" expansion.
bool fileExists(const std::string& path, void*) { return !path.empty() && access(path.c_str(), F_OK) == 0; }
std::string expandPath(const std::string& path, void*) { return path; }
bool readWhole(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    InputFile in = readInputFile(path);
    if (!in.ok) {
        if (err) *err = in.error;
        return false;
    }
    out->assign(in.bytes.begin(), in.bytes.end());
    return true;
}
bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err = "writing is not done here";
    return false;
}
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
               void*) {
    return true; // images are not decoded: the motion needs none
}

std::string firstLine(const std::string& s) {
    std::string l = s.substr(0, s.find('\n'));
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) l.pop_back();
    return l;
}

// How far a stored rotation may be from unit before it is reported: float32 stores each
// component within 6e-8 relative, so |q| of a unit quaternion written in float is within ~1.2e-7;
// exporters that print 6 digits are within ~1e-6. A normalised integer's step is 1/127 or 1/32767.
double unitSlack(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 4.0 / 127.0;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 4.0 / 32767.0;
    default: return 1e-5;
    }
}

struct Sampler {
    enum class Kind { Step, Linear, Cubic } kind = Kind::Linear;
    std::vector<double> times;
    std::vector<Quatd> values;               // one per time: the key's rotation (unit)
    std::vector<Quatd> hermite;              // CUBICSPLINE: the values as stored when within
                                             // rounding of unit (the spline is of the stored
                                             // components), else normalised as noted
    std::vector<Quatd> inTangent, outTangent; // CUBICSPLINE only
};

class Reader {
public:
    Reader(const std::string& path, double rate) : path_(path), rate_(rate) {}

    MotionRead run(std::string_view bytes, bool binary) {
        if (!load(bytes, binary) || !readNodes() || !readAnimations()) {
            r_.ok = false;
            r_.exitCode = 65;
            r_.motion = {};
            return std::move(r_);
        }
        r_.ok = true;
        r_.motion.path = path_;
        r_.motion.format = MotionFormat::Gltf;
        return std::move(r_);
    }

private:
    const std::string& path_;
    double rate_;
    tinygltf::Model model_;
    MotionRead r_;
    std::vector<int> jointOfNode_;       // node index -> joint index
    std::vector<Quatd> restRotation_;    // per joint

    bool error(const std::string& where, const std::string& what) {
        r_.error = shownPath(path_) + ": " + (where.empty() ? "" : where + ": ") + what;
        return false;
    }
    void noteOnce(const std::string& where, const std::string& what) {
        constexpr size_t kMaxNotes = 8; // then one line counting the rest
        if (r_.notes.size() < kMaxNotes) r_.notes.push_back(shownPath(path_) + ": " + where + ": " + what);
        else ++moreNotes_;
    }
    size_t moreNotes_ = 0;

    bool load(std::string_view bytes, bool binary) {
        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(skipImage, nullptr);
        loader.SetFsCallbacks({fileExists, expandPath, readWhole, writeNothing, nullptr});
        const size_t slash = path_.find_last_of('/');
        const std::string dir = slash == std::string::npos ? "." : path_.substr(0, slash);
        std::string err, warn;
        if (bytes.size() > 0xffffffffu) return error("", "too large");
        const bool ok =
            binary ? loader.LoadBinaryFromMemory(&model_, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                 unsigned(bytes.size()), dir)
                   : loader.LoadASCIIFromString(&model_, &err, &warn, bytes.data(), unsigned(bytes.size()), dir);
        if (!ok) return error("", "tinygltf cannot read it as glTF 2.0: " + clipped(firstLine(err.empty() ? warn : err), 200));
        return true;
    }

    // Parents before children, each node once: a node listed as the child of two, or in a cycle,
    // is refused (the specification's node hierarchy is a forest).
    bool readNodes() {
        const auto& nodes = model_.nodes;
        if (nodes.empty()) return error("nodes", "the file has no nodes to animate");
        std::vector<int> parent(nodes.size(), -1);
        for (size_t i = 0; i < nodes.size(); ++i)
            for (size_t c = 0; c < nodes[i].children.size(); ++c) {
                const int ch = nodes[i].children[c];
                const std::string where = idx("nodes", i) + ".children[" + std::to_string(c) + "]";
                if (ch < 0 || size_t(ch) >= nodes.size()) return error(where, "node " + std::to_string(ch) + " does not exist");
                if (parent[size_t(ch)] >= 0 || size_t(ch) == i)
                    return error(where, "node " + std::to_string(ch) + " has two parents (nodes " +
                                            std::to_string(parent[size_t(ch)] >= 0 ? parent[size_t(ch)] : ch) +
                                            " and " + std::to_string(i) + ")");
                parent[size_t(ch)] = int(i);
            }
        jointOfNode_.assign(nodes.size(), -1);
        std::vector<int> stack;
        for (size_t i = nodes.size(); i-- > 0;)
            if (parent[i] < 0) stack.push_back(int(i));
        std::map<std::string, int> names;
        while (!stack.empty()) {
            const int n = stack.back();
            stack.pop_back();
            const tinygltf::Node& node = nodes[size_t(n)];
            Joint j;
            j.name = node.name.empty() ? "node" + std::to_string(n) : node.name;
            // glTF does not require unique names; a joint is chosen by name, so a repeat gets its
            // node index.
            if (names.count(j.name) || j.name.find_first_of(" \t\n\r") != std::string::npos)
                j.name = (node.name.empty() ? "node" : node.name) + "#" + std::to_string(n);
            names[j.name] = n;
            j.parent = parent[size_t(n)] >= 0 ? jointOfNode_[size_t(parent[size_t(n)])] : -1;
            Quatd rest(1, 0, 0, 0);
            const std::string where = idx("nodes", size_t(n));
            if (node.matrix.size() == 16) {
                glm::dmat3 m;
                for (int c = 0; c < 3; ++c) {
                    Vec3d col(node.matrix[size_t(c * 4)], node.matrix[size_t(c * 4 + 1)], node.matrix[size_t(c * 4 + 2)]);
                    const double len = glm::length(col);
                    m[c] = len > 0 && std::isfinite(len) ? col / len : Vec3d(c == 0, c == 1, c == 2);
                }
                rest = fromMatrix(m);
                j.offset = Vec3d(node.matrix[12], node.matrix[13], node.matrix[14]);
            } else {
                if (node.rotation.size() == 4) {
                    if (!unitRotation(where + ".rotation", node.rotation[0], node.rotation[1], node.rotation[2],
                                      node.rotation[3], 1e-5, rest))
                        return false;
                }
                if (node.translation.size() == 3) j.offset = Vec3d(node.translation[0], node.translation[1], node.translation[2]);
            }
            jointOfNode_[size_t(n)] = int(r_.motion.joints.size());
            r_.motion.joints.push_back(std::move(j));
            restRotation_.push_back(rest);
            for (size_t c = node.children.size(); c-- > 0;) stack.push_back(node.children[c]);
        }
        for (size_t i = 0; i < nodes.size(); ++i)
            if (jointOfNode_[i] < 0) return error(idx("nodes", i), "is in a cycle of children");
        return true;
    }

    // A stored rotation x, y, z, w: finite and not zero; off unit by more than slack it is
    // normalised with a note saying how far off it was.
    bool unitRotation(const std::string& where, double x, double y, double z, double w, double slack, Quatd& out) {
        const Quatd q(w, x, y, z);
        if (!isFinite(q)) return error(where, "rotation is not four finite numbers");
        const double n = norm4(q);
        if (!(n > 1e-12)) return error(where, "rotation (" + num(x) + ", " + num(y) + ", " + num(z) + ", " + num(w) + ") has no direction (length 0)");
        if (std::abs(n - 1.0) > slack)
            noteOnce(where, "rotation has length " + num(n) + " (" + num(std::abs(n - 1.0)) + " from unit), normalised");
        out = q * (1.0 / n);
        return true;
    }

    // An accessor's elements as doubles (components per element), checked against its buffer.
    bool readAccessor(int index, const std::string& where, int components, bool allowNormalised,
                      std::vector<double>& out, int& componentType) {
        const auto& accs = model_.accessors;
        if (index < 0 || size_t(index) >= accs.size()) return error(where, "accessor " + std::to_string(index) + " does not exist");
        const tinygltf::Accessor& a = accs[size_t(index)];
        const std::string aw = where + " (" + idx("accessors", size_t(index)) + ")";
        if (a.sparse.isSparse) return error(aw, "sparse accessors are not read here");
        const int want = components == 1 ? TINYGLTF_TYPE_SCALAR : TINYGLTF_TYPE_VEC4;
        if (a.type != want) return error(aw, components == 1 ? "must be SCALAR" : "must be VEC4");
        componentType = a.componentType;
        size_t cs = 0;
        switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: cs = 4; break;
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: cs = 1; break;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: cs = 2; break;
        default: break;
        }
        if (cs == 0 || (cs != 4 && (!allowNormalised || !a.normalized)))
            return error(aw, allowNormalised ? "components must be float or normalised integers"
                                             : "components must be float");
        if (a.bufferView < 0 || size_t(a.bufferView) >= model_.bufferViews.size())
            return error(aw, "has no bufferView (an all-zero accessor is no animation)");
        const tinygltf::BufferView& v = model_.bufferViews[size_t(a.bufferView)];
        const std::string vw = idx("bufferViews", size_t(a.bufferView));
        if (v.buffer < 0 || size_t(v.buffer) >= model_.buffers.size()) return error(vw, "buffer " + std::to_string(v.buffer) + " does not exist");
        const auto& data = model_.buffers[size_t(v.buffer)].data;
        if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
            return error(vw, "bytes " + std::to_string(v.byteOffset) + " to " + std::to_string(v.byteOffset + v.byteLength) +
                                 " are out of " + idx("buffers", size_t(v.buffer)) + " (" + std::to_string(data.size()) + " bytes)");
        const size_t elem = cs * size_t(components);
        const size_t stride = v.byteStride ? v.byteStride : elem;
        if (a.count == 0) return error(aw, "count is 0");
        if (stride < elem) return error(vw, "byteStride " + std::to_string(stride) + " is less than an element's " + std::to_string(elem) + " bytes");
        // Overflow-safe: (count - 1) * stride + elem <= byteLength - byteOffset.
        const size_t room = a.byteOffset <= v.byteLength ? v.byteLength - a.byteOffset : 0;
        if (a.byteOffset > v.byteLength || elem > room || (a.count - 1) > (room - elem) / stride)
            return error(aw, std::to_string(a.count) + " elements of " + std::to_string(elem) + " bytes from byte " +
                                 std::to_string(a.byteOffset) + " are out of " + vw + " (" + std::to_string(v.byteLength) + " bytes)");
        out.resize(a.count * size_t(components));
        const unsigned char* base = data.data() + v.byteOffset + a.byteOffset;
        for (size_t e = 0; e < a.count; ++e)
            for (int c = 0; c < components; ++c) {
                const unsigned char* p = base + e * stride + size_t(c) * cs;
                double x = 0;
                // The specification's decoding of normalised integers (3.11, Animations).
                switch (a.componentType) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); x = f; break; }
                case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t i; std::memcpy(&i, p, 1); x = std::max(i / 127.0, -1.0); break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: x = *p / 255.0; break;
                case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t i; std::memcpy(&i, p, 2); x = std::max(i / 32767.0, -1.0); break; }
                default: { uint16_t i; std::memcpy(&i, p, 2); x = i / 65535.0; break; }
                }
                out[e * size_t(components) + size_t(c)] = x;
            }
        return true;
    }

    bool readSampler(size_t anim, int si, Sampler& s) {
        const tinygltf::Animation& an = model_.animations[anim];
        const std::string where = idx("animations", anim) + ".samplers[" + std::to_string(si) + "]";
        if (si < 0 || size_t(si) >= an.samplers.size()) return error(where, "does not exist");
        const tinygltf::AnimationSampler& as = an.samplers[size_t(si)];
        if (as.interpolation == "STEP") s.kind = Sampler::Kind::Step;
        else if (as.interpolation == "LINEAR") s.kind = Sampler::Kind::Linear;
        else if (as.interpolation == "CUBICSPLINE") s.kind = Sampler::Kind::Cubic;
        else return error(where + ".interpolation", quotedValue(as.interpolation) + " is not STEP, LINEAR or CUBICSPLINE");
        int type = 0;
        if (!readAccessor(as.input, where + ".input", 1, false, s.times, type)) return false;
        for (size_t i = 0; i < s.times.size(); ++i) {
            if (!std::isfinite(s.times[i]) || s.times[i] < 0)
                return error(where + ".input", "time " + num(s.times[i]) + " at [" + std::to_string(i) + "] is not a finite number of seconds >= 0");
            if (i > 0 && !(s.times[i] > s.times[i - 1]))
                return error(where + ".input", "time " + num(s.times[i]) + " at [" + std::to_string(i) +
                                                   "] is not after " + num(s.times[i - 1]) + " at [" + std::to_string(i - 1) + "]: times must increase");
        }
        std::vector<double> o;
        if (!readAccessor(as.output, where + ".output", 4, true, o, type)) return false;
        const size_t per = s.kind == Sampler::Kind::Cubic ? 3 : 1;
        if (o.size() / 4 != s.times.size() * per)
            return error(where + ".output", std::to_string(o.size() / 4) + " rotations for " + std::to_string(s.times.size()) +
                                                " times (" + (per == 3 ? "CUBICSPLINE needs 3 per time: in-tangent, value, out-tangent)" : "one per time expected)"));
        const double slack = unitSlack(type);
        for (size_t k = 0; k < s.times.size(); ++k) {
            const double* v = &o[(k * per + (per == 3 ? 1 : 0)) * 4];
            Quatd q;
            if (!unitRotation(where + ".output[" + std::to_string(k * per + (per == 3 ? 1 : 0)) + "]", v[0], v[1], v[2], v[3], slack, q))
                return false;
            s.values.push_back(q);
            if (per == 3) {
                const Quatd raw(v[3], v[0], v[1], v[2]);
                s.hermite.push_back(std::abs(norm4(raw) - 1.0) <= slack ? raw : q);
                const double* a = &o[k * 12];
                const double* b = &o[k * 12 + 8];
                const Quatd in(a[3], a[0], a[1], a[2]), out(b[3], b[0], b[1], b[2]);
                if (!isFinite(in) || !isFinite(out))
                    return error(where + ".output[" + std::to_string(k * 3) + "]", "tangents must be finite");
                s.inTangent.push_back(in);
                s.outTangent.push_back(out);
            }
        }
        return true;
    }

    bool readAnimations() {
        if (model_.animations.empty()) return error("animations", "the file has no animation");
        std::vector<Sampler> samplers;       // the first animation's rotation samplers, by channel
        std::vector<int> targets;            // their joints
        double end = 0.0;
        for (size_t a = 0; a < model_.animations.size(); ++a) {
            const tinygltf::Animation& an = model_.animations[a];
            std::map<int, size_t> animated; // node -> channel
            for (size_t c = 0; c < an.channels.size(); ++c) {
                const tinygltf::AnimationChannel& ch = an.channels[c];
                const std::string where = idx("animations", a) + ".channels[" + std::to_string(c) + "]";
                if (ch.target_node < 0) continue; // an extension's target (KHR_animation_pointer)
                if (size_t(ch.target_node) >= model_.nodes.size()) return error(where + ".target.node", "node " + std::to_string(ch.target_node) + " does not exist");
                if (ch.target_path != "rotation") {
                    if (a == 0 && ch.sampler >= 0 && size_t(ch.sampler) < an.samplers.size()) {
                        // The animation lasts as long as its longest channel, of any kind.
                        const int in = an.samplers[size_t(ch.sampler)].input;
                        if (in >= 0 && size_t(in) < model_.accessors.size() && model_.accessors[size_t(in)].maxValues.size() == 1)
                            end = std::max(end, model_.accessors[size_t(in)].maxValues[0]);
                    }
                    continue;
                }
                if (auto it = animated.find(ch.target_node); it != animated.end())
                    return error(where, "node " + std::to_string(ch.target_node) + "'s rotation is animated already by channels[" + std::to_string(it->second) + "]");
                animated[ch.target_node] = c;
                Sampler s;
                if (!readSampler(a, ch.sampler, s)) return false;
                if (a == 0) {
                    end = std::max(end, s.times.back());
                    samplers.push_back(std::move(s));
                    targets.push_back(jointOfNode_[size_t(ch.target_node)]);
                }
            }
        }
        if (moreNotes_) r_.notes.push_back(shownPath(path_) + ": and " + std::to_string(moreNotes_) + " more rotations normalised");
        const tinygltf::Animation& an = model_.animations[0];
        r_.motion.animation = an.name.empty() ? "animations[0]" : an.name;
        if (samplers.empty()) return error("animations[0]", "animates no node's rotation");
        if (!std::isfinite(end) || !(end > 0.0))
            return error("animations[0]", "lasts 0 seconds: a motion needs at least 2 frames");
        // Frames at i / rate up to the first at or after the end (within rounding of the rate).
        const double steps = std::ceil(end * rate_ - 1e-9);
        const double joints = double(r_.motion.joints.size());
        if ((steps + 1) * joints > kMaxMotionSamples)
            return error("animations[0]", "lasts " + num(end) + " s: at " + num(rate_) + " Hz that is " + num(steps + 1) +
                                              " frames of " + num(joints) + " joints, more than " + num(kMaxMotionSamples) + " samples");
        // An animation shorter than one frame at the rate is one frame: nothing to interpolate
        // (found by fuzz_motion: key times 1e-12 s apart).
        if (!(steps >= 1.0))
            return error("animations[0]", "lasts " + num(end) + " s, less than one frame at " + num(rate_) +
                                              " Hz: a motion needs at least 2 frames");
        const int frames = int(steps) + 1;
        r_.motion.frames = frames;
        r_.motion.frameTime = 1.0 / rate_;
        for (size_t j = 0; j < r_.motion.joints.size(); ++j)
            r_.motion.joints[j].rotations.assign(size_t(frames), restRotation_[j]);
        for (size_t c = 0; c < samplers.size(); ++c) {
            auto& rot = r_.motion.joints[size_t(targets[c])].rotations;
            for (int f = 0; f < frames; ++f) rot[size_t(f)] = evaluate(samplers[c], f / rate_);
        }
        for (Joint& j : r_.motion.joints)
            for (size_t f = 1; f < j.rotations.size(); ++f)
                if (dot4(j.rotations[f - 1], j.rotations[f]) < 0.0) j.rotations[f] = -j.rotations[f];
        return true;
    }

    // The sampler's curve at time t (glTF 2.0, Appendix C); before the first key and after the
    // last, the end keys' values.
    static Quatd evaluate(const Sampler& s, double t) {
        const auto& ts = s.times;
        if (t <= ts.front()) return s.values.front();
        if (t >= ts.back()) return s.values.back();
        const size_t k = size_t(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
        const double td = ts[k + 1] - ts[k];
        const double u = (t - ts[k]) / td;
        const Quatd& a = s.values[k];
        const Quatd& b = s.values[k + 1];
        switch (s.kind) {
        case Sampler::Kind::Step: return a;
        case Sampler::Kind::Linear: return slerpSin(a, alignForPath(a, b, Path::Shortest), u);
        case Sampler::Kind::Cubic: {
            const double u2 = u * u, u3 = u2 * u;
            const Quatd p = s.hermite[k] * (2 * u3 - 3 * u2 + 1) + s.outTangent[k] * (td * (u3 - 2 * u2 + u)) +
                            s.hermite[k + 1] * (-2 * u3 + 3 * u2) + s.inTangent[k + 1] * (td * (u3 - u2));
            return safeNormalize(p).value_or(a);
        }
        }
        return a;
    }
};

} // namespace

MotionRead parseGltf(std::string_view bytes, const std::string& path, bool binary, double sampleRateHz) {
    return Reader(path, sampleRateHz).run(bytes, binary);
}

} // namespace slerpviz
