#!/usr/bin/env python3
"""Writes motions with known rotations: the project's own test and lesson motion (no third-party
capture in the repository).

Every joint turns by a known closed form (a product of two axis-angle rotations whose angles are
sines of time), and the same motion is written as:
  zxy.bvh              the common capture layout: a 6-channel root (positions, then Z X Y
                       rotations), 3 rotation channels Z X Y elsewhere, spaces, LF
  six_channels_crlf.bvh  6 channels on every joint (X Y Z rotations), tabs, CRLF, '{' on the
                       name's line
  mixed_orders.bvh     each joint its own channel order (all six), the root's positions last
  linear.gltf          glTF 2.0, LINEAR rotation samplers, keys at every 2nd frame, data-URI buffer
  step.glb             the same keys, STEP samplers, binary container
  cubic.gltf + .bin    CUBICSPLINE samplers with the curve's own tangents, external buffer
  truth.json           each joint's rotation at every frame (w, x, y, z) from the closed form, and
                       the glTF keys as stored (float32, x, y, z, w) with their tangents
Joint names use ':' and '_' as Mixamo and Blender write them. Frame time 1/32 s: the glTF key
times (k/16 s) are exact in float32. Only the standard library.
Run: python3 assets/make_motion.py OUTDIR [--frames N] [--joints J]
"""
import argparse
import base64
import json
import math
import os
import struct

ORDERS = ["ZXY", "XYZ", "YZX", "ZYX", "XZY", "YXZ"]


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def axis_angle(axis, rad):
    n = math.sqrt(sum(c * c for c in axis))
    s = math.sin(rad / 2) / n
    return (math.cos(rad / 2), axis[0] * s, axis[1] * s, axis[2] * s)


def matrix(q):
    w, x, y, z = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def euler(q, order):
    """Angles (deg) a, b, c with R = R_order[0](a) R_order[1](b) R_order[2](c), intrinsic."""
    i, j, k = ("XYZ".index(c) for c in order)
    sign = 1.0 if (i, j, k) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1.0
    r = matrix(q)
    b = math.asin(max(-1.0, min(1.0, sign * r[i][k])))
    a = math.atan2(-sign * r[j][k], r[k][k])
    c = math.atan2(-sign * r[i][j], r[i][i])
    return [math.degrees(a), math.degrees(b), math.degrees(c)]


def compose(order, deg):
    q = (1.0, 0.0, 0.0, 0.0)
    for axis_name, d in zip(order, deg):
        axis = [0.0, 0.0, 0.0]
        axis["XYZ".index(axis_name)] = 1.0
        q = qmul(q, axis_angle(axis, math.radians(d)))
    return q


def skeleton(count):
    """(name, parent index, offset): a spine with two arms, then fingers, as many as asked."""
    base = ["Hips", "Spine", "mixamorig:Neck", "Left_Arm", "mixamorig:LeftForeArm", "Right_Arm"]
    parents = [-1, 0, 1, 1, 3, 1]
    joints = []
    for n in range(count):
        if n < len(base):
            joints.append((base[n], parents[n]))
        else:
            joints.append(("Finger_%d" % n, n - 1 if n % 3 else 4))
    return [(name, p, (0.0, 10.0 + n, 0.5 * n)) for n, (name, p) in enumerate(joints)]


def rotation(joint, t):
    """The closed form: joint n turns about two fixed axes by sines of time (under 80 deg, so
    that no Euler order meets gimbal lock)."""
    n = joint
    a1 = (math.cos(n), math.sin(n), 0.5)
    a2 = (0.3, math.cos(2 * n + 1), math.sin(n + 2))
    g1 = math.radians(50.0) * math.sin(2 * math.pi * (0.7 + 0.1 * n) * t + n)
    g2 = math.radians(25.0) * math.sin(2 * math.pi * 0.4 * t + 0.5 * n)
    q = qmul(axis_angle(a1, g1), axis_angle(a2, g2))
    return q if q[0] >= 0 else tuple(-c for c in q)


def fmt(v):
    return "%.12g" % v


def write_bvh(path, joints, frames, ft, orders, six_everywhere, crlf, tabs, brace_inline, pos_last):
    nl = "\r\n" if crlf else "\n"
    ind = "\t" if tabs else "  "
    lines = ["HIERARCHY"]
    children = {i: [c for c, (_, p, _) in enumerate(joints) if p == i] for i in range(len(joints))}
    layout = []  # per joint: list of channels

    def channels(i):
        rot = [a + "rotation" for a in orders[i]]
        pos = ["Xposition", "Yposition", "Zposition"]
        if i == 0 or six_everywhere:
            return rot + pos if pos_last else pos + rot
        return rot

    def emit(i, depth):
        name, _, off = joints[i]
        head = ("ROOT " if depth == 0 else "JOINT ") + name
        pad = ind * depth
        if brace_inline:
            lines.append(pad + head + " {")
        else:
            lines.append(pad + head)
            lines.append(pad + "{")
        lines.append(pad + ind + "OFFSET " + " ".join(fmt(c) for c in off))
        ch = channels(i)
        layout.append((i, ch))
        lines.append(pad + ind + "CHANNELS %d " % len(ch) + " ".join(ch))
        for c in children[i]:
            emit(c, depth + 1)
        if not children[i]:
            lines.append(pad + ind + "End Site" + (" {" if brace_inline else ""))
            if not brace_inline:
                lines.append(pad + ind + "{")
            lines.append(pad + ind + ind + "OFFSET 0 4 0")
            lines.append(pad + ind + "}")
        lines.append(pad + "}")

    emit(0, 0)
    lines += ["MOTION", "Frames: %d" % frames, "Frame Time: %s" % fmt(ft)]
    for f in range(frames):
        row = []
        for i, ch in layout:
            deg = euler(rotation(i, f * ft), orders[i])
            back = compose(orders[i], deg)
            want = rotation(i, f * ft)
            assert abs(abs(sum(a * b for a, b in zip(back, want))) - 1) < 1e-12, "euler() is wrong"
            off = joints[i][2]
            vals = {"Xposition": off[0] + 0.1 * f, "Yposition": off[1], "Zposition": off[2]}
            for c, a in zip(orders[i], deg):
                vals[c + "rotation"] = a
            row += [fmt(vals[c]) for c in ch]
        lines.append((ind if tabs else " ").join(row))
    with open(path, "w", newline="") as out:
        out.write(nl.join(lines) + nl)


def gltf_doc(joints, times, keys, interpolation, tangents, uri, glb):
    """keys[j]: rotations x, y, z, w per time (float32-rounded); tangents[j]: (in, out) per time."""
    blob = bytearray()

    def add(floats):
        start = len(blob)
        blob.extend(struct.pack("<%df" % len(floats), *floats))
        return start, len(floats) * 4

    views, accessors = [], []

    def accessor(floats, typ, count, minmax=None):
        off, length = add(floats)
        views.append({"buffer": 0, "byteOffset": off, "byteLength": length})
        a = {"bufferView": len(views) - 1, "componentType": 5126, "count": count, "type": typ}
        if minmax:
            a["min"], a["max"] = [minmax[0]], [minmax[1]]
        accessors.append(a)
        return len(accessors) - 1

    t_acc = accessor(times, "SCALAR", len(times), (times[0], times[-1]))
    samplers, channels = [], []
    for j in range(len(joints)):
        out = []
        for k in range(len(times)):
            if interpolation == "CUBICSPLINE":
                out += tangents[j][k][0] + keys[j][k] + tangents[j][k][1]
            else:
                out += keys[j][k]
        per = 3 if interpolation == "CUBICSPLINE" else 1
        o_acc = accessor(out, "VEC4", len(times) * per)
        samplers.append({"input": t_acc, "output": o_acc, "interpolation": interpolation})
        channels.append({"sampler": j, "target": {"node": j, "path": "rotation"}})
    nodes = []
    for i, (name, _, off) in enumerate(joints):
        n = {"name": name, "translation": list(off)}
        kids = [c for c, (_, p, _) in enumerate(joints) if p == i]
        if kids:
            n["children"] = kids
        nodes.append(n)
    buf = {"byteLength": len(blob)}
    if not glb:
        buf["uri"] = uri if uri else "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()
    doc = {"asset": {"version": "2.0", "generator": "slerpviz assets/make_motion.py"},
           "scene": 0, "scenes": [{"nodes": [0]}], "nodes": nodes,
           "animations": [{"name": "wave", "samplers": samplers, "channels": channels}],
           "buffers": [buf], "bufferViews": views, "accessors": accessors}
    return doc, bytes(blob)


def f32(v):
    return struct.unpack("<f", struct.pack("<f", v))[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--frames", type=int, default=97)
    ap.add_argument("--joints", type=int, default=6)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    ft = 1.0 / 32.0
    joints = skeleton(args.joints)
    frames = args.frames
    n = len(joints)
    write_bvh(os.path.join(args.out, "zxy.bvh"), joints, frames, ft, ["ZXY"] * n,
              six_everywhere=False, crlf=False, tabs=False, brace_inline=False, pos_last=False)
    write_bvh(os.path.join(args.out, "six_channels_crlf.bvh"), joints, frames, ft, ["XYZ"] * n,
              six_everywhere=True, crlf=True, tabs=True, brace_inline=True, pos_last=False)
    write_bvh(os.path.join(args.out, "mixed_orders.bvh"), joints, frames, ft,
              [ORDERS[i % 6] for i in range(n)], six_everywhere=False, crlf=False, tabs=True,
              brace_inline=False, pos_last=True)

    # glTF keys at every 2nd frame, stored in float32 (x, y, z, w), tangents in units per second.
    key_frames = list(range(0, frames, 2))
    times = [f32(f * ft) for f in key_frames]
    keys, tangents = [], []
    for j in range(n):
        ks, ts = [], []
        for f in key_frames:
            w, x, y, z = rotation(j, f * ft)
            ks.append([f32(x), f32(y), f32(z), f32(w)])
            d = 1e-6
            a, b = rotation(j, f * ft - d), rotation(j, f * ft + d)
            if sum(p * q for p, q in zip(a, b)) < 0:
                b = tuple(-c for c in b)
            if sum(p * q for p, q in zip(a, (w, x, y, z))) < 0:
                a = tuple(-c for c in a)
            der = [(b[i] - a[i]) / (2 * d) for i in range(4)]
            tan = [f32(der[1]), f32(der[2]), f32(der[3]), f32(der[0])]
            ts.append((tan, tan))
        keys.append(ks)
        tangents.append(ts)
    doc, _ = gltf_doc(joints, times, keys, "LINEAR", None, None, False)
    with open(os.path.join(args.out, "linear.gltf"), "w") as out:
        json.dump(doc, out, indent=1)
    doc, blob = gltf_doc(joints, times, keys, "CUBICSPLINE", tangents, "cubic.bin", False)
    with open(os.path.join(args.out, "cubic.gltf"), "w") as out:
        json.dump(doc, out, indent=1)
    with open(os.path.join(args.out, "cubic.bin"), "wb") as out:
        out.write(blob)
    doc, blob = gltf_doc(joints, times, keys, "STEP", None, None, True)
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    blob += b"\0" * (-len(blob) % 4)
    glb = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(blob))
    glb += struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(blob), 0x004E4942) + blob
    with open(os.path.join(args.out, "step.glb"), "wb") as out:
        out.write(glb)

    truth = {"frames": frames, "frame_time": ft,
             "joints": [{"name": name, "parent": p,
                         "rotations": [list(rotation(i, f * ft)) for f in range(frames)]}
                        for i, (name, p, _) in enumerate(joints)],
             "gltf": {"key_frames": key_frames, "times": times, "keys": keys,
                      "tangents": [[t[0] for t in ts] for ts in tangents]}}
    with open(os.path.join(args.out, "truth.json"), "w") as out:
        json.dump(truth, out)


if __name__ == "__main__":
    main()
