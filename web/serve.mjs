// A small static file server for the viewer, on 127.0.0.1 only (the page must come over http:
// browsers block the loader's fetch from file://). GET and HEAD; no directory listings; nothing
// is cached (a re-exported file shows on reload).
//
//   node serve.mjs ROOT [--port N] [--mount /PREFIX/=DIR]... [--open PATH]
//
// --port 0 takes a free port; a port in use moves to the next (up to 20 tries) unless --strict.
// --mount serves DIR under /PREFIX/ (e.g. the folder of a .glb to open). --open PATH is printed
// as the URL to open. Also a module: serve({ root, mounts, port }) -> { server, url, close() }.
import { createServer } from 'node:http';
import { createReadStream } from 'node:fs';
import { stat } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const kTypes = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.map': 'application/json',
  '.glb': 'model/gltf-binary',
  '.gltf': 'model/gltf+json',
  '.bin': 'application/octet-stream',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.webp': 'image/webp',
  '.gif': 'image/gif',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.mp4': 'video/mp4',
  '.webm': 'video/webm',
  '.wasm': 'application/wasm',
};

// The file a request path names, or null when it names nothing under the roots (".." included).
export function resolveRequest(urlPath, root, mounts = []) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath.split('?')[0]);
  } catch {
    return null;
  }
  if (decoded.includes('\0')) return null;
  let base = root, rest = decoded;
  for (const m of mounts) {
    if (decoded.startsWith(m.prefix)) {
      base = m.dir;
      rest = decoded.slice(m.prefix.length - 1);
      break;
    }
  }
  const file = path.resolve(base, '.' + path.posix.normalize('/' + rest));
  const inside = path.relative(base, file);
  if (inside.startsWith('..') || path.isAbsolute(inside)) return null;
  return file;
}

export async function serve({ root, mounts = [], port = 0, strict = false, log = () => {} }) {
  const absoluteRoot = path.resolve(root);
  const absoluteMounts = mounts.map((m) => ({ prefix: m.prefix, dir: path.resolve(m.dir) }));
  const server = createServer(async (request, response) => {
    const reply = (status, text) => {
      response.writeHead(status, { 'Content-Type': 'text/plain; charset=utf-8', 'Cache-Control': 'no-store' });
      response.end(request.method === 'HEAD' ? undefined : `${text}\n`);
      log(`${status} ${request.method} ${request.url}`);
    };
    if (request.method !== 'GET' && request.method !== 'HEAD') return reply(405, 'only GET and HEAD');
    let file = resolveRequest(request.url, absoluteRoot, absoluteMounts);
    if (file === null) return reply(404, 'not found');
    try {
      let info = await stat(file);
      if (info.isDirectory()) {
        file = path.join(file, 'index.html');
        info = await stat(file);
      }
      if (!info.isFile()) return reply(404, 'not found');
      response.writeHead(200, {
        'Content-Type': kTypes[path.extname(file).toLowerCase()] ?? 'application/octet-stream',
        'Content-Length': info.size,
        'Cache-Control': 'no-store',
      });
      if (request.method === 'HEAD') return response.end();
      createReadStream(file).on('error', () => response.destroy()).pipe(response);
    } catch {
      reply(404, 'not found');
    }
  });
  const listen = (p) =>
    new Promise((resolve, reject) => {
      server.once('error', reject);
      server.listen(p, '127.0.0.1', () => {
        server.off('error', reject);
        resolve();
      });
    });
  for (let attempt = 0; ; ++attempt) {
    try {
      await listen(port === 0 ? 0 : port + attempt);
      break;
    } catch (error) {
      if (error.code !== 'EADDRINUSE' || strict || port === 0 || attempt >= 19) throw error;
    }
  }
  const url = `http://127.0.0.1:${server.address().port}/`;
  return { server, url, close: () => new Promise((resolve) => server.close(resolve)) };
}

function usage(problem) {
  console.error(`serve.mjs: ${problem}\nusage: node serve.mjs ROOT [--port N] [--strict] [--mount /PREFIX/=DIR]... [--open PATH]`);
  process.exit(2);
}

async function main(argv) {
  let root = null, port = 8000, strict = false, open = '';
  const mounts = [];
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    const value = () => (i + 1 < argv.length ? argv[++i] : usage(`${a} needs a value`));
    if (a === '--port') {
      port = Number(value());
      if (!Number.isInteger(port) || port < 0 || port > 65535) usage(`--port ${argv[i]} is not a port number`);
    } else if (a === '--strict') strict = true;
    else if (a === '--open') open = value();
    else if (a === '--mount') {
      const m = /^(\/[^=]*\/)=(.+)$/.exec(value());
      if (!m) usage(`--mount ${argv[i]} is not /PREFIX/=DIR`);
      mounts.push({ prefix: m[1], dir: m[2] });
    } else if (a.startsWith('-')) usage(`unknown option ${a}`);
    else if (root === null) root = a;
    else usage(`unexpected argument ${a}`);
  }
  if (root === null) usage('no ROOT folder given');
  for (const dir of [root, ...mounts.map((m) => m.dir)]) {
    const info = await stat(dir).catch(() => null);
    if (!info || !info.isDirectory()) usage(`${dir} is not a folder`);
  }
  const { url } = await serve({ root, mounts, port, strict });
  console.log(`serving ${path.resolve(root)} on ${url} (Ctrl-C stops)`);
  console.log(`open ${url}${open}`);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main(process.argv.slice(2)).catch((error) => {
    console.error(`serve.mjs: ${error.message}`);
    process.exit(1);
  });
}
