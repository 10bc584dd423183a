# Plays an exported .glb through Blender's own glTF importer, run headless, and compares every
# group's object with the engine's world matrices (tests/player/world_matrices.cpp's JSON), as
# play_three.mjs does for three.js (same figures, same limits):
#   blender --background --factory-startup --python play_blender.py -- FILE.glb ENGINE.json [--corrupt-key]
# Blender keeps one action a node and an animation (muted NLA tracks; only the first animation's
# actions are made active); each group object here plays the action of its own node, made to
# repeat (a Cycles modifier on its curves, what a Blender user does to loop an action; the NLA
# tracks removed, as Blender holds an action past its range while they are there), so every loop
# of the loops layout runs at its own length. Blender is
# Z-up: the importer turns glTF's (x, y, z) into (x, -z, y), undone here before comparing.
# --corrupt-key moves one translation key by 5 % of its channel's extent (the key nearest a
# compared time), in a copy of the file: the comparison must then fail.
# --min-period S: groups moved by a motion of a period under S seconds (engine JSON's
# shortest_period) are compared and reported apart, not failed: Blender's clock is a float frame
# number, whose resolution past a few thousand frames is a visible part of a turn that short
# (a turn in under a second is fewer than 24 frames: a strobe at Blender's 24 a second anyway).
# Prints one line "blender: {...}". Exit status: 0 all within, 1 not, 2 the file cannot be played.
import json
import math
import os
import struct
import sys
import tempfile

import bpy
from mathutils import Matrix

try:
    import numpy
    # Debian 12 pairs Blender 3.4, whose glTF importer still names numpy.bool, with numpy 1.24,
    # which removed it: the import fails without this alias (the builtin bool it always meant).
    if "bool" not in numpy.__dict__:
        numpy.bool = bool
except ImportError:
    pass  # the importer needs numpy (python3-numpy); it says so itself

REL_POSITION = 1e-4
FLOAT_ROUNDING = 1e-6
ANGLE_DEGREES = 0.05


def fail(message):
    print("play_blender: " + message, file=sys.stderr)
    sys.exit(2)


def read_glb(data):
    if data[:4] != b"glTF":
        fail("not a .glb file")
    offset, doc, binary = 12, None, None
    while offset + 8 <= len(data):
        length, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8:offset + 8 + length]
        if kind == 0x4E4F534A:
            doc = json.loads(chunk.decode("utf-8"))
        elif kind == 0x004E4942:
            binary = bytearray(chunk)
        offset += 8 + length
    return doc, binary


def write_glb(doc, binary):
    text = json.dumps(doc).encode("utf-8")
    text += b" " * ((4 - len(text) % 4) % 4)
    binary = bytes(binary) + b"\0" * ((4 - len(binary) % 4) % 4)
    total = 12 + 8 + len(text) + 8 + len(binary)
    return (struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(text), 0x4E4F534A) + text +
            struct.pack("<II", len(binary), 0x004E4942) + binary)


def floats_at(doc, accessor_index):
    a = doc["accessors"][accessor_index]
    v = doc["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
    return v.get("byteOffset", 0) + a.get("byteOffset", 0), a["count"] * width


def corrupt_key(doc, binary, times):
    for a, anim in enumerate(doc.get("animations", [])):
        channel = next((c for c in anim["channels"] if c["target"]["path"] == "translation"), None)
        if channel is None:
            continue
        sampler = anim["samplers"][channel["sampler"]]
        at, n = floats_at(doc, sampler["input"])
        keys = struct.unpack_from("<%df" % n, binary, at)
        out_at, m = floats_at(doc, sampler["output"])
        values = list(struct.unpack_from("<%df" % m, binary, out_at))
        stride, value_at = (9, 3) if sampler["interpolation"] == "CUBICSPLINE" else (3, 0)
        duration = keys[-1]
        best, best_gap = 1, float("inf")
        for k in range(1, len(keys) - 1):
            for t in times:
                gap = abs(math.fmod(t, duration) - keys[k]) / (keys[k + 1] - keys[k - 1])
                if gap < best_gap:
                    best, best_gap = k, gap
        xs = values[value_at::stride]
        delta = 0.05 * max(max(xs) - min(xs), 1e-3)
        values[best * stride + value_at] += delta
        struct.pack_into("<%df" % m, binary, out_at, *values)
        return {"animation": a, "node": channel["target"]["node"], "key": best, "time": keys[best], "delta": delta}
    fail("--corrupt-key: the file has no translation channel")


def angle_degrees(a, b):
    """The angle between two 3-vectors, in double precision and exact for tiny angles (mathutils'
    Vector.angle takes an acos of floats: nothing under 0.02 degrees)."""
    cross = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    return math.degrees(math.atan2(math.hypot(*cross), sum(x * y for x, y in zip(a, b))))


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    corrupt = "--corrupt-key" in args
    args = [a for a in args if a != "--corrupt-key"]
    min_period = 0.0
    if "--min-period" in args:
        at = args.index("--min-period")
        min_period = float(args[at + 1])
        del args[at:at + 2]
    if len(args) != 2:
        fail("usage: blender --background --python play_blender.py -- FILE.glb ENGINE.json [--corrupt-key] "
             "[--min-period S]")
    path, engine_path = args
    with open(engine_path) as f:
        engine = json.load(f)
    corrupted = None
    if corrupt:
        with open(path, "rb") as f:
            doc, binary = read_glb(f.read())
        corrupted = corrupt_key(doc, binary, engine["times"])
        path = os.path.join(tempfile.mkdtemp(), "corrupted.glb")
        with open(path, "wb") as f:
            f.write(write_glb(doc, binary))

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    scene = bpy.context.scene
    fps = scene.render.fps / scene.render.fps_base

    by_group = {}
    for obj in scene.objects:
        if "cg_group" in obj.keys():
            by_group[int(obj["cg_group"])] = obj
        data = obj.animation_data
        if not data:
            continue
        # The action of this node's own track (one a node: each node moves in one animation).
        actions = [s.action for t in data.nla_tracks for s in t.strips if s.action] or ([data.action] if data.action else [])
        if not actions:
            continue
        action = actions[0]
        for curve in action.fcurves:
            curve.modifiers.new("CYCLES")
            curve.update()
        action.update_tag()
        # The action alone, no NLA: with tracks present Blender holds an action past its range.
        while data.nla_tracks:
            data.nla_tracks.remove(data.nla_tracks[0])
        data.action = action
    bpy.context.view_layer.update()
    if len(by_group) != engine["groups"]:
        fail("%d objects carry cg_group, the scene has %d groups" % (len(by_group), engine["groups"]))

    # Blender's axes from glTF's: (x, y, z) -> (x, -z, y).
    to_blender = Matrix(((1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)))
    from_blender = to_blender.inverted()

    groups = engine["groups"]
    extent, reach = [], []
    for g in range(groups):
        ps = [w[g][12:15] for w in engine["worlds"]]
        lo = [min(p[i] for p in ps) for i in range(3)]
        hi = [max(p[i] for p in ps) for i in range(3)]
        extent.append(math.dist(lo, hi))
        reach.append(max(math.hypot(*p) for p in ps))

    worst = {"position": 0.0, "relative": 0.0, "angle": 0.0, "over": 0.0, "group": -1, "time": 0.0}
    failures = 0
    failing = {}  # group: its worst ratio to what is allowed
    apart = {}    # the same, for the groups --min-period sets apart
    for i, t in enumerate(engine["times"]):
        frame = t * fps
        if abs(frame - round(frame)) < 1e-6:
            frame = round(frame)  # a whole frame, as Blender plays them
        scene.frame_set(int(math.floor(frame)), subframe=frame - math.floor(frame))
        for g in range(groups):
            ours = from_blender @ by_group[g].matrix_world @ to_blender
            e = engine["worlds"][i][g]  # column-major
            theirs = Matrix([[e[c * 4 + r] for c in range(4)] for r in range(4)])
            position = (ours.translation - theirs.translation).length
            angle = 0.0
            for c in range(3):
                a = [ours[r][c] for r in range(3)]
                b = [theirs[r][c] for r in range(3)]
                angle = max(angle, angle_degrees(a, b))
            allowed = REL_POSITION * extent[g] + FLOAT_ROUNDING * (reach[g] + 1)
            over = max(position / allowed, angle / ANGLE_DEGREES)
            shortest = engine["shortest_period"][g]
            if 0 < shortest < min_period:
                apart[g] = max(apart.get(g, 0.0), over)
                continue
            if over > 1:
                failures += 1
                failing[g] = max(failing.get(g, 0.0), over)
            worst["position"] = max(worst["position"], position)
            if extent[g] > 0:
                worst["relative"] = max(worst["relative"], position / extent[g])
            worst["angle"] = max(worst["angle"], angle)
            if over > worst["over"]:
                worst.update(over=over, group=g, time=t)
    print("blender: " + json.dumps({
        "file": args[0], "blender": bpy.app.version_string, "times": len(engine["times"]), "groups": groups,
        "worst_position": worst["position"], "worst_position_over_motion_extent": worst["relative"],
        "worst_angle_degrees": worst["angle"], "worst_over_allowed": worst["over"], "worst_group": worst["group"],
        "worst_time": worst["time"], "failures": failures, "failing_groups": len(failing),
        "worst_failing": sorted(failing.items(), key=lambda x: -x[1])[:8], "min_period": min_period,
        "apart_groups": len(apart), "apart_over_allowed": sorted(apart.items(), key=lambda x: -x[1])[:8],
        "corrupted": corrupted}))
    sys.stdout.flush()
    sys.exit(1 if failures else 0)


main()
