// The control bar and the page's input: play/pause, the time scrubber, speed, look, the camera's
// home, opening or dropping files, and keys (space: play/pause, ←/→: a frame back/forward at
// 25 frames a second, h: the scene's camera). Everything goes through the Viewer's methods.
import { formatSeconds } from './params.js';

const kFrame = 1 / 25;  // the engine's default --fps

export function wireControls(viewer, { onFiles }) {
  const $ = (id) => document.getElementById(id);
  const play = $('play'), scrub = $('scrub'), clock = $('clock'), speed = $('speed'), look = $('look');
  let scrubbing = false;

  const refresh = () => {
    const animated = viewer.duration > 0;
    play.textContent = viewer.playing ? 'Pause' : 'Play';
    play.disabled = scrub.disabled = !animated;
    scrub.max = String(animated ? viewer.duration : 1);
    if (!scrubbing) scrub.value = String(viewer.cycleTime());
    clock.textContent = animated ? `${formatSeconds(viewer.cycleTime())} / ${formatSeconds(viewer.duration)}`
                                 : 'no animation';
    const speedText = String(viewer.speed);
    if (![...speed.options].some((o) => o.value === speedText)) speed.add(new Option(`${speedText}×`, speedText));
    speed.value = speedText;
    look.value = viewer.look;
    look.querySelector('option[value="engine"]').disabled = viewer.engineLook === null;
  };
  viewer.onChange = refresh;

  play.addEventListener('click', () => viewer.setPlaying(!viewer.playing));
  scrub.addEventListener('input', () => {
    scrubbing = true;
    // Keeps the clock's lap: scrubbing within the repeat the clock is in.
    const lap = viewer.time - viewer.cycleTime();
    viewer.setTime(lap + Number(scrub.value));
  });
  scrub.addEventListener('change', () => {
    scrubbing = false;
    refresh();
  });
  scrub.addEventListener('pointerdown', () => viewer.setPlaying(false));
  speed.addEventListener('change', () => viewer.setSpeed(Number(speed.value)));
  look.addEventListener('change', () => viewer.setLook(look.value));
  $('home').addEventListener('click', () => viewer.goHome());
  $('file').addEventListener('change', (e) => {
    if (e.target.files.length > 0) onFiles([...e.target.files]);
    e.target.value = '';
  });

  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
    if (e.key === ' ') viewer.setPlaying(!viewer.playing);
    else if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
      viewer.setPlaying(false);
      viewer.setTime(viewer.time + (e.key === 'ArrowRight' ? kFrame : -kFrame));
    } else if (e.key === 'h') viewer.goHome();
    else return;
    e.preventDefault();
  });

  const hint = $('drop-hint');
  window.addEventListener('dragover', (e) => {
    e.preventDefault();
    hint.hidden = false;
  });
  window.addEventListener('dragleave', (e) => {
    if (e.relatedTarget === null) hint.hidden = true;
  });
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    hint.hidden = true;
    // A dropped folder is only reachable through its entry, taken while the event lasts.
    const entries = e.dataTransfer ? [...e.dataTransfer.items].map((i) => i.webkitGetAsEntry?.()).filter(Boolean) : [];
    if (e.dataTransfer && (e.dataTransfer.files.length > 0 || entries.length > 0)) onFiles([...e.dataTransfer.files], entries);
  });
  refresh();
}

// Of dropped or chosen files, the one glTF to open and the rest (its .bin and images).
export function pickMain(files) {
  const main = files.find((f) => /\.(glb|gltf)$/i.test(f.name));
  if (!main) throw new Error(`no .glb or .gltf among ${files.map((f) => f.name).join(', ')}`);
  return { main, others: files.filter((f) => f !== main) };
}
