// Reads scene files in the browser with the engine's own code: the scene module (web/wasm, the
// engine's scene loader, animation and glTF export compiled to WebAssembly) reads the XML and the
// models, patches and textures it names from an in-memory file system, and gives the .glb the
// engine's --export would write, with the engine's warnings and error, word for word.
//
// Files reach the module's file system from a `fetchFile(path)` callback (a server's files, or
// dropped ones). Which files a scene needs is learnt from the module itself: every path it looked
// for and did not find during a read is fetched, and the read is tried again, until it succeeds
// or asks for nothing new (then its error is the engine's, e.g. `model file "x.3d" not found`).
// The `file="..."` values of the XML are fetched up front (and NAME.3d.indexed where NAME.3d is
// missing), so that a scene usually reads at the first try.
//
// Layout: a scene at FS path /site/files/a/NAME.xml is read with /site/files/a as the working
// directory and NAME.xml as its name, as a person runs `engine NAME.xml` beside their files, so
// messages read `NAME.xml:12: ...` as the engine prints them there.

const kGlbPath = '/out/scene.glb';
const kEnoent = 44;  // emscripten's errno for "no such file or directory"

let modulePromise = null;

// The scene module, loaded once (scene_reader.js and scene_reader.wasm beside index.html).
export function loadSceneModule() {
  if (!modulePromise) {
    modulePromise = import(new URL('../scene_reader.js', import.meta.url).href)
      .then((m) => m.default())
      .catch((error) => {
        modulePromise = null;
        throw new Error(`the scene module (scene_reader.js) did not load: ${error.message ?? error}`);
      });
  }
  return modulePromise;
}

export function dirname(path) {
  const at = path.lastIndexOf('/');
  return at <= 0 ? '/' : path.slice(0, at);
}

export function basename(path) {
  return path.slice(path.lastIndexOf('/') + 1);
}

// `name` (as a scene writes it: relative, maybe with backslashes or ..) against folder `dir`,
// as an absolute, normalised path.
export function resolvePath(dir, name) {
  const parts = [];
  const slashed = name.replace(/\\/g, '/');
  for (const part of (slashed.startsWith('/') ? slashed : `${dir}/${slashed}`).split('/')) {
    if (part === '' || part === '.') continue;
    if (part === '..') parts.pop();
    else parts.push(part);
  }
  return `/${parts.join('/')}`;
}

// The values of the file="..." attributes of a scene's text (any case, either quote): the models
// and textures it names, fetched before the first read.
export function namedFiles(xml) {
  const names = new Set();
  for (const m of xml.matchAll(/\bfile\s*=\s*(?:"([^"<>]*)"|'([^'<>]*)')/gi)) {
    const name = (m[1] ?? m[2]).trim();
    if (name !== '') names.add(name);
  }
  return [...names];
}

export class SceneReader {
  constructor(module) {
    this.module = module;
    this.FS = module.FS;
    this.misses = null;  // while a read runs: the absolute paths looked for and not found
    // Every path the module stats or opens in vain is recorded (the loader looks for a model as
    // written, then as NAME.indexed, then with slashes for backslashes).
    for (const name of ['stat', 'lstat', 'open']) {
      const original = this.FS[name].bind(this.FS);
      this.FS[name] = (path, ...rest) => {
        try {
          return original(path, ...rest);
        } catch (error) {
          if (this.misses && typeof path === 'string' && error && error.errno === kEnoent)
            this.misses.add(resolvePath(this.FS.cwd(), path));
          throw error;
        }
      };
    }
  }

  has(path) {
    return this.FS.analyzePath(path).exists;
  }

  write(path, bytes) {
    this.FS.mkdirTree(dirname(path));
    this.FS.writeFile(path, bytes);
  }

  text(path) {
    return this.has(path) ? this.FS.readFile(path, { encoding: 'utf8' }) : null;
  }

  // Removes every file under `dir` (a new scene or a new drop starts from nothing).
  clear(dir) {
    if (!this.has(dir)) return;
    for (const name of this.FS.readdir(dir)) {
      if (name === '.' || name === '..') continue;
      const path = `${dir}/${name}`;
      if (this.FS.isDir(this.FS.stat(path).mode)) {
        this.clear(path);
        this.FS.rmdir(path);
      } else {
        this.FS.unlink(path);
      }
    }
  }

  // One read of the scene at absolute `path`: { warnings, error, glb (Uint8Array or null),
  // missing (absolute paths looked for and not found) }.
  readOnce(path, strict) {
    this.FS.mkdirTree(dirname(kGlbPath));
    this.FS.mkdirTree(dirname(path));
    this.FS.chdir(dirname(path));
    this.misses = new Set();
    let report;
    try {
      report = JSON.parse(this.module.ccall('cg_read_scene', 'string', ['string', 'number', 'string'],
                                            [basename(path), strict ? 1 : 0, kGlbPath]));
    } finally {
      this.FS.chdir('/');
    }
    const missing = [...this.misses];
    this.misses = null;
    let glb = null;
    if (report.glb) {
      glb = this.FS.readFile(kGlbPath);
      this.FS.unlink(kGlbPath);
    }
    return { warnings: report.warnings, error: report.error, glb, missing };
  }

  // Reads the scene at absolute `path`, fetching what it needs through `fetchFile(path)`
  // (resolves to a Uint8Array, or null when there is no such file). `tried` (a Set) holds the
  // paths already fetched or known missing; pass the same one to a re-read of an edited scene.
  async read(path, { strict = false, fetchFile = async () => null, tried = new Set() } = {}) {
    const fetchAll = async (paths) => {
      const fresh = paths.filter((p) => !tried.has(p) && !this.has(p));
      for (const p of fresh) tried.add(p);
      const got = await Promise.all(fresh.map((p) => fetchFile(p)));
      fresh.forEach((p, i) => got[i] && this.write(p, got[i]));
      return got.some((bytes) => bytes);
    };
    await fetchAll([path]);
    const xml = this.text(path);
    if (xml !== null) {
      const named = namedFiles(xml).map((name) => resolvePath(dirname(path), name));
      await fetchAll(named);
      // A model NAME.3d may exist only as NAME.3d.indexed (the engine looks there next): asked
      // for now, not after a read that fails for it.
      await fetchAll(named.filter((p) => !this.has(p) && /\.3d$/i.test(p)).map((p) => `${p}.indexed`));
    }
    for (;;) {
      const result = this.readOnce(path, strict);
      if (result.glb || !(await fetchAll(result.missing))) return result;
    }
  }
}
