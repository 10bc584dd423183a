// The page's scene files (docs/web.md, "Scene files"): a scene .xml read with the engine's own
// code (scene-reader.js), three ways in:
//  - a URL (index.html?scene=files/NAME.xml): the XML and what it names, fetched from beside it;
//  - dropped or chosen files (an XML with its models and textures), or a dropped folder;
//  - the editor pane, which holds the scene's XML: an edit is read again shortly after typing
//    stops and redrawn keeping the camera and the time; a broken edit shows the engine's
//    `file:line` message and keeps the last good picture.
// Each read lists the engine's warnings (#warnings) and logs them to the console.
import { SceneReader, loadSceneModule, basename, resolvePath } from './scene-reader.js';

const kSite = '/site';  // the page's folder in the module's file system (URL mode)
const kDrop = '/drop';  // dropped files
const kEditDelay = 250;  // ms after the last keystroke

// Reads a dropped folder's entries (FileSystemEntry) into [{ path, file }], paths relative to
// the dropped item's parent ("scenes/a.xml").
async function walk(entry, out) {
  if (entry.isFile) {
    const file = await new Promise((resolve, reject) => entry.file(resolve, reject));
    out.push({ path: entry.fullPath.replace(/^\//, ''), file });
  } else if (entry.isDirectory) {
    const reader = entry.createReader();
    for (;;) {
      const batch = await new Promise((resolve, reject) => reader.readEntries(resolve, reject));
      if (batch.length === 0) break;
      for (const e of batch) await walk(e, out);
    }
  }
}

// True when dropped or chosen files hold a scene (an .xml), or a folder was dropped.
export function holdsScene(files, entries = []) {
  return entries.some((e) => e.isDirectory) || files.some((f) => /\.xml$/i.test(f.name));
}

export class ScenePage {
  // `say(text)` shows a line on the page ('' hides it); `strict` reads as the engine's --strict.
  constructor(viewer, { say, editor, warnings, strict = false }) {
    this.viewer = viewer;
    this.say = say;
    this.editor = editor;
    this.warningList = warnings;
    this.strict = strict;
    this.reader = null;
    this.source = null;  // { path, fetchFile, tried }: the scene shown and where its files come from
    this.pending = null;
    this.editor.addEventListener('input', () => {
      clearTimeout(this.pending);
      this.pending = setTimeout(() => this.#edited(), kEditDelay);
    });
  }

  async #readerReady() {
    if (!this.reader) this.reader = new SceneReader(await loadSceneModule());
    return this.reader;
  }

  // The scene at `url` (relative to the page), its files fetched from the same server.
  async openUrl(url) {
    const reader = await this.#readerReady();
    const base = new URL('.', document.baseURI);
    const target = new URL(url, base);
    if (target.origin !== base.origin || !target.pathname.startsWith(base.pathname))
      throw new Error(`scene=${url} is not in the page's folder`);
    const path = resolvePath(kSite, decodeURIComponent(target.pathname.slice(base.pathname.length)));
    reader.clear(kSite);
    const fetchFile = async (p) => {
      if (!p.startsWith(`${kSite}/`)) return null;  // above the page's folder: not served
      const response = await fetch(new URL(p.slice(kSite.length + 1).split('/').map(encodeURIComponent).join('/'), base));
      return response.ok ? new Uint8Array(await response.arrayBuffer()) : null;
    };
    await this.#open({ path, fetchFile, tried: new Set() });
  }

  // Dropped or chosen files (File[]), or the entries of a dropped folder: the one .xml among
  // them is the scene (several: the first by path, said on the page).
  async openFiles(files, entries = []) {
    const reader = await this.#readerReady();
    const listed = [];
    if (entries.some((e) => e.isDirectory)) for (const e of entries) await walk(e, listed);
    else for (const f of files) listed.push({ path: f.webkitRelativePath || f.name, file: f });
    reader.clear(kDrop);
    for (const { path, file } of listed) reader.write(`${kDrop}/${path}`, new Uint8Array(await file.arrayBuffer()));
    const scenes = listed.map((l) => l.path).filter((p) => /\.xml$/i.test(p)).sort();
    if (scenes.length === 0) throw new Error(`no scene (.xml) among ${listed.map((l) => l.path).join(', ')}`);
    await this.#open({ path: `${kDrop}/${scenes[0]}`, fetchFile: async () => null, tried: new Set() });
    if (scenes.length > 1) console.warn(`${scenes.length} scenes dropped; showing ${scenes[0]}`);
  }

  async #open(source) {
    this.source = source;
    this.say(`reading ${basename(source.path)} …`);
    let glb;
    try {
      glb = await this.#read();
    } finally {  // a scene that does not read is still there to mend in the editor
      this.editor.value = this.reader.text(source.path) ?? '';
      this.editor.hidden = false;
    }
    await this.viewer.load({ main: new File([glb], basename(source.path)), others: [] });
    this.say('');
  }

  // Reads the current scene; resolves to its .glb bytes, or rejects with the engine's error.
  async #read() {
    const { path, fetchFile, tried } = this.source;
    const begun = performance.now();
    const result = await this.reader.read(path, { strict: this.strict, fetchFile, tried });
    console.info(`${basename(path)} read in ${Math.round(performance.now() - begun)} ms`);
    this.#listWarnings(result.warnings);
    if (result.error) throw new Error(result.error);
    return result.glb;
  }

  #listWarnings(warnings) {
    this.warningList.replaceChildren(...warnings.map((w) => Object.assign(document.createElement('li'), { textContent: w })));
    this.warningList.hidden = warnings.length === 0;
    for (const w of warnings) console.warn(w);
  }

  // The editor's text as the scene: redrawn with the camera and time kept, or the error shown
  // over the last good picture. The title says which ("ready" or "error: ..."), for scripts.
  async #edited() {
    if (!this.source) return;
    this.reader.write(this.source.path, new TextEncoder().encode(this.editor.value));
    try {
      const glb = await this.#read();
      await this.viewer.load({ main: new File([glb], basename(this.source.path)), others: [] }, { keepView: true });
      this.say('');
      await this.viewer.drawNow();
      document.title = 'ready';
    } catch (error) {
      const text = error && error.message ? error.message : String(error);
      this.say(`error: ${text}`);
      document.title = `error: ${text}`;
    }
  }
}
