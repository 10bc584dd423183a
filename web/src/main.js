// The page's entry: reads the URL parameters, opens the file they name (a .glb or .gltf, or a
// scene .xml read by the engine's code: scene-page.js), and reports through document.title for
// scripts (docs/web.md, "URL parameters"):
//   "ready"       the file is loaded and its frame (at t=, when given) is on the screen; also
//                 after an edit in the editor pane is drawn;
//   "error: ..."  the parameters, the file or WebGL failed, or the scene (or an edit of it) does
//                 not read: the engine's message; the same text is shown on the page;
//   "NAME — cg-toolchain viewer"  a file opened or dropped by hand is on the screen.
import { Viewer } from './viewer.js';
import { wireControls, pickMain } from './controls.js';
import { parseParams } from './params.js';
import { ScenePage, holdsScene } from './scene-page.js';

const message = document.getElementById('message');
const kTitle = document.title;

function say(text) {
  message.textContent = text;
  message.hidden = text === '';
}

function fail(error) {
  const text = error && error.message ? error.message : String(error);
  document.title = `error: ${text}`;
  say(`error: ${text}`);
  console.error(text);
}

// A page bug must not leave a script waiting for "ready" until its timeout.
window.addEventListener('error', (e) => fail(e.error || e.message));
window.addEventListener('unhandledrejection', (e) => fail(e.reason));

async function start() {
  const params = parseParams(window.location.search);
  for (const w of params.warnings) console.warn(w);
  if (!params.ui) document.body.classList.add('no-ui');
  const viewer = new Viewer(document.getElementById('view'));
  viewer.setSpeed(params.speed);
  viewer.setLook(params.look);

  const open = async (source, name) => {
    say(`loading ${name} …`);
    await viewer.load(source);
    say('');
    await viewer.drawNow();
    document.title = `${viewer.name} — ${kTitle}`;
  };
  const scenes = new ScenePage(viewer, {
    say,
    editor: document.getElementById('editor'),
    warnings: document.getElementById('warnings'),
    strict: params.strict,
  });
  wireControls(viewer, {
    onFiles: (files, entries = []) => {
      if (holdsScene(files, entries)) {
        // A scene read by the engine's code: its title once drawn is the scene's name.
        scenes.openFiles(files, entries).then(() => viewer.drawNow())
          .then(() => { document.title = `${viewer.name} — ${kTitle}`; }).catch(fail);
        return;
      }
      let picked;
      try {
        picked = pickMain(files);
      } catch (error) {
        fail(error);
        return;
      }
      open(picked, picked.main.name).catch(fail);
    },
  });

  if (params.src === null && params.scene === null) {
    say('Drop a scene folder, a scene .xml with its files, or a .glb or .gltf file here, or open one (the button below).');
    return;
  }
  if (params.time !== null) viewer.setPlaying(false);
  if (params.scene !== null) await scenes.openUrl(params.scene);
  else await open(params.src, params.src);
  if (params.time !== null) viewer.setTime(params.time);
  await viewer.drawNow();
  document.title = 'ready';
}

start().catch(fail);
