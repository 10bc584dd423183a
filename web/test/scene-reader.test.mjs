// node --test: the scene reader's path logic (src/scene-reader.js), without the module.
import test from 'node:test';
import assert from 'node:assert/strict';
import { resolvePath, namedFiles, dirname, basename } from '../src/scene-reader.js';

test('a scene names files relative to its folder, with .. and backslashes as the engine reads them', () => {
  assert.equal(resolvePath('/site/files', 'box.3d'), '/site/files/box.3d');
  assert.equal(resolvePath('/site/files/a', '../models\\box.3d'), '/site/files/models/box.3d');
  assert.equal(resolvePath('/site/files', './x/./y.png'), '/site/files/x/y.png');
  assert.equal(resolvePath('/site/files', '/abs/z.3d'), '/abs/z.3d');
  assert.equal(resolvePath('/site', '../../../up.3d'), '/up.3d');
});

test('the files a scene names: every file= value, either quote, any case, once each', () => {
  const xml = `<world><model file="a.3d"/><MODEL FILE = 'b.3d'><texture file="t.png"/></MODEL>
               <model file="a.3d"/><model file=""/><model name="file=x"/></world>`;
  assert.deepEqual(namedFiles(xml), ['a.3d', 'b.3d', 't.png']);
});

test('dirname and basename of module paths', () => {
  assert.equal(dirname('/site/files/test.xml'), '/site/files');
  assert.equal(dirname('/test.xml'), '/');
  assert.equal(basename('/site/files/test.xml'), 'test.xml');
});
