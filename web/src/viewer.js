// The viewer: one three.js renderer on the page's canvas, the loaded glTF, its animation clock,
// orbit controls, and the two looks (docs/web.md). No DOM beyond the canvas: the control bar
// (controls.js) drives it through the methods below and listens with onChange.
//
// Invariants:
//  - the drawn frame is a function of (file, time, camera, look, canvas size) only: time is an
//    absolute clock position (mixer.setTime), never accumulated deltas, so t=5 is the same frame
//    however it was reached;
//  - the camera's aspect is the canvas's: the page opens with the scene's exported camera (its
//    position, orientation, vertical field of view, near and far) at the window's size, as the
//    engine's window does.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import { EngineLook, hasFixedFunction } from './engine_look.js';
import { cycleTime, scrubberLength } from './params.js';

export class Viewer {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor(0x000000, 1);  // the engine's background
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(60, 1, 0.5, 1000);
    this.controls = null;
    this.content = null;      // the loaded glTF's scene
    this.mixer = null;
    this.duration = 0;        // the scrubber's length in seconds (0: no animation)
    this.time = 0;
    this.speed = 1;
    this.playing = true;
    this.engineLook = null;   // null: the file has no fixed-function colours
    this.look = 'three';        // the look drawn now
    this.preferredLook = 'auto';  // the look asked for, kept for the next file
    this.home = null;         // the scene's camera: { position, quaternion, fov, near, far, target }
    this.name = '';
    this.onChange = () => {};  // called when time, play state, look or file change
    this.lastTick = null;
    this.pendingFrame = false;
    new ResizeObserver(() => this.#resize()).observe(canvas);
    this.#resize();
  }

  // Loads a glTF from a URL (relative to the page) or from dropped files ({ main: File, others:
  // File[] }: a .gltf with its .bin and images). Resolves when the first frame can be drawn;
  // rejects with an Error whose message names the file. `keepView`: the camera and the clock stay
  // as they are (a scene read again after an edit); otherwise the file opens at its own camera, t = 0.
  async load(source, { keepView = false } = {}) {
    const manager = new THREE.LoadingManager();
    const blobs = [];
    let gltf;
    try {
      const loader = new GLTFLoader(manager);
      if (typeof source === 'string') {
        gltf = await loader.loadAsync(source);
        this.name = decodeURIComponent(source.split('/').pop());
      } else {
        const byName = new Map();
        for (const f of source.others) {
          const url = URL.createObjectURL(f);
          blobs.push(url);
          byName.set(f.name, url);
        }
        manager.setURLModifier((url) => byName.get(decodeURIComponent(url.split('/').pop())) ?? url);
        gltf = await loader.parseAsync(await source.main.arrayBuffer(), '');
        this.name = source.main.name;
      }
    } catch (error) {
      const what = typeof source === 'string' ? source : source.main.name;
      const message = error && error.message ? error.message : String(error);
      throw new Error(message.includes(what) ? message : `${what}: ${message}`);
    } finally {
      for (const url of blobs) URL.revokeObjectURL(url);
    }
    this.#show(gltf, keepView && this.home !== null);
  }

  #show(gltf, keepView) {
    const time = this.time;
    if (this.content) {
      this.scene.remove(this.content);
      if (this.engineLook) this.engineLook.dispose();
      this.mixer.stopAllAction();
    }
    this.content = gltf.scene;
    this.scene.add(this.content);
    this.mixer = new THREE.AnimationMixer(this.content);
    // Every animation plays at once, each looping at its own length (LoopRepeat on one absolute
    // clock: the loops layout stays exact at any time); the scrubber spans the common cycle.
    for (const clip of gltf.animations) this.mixer.clipAction(clip).play();
    this.duration = scrubberLength(gltf.animations.map((c) => c.duration), gltf.scene.userData.cg_common_cycle);
    this.engineLook = hasFixedFunction(this.content) ? new EngineLook(this.content) : null;
    for (const w of this.engineLook ? this.engineLook.warnings : []) console.warn(`${this.name}: ${w}`);
    this.setLook(this.preferredLook);
    this.setTime(0);
    this.home = this.#homeCamera(gltf);
    if (keepView) this.setTime(time);
    else this.goHome();
    this.onChange();
  }

  // The scene's first camera where it is at t = 0 (glTF cameras look down their local -Z), or,
  // for files without one, a view of the whole content from +Z. The orbit target is the point on
  // the view axis nearest the content's centre, so orbiting starts without a jump.
  #homeCamera(gltf) {
    this.content.updateMatrixWorld(true);
    const box = new THREE.Box3().setFromObject(this.content);
    const centre = box.isEmpty() ? new THREE.Vector3() : box.getCenter(new THREE.Vector3());
    const radius = box.isEmpty() ? 1 : Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-3);
    const source = gltf.cameras.find((c) => c.isPerspectiveCamera);
    const home = { position: new THREE.Vector3(), quaternion: new THREE.Quaternion() };
    if (source) {
      source.updateWorldMatrix(true, false);
      source.matrixWorld.decompose(home.position, home.quaternion, new THREE.Vector3());
      Object.assign(home, { fov: source.fov, near: source.near, far: source.far });
    } else {
      home.fov = 50;
      home.position.copy(centre).add(new THREE.Vector3(0, 0, radius / Math.tan(THREE.MathUtils.degToRad(25))));
      home.near = radius / 100;
      home.far = radius * 100;
    }
    const forward = new THREE.Vector3(0, 0, -1).applyQuaternion(home.quaternion);
    const along = centre.clone().sub(home.position).dot(forward);
    home.target = home.position.clone().addScaledVector(forward, along > 1e-6 ? along : radius);
    return home;
  }

  // Back to the scene's camera (the orbit controls restart around its target).
  goHome() {
    const h = this.home;
    if (!h) return;
    this.camera.position.copy(h.position);
    this.camera.quaternion.copy(h.quaternion);
    this.camera.up.set(0, 1, 0).applyQuaternion(h.quaternion);
    Object.assign(this.camera, { fov: h.fov, near: h.near, far: h.far });
    this.#resize();
    if (this.controls) this.controls.dispose();
    this.controls = new OrbitControls(this.camera, this.canvas);  // reads camera.up here
    this.controls.target.copy(h.target);
    this.controls.update();
    this.controls.addEventListener('change', () => this.requestFrame());
    this.requestFrame();
  }

  // 'engine' (the fixed-function look; only for files with the toolchain's colours), 'three'
  // (three.js's physically based look, as other glTF viewers draw), or 'auto' (engine when it can).
  setLook(look) {
    this.preferredLook = look;
    const engine = this.engineLook !== null && look !== 'three';
    if (this.engineLook) this.engineLook.use(engine);
    this.look = engine ? 'engine' : 'three';
    // GL writes its numbers to the window as they are; three.js encodes linear colours as sRGB.
    this.renderer.outputColorSpace = engine ? THREE.LinearSRGBColorSpace : THREE.SRGBColorSpace;
    this.requestFrame();
    this.onChange();
  }

  setTime(t) {
    this.time = t;
    if (this.mixer) this.mixer.setTime(t);
    this.requestFrame();
    this.onChange();
  }

  // The time inside the animation's repeat, [0, duration).
  cycleTime() {
    return cycleTime(this.time, this.duration);
  }

  setPlaying(playing) {
    this.playing = playing;
    this.lastTick = null;
    this.requestFrame();
    this.onChange();
  }

  setSpeed(speed) {
    this.speed = speed;
    this.onChange();
  }

  // Draws now, then resolves once the browser has shown the frame (two animation frames later).
  drawNow() {
    this.#draw();
    return new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  }

  requestFrame() {
    if (this.pendingFrame) return;
    this.pendingFrame = true;
    requestAnimationFrame((now) => this.#tick(now));
  }

  #tick(now) {
    this.pendingFrame = false;
    if (this.playing && this.mixer && this.duration > 0) {
      if (this.lastTick !== null) this.setTime(this.time + ((now - this.lastTick) / 1000) * this.speed);
      this.lastTick = now;
      this.requestFrame();
    }
    this.#draw();
  }

  #draw() {
    if (this.engineLook && this.engineLook.active) this.engineLook.update(this.camera);
    this.renderer.render(this.scene, this.camera);
  }

  #resize() {
    const width = Math.max(this.canvas.clientWidth, 1), height = Math.max(this.canvas.clientHeight, 1);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.requestFrame();
  }
}
