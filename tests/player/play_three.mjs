// Plays an exported .glb with three.js's own animation system (GLTFLoader and AnimationMixer,
// the pinned npm package beside this file), in node with no browser, and compares every group's
// node with the engine's world matrices (tests/player/world_matrices.cpp's JSON):
//   node play_three.mjs FILE.glb ENGINE.json [--corrupt-key]
// Every animation of the file plays at once, each looping at its own length (the loops layout;
// the cycle layout has one). The node that carries extras.cg_group = g (export/node_tree.hpp) is
// group g. At each of the engine's times: the position's distance, and the largest angle between
// corresponding axes (the world matrix's columns, normalised), in degrees.
// A group passes where its position is within 1e-4 of the extent of its own motion (the bounding
// box diagonal of its world positions over the times) plus 1e-6 of its distance from the origin
// (float rounding), and its axes within 0.05 degrees.
// --corrupt-key moves one translation key (the one nearest a compared time, of the first
// translation channel) by 5 % of its channel's extent before loading: the comparison must fail.
// Prints one JSON line of figures. Exit status: 0 all within, 1 not, 2 the file cannot be played.
import { readFile } from 'node:fs/promises';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const kRelativePosition = 1e-4;
const kFloatRounding = 1e-6;
const kAngleDegrees = 0.05;

function fail(message) {
  console.error(`play_three: ${message}`);
  process.exit(2);
}

// A GLB's JSON and binary chunks.
function readGlb(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0, true) !== 0x46546c67) fail('not a .glb file');
  let offset = 12;
  let json = null;
  let bin = null;
  while (offset + 8 <= bytes.byteLength) {
    const length = view.getUint32(offset, true);
    const type = view.getUint32(offset + 4, true);
    const chunk = bytes.subarray(offset + 8, offset + 8 + length);
    if (type === 0x4e4f534a) json = JSON.parse(new TextDecoder().decode(chunk));
    else if (type === 0x004e4942) bin = new Uint8Array(chunk);  // a copy, to edit
    offset += 8 + length;
  }
  if (!json) fail('no JSON chunk');
  return { json, bin };
}

function writeGlb(json, bin) {
  const pad = (n) => (4 - (n % 4)) % 4;
  let text = JSON.stringify(json);
  text += ' '.repeat(pad(new TextEncoder().encode(text).length));
  const jsonBytes = new TextEncoder().encode(text);
  const binLength = bin ? bin.byteLength + pad(bin.byteLength) : 0;
  const total = 12 + 8 + jsonBytes.byteLength + (bin ? 8 + binLength : 0);
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonBytes.byteLength, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.set(jsonBytes, 20);
  if (bin) {
    const at = 20 + jsonBytes.byteLength;
    view.setUint32(at, binLength, true);
    view.setUint32(at + 4, 0x004e4942, true);
    out.set(bin, at + 8);
  }
  return out.buffer;
}

// Only the node tree and the animations matter here: meshes, materials and textures go (node has
// no image decoder).
function withoutDrawing(json) {
  for (const key of ['meshes', 'materials', 'textures', 'images', 'samplers']) delete json[key];
  for (const node of json.nodes ?? []) delete node.mesh;
}

function floatsOf(json, bin, accessorIndex) {
  const a = json.accessors[accessorIndex];
  const v = json.bufferViews[a.bufferView];
  const width = { SCALAR: 1, VEC3: 3, VEC4: 4 }[a.type];
  return new Float32Array(bin.buffer, bin.byteOffset + (v.byteOffset ?? 0) + (a.byteOffset ?? 0), a.count * width);
}

// Moves the key of the first translation channel nearest (in its animation's own time) to one of
// `times`, by 5 % of the channel's extent along x. Returns what it did.
function corruptKey(json, bin, times) {
  for (const [a, anim] of (json.animations ?? []).entries()) {
    const channel = anim.channels.find((c) => c.target.path === 'translation');
    if (!channel) continue;
    const sampler = anim.samplers[channel.sampler];
    const input = floatsOf(json, bin, sampler.input);
    const output = floatsOf(json, bin, sampler.output);
    const duration = input[input.length - 1];
    const stride = sampler.interpolation === 'CUBICSPLINE' ? 9 : 3;
    const valueAt = sampler.interpolation === 'CUBICSPLINE' ? 3 : 0;
    let best = 1;
    let bestGap = Infinity;
    for (let k = 1; k + 1 < input.length; ++k) {
      for (const t of times) {
        const gap = Math.abs((t % duration) - input[k]) / (input[k + 1] - input[k - 1]);
        if (gap < bestGap) [best, bestGap] = [k, gap];
      }
    }
    let lo = Infinity;
    let hi = -Infinity;
    for (let k = 0; k < input.length; ++k) {
      lo = Math.min(lo, output[k * stride + valueAt]);
      hi = Math.max(hi, output[k * stride + valueAt]);
    }
    const delta = 0.05 * Math.max(hi - lo, 1e-3);
    output[best * stride + valueAt] += delta;
    return { animation: a, node: channel.target.node, key: best, time: input[best], delta };
  }
  fail('--corrupt-key: the file has no translation channel');
}

function column(m, c) {
  const v = new THREE.Vector3(m[4 * c], m[4 * c + 1], m[4 * c + 2]);
  return v.normalize();
}

const args = process.argv.slice(2);
const corrupt = args.includes('--corrupt-key');
const [file, enginePath] = args.filter((a) => a !== '--corrupt-key');
if (!file || !enginePath) {
  console.error('usage: node play_three.mjs FILE.glb ENGINE.json [--corrupt-key]');
  process.exit(2);
}
const engine = JSON.parse(await readFile(enginePath, 'utf8'));
const { json, bin } = readGlb(new Uint8Array(await readFile(file)));
const corrupted = corrupt ? corruptKey(json, bin, engine.times) : null;
withoutDrawing(json);
const gltf = await new Promise((resolve, reject) =>
  new GLTFLoader().parse(writeGlb(json, bin), '', resolve, reject)).catch((e) => fail(`GLTFLoader: ${e}`));

const root = gltf.scene;
const mixer = new THREE.AnimationMixer(root);
for (const clip of gltf.animations) mixer.clipAction(clip).play();  // LoopRepeat, each its own length
const byGroup = new Map();
root.traverse((o) => {
  if (Number.isInteger(o.userData?.cg_group)) byGroup.set(o.userData.cg_group, o);
});
if (byGroup.size !== engine.groups) fail(`${byGroup.size} nodes carry cg_group, the scene has ${engine.groups} groups`);

// Each group's motion extent and distance from the origin, from the engine's positions.
const extent = [];
const reach = [];
for (let g = 0; g < engine.groups; ++g) {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  let far = 0;
  for (const worlds of engine.worlds) {
    const m = worlds[g];
    for (let i = 0; i < 3; ++i) {
      lo[i] = Math.min(lo[i], m[12 + i]);
      hi[i] = Math.max(hi[i], m[12 + i]);
    }
    far = Math.max(far, Math.hypot(m[12], m[13], m[14]));
  }
  extent.push(Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
  reach.push(far);
}

const worst = { position: 0, relative: 0, angle: 0, over: 0, group: -1, time: 0 };
let failures = 0;
for (const [i, t] of engine.times.entries()) {
  mixer.setTime(t);
  root.updateMatrixWorld(true);
  for (let g = 0; g < engine.groups; ++g) {
    const ours = byGroup.get(g).matrixWorld.elements;
    const theirs = engine.worlds[i][g];
    const position = Math.hypot(ours[12] - theirs[12], ours[13] - theirs[13], ours[14] - theirs[14]);
    let angle = 0;
    for (let c = 0; c < 3; ++c) angle = Math.max(angle, THREE.MathUtils.radToDeg(column(ours, c).angleTo(column(theirs, c))));
    const allowed = kRelativePosition * extent[g] + kFloatRounding * (reach[g] + 1);
    const over = Math.max(position / allowed, angle / kAngleDegrees);
    if (over > 1) ++failures;
    worst.position = Math.max(worst.position, position);
    if (extent[g] > 0) worst.relative = Math.max(worst.relative, position / extent[g]);
    worst.angle = Math.max(worst.angle, angle);
    if (over > worst.over) Object.assign(worst, { over, group: g, time: t });
  }
}
console.log(JSON.stringify({
  file,
  animations: gltf.animations.length,
  times: engine.times.length,
  groups: engine.groups,
  worst_position: worst.position,
  worst_position_over_motion_extent: worst.relative,
  worst_angle_degrees: worst.angle,
  worst_over_allowed: worst.over,
  worst_group: worst.group,
  worst_time: worst.time,
  failures,
  corrupted,
}));
process.exit(failures > 0 ? 1 : 0);
