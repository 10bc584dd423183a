// node --test: the static server (serve.mjs): what it serves, and what it refuses.
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtemp, writeFile, mkdir, rm } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { resolveRequest, serve } from '../serve.mjs';

test('paths stay inside the root and the mounts', () => {
  assert.equal(resolveRequest('/index.html', '/srv/web'), '/srv/web/index.html');
  assert.equal(resolveRequest('/a/../b.js?x=1', '/srv/web'), '/srv/web/b.js');
  assert.equal(resolveRequest('/../etc/passwd', '/srv/web'), '/srv/web/etc/passwd');
  assert.equal(resolveRequest('/%2e%2e/%2e%2e/etc/passwd', '/srv/web'), '/srv/web/etc/passwd');
  assert.equal(resolveRequest('/%00', '/srv/web'), null);
  assert.equal(resolveRequest('/%E0%A4%A', '/srv/web'), null);
  const mounts = [{ prefix: '/files/', dir: '/home/u/scenes' }];
  assert.equal(resolveRequest('/files/solar.glb', '/srv/web', mounts), '/home/u/scenes/solar.glb');
  assert.equal(resolveRequest('/files/../../x', '/srv/web', mounts), '/home/u/scenes/x');
  assert.equal(resolveRequest('/filesx/a', '/srv/web', mounts), '/srv/web/filesx/a');
});

test('serves files with their types on 127.0.0.1, 404 for the rest, only GET and HEAD', async () => {
  const root = await mkdtemp(path.join(os.tmpdir(), 'cg-serve-'));
  await writeFile(path.join(root, 'index.html'), '<!doctype html>');
  await mkdir(path.join(root, 'scenes'));
  await writeFile(path.join(root, 'scenes', 'a.glb'), Buffer.from('glTF'));
  const server = await serve({ root, port: 0 });
  try {
    assert.match(server.url, /^http:\/\/127\.0\.0\.1:\d+\/$/);
    let r = await fetch(server.url);
    assert.equal(r.status, 200);
    assert.equal(r.headers.get('content-type'), 'text/html; charset=utf-8');
    r = await fetch(server.url + 'scenes/a.glb');
    assert.equal(r.headers.get('content-type'), 'model/gltf-binary');
    assert.equal(r.headers.get('cache-control'), 'no-store');
    assert.equal(await r.text(), 'glTF');
    assert.equal((await fetch(server.url + 'scenes/')).status, 404);  // no listings
    assert.equal((await fetch(server.url + 'missing.js')).status, 404);
    assert.equal((await fetch(server.url + 'index.html', { method: 'POST' })).status, 405);
  } finally {
    await server.close();
    await rm(root, { recursive: true, force: true });
  }
});
