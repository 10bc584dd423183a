// node --test: the page's URL parameters (src/params.js).
import test from 'node:test';
import assert from 'node:assert/strict';
import { parseParams, cycleTime, formatSeconds, scrubberLength } from '../src/params.js';

test('src and t: the file and the frame to stop at', () => {
  const p = parseParams('?src=scenes/solar.glb&t=2.5');
  assert.equal(p.src, 'scenes/solar.glb');
  assert.equal(p.time, 2.5);
  assert.equal(p.ui, true);
  assert.equal(p.look, 'auto');
  assert.equal(p.speed, 1);
});

test('no parameters: nothing to open, the clock free', () => {
  const p = parseParams('');
  assert.equal(p.src, null);
  assert.equal(p.time, null);
});

test('a time that is not a number names the parameter', () => {
  assert.throws(() => parseParams('?src=a.glb&t=soon'), { message: 't=soon is not a number' });
  assert.throws(() => parseParams('?src=a.glb&t='), { message: 't= is not a number' });
  assert.throws(() => parseParams('?src=a.glb&t=Infinity'), { message: 't=Infinity is not a number' });
  assert.throws(() => parseParams('?src=a.glb&speed=fast'), { message: 'speed=fast is not a number' });
});

test('t without src, an empty src, a repeated parameter, a bad look or ui are errors', () => {
  assert.throws(() => parseParams('?t=1'), /t= needs src=/);
  assert.throws(() => parseParams('?src='), /src= is empty/);
  assert.throws(() => parseParams('?src=a.glb&t=1&t=2'), /t= is given 2 times/);
  assert.throws(() => parseParams('?src=a.glb&look=pretty'), /look=pretty is not one of auto, engine, three/);
  assert.throws(() => parseParams('?src=a.glb&ui=no'), /ui=no is not 0 or 1/);
});

test('an unknown parameter is a warning, not an error', () => {
  const p = parseParams('?src=a.glb&utm_source=mail');
  assert.equal(p.src, 'a.glb');
  assert.deepEqual(p.warnings, ['unknown parameter utm_source= ignored (known: src, scene, t, speed, look, ui, strict)']);
});

test('look, ui and speed', () => {
  const p = parseParams('?src=a.glb&look=three&ui=0&speed=0.25');
  assert.equal(p.look, 'three');
  assert.equal(p.ui, false);
  assert.equal(p.speed, 0.25);
  assert.equal(parseParams('?src=a.glb&ui=true').ui, true);
});

test('scene and strict: a scene file read by the engine code, as --strict reads it', () => {
  const p = parseParams('?scene=files/test_2_4.xml&t=3&strict=1');
  assert.equal(p.scene, 'files/test_2_4.xml');
  assert.equal(p.src, null);
  assert.equal(p.time, 3);
  assert.equal(p.strict, true);
  assert.equal(parseParams('?scene=a.xml').strict, false);
  assert.throws(() => parseParams('?scene='), /scene= is empty/);
  assert.throws(() => parseParams('?scene=a.xml&src=a.glb'), /src= and scene= are both given/);
  assert.throws(() => parseParams('?scene=a.xml&strict=yes'), { message: 'strict=yes is not 0 or 1' });
});

test('src keeps URL escapes decoded once', () => {
  assert.equal(parseParams('?src=my%20scene.glb').src, 'my scene.glb');
});

test('cycleTime repeats as three.js loops a clip', () => {
  assert.equal(cycleTime(25, 20), 5);
  assert.equal(cycleTime(-5, 20), 15);
  assert.equal(cycleTime(40, 20), 0);
  assert.equal(cycleTime(3, 0), 0);
});

test('formatSeconds', () => {
  assert.equal(formatSeconds(2.5), '2.50 s');
  assert.equal(formatSeconds(62.25), '1:02.3');
  assert.equal(formatSeconds(3296), '54:56.0');
  assert.equal(formatSeconds(3723.4), '1:02:03.4');
  assert.equal(formatSeconds(-1), '-1.00 s');
});

test('the scrubber spans the common cycle when the file names one, else the longest loop', () => {
  assert.equal(scrubberLength([3, 10], 30), 30);  // test_3_1 in loops: lcm(3, 10)
  assert.equal(scrubberLength([30], 30), 30);     // the same in one animation over the cycle
  assert.equal(scrubberLength([0.4375, 3296, 120.5], undefined), 3296);  // no common cycle
  assert.equal(scrubberLength([4, 5], 'x'), 5);
  assert.equal(scrubberLength([], 30), 0);        // nothing animated
});
