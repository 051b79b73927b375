// Real-browser test of the web build: serves dist/ on 127.0.0.1 and drives Debian's Chromium
// (headless, WebGL2 on SwiftShader) with playwright-core. Run by .ci/test after `trunk build
// --release`:  node --test tests/web/browser.test.mjs
//
// Environment: GYROROTOR_DIST (default: ../../dist), CHROMIUM (default: /usr/bin/chromium).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const dist = path.resolve(process.env.GYROROTOR_DIST ?? path.join(here, '..', '..', 'dist'));
const executablePath = process.env.CHROMIUM ?? '/usr/bin/chromium';
// Without the background-networking flags Chromium tries to reach Google on a closed network.
const chromiumArgs = [
  '--no-sandbox',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--enable-unsafe-swiftshader',
];
const viewport = { width: 1280, height: 800 };
const START_TIMEOUT_MS = 90_000;

const types = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
};

let server;
let origin;
let browser;

before(async () => {
  assert.ok(fs.existsSync(path.join(dist, 'index.html')), `no web build in ${dist}: run trunk build --release`);
  server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    const rel = decodeURIComponent(url.pathname).replace(/^\/+/, '') || 'index.html';
    const file = path.resolve(dist, rel);
    if (!file.startsWith(dist + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404).end('not found');
      return;
    }
    res.writeHead(200, { 'Content-Type': types[path.extname(file)] ?? 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  origin = `http://127.0.0.1:${server.address().port}`;
  browser = await chromium.launch({ executablePath, args: chromiumArgs });
});

after(async () => {
  await browser?.close();
  await new Promise((resolve) => server?.close(resolve) ?? resolve());
});

/** A fresh page (own storage) with page errors collected. */
async function newPage(options = {}) {
  const context = await browser.newContext({ viewport, ...options });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  return { context, page, errors };
}

/** Opens the app at `query` and waits until it has rendered `frames` frames. */
async function open(page, query = '', frames = 3) {
  await page.goto(`${origin}/index.html${query}`);
  await page.waitForFunction((n) => (window.gyrorotor?.state()?.frame ?? 0) >= n, frames, {
    timeout: START_TIMEOUT_MS,
  });
}

const state = (page) => page.evaluate(() => window.gyrorotor.state());
const layout = (page) => page.evaluate(() => window.gyrorotor.layout());

/** Waits until the number of trajectories is `n`. */
async function waitForTrajectories(page, n) {
  await page.waitForFunction((k) => window.gyrorotor.state().trajectories.length === k, n, {
    timeout: 10_000,
  });
}

/** Pixel statistics of a page region, decoded in the page from a PNG screenshot. */
async function regionStats(page, rect) {
  const png = await page.screenshot({ clip: rect });
  return page.evaluate(async (b64) => {
    const blob = await (await fetch(`data:image/png;base64,${b64}`)).blob();
    const image = await createImageBitmap(blob);
    const canvas = new OffscreenCanvas(image.width, image.height);
    const ctx = canvas.getContext('2d');
    ctx.drawImage(image, 0, 0);
    const { data } = ctx.getImageData(0, 0, image.width, image.height);
    let orange = 0;
    let [sx, sy] = [0, 0];
    const colours = new Set();
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      // The disc's material (0.75, 0.45, 0.12), lit and shaded: red over green over blue.
      if (r > 90 && r > g + 30 && g > b + 30) {
        orange += 1;
        sx += (i / 4) % image.width;
        sy += Math.floor(i / 4 / image.width);
      }
      colours.add((r << 16) | (g << 8) | b);
    }
    return {
      pixels: data.length / 4,
      orange,
      // Where the disc-coloured pixels are, as fractions of the region.
      centroid: orange ? [sx / orange / image.width, sy / orange / image.height] : null,
      colours: colours.size,
    };
  }, png.toString('base64'));
}

test('starts without page errors, hides the loading message, shows the 3D disc', async () => {
  const { context, page, errors } = await newPage();
  const loading = await (async () => {
    await page.goto(`${origin}/index.html`);
    return page.evaluate(() => document.getElementById('gyrorotor_status')?.textContent ?? '');
  })();
  await page.waitForFunction(() => (window.gyrorotor?.state()?.frame ?? 0) >= 1, null, {
    timeout: START_TIMEOUT_MS,
    polling: 'raf',
  });
  const firstFrameMs = await page.evaluate(() => performance.now());
  const wasmBytes = fs.statSync(path.join(dist, 'gyrorotor_bg.wasm')).size;
  console.log(
    `time to first rendered frame: ${firstFrameMs.toFixed(0)} ms after navigation start ` +
      `(headless Chromium, WebGL2 on SwiftShader, wasm ${(wasmBytes / 1e6).toFixed(2)} MB)`,
  );
  assert.match(loading, /Loading|^$/, 'a loading message before the app starts');
  await page.waitForFunction(() => window.gyrorotor.state().frame >= 5, null, { timeout: 30_000 });
  const status = await page.evaluate(() => document.getElementById('gyrorotor_status').hidden);
  assert.equal(status, true, 'the loading message is hidden once the app draws');

  const s = await state(page);
  assert.equal(s.running, true);
  assert.equal(s.params.omega2 > 0, true);
  assert.ok(s.trajectories.length >= 1, 'the default state has showcase trajectories');

  // Frame rate of this software-rendered browser (for the note; no bound asserted).
  const [f0, t0] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
  await page.waitForTimeout(3000);
  const [f1, t1] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
  console.log(`frame rate: ${((1000 * (f1 - f0)) / (t1 - t0)).toFixed(1)} frames/s at ${viewport.width}×${viewport.height} (SwiftShader, running)`);

  // A fixed pose for the picture: one trajectory at rest at φ = 0, paused at t = 0 (the
  // disc turns with φ and the support with ω2 t, so a running picture varies).
  await page.evaluate(() =>
    window.gyrorotor.set({ trajectories: [{ phi0: 0, dphi0: 0 }], running: false }),
  );
  await page.waitForFunction(() => {
    const st = window.gyrorotor.state();
    return !st.running && st.trajectories.length === 1 && st.t === 0;
  });
  // Paused and at rest, the app stops repainting: the frame that applied this is on screen.
  await page.waitForTimeout(500);
  const l = await layout(page);
  for (const name of ['phase_plane', 'potential', 'time_series', 'scene']) {
    assert.ok(l[name] && l[name].width > 50 && l[name].height > 50, `layout().${name}: ${JSON.stringify(l[name])}`);
  }
  const scene = await regionStats(page, l.scene);
  console.log(`disc-coloured pixels: ${scene.orange} of ${scene.pixels} in the 3D view`);
  assert.ok(scene.colours > 200, `the 3D view is not blank: ${scene.colours} colours`);
  assert.ok(
    scene.orange > 0.02 * scene.pixels,
    `the disc shows in the 3D view: ${scene.orange} of ${scene.pixels} pixels disc-coloured`,
  );
  // The default camera frames the apparatus: the disc is in the middle of the view.
  const [cx, cy] = scene.centroid;
  assert.ok(cx > 0.2 && cx < 0.8 && cy > 0.2 && cy < 0.8, `disc pixels centred at ${scene.centroid}`);

  assert.deepEqual(errors, []);
  await context.close();
});

test('a click on the phase plane adds one trajectory there', async () => {
  const { context, page, errors } = await newPage();
  await open(page);
  const before = (await state(page)).trajectories.length;
  const pp = (await layout(page)).phase_plane;
  await page.mouse.click(pp.x + 0.8 * pp.width, pp.y + 0.15 * pp.height);
  await waitForTrajectories(page, before + 1);
  const s = await state(page);
  const added = s.trajectories[s.trajectories.length - 1];
  // Right of centre and above the axis: φ0 > 0, φ'0 > 0.
  assert.ok(added.phi0 > 0 && added.dphi0 > 0, `added at ${JSON.stringify(added)}`);
  assert.equal(s.selected, s.trajectories.length - 1, 'the new trajectory is selected');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a finger tap on the phase plane adds one trajectory; a finger drags a slider', async () => {
  const { context, page, errors } = await newPage({ hasTouch: true });
  await open(page, '?omega2=5');
  const before = (await state(page)).trajectories.length;
  const l = await layout(page);
  const pp = l.phase_plane;
  await page.touchscreen.tap(pp.x + 0.2 * pp.width, pp.y + 0.8 * pp.height);
  await waitForTrajectories(page, before + 1);
  const added = (await state(page)).trajectories[before];
  assert.ok(added.phi0 < 0 && added.dphi0 < 0, `tapped at ${JSON.stringify(added)}`);

  // Drag the ω2 slider (0 to 80 rad/s) with one finger from 10 % to 70 % of its rail.
  const rail = l.sliders.omega2;
  assert.ok(rail, `layout().sliders: ${JSON.stringify(l.sliders)}`);
  const y = rail.y + rail.height / 2;
  const cdp = await context.newCDPSession(page);
  const touch = (type, x) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y }] });
  await touch('touchStart', rail.x + 0.1 * rail.width);
  for (let k = 1; k <= 12; k += 1) {
    await touch('touchMove', rail.x + (0.1 + 0.05 * k) * rail.width);
    await page.waitForTimeout(20);
  }
  await touch('touchEnd');
  await page.waitForFunction(() => window.gyrorotor.state().params.omega2 > 30, null, { timeout: 10_000 });
  const omega2 = (await state(page)).params.omega2;
  assert.ok(omega2 > 30 && omega2 < 80, `ω2 after the drag: ${omega2}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('?preset=double-figure-eight gives two centres and two saddles', async () => {
  const { context, page, errors } = await newPage();
  await open(page, '?preset=double-figure-eight');
  const s = await state(page);
  const count = (kind) => s.equilibria.filter((e) => e.kind === kind).length;
  assert.equal(count('center'), 2, JSON.stringify(s.equilibria));
  assert.equal(count('saddle'), 2, JSON.stringify(s.equilibria));
  assert.deepEqual(s.warnings, []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('?e=abc&omega2=12 warns about e, keeps ω2 = 12 and runs', async () => {
  const { context, page, errors } = await newPage();
  await open(page);
  const defaults = (await state(page)).params;
  await open(page, '?e=abc&omega2=12');
  const s = await state(page);
  assert.equal(s.params.omega2, 12);
  assert.equal(s.params.e, defaults.e, 'the malformed e is ignored, the default stays');
  assert.equal(s.warnings.length, 1, JSON.stringify(s.warnings));
  assert.match(s.warnings[0], /^e=abc ignored: not a number; allowed range is \[0, 1000\] m$/);
  await page.waitForFunction((f) => window.gyrorotor.state().frame > f + 5, s.frame, { timeout: 10_000 });
  assert.equal((await state(page)).running, true);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the address follows the state, and opening it restores the state', async () => {
  const { context, page, errors } = await newPage();
  await open(page, '?preset=double-figure-eight');
  const warnings = await page.evaluate(() =>
    window.gyrorotor.set({ params: { omega2: 20.5, g: 'x' }, add: [{ phi0: 0.5, dphi0: -1.25 }] }),
  );
  assert.deepEqual(warnings, ['set: params.g = "x" ignored: allowed range is [0, 1000] m/s²']);
  await page.waitForFunction(() => location.search.includes('omega2=20.5'), null, { timeout: 10_000 });
  const search = await page.evaluate(() => location.search);
  assert.match(search, /preset=double-figure-eight/);
  assert.match(search, /ic=[^&]*0\.5,-1\.25/);
  const s = await state(page);
  assert.equal(s.link, search.slice(1));

  const { context: c2, page: p2, errors: e2 } = await newPage();
  await open(p2, search);
  const restored = await state(p2);
  assert.deepEqual(restored.params, s.params);
  assert.deepEqual(restored.trajectories, s.trajectories);
  assert.deepEqual(restored.warnings, []);
  assert.deepEqual(errors, []);
  assert.deepEqual(e2, []);
  await c2.close();
  await context.close();
});

test('without WebGL2 or WebGPU the page explains why instead of going blank', async () => {
  const noGpu = await chromium.launch({
    executablePath,
    args: [...chromiumArgs, '--disable-3d-apis', '--disable-webgl', '--disable-webgpu'],
  });
  try {
    const page = await noGpu.newPage({ viewport });
    await page.goto(`${origin}/index.html`);
    await page.waitForFunction(
      () => document.getElementById('gyrorotor_status')?.hasAttribute('data-error'),
      null,
      { timeout: START_TIMEOUT_MS },
    );
    const text = await page.evaluate(() => {
      const el = document.getElementById('gyrorotor_status');
      return el.hidden ? '' : el.textContent;
    });
    assert.match(text, /could not start: it needs WebGL2 or WebGPU/);
  } finally {
    await noGpu.close();
  }
});
