// The page's URL parameters (docs/web.md, "URL parameters"). Pure: no DOM, so node's test runner
// checks it (web/test/params.test.mjs).
//
//   src=FILE.glb   the file to open, relative to the page (or an absolute http URL)
//   scene=F.xml    a scene file to read with the engine's own code (scene-reader.js), relative
//                  to the page; its models, patches and textures are fetched from beside it
//   strict=1       read the scene as the engine's --strict does
//   t=SECONDS      stop the clock at t and draw that frame; then document.title is "ready"
//   speed=X        the clock's rate (default 1; 0 is allowed: time stands still while "playing")
//   look=L         engine | three | auto (default: engine for files this toolchain wrote)
//   ui=0           hide the control bar (for screenshots)
//
// A malformed value throws an Error whose message names the parameter; an unknown parameter is
// a warning, not an error, so links with extra parameters (trackers, cache busters) still open.

export const kLooks = ['auto', 'engine', 'three'];

const kKnown = ['src', 'scene', 't', 'speed', 'look', 'ui', 'strict'];

function number(name, text) {
  const trimmed = text.trim();
  const value = trimmed === '' ? NaN : Number(trimmed);
  if (!Number.isFinite(value)) throw new Error(`${name}=${text} is not a number`);
  return value;
}

// A 0/1 parameter (also false/true); `otherwise` when absent.
function flag(query, name, otherwise) {
  if (!query.has(name)) return otherwise;
  const value = query.get(name);
  if (!['0', '1', 'false', 'true'].includes(value)) throw new Error(`${name}=${value} is not 0 or 1`);
  return value === '1' || value === 'true';
}

export function parseParams(search) {
  const query = new URLSearchParams(search);
  const params = { src: null, scene: null, strict: false, time: null, speed: 1, look: 'auto', ui: true, warnings: [] };
  for (const key of new Set(query.keys())) {
    if (!kKnown.includes(key)) params.warnings.push(`unknown parameter ${key}= ignored (known: ${kKnown.join(', ')})`);
    else if (query.getAll(key).length > 1) throw new Error(`${key}= is given ${query.getAll(key).length} times`);
  }
  if (query.has('src')) {
    params.src = query.get('src');
    if (params.src === '') throw new Error('src= is empty (give a .glb or .gltf file, relative to the page)');
  }
  if (query.has('scene')) {
    params.scene = query.get('scene');
    if (params.scene === '') throw new Error('scene= is empty (give a scene .xml file, relative to the page)');
    if (params.src !== null) throw new Error('src= and scene= are both given (open one file)');
  }
  if (query.has('t')) {
    params.time = number('t', query.get('t'));
    if (params.src === null && params.scene === null) throw new Error('t= needs src= or scene= (the file to show at that time)');
  }
  params.strict = flag(query, 'strict', false);
  if (query.has('speed')) params.speed = number('speed', query.get('speed'));
  if (query.has('look')) {
    params.look = query.get('look');
    if (!kLooks.includes(params.look)) throw new Error(`look=${params.look} is not one of ${kLooks.join(', ')}`);
  }
  params.ui = flag(query, 'ui', true);
  return params;
}

// The clock's position inside an animation of `duration` seconds that repeats (as three.js's
// AnimationAction with LoopRepeat plays it): t mod duration, in [0, duration).
export function cycleTime(t, duration) {
  if (!(duration > 0)) return 0;
  const r = t % duration;
  return r < 0 ? r + duration : r;
}

// The scrubber's length for animations of `lengths` seconds that play together, each looping on
// its own: the common cycle the export names (the scene's extras.cg_common_cycle: after it every
// loop is back at its start), else the longest animation; 0 when there is none.
export function scrubberLength(lengths, commonCycle) {
  if (lengths.length === 0) return 0;
  const common = Number(commonCycle);
  if (Number.isFinite(common) && common > 0) return common;
  return Math.max(0, ...lengths);
}

// "12.34 s" / "1:02:03.4" style text for the clock.
export function formatSeconds(t) {
  if (!Number.isFinite(t)) return '–';
  const sign = t < 0 ? '-' : '';
  const a = Math.abs(t);
  if (a < 60) return `${sign}${a.toFixed(2)} s`;
  const h = Math.floor(a / 3600), m = Math.floor((a % 3600) / 60), s = a % 60;
  const ss = s.toFixed(1).padStart(4, '0');
  return h > 0 ? `${sign}${h}:${String(m).padStart(2, '0')}:${ss}` : `${sign}${m}:${ss}`;
}
