// Writing a reduced motion (see motion_export.hpp): glTF through tinygltf's writer (which makes
// the data URI or the GLB container), BVH as text here.
#include "motion_export.hpp"

#include "core/rotation.hpp"
#include "core/sequence.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace slerpviz {

std::optional<ExportFormat> exportFormatFor(const std::string& path) {
    const size_t dot = path.find_last_of('.');
    const size_t slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::nullopt;
    std::string e = path.substr(dot + 1);
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (e == "gltf") return ExportFormat::Gltf;
    if (e == "glb") return ExportFormat::Glb;
    if (e == "bvh") return ExportFormat::Bvh;
    return std::nullopt;
}

namespace {

// Appends floats to the one buffer, as one bufferView and one accessor; returns the accessor.
int addAccessor(tinygltf::Model& m, const std::vector<float>& v, int type, size_t count) {
    auto& data = m.buffers[0].data;
    const size_t start = data.size();
    data.resize(start + v.size() * 4);
    std::memcpy(data.data() + start, v.data(), v.size() * 4);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = start;
    view.byteLength = v.size() * 4;
    m.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = int(m.bufferViews.size()) - 1;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = type;
    a.count = count;
    if (type == TINYGLTF_TYPE_SCALAR) { // input accessors must say their range (glTF 2.0, 3.11)
        a.minValues = {double(v.front())};
        a.maxValues = {double(v.back())};
    }
    m.accessors.push_back(a);
    return int(m.accessors.size()) - 1;
}

void pushXyzw(std::vector<float>& out, const Quatd& q) {
    out.insert(out.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
}

// SQUAD's derivative at key time t from one side (side -1: arriving, +1: leaving), per second:
// a second-order one-sided difference inside the segment, step a thousandth of it.
Quatd squadTangent(const PreparedSequence& s, double t, double segment, int side) {
    const double d = side * segment * 1e-3;
    const Quatd q0 = s.evaluate(t), q1 = s.evaluate(t + d), q2 = s.evaluate(t + 2 * d);
    return (q0 * -3.0 + q1 * 4.0 - q2) * (1.0 / (2.0 * d));
}

} // namespace

std::string exportGltf(const Motion& motion, const std::vector<JointReduction>& reductions, bool binary) {
    tinygltf::Model m;
    m.asset.version = "2.0";
    m.asset.generator = "slerpviz export";
    m.buffers.emplace_back();
    tinygltf::Scene scene;
    for (size_t j = 0; j < motion.joints.size(); ++j) {
        const Joint& jt = motion.joints[j];
        tinygltf::Node n;
        n.name = jt.name;
        n.translation = {jt.offset.x, jt.offset.y, jt.offset.z};
        m.nodes.push_back(n);
        if (jt.parent < 0) scene.nodes.push_back(int(j));
        else m.nodes[size_t(jt.parent)].children.push_back(int(j));
    }
    m.scenes.push_back(scene);
    m.defaultScene = 0;
    tinygltf::Animation anim;
    anim.name = motion.animation.empty() ? "reduced" : motion.animation;
    for (const JointReduction& r : reductions) {
        const Joint& jt = motion.joints[size_t(r.joint)];
        std::vector<float> times;
        for (int k : r.keys) times.push_back(float(motion.timeOf(k)));
        const int input = addAccessor(m, times, TINYGLTF_TYPE_SCALAR, times.size());
        std::vector<float> out;
        tinygltf::AnimationSampler s;
        s.input = input;
        if (r.method == MotionMethod::Squad) {
            Sequence seq;
            for (int k : r.keys) seq.keys.push_back({motion.timeOf(k), jt.rotations[size_t(k)]});
            SequenceOptions o;
            o.kind = SequenceMethod::Squad;
            const PreparedSequence ps(seq, o);
            const auto& keys = ps.keys(); // sign-aligned: the curve's own signs at the keys
            for (size_t i = 0; i < keys.size(); ++i) {
                const double t = keys[i].time;
                const Quatd in = i > 0 ? squadTangent(ps, t, t - keys[i - 1].time, -1) : Quatd(0, 0, 0, 0);
                const Quatd outT = i + 1 < keys.size() ? squadTangent(ps, t, keys[i + 1].time - t, +1) : Quatd(0, 0, 0, 0);
                pushXyzw(out, in);
                pushXyzw(out, keys[i].q);
                pushXyzw(out, outT);
            }
            s.interpolation = "CUBICSPLINE";
        } else {
            for (int k : r.keys) pushXyzw(out, jt.rotations[size_t(k)]);
            s.interpolation = "LINEAR";
        }
        s.output = addAccessor(m, out, TINYGLTF_TYPE_VEC4, out.size() / 4);
        anim.samplers.push_back(s);
        tinygltf::AnimationChannel c;
        c.sampler = int(anim.samplers.size()) - 1;
        c.target_node = r.joint;
        c.target_path = "rotation";
        anim.channels.push_back(c);
    }
    m.animations.push_back(anim);
    std::ostringstream os;
    tinygltf::TinyGLTF writer;
    writer.WriteGltfSceneToStream(&m, os, !binary, binary);
    return os.str();
}

namespace {

std::string fmt(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return buf;
}

// The channels written for joint j: a BVH's own (a third rotation axis added to two); a glTF's
// Z X Y rotations, the root's positions first.
std::vector<int> channelsFor(const Motion& motion, size_t j) {
    const Joint& jt = motion.joints[j];
    if (motion.format != MotionFormat::Bvh) {
        std::vector<int> c;
        if (jt.parent < 0) c = {0, 1, 2};
        c.insert(c.end(), {5, 3, 4});
        return c;
    }
    std::vector<int> c = jt.channels;
    if (jt.rotationAxes.size() == 2) {
        const int missing = 3 - jt.rotationAxes[0] - jt.rotationAxes[1];
        c.push_back(3 + missing);
    }
    return c;
}

} // namespace

std::string exportBvh(const Motion& motion, const std::vector<JointReduction>& reductions) {
    std::string t = "HIERARCHY\n";
    std::vector<int> open;
    std::vector<std::vector<int>> channels(motion.joints.size());
    static const char* kNames[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
    auto close = [&](int until) {
        while (!open.empty() && open.back() != until) {
            const Joint& jt = motion.joints[size_t(open.back())];
            const std::string pad(open.size() * 2 - 2, ' ');
            if (jt.hasEndSite)
                t += pad + "  End Site\n" + pad + "  {\n" + pad + "    OFFSET " + fmt(jt.endSite.x) + " " +
                     fmt(jt.endSite.y) + " " + fmt(jt.endSite.z) + "\n" + pad + "  }\n";
            t += pad + "}\n";
            open.pop_back();
        }
    };
    for (size_t j = 0; j < motion.joints.size(); ++j) {
        const Joint& jt = motion.joints[j];
        close(jt.parent); // joints come parents first, depth first: close back to the parent
        const std::string pad(open.size() * 2, ' ');
        t += pad + (jt.parent < 0 ? "ROOT " : "JOINT ") + jt.name + "\n" + pad + "{\n";
        t += pad + "  OFFSET " + fmt(jt.offset.x) + " " + fmt(jt.offset.y) + " " + fmt(jt.offset.z) + "\n";
        channels[j] = channelsFor(motion, j);
        t += pad + "  CHANNELS " + std::to_string(channels[j].size());
        for (int c : channels[j]) t += std::string(" ") + kNames[c];
        t += "\n";
        open.push_back(int(j));
    }
    close(-1);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", motion.frameTime);
    t += "MOTION\nFrames: " + std::to_string(motion.frames) + "\nFrame Time: " + buf + "\n";
    std::vector<std::vector<double>> previous(motion.joints.size());
    for (int f = 0; f < motion.frames; ++f) {
        std::string row;
        for (size_t j = 0; j < motion.joints.size(); ++j) {
            const Joint& jt = motion.joints[j];
            const Quatd q = safeNormalize(reductions[j].rebuilt[size_t(f)]).value_or(Quatd(1, 0, 0, 0));
            std::vector<int> axes;
            for (int c : channels[j])
                if (c >= 3) axes.push_back(c - 3);
            std::vector<double> deg(axes.size());
            if (axes.size() == 1) {
                // A rotation about the one axis (what a one-channel joint's keys rebuild).
                const double s = axes[0] == 0 ? q.x : axes[0] == 1 ? q.y : q.z;
                deg[0] = 2.0 * std::atan2(s, q.w) * 180.0 / M_PI;
            } else if (axes.size() == 3) {
                std::string name;
                for (int a : axes) name += char('X' + a);
                const Vec3d e = toEuler(q, *parseEulerOrder(name));
                for (int i = 0; i < 3; ++i) deg[size_t(i)] = e[i] * 180.0 / M_PI;
            }
            // Unwrapped: each angle within 180 degrees of the frame before's.
            for (size_t i = 0; i < deg.size() && !previous[j].empty(); ++i)
                deg[i] += 360.0 * std::round((previous[j][i] - deg[i]) / 360.0);
            previous[j] = deg;
            size_t r = 0, p = 0;
            const size_t positionsPerFrame = jt.channels.size() - jt.rotationAxes.size();
            for (int c : channels[j]) {
                double v;
                if (c >= 3) v = deg[r++];
                else if (motion.format == MotionFormat::Bvh) v = jt.positions[size_t(f) * positionsPerFrame + p++];
                else v = jt.offset[c];
                if (!row.empty()) row += ' ';
                row += fmt(v);
            }
        }
        t += row + "\n";
    }
    return t;
}

} // namespace slerpviz
