// The "engine look": draws a file this toolchain exported as the engine draws its scene, with
// OpenGL's fixed-function equations instead of three.js's physically based ones (docs/web.md,
// "Looks"). It reads what the export keeps for this (docs/formats.md, "Materials" and "Camera
// and lights"):
//  - each material's extras.cg_fixed_function: diffuse, ambient, specular, emissive, shininess;
//  - each light's colour (GL's diffuse) and extras.cg_fixed_function.specular, its node's
//    position, and for directional and spot lights the node's -Z axis (where it shines);
//  - KHR_materials_unlit (three.js: MeshBasicMaterial): the scene has no lights and the engine
//    draws the material's base colour as it is.
// The equations are the fixed-function pipeline's as the engine sets it up (render/renderer.cpp):
// per-vertex lighting in eye space, normals renormalised, global ambient 1 and lights without
// ambient, Blinn-Phong with a viewer at infinity (no GL_LIGHT_MODEL_LOCAL_VIEWER), spots with a
// hard edge (exponent 0) and no attenuation, the colour clamped to [0, 1] per vertex, then
// modulated by the texture (GL_MODULATE, the specular included). Colours are not converted to or
// from sRGB: GL writes the numbers it computes, and so does this.
import * as THREE from 'three';
import { kDefaultAmbient, kDefaultDiffuse } from './fixed_function.js';

export const kMaxLights = 8;  // GL_MAX_LIGHTS on the engine's drivers; the engine warns past it

const vertexShader = /* glsl */ `
#define MAX_LIGHTS ${kMaxLights}
uniform bool uLit;
uniform vec3 uColour;  // unlit: what is drawn; lit: the material's diffuse
uniform vec3 uAmbient, uSpecular, uEmissive;
uniform float uShininess;
uniform int uLightCount;
uniform vec4 uLightPosition[MAX_LIGHTS];  // eye space; w = 0: a direction towards the light
uniform vec3 uLightDiffuse[MAX_LIGHTS];
uniform vec3 uLightSpecular[MAX_LIGHTS];
uniform vec3 uSpotDirection[MAX_LIGHTS];  // eye space
uniform float uSpotCosCutoff[MAX_LIGHTS]; // -2: not a spot
varying vec3 vColour;
varying vec2 vUv;

void main() {
  vUv = uv;
  vec4 eye = modelViewMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * eye;
  if (!uLit) {
    vColour = uColour;
    return;
  }
  vec3 n = normalize(normalMatrix * normal);
  vec3 c = uEmissive + uAmbient;  // global ambient (1, 1, 1) times the material's ambient
  for (int i = 0; i < MAX_LIGHTS; ++i) {
    if (i >= uLightCount) break;
    vec3 l = uLightPosition[i].w == 0.0 ? normalize(uLightPosition[i].xyz)
                                        : normalize(uLightPosition[i].xyz - eye.xyz);
    if (uSpotCosCutoff[i] > -1.5 && dot(-l, normalize(uSpotDirection[i])) < uSpotCosCutoff[i]) continue;
    float nl = dot(n, l);
    if (nl <= 0.0) continue;  // no diffuse, and GL's specular factor f is 0 too
    c += uLightDiffuse[i] * uColour * nl;
    float nh = max(dot(n, normalize(l + vec3(0.0, 0.0, 1.0))), 0.0);
    c += uLightSpecular[i] * uSpecular * (uShininess > 0.0 ? pow(nh, uShininess) : 1.0);
  }
  vColour = clamp(c, 0.0, 1.0);
}
`;

const fragmentShader = /* glsl */ `
uniform bool uTextured;
uniform sampler2D uMap;
varying vec3 vColour;
varying vec2 vUv;

void main() {
  vec3 c = vColour;
  if (uTextured) c *= texture2D(uMap, vUv).rgb;
  gl_FragColor = vec4(c, 1.0);  // GL draws opaque: no blending, alpha unused
}
`;

function vec3(array, fallback) {
  return Array.isArray(array) && array.length >= 3 ? new THREE.Vector3(array[0], array[1], array[2]) : fallback;
}

// True when some material of `root` carries the toolchain's fixed-function colours.
export function hasFixedFunction(root) {
  let found = false;
  root.traverse((o) => {
    for (const m of materialsOf(o)) if (m.userData && m.userData.cg_fixed_function) found = true;
  });
  return found;
}

function materialsOf(object) {
  if (!object.isMesh) return [];
  return Array.isArray(object.material) ? object.material : [object.material];
}

// The texture as the engine samples it: the same image, filters and wrapping, with no sRGB
// decoding (GL's GL_RGBA texture hands the shader the bytes over 255).
function rawTexture(map) {
  if (!map) return null;
  const t = map.clone();
  t.colorSpace = THREE.NoColorSpace;
  t.needsUpdate = true;
  return t;
}

export class EngineLook {
  // `root`: the loaded glTF scene. Builds a fixed-function material for every material with
  // extras.cg_fixed_function; others keep three.js's material in both looks.
  constructor(root) {
    this.root = root;
    this.lights = [];
    root.traverse((o) => {
      if (o.isLight && !o.isAmbientLight) this.lights.push(o);
    });
    this.warnings = [];
    if (this.lights.length > kMaxLights)
      this.warnings.push(`only the first ${kMaxLights} of ${this.lights.length} lights are used (as the engine does)`);
    this.shared = {
      uLightCount: { value: Math.min(this.lights.length, kMaxLights) },
      uLightPosition: { value: Array.from({ length: kMaxLights }, () => new THREE.Vector4()) },
      uLightDiffuse: { value: Array.from({ length: kMaxLights }, () => new THREE.Vector3()) },
      uLightSpecular: { value: Array.from({ length: kMaxLights }, () => new THREE.Vector3()) },
      uSpotDirection: { value: Array.from({ length: kMaxLights }, () => new THREE.Vector3(0, 0, -1)) },
      uSpotCosCutoff: { value: new Array(kMaxLights).fill(-2) },
    };
    this.swaps = [];  // [mesh, three.js material, engine material] (one per mesh)
    const made = new Map();  // three.js material -> engine material (meshes share materials)
    root.traverse((o) => {
      if (!o.isMesh || Array.isArray(o.material)) return;
      const m = o.material;
      if (!m.userData || !m.userData.cg_fixed_function) return;
      if (!made.has(m)) made.set(m, this.#material(m));
      this.swaps.push([o, m, made.get(m)]);
    });
    this.materials = [...made.values()];
    this.active = false;
  }

  #material(m) {
    const ff = m.userData.cg_fixed_function;
    const lit = !m.isMeshBasicMaterial;  // KHR_materials_unlit: the scene has no lights
    const colour = lit ? vec3(ff.diffuse, new THREE.Vector3().setScalar(kDefaultDiffuse))
                       : new THREE.Vector3(m.color.r, m.color.g, m.color.b);
    const map = rawTexture(m.map);
    return new THREE.ShaderMaterial({
      name: `${m.name || 'material'} (engine look)`,
      vertexShader,
      fragmentShader,
      side: m.side,
      uniforms: {
        ...this.shared,
        uLit: { value: lit },
        uColour: { value: colour },
        uAmbient: { value: vec3(ff.ambient, new THREE.Vector3().setScalar(kDefaultAmbient)) },
        uSpecular: { value: vec3(ff.specular, new THREE.Vector3()) },
        uEmissive: { value: vec3(ff.emissive, new THREE.Vector3()) },
        uShininess: { value: Number.isFinite(ff.shininess) ? ff.shininess : 0 },
        uTextured: { value: map !== null },
        uMap: { value: map },
      },
    });
  }

  // Puts the engine's materials on (true) or three.js's back (false).
  use(on) {
    for (const [mesh, three, engine] of this.swaps) mesh.material = on ? engine : three;
    this.active = on;
  }

  // The lights in the camera's eye space, as GL holds them after glLightfv with the view matrix
  // loaded. Call before each render (the camera moves; lights may be animated).
  update(camera) {
    camera.updateMatrixWorld();
    const view = camera.matrixWorldInverse;
    const u = this.shared;
    const position = new THREE.Vector3(), target = new THREE.Vector3(), direction = new THREE.Vector3();
    for (let i = 0; i < u.uLightCount.value; ++i) {
      const light = this.lights[i];
      light.updateWorldMatrix(true, true);
      light.getWorldPosition(position);
      const ff = light.userData.cg_fixed_function || {};
      u.uLightDiffuse.value[i].set(light.color.r, light.color.g, light.color.b);
      u.uLightSpecular.value[i].copy(vec3(ff.specular, new THREE.Vector3(light.color.r, light.color.g, light.color.b)));
      const shines = light.target ? light.target.getWorldPosition(target).sub(position).normalize() : null;
      if (light.isDirectionalLight) {
        direction.copy(shines).negate().transformDirection(view);  // towards the light
        u.uLightPosition.value[i].set(direction.x, direction.y, direction.z, 0);
      } else {
        position.applyMatrix4(view);
        u.uLightPosition.value[i].set(position.x, position.y, position.z, 1);
      }
      if (light.isSpotLight) {
        u.uSpotDirection.value[i].copy(shines).transformDirection(view);
        u.uSpotCosCutoff.value[i] = Math.cos(light.angle);
      } else {
        u.uSpotCosCutoff.value[i] = -2;
      }
    }
  }

  dispose() {
    this.use(false);
    for (const m of this.materials) {
      if (m.uniforms.uMap.value) m.uniforms.uMap.value.dispose();
      m.dispose();
    }
  }
}
