// Renders pages of the web viewer in headless Chromium (Debian's `chromium`, driven by the pinned
// puppeteer-core beside this file) and screenshots them, for the browser test
// (tests/browser/browser_test.cpp). One browser for all pages; pages one after another (the
// machines that run this have two cores and SwiftShader draws WebGL on them).
//
//   node render_pages.mjs JOBS.json
//
// JOBS.json: {
//   "root": the viewer's folder (index.html and its node_modules), served on 127.0.0.1,
//   "mounts": [{ "prefix": "/scenes/", "dir": "..." }],   more folders under the server
//   "results": where to write the results (JSON),
//   "timeout_s": how long one page may take to say "ready" or "error: ..." in its title,
//   "poll_ms": how often the title is looked at (default 100; a page's "seconds" are that precise),
//   "jobs": [{ "page": "index.html?src=scenes/x.glb&t=2&ui=0", "width": 400, "height": 300,
//              "screenshot": "x.png" (optional),
//              "drop": ["scenes/x.gltf", "scenes/x.bin"] (optional: files the page fetches and
//                      that are then dropped on it, as a person drags them from a file manager),
//              "drop_folder": "lab/scene" (optional, with "drop": the files dropped as the folder
//                      "lab" holding the folder "scene" that holds them: the entries a browser
//                      gives for a dropped folder, FileSystemDirectoryEntry and its reader, which
//                      hands them out three at a time as readEntries batches do),
//              "edits": [{ "from": "y=\"1\"", "to": "y=\"2\"", "screenshot": "x-edited.png" }]
//                      (optional: once the page is ready, each replaces text in the editor pane's
//                      scene XML in turn, as typing does, and waits for the page's new title) }] }
// Results: [{ "page", "title", "seconds", "screenshot", "log": [console lines], "warnings": [the
// page's list of load warnings], "edits": [{ "title", "seconds", "screenshot" }] }], one a job, in
// order. Exit status: 0 when every page reached a title ("ready" or "error: ..."; the test judges
// which was expected), 1 when one timed out or the browser failed, 2 bad arguments.
//
// Chromium: $CG_CHROMIUM, else `chromium` on the PATH. Flags: SwiftShader for WebGL (no GPU
// needed), and everything that would reach for the network switched off (the machines running
// this have none, and the attempts cost time); --no-sandbox as root (Chromium refuses otherwise).
import { readFile, writeFile, mkdtemp, rm } from 'node:fs/promises';
import { execFileSync } from 'node:child_process';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

function chromiumPath() {
  if (process.env.CG_CHROMIUM) return process.env.CG_CHROMIUM;
  try {
    return execFileSync('/bin/sh', ['-c', 'command -v chromium'], { encoding: 'utf8' }).trim();
  } catch {
    throw new Error('chromium is not installed (scripts/install-deps.sh installs it)');
  }
}

// Runs in the page: replaces `from` by `to` in the editor pane, as typing does.
function edit(from, to) {
  const editor = document.getElementById('editor');
  if (!editor.value.includes(from)) throw new Error(`the editor does not hold ${from}`);
  editor.value = editor.value.split(from).join(to);
  document.title = 'editing';
  editor.dispatchEvent(new Event('input'));
}

// Runs in the page: fetches `urls` and drops them on the window as files.
async function drop(urls) {
  const transfer = new DataTransfer();
  for (const url of urls) {
    const blob = await (await fetch(url)).blob();
    transfer.items.add(new File([blob], url.split('/').pop()));
  }
  window.dispatchEvent(new DragEvent('dragover', { dataTransfer: transfer, cancelable: true }));
  window.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, cancelable: true }));
}

// Runs in the page: fetches `urls` and drops them on the window as the folder `folder` ("a/b":
// the folder a holding the folder b holding the files), through the entries API a browser gives
// for a dropped folder (puppeteer cannot drag a real one).
async function dropFolder(urls, folder) {
  const files = [];
  for (const url of urls) files.push(new File([await (await fetch(url)).blob()], url.split('/').pop()));
  const fileEntry = (file, dir) => ({
    isFile: true, isDirectory: false, name: file.name, fullPath: `${dir}/${file.name}`,
    file: (resolve) => setTimeout(() => resolve(file)),
  });
  const folderEntry = (path, children) => ({
    isFile: false, isDirectory: true, name: path.split('/').pop(), fullPath: path,
    createReader: () => {
      let at = 0;
      return {
        readEntries: (resolve) => {
          const batch = children.slice(at, at + 3);
          at += batch.length;
          setTimeout(() => resolve(batch));
        },
      };
    },
  });
  const parts = folder.split('/');
  let path = `/${parts.join('/')}`;
  let entry = folderEntry(path, files.map((f) => fileEntry(f, path)));
  for (let k = parts.length - 1; k > 0; --k) {
    path = `/${parts.slice(0, k).join('/')}`;
    entry = folderEntry(path, [entry]);
  }
  const event = new Event('drop', { cancelable: true });
  Object.defineProperty(event, 'dataTransfer', { value: { files: [], items: [{ webkitGetAsEntry: () => entry }] } });
  window.dispatchEvent(event);
}

async function main() {
  if (process.argv.length !== 3) {
    console.error('usage: node render_pages.mjs JOBS.json');
    process.exit(2);
  }
  const spec = JSON.parse(await readFile(process.argv[2], 'utf8'));
  const { serve } = await import(path.resolve(spec.root, 'serve.mjs'));
  const server = await serve({ root: spec.root, mounts: spec.mounts ?? [], port: 0 });
  const profile = await mkdtemp(path.join(os.tmpdir(), 'cg-chromium-'));
  const args = [
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--disable-quic', '--disable-default-apps', '--disable-extensions',
    '--force-color-profile=srgb', '--hide-scrollbars', '--mute-audio',
  ];
  if (process.getuid && process.getuid() === 0) args.push('--no-sandbox');
  let browser = null;
  const results = [];
  let status = 0;
  try {
    browser = await puppeteer.launch({
      executablePath: chromiumPath(),
      headless: true,
      userDataDir: profile,
      args,
      protocolTimeout: (spec.timeout_s ?? 120) * 2000,
    });
    for (const job of spec.jobs) {
      const page = await browser.newPage();
      const log = [];
      page.on('console', (m) => log.push(`${m.type()}: ${m.text()}`));
      page.on('pageerror', (e) => log.push(`pageerror: ${e.message}`));
      page.on('requestfailed', (r) => log.push(`requestfailed: ${r.url()} ${r.failure()?.errorText ?? ''}`));
      await page.setViewport({ width: job.width, height: job.height, deviceScaleFactor: 1 });
      const started = Date.now();
      const result = { page: job.page, title: '', seconds: 0, screenshot: null, log };
      try {
        await page.goto(server.url + job.page, { waitUntil: 'load', timeout: (spec.timeout_s ?? 120) * 1000 });
        const timeout = (spec.timeout_s ?? 120) * 1000;
        if (job.drop) {
          await page.waitForFunction(() => document.getElementById('message').textContent.startsWith('Drop'), { timeout });
          if (job.drop_folder) await page.evaluate(dropFolder, job.drop, job.drop_folder);
          else await page.evaluate(drop, job.drop);
          await page.waitForFunction(
            () => document.title.endsWith(' — cg-toolchain viewer') || document.title.startsWith('error:'),
            { timeout, polling: spec.poll_ms ?? 100 });
        } else {
          await page.waitForFunction(() => document.title === 'ready' || document.title.startsWith('error:'), {
            timeout,
            polling: spec.poll_ms ?? 100,
          });
        }
        result.title = await page.title();
        result.seconds = (Date.now() - started) / 1000;
        result.warnings = await page.evaluate(() => [...document.querySelectorAll('#warnings li')].map((li) => li.textContent));
        if (job.screenshot) {
          await page.screenshot({ path: job.screenshot, type: 'png' });
          result.screenshot = job.screenshot;
        }
        result.edits = [];
        for (const e of job.edits ?? []) {
          const begun = Date.now();
          await page.evaluate(edit, e.from, e.to);
          await page.waitForFunction(() => document.title === 'ready' || document.title.startsWith('error:'), {
            timeout,
            polling: 20,
          });
          const done = { title: await page.title(), seconds: (Date.now() - begun) / 1000, screenshot: null };
          if (e.screenshot) {
            await page.screenshot({ path: e.screenshot, type: 'png' });
            done.screenshot = e.screenshot;
          }
          result.edits.push(done);
        }
      } catch (error) {
        result.title = `timeout or failure: ${error.message}`;
        result.seconds = (Date.now() - started) / 1000;
        status = 1;
      }
      console.error(`${job.page} (${job.width}x${job.height}): ${result.title} in ${result.seconds.toFixed(1)} s`);
      results.push(result);
      await page.close();
    }
  } finally {
    if (browser) await browser.close();
    await server.close();
    await rm(profile, { recursive: true, force: true });
    if (spec.results) await writeFile(spec.results, JSON.stringify(results, null, 1));
  }
  process.exit(status);
}

main().catch((error) => {
  console.error(`render_pages: ${error.message}`);
  process.exit(1);
});
