#!/usr/bin/env python3
"""Writes the bad-input cases (and fuzz seeds) whose glTF files are easier made than typed:
nesting too deep, extras too wide, a mesh drawn by many nodes, containers that lie.
Run from anywhere: python3 tests/bad_inputs/make_gltf_cases.py (it rewrites the same files)."""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
SEEDS = os.path.join(HERE, "..", "..", "fuzz", "seeds", "import")
SCENE = '<world>\n  <group>\n    <models>\n      <model file="{}"/>\n    </models>\n  </group>\n</world>\n'

# One triangle: three float positions, three u16 indices, padded to 4 bytes.
TRIANGLE = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3H", 0, 1, 2) + b"\0\0"


def triangle_gltf(uri=None, count=3, nodes=1, materials=0):
    doc = {
        "asset": {"version": "2.0"},
        "scenes": [{"nodes": list(range(nodes))}],
        "nodes": [{"mesh": 0} for _ in range(nodes)],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(TRIANGLE),
                     "uri": uri or "data:application/octet-stream;base64," + base64.b64encode(TRIANGLE).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5123, "count": count, "type": "SCALAR"}],
    }
    if materials:
        doc["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 1]}} for _ in range(materials)]
        prims = doc["meshes"][0]["primitives"]
        doc["meshes"][0]["primitives"] = [dict(prims[0], material=m) for m in range(materials)]
    return doc


def glb(doc, binary=b""):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    out = struct.pack("<II", len(text), 0x4E4F534A) + text
    if binary:
        binary += b"\0" * (-len(binary) % 4)
        out += struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(out)) + out


def glb_of_text(text):
    """A .glb whose JSON chunk is `text` as it is (no binary chunk)."""
    data = text.encode() + b" " * (-len(text.encode()) % 4)
    return struct.pack("<4sII", b"glTF", 2, 20 + len(data)) + struct.pack("<II", len(data), 0x4E4F534A) + data


def write(case, name, data, scene_model=None):
    folder = os.path.join(HERE, "cases", case)
    os.makedirs(os.path.dirname(os.path.join(folder, name)), exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(folder, name), mode) as f:
        f.write(data)
    if scene_model:
        with open(os.path.join(folder, "scene.xml"), "w") as f:
            f.write(SCENE.format(scene_model))


def seed(name, data):
    os.makedirs(SEEDS, exist_ok=True)
    with open(os.path.join(SEEDS, name), "wb" if isinstance(data, bytes) else "w") as f:
        f.write(data)


def deep_extras(levels):
    """A triangle whose node's extras are `levels` arrays deep: as JSON text (json.dumps recurses)."""
    text = json.dumps(triangle_gltf(), separators=(",", ":"))
    return text.replace('"nodes":[{"mesh":0}]', '"nodes":[{"mesh":0,"extras":' + "[" * levels + "]" * levels + "}]", 1)


def main():
    # Depth: refused before anything recurses (the file was 20 000 levels in 40 KB).
    deep = deep_extras(2000)
    write("import_gltf_json_nested_too_deep", "m.gltf", deep, "m.gltf")
    write("import_glb_json_nested_too_deep", "m.glb", glb_of_text(deep), "m.glb")
    # Just inside the limit (64 levels in all: the root, "nodes", the node, 61 arrays): read.
    write("import_gltf_json_nested_to_the_limit", "m.gltf", deep_extras(61), "m.gltf")
    seed("nested_too_deep.gltf", deep_extras(200))
    seed("nested_too_deep.glb", glb_of_text(deep_extras(200)))

    # Width: extras everywhere (left out), a material's own cg_fixed_function kept.
    wide = triangle_gltf(materials=1)
    wide["extras"] = list(range(500))
    wide["nodes"][0]["extras"] = {"big": [0.5] * 500, "nested": [[1, 2], {"a": [3]}]}
    wide["meshes"][0]["extras"] = "text " * 50
    wide["materials"][0]["extras"] = {"cg_fixed_function": {"diffuse": [0, 1, 0]}, "other": [1] * 300}
    wide["extensions"] = {"VENDOR_thing": {"data": list(range(200))}}
    wide["animations"] = [{"channels": [], "samplers": []}]
    write("import_gltf_extras_are_left_out", "m.gltf", json.dumps(wide), "m.gltf")
    seed("wide_extras.gltf", json.dumps(wide))
    seed("wide_extras.glb", glb(wide))

    # Over the memory budget: made at run time by tests/cli/import_bounds_test.cpp (too big to keep).

    # One mesh drawn by many nodes: the product checked from the counts first. The indices
    # accessor claims 60 000 000 indices (far more than its view holds): the count check comes
    # before the data is looked at, so the message is the triangle limit's.
    instanced = triangle_gltf(count=60_000_000, nodes=3)
    write("import_gltf_instances_over_the_triangle_limit", "m.gltf", json.dumps(instanced), "m.gltf")
    seed("many_instances.gltf", json.dumps(triangle_gltf(nodes=600)))

    # Containers that lie, looked at before the file is read whole.
    honest = glb(triangle_gltf(uri=None))
    write("import_glb_header_claims_more_than_the_file", "m.glb",
          honest[:8] + struct.pack("<I", 1 << 30) + honest[12:], "m.glb")
    write("import_gltf_starts_with_zeros", "m.gltf", b"\0" * 64, "m.gltf")

    # Buffers that are not files: what they are is said.
    # (tinygltf finds no absolute URI: /dev/zero is reached from the case's folder, wherever it is.)
    write("import_gltf_buffer_is_a_device", "m.gltf", json.dumps(triangle_gltf(uri="../" * 40 + "dev/zero")), "m.gltf")
    write("import_gltf_buffer_is_a_folder", "m.gltf", json.dumps(triangle_gltf(uri="sub")), "m.gltf")
    write("import_gltf_buffer_is_a_folder", "sub/keep.txt", "a folder, named as a glTF buffer\n")

    # Every file a reader opens is an input: outputs never replace them.
    write("engine_export_over_a_gltf_buffer", "m.gltf", json.dumps(triangle_gltf(uri="data.bin")), "m.gltf")
    write("engine_export_over_a_gltf_buffer", "data.bin", TRIANGLE)
    textured = triangle_gltf(uri="data.bin")
    textured["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    textured["textures"] = [{"source": 0}]
    textured["images"] = [{"uri": "img.png"}]
    textured["meshes"][0]["primitives"][0]["material"] = 0
    write("engine_output_over_a_gltf_image", "m.gltf", json.dumps(textured), "m.gltf")
    write("engine_output_over_a_gltf_image", "data.bin", TRIANGLE)
    with open(os.path.join(HERE, "shared", "tiny.png"), "rb") as f:
        write("engine_output_over_a_gltf_image", "img.png", f.read())
    write("engine_export_over_a_model_in_parts", "m.gltf", json.dumps(triangle_gltf(materials=2)), "m.gltf")


if __name__ == "__main__":
    main()
