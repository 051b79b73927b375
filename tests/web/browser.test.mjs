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
import zlib from 'node:zlib';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const dist = path.resolve(process.env.GYROROTOR_DIST ?? path.join(here, '..', '..', 'dist'));
const repoRoot = path.resolve(here, '..', '..');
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
  // Headers up to 2 MiB (Chromium's longest URL): a test opens a link of 10⁵ keys.
  server = http.createServer({ maxHeaderSize: 2 ** 21 }, (req, res) => {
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
/** The app's saved settings (localStorage), parsed; null when none. */
const saved = (page) => page.evaluate(() => JSON.parse(localStorage.getItem('gyrorotor.settings') ?? 'null'));

/**
 * Makes the app save its settings now and waits until `predicate(saved settings)` holds: the
 * app saves when its canvas loses focus (eframe), else every 30 s.
 */
async function saveSession(page, predicate) {
  await page.focus('#gyrorotor_canvas');
  await page.waitForTimeout(200);
  await page.evaluate(() => document.getElementById('gyrorotor_canvas').blur());
  await page.waitForFunction(
    (source) => {
      const settings = JSON.parse(localStorage.getItem('gyrorotor.settings') ?? 'null');
      return settings !== null && new Function('s', `return (${source})(s)`)(settings);
    },
    predicate.toString(),
    { timeout: 40_000, polling: 200 },
  );
}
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
      // The disc's orange sectors (0.80, 0.33, 0.03), lit and shaded: red over green over blue.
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

  // Frame rate of this software-rendered browser (for the note; no bound asserted), and where
  // a frame's time goes: timing() gives the means since its previous call.
  await page.evaluate(() => window.gyrorotor.timing());
  const [f0, t0] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
  await page.waitForTimeout(3000);
  const [f1, t1] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
  const split = await page.evaluate(() => window.gyrorotor.timing());
  console.log(`frame rate: ${((1000 * (f1 - f0)) / (t1 - t0)).toFixed(1)} frames/s at ${viewport.width}×${viewport.height} (SwiftShader, running)`);
  const ms = (x) => `${x.toFixed(1)} ms`;
  console.log(
    `frame split (mean of ${split.frames} frames): interval ${ms(split.interval_ms)} = ` +
      `cpu_usage ${ms(split.cpu_usage_ms)} (app logic + ui ${ms(split.app_ms)}, ` +
      `egui tessellation + paint ${ms(split.tessellate_paint_ms)}) + waiting for the ` +
      `animation frame or the GPU ${ms(split.wait_ms)}`,
  );
  assert.ok(split.frames > 0 && split.interval_ms > 0, `timing(): ${JSON.stringify(split)}`);
  assert.ok(
    split.cpu_usage_ms > 0 && split.app_ms > 0 && split.app_ms <= split.cpu_usage_ms,
    `timing(): ${JSON.stringify(split)}`,
  );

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

/** One finger along a slider's rail, from 10 % to 70 % of it, through the DevTools protocol. */
async function fingerAlongRail(context, page, rail) {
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
}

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
  await fingerAlongRail(context, page, rail);
  await page.waitForFunction(() => window.gyrorotor.state().params.omega2 > 30, null, { timeout: 10_000 });
  const omega2 = (await state(page)).params.omega2;
  assert.ok(omega2 > 30 && omega2 < 80, `ω2 after the drag: ${omega2}`);
  assert.deepEqual(errors, []);
  await context.close();
});

/** Every rectangle of `layout()`, by name ("phase_plane", "tiles.scene", "sliders.omega2", …). */
test('a phone (390 × 844, touch): one view across the width, a tap adds a trajectory, the parameters slide in and a finger moves a slider', async () => {
  const { context, page, errors } = await newPage({
    viewport: { width: 390, height: 844 },
    deviceScaleFactor: 3,
    isMobile: true,
    hasTouch: true,
  });
  await open(page, '?omega2=5', 5);
  let l = await layout(page);
  const tiles = Object.entries(l.tiles);
  assert.equal(tiles.length, 1, JSON.stringify(l.tiles));
  const pp = l.phase_plane;
  assert.ok(pp.width >= 0.85 * 390 && pp.height >= 300, `the phase plane: ${JSON.stringify(pp)}`);
  for (const name of ['menu', 'play', 'parameters', 'help', 'scene', 'phase_plane']) {
    const r = l.controls[name];
    assert.ok(r && r.width >= 24 && r.height >= 24, `${name}: ${JSON.stringify(r)}`);
  }
  const before = (await state(page)).trajectories.length;
  await page.touchscreen.tap(pp.x + 0.3 * pp.width, pp.y + 0.7 * pp.height);
  await waitForTrajectories(page, before + 1);

  // The parameters: one tap opens them, the ω2 slider across the panel.
  const p = l.controls.parameters;
  await page.touchscreen.tap(p.x + p.width / 2, p.y + p.height / 2);
  await page.waitForFunction(() => window.gyrorotor.layout().sliders.omega2 !== undefined, null, {
    timeout: 10_000,
  });
  await page.waitForTimeout(500);
  l = await layout(page);
  const rail = l.sliders.omega2;
  assert.ok(rail.width >= 120 && rail.x + rail.width <= 390, `the rail: ${JSON.stringify(rail)}`);
  await fingerAlongRail(context, page, rail);
  await page.waitForFunction(() => window.gyrorotor.state().params.omega2 > 30, null, { timeout: 10_000 });

  // On its side: two views side by side.
  await page.setViewportSize({ width: 844, height: 390 });
  await page.waitForFunction(() => Object.keys(window.gyrorotor.layout().tiles).length === 2, null, {
    timeout: 10_000,
  });
  assert.deepEqual(errors, []);
  await context.close();
});

function rectangles(l) {
  const out = {};
  for (const [name, r] of Object.entries(l)) {
    if (r && typeof r === 'object' && 'width' in r) out[name] = r;
  }
  for (const group of ['tiles', 'sliders']) {
    for (const [name, r] of Object.entries(l[group] ?? {})) out[`${group}.${name}`] = r;
  }
  return out;
}

test('at devicePixelRatio 1, 2 and 3: the layout in CSS pixels, clicks and taps where drawn, the canvas at the capped or the device pixels', async () => {
  // What DPR 1 gave, for the others to equal: the rectangles, the disc's place, ω2 after the
  // click, the φ' axis' extent found from the tap.
  let reference;
  // On SwiftShader the canvas is drawn at 1 device pixel per CSS pixel (index.html's
  // data-software-max-pixel-ratio); with the cap lifted to 3, at the device's pixels (as with a
  // GPU), which makes a frame about 3 times as long at DPR 2.
  const runs = [
    { dpr: 1, cap: 1 },
    { dpr: 2, cap: 1 },
    { dpr: 3, cap: 1 },
    { dpr: 2, cap: 3 },
  ];
  for (const { dpr, cap } of runs) {
    const what = `DPR ${dpr}, software cap ${cap}`;
    const started = performance.now();
    const { context, page, errors } = await newPage({ deviceScaleFactor: dpr, hasTouch: true });
    await open(page);
    await page.evaluate((c) => document.getElementById('gyrorotor_canvas').setAttribute('data-software-max-pixel-ratio', c), String(cap));
    // The frame rate (printed, no bound) at DPR 1 and at DPR 2, capped and not.
    let fps = NaN;
    if (dpr !== 3) {
      await page.waitForFunction((f) => window.gyrorotor.state().frame > f + 1, (await state(page)).frame, { timeout: 30_000 });
      const [f0, t0] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
      await page.waitForTimeout(1500);
      const [f1, t1] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
      fps = (1000 * (f1 - f0)) / (t1 - t0);
    }

    // A fixed pose (as in the first test): one trajectory at rest at φ = 0, paused at t = 0.
    await page.evaluate(() => window.gyrorotor.set({ trajectories: [{ phi0: 0, dphi0: 0 }], running: false }));
    await page.waitForFunction(() => {
      const st = window.gyrorotor.state();
      return !st.running && st.trajectories.length === 1 && st.t === 0;
    });
    await page.waitForTimeout(300);

    // The canvas' backing store: its CSS size times the ratio drawn at (to a pixel's snapping).
    const canvas = await page.evaluate(() => {
      const c = document.getElementById('gyrorotor_canvas');
      const r = c.getBoundingClientRect();
      return { width: c.width, height: c.height, css: [r.width, r.height], ratio: devicePixelRatio };
    });
    assert.equal(canvas.ratio, dpr);
    const drawn = Math.min(dpr, cap);
    const l = await layout(page);
    const rects = rectangles(l);
    const scene = await regionStats(page, l.scene);
    console.log(
      `${what}: canvas ${canvas.width}×${canvas.height} for ${canvas.css.join('×')} CSS px, ` +
        `phase plane ${l.phase_plane.width.toFixed(1)}×${l.phase_plane.height.toFixed(1)} at ` +
        `(${l.phase_plane.x.toFixed(1)}, ${l.phase_plane.y.toFixed(1)})` +
        (Number.isNaN(fps) ? '' : `, ${fps.toFixed(1)} frames/s (SwiftShader, running)`) +
        ` (${((performance.now() - started) / 1000).toFixed(1)} s so far)`,
    );
    assert.ok(
      Math.abs(canvas.width - drawn * canvas.css[0]) <= 1 && Math.abs(canvas.height - drawn * canvas.css[1]) <= 1,
      `${what}: canvas ${canvas.width}×${canvas.height} for ${canvas.css.join('×')} CSS px`,
    );
    if (dpr === 1) {
      assert.ok(scene.orange > 0.02 * scene.pixels, `DPR 1: the disc shows: ${JSON.stringify(scene)}`);
    } else {
      // The same rectangles, within a pixel.
      assert.deepEqual(Object.keys(rects).sort(), Object.keys(reference.rects).sort());
      for (const [name, r] of Object.entries(rects)) {
        const r1 = reference.rects[name];
        for (const k of ['x', 'y', 'width', 'height']) {
          assert.ok(Math.abs(r[k] - r1[k]) <= 1, `${what}: layout().${name}.${k} ${r[k]} vs ${r1[k]} at DPR 1`);
        }
      }
      // Drawn where layout() says: the disc at the same place in the 3D view's rectangle.
      const [cx, cy] = scene.centroid ?? [NaN, NaN];
      const [rx, ry] = reference.scene.centroid;
      assert.ok(
        Math.abs(cx - rx) < 0.02 && Math.abs(cy - ry) < 0.02 &&
          Math.abs(scene.orange / scene.pixels - reference.scene.orange / reference.scene.pixels) < 0.01,
        `${what}: disc at ${scene.centroid}, ${scene.orange} of ${scene.pixels} px; at DPR 1 ` +
          `${reference.scene.centroid}, ${reference.scene.orange} of ${reference.scene.pixels}`,
      );
    }

    // A tap on the phase plane, right of centre and above the axis: the trajectory starts at
    // the tapped φ through the axis [−π, π] (the fitted bounds) and at the tapped φ'.
    const pp = l.phase_plane;
    const [x, y] = [Math.round(pp.x + 0.7 * pp.width), Math.round(pp.y + 0.3 * pp.height)];
    await page.touchscreen.tap(x, y);
    await waitForTrajectories(page, 2);
    const added = (await state(page)).trajectories[1];
    const phiPx = (2 * Math.PI) / pp.width;
    const phiTapped = -Math.PI + (x - pp.x) * phiPx;
    assert.ok(Math.abs(added.phi0 - phiTapped) <= phiPx, `${what}: φ0 ${added.phi0} vs tapped ${phiTapped}`);
    // φ' is symmetric about the axis: φ' = E (1 − 2 (y − top) / height), E from this tap.
    const vy = (y - pp.y) / pp.height;
    const extent = added.dphi0 / (1 - 2 * vy);

    // A click a quarter of the way along the ω2 slider's rail (0 to 80 rad/s); not where the
    // picture is drawn at the device's pixels, for time (the pointer's mapping does not depend
    // on the canvas' pixels, and the tap above has checked it there).
    const rail = l.sliders.omega2;
    let omega2 = null;
    if (cap === 1) {
      await page.mouse.click(Math.round(rail.x + 0.25 * rail.width), Math.round(rail.y + rail.height / 2));
      await page.waitForFunction(() => window.gyrorotor.state().params.omega2 !== 40, null, { timeout: 10_000 });
      omega2 = (await state(page)).params.omega2;
    }

    if (dpr === 1) {
      assert.ok(added.dphi0 > 0 && extent > 0, `DPR 1: tapped at ${JSON.stringify(added)}`);
      assert.ok(omega2 > 10 && omega2 < 30, `DPR 1: ω2 ${omega2} after a click at a quarter of 0…80`);
      reference = { rects, scene, omega2, extent, dphiPx: (2 * extent) / pp.height, omega2Px: 80 / rail.width };
    } else {
      // φ' through the same axis as at DPR 1, to a pixel's worth; ω2 as at DPR 1, to a pixel's.
      assert.ok(
        Math.abs((extent - reference.extent) * (1 - 2 * vy)) <= reference.dphiPx,
        `${what}: φ'0 ${added.dphi0}, axis extent ${extent} vs ${reference.extent} at DPR 1`,
      );
      if (omega2 !== null) {
        assert.ok(Math.abs(omega2 - reference.omega2) <= reference.omega2Px, `${what}: ω2 ${omega2} vs ${reference.omega2} at DPR 1`);
      }
    }
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('the (λ, ψ) map is reported by layout(), and a click outside the astroid leaves two equilibria', async () => {
  const { context, page, errors } = await newPage();
  await open(page);
  assert.equal((await state(page)).equilibria.length, 4, 'figure eight');
  const l = await layout(page);
  const map = l.lambda_psi;
  assert.ok(map && map.width > 50 && map.height > 50, `layout().lambda_psi: ${JSON.stringify(map)}`);
  // The other views: the potential is shown, T(E), φ*(p) and the atlas are tabs (not shown: null).
  assert.ok(l.potential, 'potential shown');
  assert.equal(l.period_energy, null);
  assert.equal(l.bifurcation, null);
  assert.equal(l.atlas, null);
  // Far right and above the middle: λ > 1, ψ > 0, outside the astroid.
  await page.mouse.click(map.x + 0.93 * map.width, map.y + 0.3 * map.height);
  await page.waitForFunction(() => window.gyrorotor.state().equilibria.length === 2, null, {
    timeout: 10_000,
  });
  const s = await state(page);
  assert.ok(s.params.a > 0, `a = ${s.params.a}`);
  assert.ok(s.params.omega2 > 0 && s.params.omega2 < 40, `ω2 = ${s.params.omega2}`);
  assert.equal(s.params.e, 0.04, 'the other parameters stay');
  assert.deepEqual(errors, []);
  await context.close();
});

test('?layout=analysis shows the bifurcation diagram and T(E); a click in the diagram sets ω2', async () => {
  const { context, page, errors } = await newPage();
  await open(page, '?layout=analysis');
  const l = await layout(page);
  assert.equal(l.layout, 'analysis');
  assert.deepEqual(Object.keys(l.tiles).sort(), ['bifurcation', 'period_energy', 'phase_plane']);
  for (const view of ['bifurcation', 'period_energy', 'phase_plane']) {
    const r = l[view];
    assert.ok(r && r.width > 100 && r.height > 100, `layout().${view}: ${JSON.stringify(r)}`);
  }
  assert.equal(l.scene, null, 'no 3D view in this layout');
  // A click a fifth of the way across the diagram: ω2 there (its range starts at 0).
  const d = l.bifurcation;
  const before = (await state(page)).params.omega2;
  await page.mouse.click(d.x + 0.2 * d.width, d.y + 0.5 * d.height);
  await page.waitForFunction((w) => window.gyrorotor.state().params.omega2 !== w, before, { timeout: 10_000 });
  const s = await state(page);
  assert.ok(s.params.omega2 > 0 && s.params.omega2 < before, `ω2 ${before} → ${s.params.omega2}`);
  assert.equal(s.equilibria.length, 2, 'below the pitchfork: one centre, one saddle');
  assert.match(s.link, /layout=analysis/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('?layout=all renders the four parameter-space views; frame rate with and without the atlas filling', async () => {
  const { context, page, errors } = await newPage();
  await open(page, '?layout=all', 5);
  const l = await layout(page);
  for (const view of ['bifurcation', 'lambda_psi', 'atlas', 'period_energy', 'phase_plane', 'potential', 'time_series', 'scene']) {
    const r = l[view];
    assert.ok(r && r.width > 50 && r.height > 50, `layout().${view}: ${JSON.stringify(r)}`);
  }
  // The Poincaré section's tile (at constant speed it offers the modulation: no plot).
  assert.ok(l.tiles.poincare && l.tiles.poincare.width > 50, JSON.stringify(l.tiles.poincare));
  assert.equal(l.poincare, null);
  assert.equal(Object.keys(l.tiles).length, 9);
  // The atlas fills progressively; a changed a (not on an axis? it is: ω2 × a) or e restarts it.
  const rate = async (ms) => {
    const [f0, t0] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
    await page.waitForTimeout(ms);
    const [f1, t1] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
    return (1000 * (f1 - f0)) / (t1 - t0);
  };
  await page.evaluate(() => window.gyrorotor.set({ params: { e: 0.035 } }));
  await page.waitForFunction(() => window.gyrorotor.state().params.e === 0.035, null, { timeout: 10_000 });
  const filling = await rate(2000);
  const progress = await page.evaluate(() => window.gyrorotor.state().atlas_progress);
  await page.waitForFunction(() => window.gyrorotor.state().atlas_progress === 1, null, { timeout: 120_000 });
  const filled = await rate(2000);
  console.log(
    `frame rate, layout "all" at ${viewport.width}×${viewport.height} (SwiftShader): ` +
      `${filling.toFixed(1)} frames/s while the atlas fills (at ${(100 * progress).toFixed(0)} %), ` +
      `${filled.toFixed(1)} frames/s once it is complete`,
  );
  assert.ok(filling > 0 && filled > 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('?layout=poincare with the modulated drive fills the section in over frames; a click adds a start', async () => {
  const { context, page, errors } = await newPage();
  await open(page, '?layout=poincare&drive=modulated&mod_depth=0.01&mod_omega=10');
  const l = await layout(page);
  const r = l.poincare;
  assert.ok(r && r.width > 300 && r.height > 300, `layout().poincare: ${JSON.stringify(r)}`);
  await page.waitForFunction(() => (window.gyrorotor.state().poincare?.points ?? 0) > 0, null, { timeout: 30_000 });
  const early = (await state(page)).poincare;
  const [f0, t0] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
  await page.waitForFunction(() => window.gyrorotor.state().poincare?.progress === 1, null, { timeout: 180_000 });
  const [f1, t1] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
  const done = (await state(page)).poincare;
  console.log(
    `Poincaré section on the page: ${early.points} points at the first look (${(100 * early.progress).toFixed(0)} %), ` +
      `the rest in ${((t1 - t0) / 1000).toFixed(1)} s over ${f1 - f0} frames (${((1000 * (f1 - f0)) / (t1 - t0)).toFixed(1)} frames/s)`,
  );
  assert.ok(early.progress < 1, `filled in over frames: ${JSON.stringify(early)}`);
  assert.deepEqual(done, { progress: 1, points: 24 * 300, starts: 24, periods: 300 });
  // A click inside the plot (away from its axes) adds a start and computes its points.
  await page.mouse.click(r.x + 0.6 * r.width, r.y + 0.35 * r.height);
  await page.waitForFunction(() => window.gyrorotor.state().poincare?.starts === 25, null, { timeout: 10_000 });
  await page.waitForFunction(() => window.gyrorotor.state().poincare?.progress === 1, null, { timeout: 60_000 });
  assert.equal((await state(page)).poincare.points, 25 * 300);
  assert.deepEqual(errors, []);
  await context.close();
});

test('export() returns the SVG, CSV and PNG files of the live state', async () => {
  const { context, page, errors } = await newPage({ acceptDownloads: true });
  await open(page, '?preset=figure-eight');
  await waitForTrajectories(page, (await state(page)).trajectories.length || 1);
  // SVG: XML with the axes' names and the parameters as text.
  const svg = await page.evaluate(() => window.gyrorotor.export('phase_plane', 'svg'));
  assert.match(svg, /^<svg/);
  const parsed = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    return { error: doc.querySelector('parsererror') !== null, text: doc.documentElement.textContent };
  }, svg);
  assert.equal(parsed.error, false, 'the SVG parses');
  assert.ok(parsed.text.includes('ω2 = 40'), 'the caption names ω2');
  // CSV: the equilibria, one row each, as state() reports them.
  const csv = await page.evaluate(() => window.gyrorotor.export('potential', 'csv'));
  const rows = csv.trim().split('\n');
  assert.equal(rows[0], 'phi_rad,kind,v2,energy');
  assert.equal(rows.length - 1, (await state(page)).equilibria.length);
  // PNG: base64 of a PNG of the view's size on the page, and twice that at scale 2.
  const sizes = await page.evaluate(async () => {
    const size = async (b64) => {
      const blob = await (await fetch(`data:image/png;base64,${b64}`)).blob();
      const image = await createImageBitmap(blob);
      return [image.width, image.height];
    };
    const one = await window.gyrorotor.export('phase_plane', 'png');
    const two = await window.gyrorotor.export('phase_plane', 'png', { scale: 2 });
    return { one: await size(one), two: await size(two) };
  });
  // The view's tile on the page (CSS px = egui points here).
  const tile = (await layout(page)).tiles.phase_plane;
  assert.ok(
    Math.abs(sizes.one[0] - tile.width) <= 1 && Math.abs(sizes.one[1] - tile.height) <= 1,
    `1× ${sizes.one} vs the tile ${tile.width}×${tile.height}`,
  );
  assert.deepEqual(sizes.two, [2 * sizes.one[0], 2 * sizes.one[1]]);
  // Bad arguments: the promise is rejected with the reason.
  const refused = await page.evaluate(() =>
    window.gyrorotor.export('scene', 'svg').then(() => 'resolved', (e) => String(e.message)),
  );
  assert.match(refused, /no vector figure/);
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

/** The share of a page region's pixels brighter than mid-grey. */
async function brightShare(page, rect) {
  const png = await page.screenshot({ clip: rect });
  return page.evaluate(async (b64) => {
    const image = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
    const canvas = new OffscreenCanvas(image.width, image.height);
    const ctx = canvas.getContext('2d');
    ctx.drawImage(image, 0, 0);
    const { data } = ctx.getImageData(0, 0, image.width, image.height);
    let bright = 0;
    for (let i = 0; i < data.length; i += 4) bright += data[i] + data[i + 1] + data[i + 2] > 480 ? 1 : 0;
    return bright / (data.length / 4);
  }, png.toString('base64'));
}

test('?theme=projector draws the app light, the 3D disc still shown; set() turns it dark again', async () => {
  const { context, page, errors } = await newPage();
  await open(page, '?theme=projector', 5);
  assert.equal((await state(page)).theme, 'projector');
  assert.match((await state(page)).link, /theme=projector/);
  const rects = rectangles(await layout(page));
  const plane = rects.phase_plane;
  const scene = rects.scene;
  const light = await brightShare(page, plane);
  assert.ok(light > 0.6, `the phase plane is light: ${light}`);
  const sceneStats = await regionStats(page, scene);
  assert.ok(sceneStats.orange > 200, `the disc is drawn on the light scene: ${JSON.stringify(sceneStats)}`);
  assert.ok((await brightShare(page, scene)) > 0.5, 'the scene is light');
  await page.evaluate(() => window.gyrorotor.set({ theme: 'dark' }));
  await page.waitForFunction(() => window.gyrorotor.state().theme === 'dark');
  await page.waitForTimeout(300);
  const dark = await brightShare(page, plane);
  assert.ok(dark < 0.2, `the phase plane is dark again: ${dark}`);
  assert.deepEqual((await state(page)).warnings, []);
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
  assert.deepEqual(warnings, ['set: params.g = "x" ignored: not a number; allowed range is [0, 1000] m/s²']);
  await page.waitForFunction(() => location.search.includes('omega2=20.5'), null, { timeout: 10_000 });
  const search = await page.evaluate(() => location.search);
  assert.match(search, /preset=double-figure-eight/);
  assert.match(search, /ic=[^&]*0\.5,-1\.25/);
  const s = await state(page);
  assert.equal(s.link, search.slice(1));

  const { context: c2, page: p2, errors: e2 } = await newPage();
  await open(p2, search);
  const restored = await state(p2);
  const starts = (st) => st.trajectories.map(({ phi0, dphi0 }) => ({ phi0, dphi0 }));
  assert.deepEqual(restored.params, s.params);
  assert.deepEqual(starts(restored), starts(s));
  assert.deepEqual(restored.warnings, []);
  assert.deepEqual(errors, []);
  assert.deepEqual(e2, []);
  await c2.close();
  await context.close();
});

test('a link without parameters (?fbclid=…) keeps the saved session and warns', async () => {
  const { context, page, errors } = await newPage();
  await open(page);
  await page.evaluate(() =>
    window.gyrorotor.set({
      preset: 'tilted-eight',
      params: { omega2: 33 },
      trajectories: [{ phi0: 0.5, dphi0: -1.25 }, { phi0: 1e-300, dphi0: 2 }],
    }),
  );
  await page.waitForFunction(() => window.gyrorotor.state().params.omega2 === 33, null, { timeout: 10_000 });
  const before = await state(page);
  await saveSession(page, (s) => s.params.omega2 === 33);

  // What social sites append to every shared link.
  await open(page, '?fbclid=IwAR0xYz');
  const s = await state(page);
  assert.deepEqual(s.params, before.params, 'the saved parameters');
  assert.deepEqual(
    s.trajectories.map(({ phi0, dphi0 }) => [phi0, dphi0]),
    [[0.5, -1.25], [1e-300, 2]],
    'the saved trajectories',
  );
  assert.deepEqual(s.warnings, ['fbclid ignored: unknown key']);
  // The address now says what the state is, and the next save keeps the session.
  await page.waitForFunction((link) => location.search === `?${link}`, s.link, { timeout: 10_000 });
  assert.match(s.link, /preset=tilted-eight&omega2=33&ic=0\.5,-1\.25;1e-300,2/);
  await page.evaluate(() => window.gyrorotor.set({ add: [{ phi0: 0.25, dphi0: 0 }] }));
  await saveSession(page, (st) => st.initial_conditions.length === 3);
  assert.equal((await saved(page)).params.omega2, 33, 'the session survives the next save');

  // A `+` in a number is its sign; a key present overrides the session's value.
  await open(page, '?ic=1e+3,0&rate=2');
  const plus = await state(page);
  assert.deepEqual(plus.trajectories.map((t) => t.phi0), [1000]);
  assert.deepEqual(plus.warnings, []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a crafted link of 10⁵ keys loads quickly and shows a handful of warnings', async () => {
  const { context, page, errors } = await newPage();
  const plainStart = performance.now();
  await open(page);
  const plainMs = performance.now() - plainStart;
  const keys = Array.from({ length: 100_000 }, (_, k) => `k${k}=1`).join('&');
  const craftedStart = performance.now();
  await open(page, `?${keys}`);
  const craftedMs = performance.now() - craftedStart;
  console.log(
    `10⁵-key link (${keys.length} bytes): first frames after ${craftedMs.toFixed(0)} ms ` +
      `(plain page: ${plainMs.toFixed(0)} ms)`,
  );
  const s = await state(page);
  assert.ok(s.warnings.length <= 6, JSON.stringify(s.warnings));
  assert.match(s.warnings[0], /^link of \d+ bytes: only its first 16384 are read/);
  assert.match(s.warnings[s.warnings.length - 1], /^and \d+ more$/);
  assert.ok(JSON.stringify(s.warnings).length < 1000);
  // It keeps drawing at its usual pace (the notice line is short).
  const [f0, t0] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
  await page.waitForTimeout(1500);
  const [f1, t1] = await page.evaluate(() => [window.gyrorotor.state().frame, performance.now()]);
  console.log(`frame rate with the crafted link: ${((1000 * (f1 - f0)) / (t1 - t0)).toFixed(1)} frames/s`);
  assert.ok(f1 > f0 + 3, `frames ${f0} → ${f1}`);

  // `ic` with 10⁵ entries is over the bound: not read, one warning.
  const ics = Array.from({ length: 100_000 }, (_, k) => `${k},0`).join(';');
  await open(page, `?ic=${ics}`);
  assert.equal((await state(page)).warnings.length, 1);

  // A huge value given to set(): the warning quotes a prefix, and state() stays small.
  const stateMs = () =>
    page.evaluate(() => {
      const started = performance.now();
      for (let k = 0; k < 20; k += 1) window.gyrorotor.state();
      return (performance.now() - started) / 20;
    });
  const beforeMs = await stateMs();
  const warnings = await page.evaluate(() => window.gyrorotor.set({ preset: 'x'.repeat(5e7) }));
  assert.equal(warnings.length, 1);
  // A short prefix and the allowed names (the seven presets), not the 50 MB.
  assert.ok(warnings[0].length < 300, `${warnings[0].length} characters`);
  await page.waitForFunction((f) => window.gyrorotor.state().frame > f + 2, (await state(page)).frame);
  const afterMs = await stateMs();
  console.log(`state(): ${beforeMs.toFixed(2)} ms per call before a 50 MB set(), ${afterMs.toFixed(2)} ms after`);
  assert.ok(JSON.stringify(await state(page)).length < 10_000);
  assert.deepEqual(errors, []);
  await context.close();
});

test('state() reports each trajectory now, its energy drift, the live step, and φ advances while running', async () => {
  const { context, page, errors } = await newPage();
  await open(page);
  const s0 = await state(page);
  await page.waitForFunction((t) => window.gyrorotor.state().t > t + 1, s0.t, { timeout: 30_000 });
  const s1 = await state(page);
  assert.ok(s1.trajectories.length >= 1);
  for (const [a, b] of s1.trajectories.map((t, k) => [s0.trajectories[k], t])) {
    for (const key of ['phi0', 'dphi0', 'phi', 'dphi', 'energy_drift']) {
      assert.equal(typeof b[key], 'number', `${key} in ${JSON.stringify(b)}`);
    }
    assert.deepEqual([b.phi0, b.dphi0], [a.phi0, a.dphi0], 'the starts stay');
    assert.notEqual(b.phi, a.phi, `φ advances: ${a.phi} → ${b.phi}`);
    assert.ok(b.energy_drift >= 0 && b.energy_drift < 1e-6, `energy drift ${b.energy_drift}`);
  }
  console.log(`energy drift after ${s1.t.toFixed(2)} s: ${Math.max(...s1.trajectories.map((t) => t.energy_drift)).toExponential(2)} at most`);
  // The live step: 1 ms here, a fraction of it at stiff parameters.
  assert.equal(s1.step_s, 0.001);
  await page.evaluate(() => window.gyrorotor.set({ params: { omega2: 1e4, beta_deg: 90 } }));
  await page.waitForFunction(() => window.gyrorotor.state().params.omega2 === 1e4, null, { timeout: 10_000 });
  const stiff = await state(page);
  console.log(`live step at ω2 = 10⁴ rad/s, β = 90°: ${stiff.step_s} s`);
  assert.ok(stiff.step_s > 0 && stiff.step_s < 0.001, `step_s ${stiff.step_s}`);
  // Paused, φ stands still.
  await page.evaluate(() => window.gyrorotor.set({ running: false }));
  await page.waitForFunction(() => !window.gyrorotor.state().running);
  const p0 = (await state(page)).trajectories.map((t) => t.phi);
  await page.waitForTimeout(300);
  assert.deepEqual((await state(page)).trajectories.map((t) => t.phi), p0);
  assert.deepEqual(errors, []);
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

/**
 * `set(value)`, then waits for the frame that applies it (`set()` asks for one even while
 * paused; the frame number is read before the call, so a frame drawn in between counts).
 * Returns the call's result.
 */
async function setAndWait(page, value) {
  const { warnings, frame } = await page.evaluate((v) => {
    const frame = window.gyrorotor.state().frame;
    return { warnings: window.gyrorotor.set(v), frame };
  }, value);
  await page.waitForFunction((f) => window.gyrorotor.state().frame > f, frame);
  return warnings;
}

test('set() changes nothing it ignores, returns every refusal, takes state() back; a notice ends with its cause', async () => {
  const { context, page, errors } = await newPage();
  await open(page, '?drive=modulated&mod_depth=0.01&mod_omega=10&paused=1');
  const before = await state(page);
  assert.equal(before.trajectories.length, 4, 'the showcase trajectories');
  // An ignored list leaves the trajectories (and the link's ic) as they are.
  for (const bad of [{ trajectories: [{ phi0: '0.5', dphi0: 0 }] }, { trajectories: { phi0: 0.5, dphi0: 0 } }]) {
    const warnings = await setAndWait(page, bad);
    assert.equal(warnings.length, 1, JSON.stringify(warnings));
    assert.match(warnings[0], /left as they are/);
    const now = await state(page);
    assert.deepEqual(now.trajectories.map((t) => [t.phi0, t.dphi0]), before.trajectories.map((t) => [t.phi0, t.dphi0]));
    assert.equal(now.link, before.link);
    assert.equal(now.notice, `${warnings[0]}.`, 'the notice line says it too');
  }
  // set(state()) restores without a warning, the programme included.
  const saved = await state(page);
  assert.deepEqual(await setAndWait(page, { preset: 'tilted-eight' }), []);
  assert.deepEqual(await setAndWait(page, saved), []);
  const back = await state(page);
  assert.deepEqual(back.drive, saved.drive);
  assert.deepEqual(back.params, saved.params);
  assert.equal(back.link, saved.link);
  // Freeing the support turns the programme off and says so; driving it again ends the notice.
  assert.deepEqual(await setAndWait(page, { support: 'free', j2: 0.01 }), []);
  assert.match((await state(page)).notice ?? '', /programme is off/);
  // A programme on the free support is refused in the call's result, with the link's words.
  const refused = await setAndWait(page, { drive: 'ramp', omega2_end: 50, ramp_s: 10 });
  assert.deepEqual(refused, ['set: drive=ramp ignored: a free support has no programme']);
  const preset = await setAndWait(page, { preset: 'spin-up-through-the-pitchfork' });
  assert.deepEqual(preset, ['set: drive=ramp ignored: a free support has no programme']);
  assert.equal((await state(page)).drive.kind, 'constant');
  assert.deepEqual(await setAndWait(page, { support: 'driven' }), []);
  assert.equal((await state(page)).notice, null, 'the notice about the free support ended with it');
  // Two calls before a frame: the second meets the state the first leads to.
  const pair = await page.evaluate(() => [
    window.gyrorotor.set({ support: 'free' }),
    window.gyrorotor.set({ drive: 'modulated', mod_depth: 0.1, mod_omega: 5 }),
  ]);
  assert.deepEqual(pair, [[], ['set: drive=modulated ignored: a free support has no programme']]);
  assert.deepEqual(errors, []);
  await context.close();
});

// Issue 20, items 6 and 7: lectures in the fragment, embedding, the reveal.js slides.

/** Servers started by a test, closed after all. */
const extraServers = [];
after(async () => {
  await Promise.all(extraServers.map((s) => new Promise((resolve) => s.close(resolve))));
});

/**
 * A static server of the files under `root` (only below the `allowed` folders of it, where
 * given), on its own origin. `maxUrlBytes`: request URLs longer than this get 414, as nginx
 * does for request lines over 8 KiB (its large_client_header_buffers default). `cors`: every
 * answer carries Access-Control-Allow-Origin: * (what a page in a sandboxed iframe, whose
 * origin is opaque, needs to load its module script and wasm from its own server).
 */
async function staticServer({ root, allowed = [''], maxUrlBytes = Infinity, cors = false }) {
  const requests = [];
  const s = http.createServer({ maxHeaderSize: 2 ** 21 }, (req, res) => {
    requests.push(req.url);
    if (req.url.length > maxUrlBytes) {
      res.writeHead(414).end('URI Too Long');
      return;
    }
    const url = new URL(req.url, 'http://127.0.0.1');
    let rel = decodeURIComponent(url.pathname).replace(/^\/+/, '');
    if (rel === '' || rel.endsWith('/')) rel += 'index.html';
    const file = path.resolve(root, rel);
    const inside = allowed.some((a) => file.startsWith(path.resolve(root, a) + path.sep));
    if (!inside || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404).end('not found');
      return;
    }
    const headers = { 'Content-Type': types[path.extname(file)] ?? 'application/octet-stream' };
    if (cors) headers['Access-Control-Allow-Origin'] = '*';
    res.writeHead(200, headers);
    fs.createReadStream(file).pipe(res);
  });
  await new Promise((resolve) => s.listen(0, '127.0.0.1', resolve));
  extraServers.push(s);
  return { origin: `http://127.0.0.1:${s.address().port}`, requests };
}

/** A lecture's link value as the app writes it: its JSON, raw-deflated, in base64url. */
function lectureValue(lecture) {
  const json = JSON.stringify({ format: 'gyrorotor-lecture', version: 1, ...lecture });
  return zlib.deflateRawSync(Buffer.from(json), { level: 9 }).toString('base64url');
}

/** A lecture of `n` bookmarks whose states do not compress: 20 trajectories each at full precision. */
function longLecture(n) {
  let seed = 12345;
  const random = () => {
    seed = (seed * 1103515245 + 12345) % 2 ** 31;
    return seed / 2 ** 31;
  };
  const bookmarks = [];
  for (let k = 0; k < n; k += 1) {
    const ics = Array.from({ length: 20 }, () => `${(6 * random() - 3).toPrecision(17)},${(20 * random() - 10).toPrecision(17)}`);
    bookmarks.push({
      name: `state ${k + 1}`,
      caption: `caption of state ${k + 1}`,
      state: `omega2=${(20 + k).toString()}&ic=${ics.join(';')}`,
    });
  }
  return { title: 'Twenty states', bookmarks };
}

test('a lecture of 20 bookmarks opens through a server that refuses request lines over 8 KiB', async () => {
  const server8k = await staticServer({ root: dist, maxUrlBytes: 8192 });
  const value = lectureValue(longLecture(20));
  console.log(`lecture of 20 bookmarks: ${value.length} bytes of link value`);
  assert.ok(value.length > 8192, `long enough to be refused in a query: ${value.length} bytes`);
  // The old form, in the query: the server refuses it.
  const refused = await fetch(`${server8k.origin}/index.html?lecture=${value}`);
  assert.equal(refused.status, 414, 'the query form is refused');

  const { context, page, errors } = await newPage();
  await page.goto(`${server8k.origin}/index.html#lecture=${value}`);
  await page.waitForFunction(() => (window.gyrorotor?.state()?.frame ?? 0) >= 3, null, { timeout: START_TIMEOUT_MS });
  let s = await state(page);
  assert.deepEqual(s.lecture, { title: 'Twenty states', bookmarks: 20, current: 0, active: true });
  assert.deepEqual(s.warnings, []);
  assert.equal(s.params.omega2, 20, 'the first bookmark');
  // The address keeps the lecture in the fragment; the state in the query, short.
  await page.waitForFunction(() => location.hash.endsWith('&bookmark=1') && location.search.length > 1, null, { timeout: 10_000 });
  const address = await page.evaluate(() => ({ search: location.search, hash: location.hash }));
  // (The app writes the lecture's JSON again, deflated by its own encoder: other bytes.)
  assert.match(address.hash, /^#lecture=[\w-]{4096,}&bookmark=1$/);
  assert.ok(address.search.length < 8192, `query of ${address.search.length} bytes`);
  assert.equal(address.search, `?${s.link}`);
  assert.equal(address.hash, `#${s.fragment}`);
  // A clicker's PageDown: the next bookmark, and the address follows.
  await page.focus('#gyrorotor_canvas');
  await page.keyboard.press('PageDown');
  await page.waitForFunction(() => window.gyrorotor.state().lecture.current === 1, null, { timeout: 10_000 });
  await page.waitForFunction(() => location.hash.endsWith('&bookmark=2') && location.search.includes('omega2=21'), null, { timeout: 10_000 });
  // Reloaded through the same server: the same lecture, at the same bookmark.
  await page.reload();
  await page.waitForFunction(() => (window.gyrorotor?.state()?.frame ?? 0) >= 3, null, { timeout: START_TIMEOUT_MS });
  s = await state(page);
  assert.equal(s.lecture.current, 1);
  assert.equal(s.params.omega2, 21);
  assert.deepEqual(s.warnings, []);
  assert.ok(server8k.requests.every((u) => u.length <= 8192 || u.includes('?lecture=')), 'only the refused fetch was long');
  // Old links keep working where the server takes them: ?lecture=paper.
  await open(page, '?lecture=paper');
  s = await state(page);
  assert.equal(s.lecture.title, 'The paper in ten states');
  await page.waitForFunction(() => location.hash === '#lecture=paper&bookmark=1', null, { timeout: 10_000 });
  assert.deepEqual(errors, []);
  await context.close();
});

/** The frame of the page whose address starts with `prefix`, once its app has drawn `frames` frames. */
async function appFrame(page, prefix, frames = 5) {
  let frame;
  const deadline = Date.now() + START_TIMEOUT_MS;
  while (!(frame = page.frames().find((f) => f.url().startsWith(prefix)))) {
    assert.ok(Date.now() < deadline, `no frame at ${prefix}: ${page.frames().map((f) => f.url())}`);
    await page.waitForTimeout(200);
  }
  await frame.waitForFunction((n) => (window.gyrorotor?.state()?.frame ?? 0) >= n, frames, { timeout: START_TIMEOUT_MS });
  return frame;
}

/** Whether a region of the page shows a drawn picture, not one flat colour. */
async function drawn(page, rect, what) {
  const stats = await regionStats(page, rect);
  console.log(`${what}: ${stats.colours} colours, ${stats.orange} disc-coloured of ${stats.pixels} pixels`);
  assert.ok(stats.colours > 40, `${what} is drawn: ${stats.colours} colours`);
  return stats;
}

test('embed=1 in a sandboxed cross-origin iframe: the views alone, no page errors, open in full in a new tab', async () => {
  // The host page on one origin, the app on another; the strictest sandbox (scripts, popups):
  // an opaque origin, where localStorage and history.replaceState throw.
  const app = await staticServer({ root: dist, cors: true });
  const host = http.createServer((req, res) => {
    const src = `${app.origin}/index.html?preset=tilted-eight&layout=h(scene*0.4,phase_plane*0.6)&embed=1`;
    res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8' });
    res.end(`<!DOCTYPE html><body style="margin:0;background:#fff"><iframe id="app" src="${src}" sandbox="allow-scripts allow-popups" style="width:900px;height:500px;border:0"></iframe></body>`);
  });
  await new Promise((resolve) => host.listen(0, '127.0.0.1', resolve));
  extraServers.push(host);
  const { context, page, errors } = await newPage();
  await page.goto(`http://127.0.0.1:${host.address().port}/`);
  const frame = await appFrame(page, app.origin);
  const s = await frame.evaluate(() => window.gyrorotor.state());
  assert.equal(s.embedded, true);
  assert.match(s.link, /preset=tilted-eight/);
  const inner = await frame.evaluate(() => window.gyrorotor.layout());
  assert.equal(inner.layout, 'h(scene*0.4,phase_plane*0.6)');
  assert.equal(inner.sliders && Object.keys(inner.sliders).length, 0, 'no parameters panel');
  // The views fill the frame's width: no parameters panel beside them.
  assert.ok(inner.tiles.scene.x < 10 && inner.tiles.phase_plane.x + inner.tiles.phase_plane.width > 890, JSON.stringify(inner.tiles));
  const box = await page.locator('#app').boundingBox();
  const scene = await drawn(page, { x: box.x + inner.scene.x, y: box.y + inner.scene.y, width: inner.scene.width, height: inner.scene.height }, 'the embedded 3D view');
  assert.ok(scene.orange > 0, 'the disc shows');
  // The frame's address stays as it was opened (with embed=1).
  assert.match(frame.url(), /embed=1/);
  // "open in full" (top right of the frame): the same state in a new tab, not embedded.
  const popup = context.waitForEvent('page', { timeout: 15_000 });
  await page.mouse.click(box.x + box.width - 45, box.y + 20);
  const full = await popup;
  await full.waitForFunction(() => (window.gyrorotor?.state()?.frame ?? 0) >= 3, null, { timeout: START_TIMEOUT_MS });
  const fullState = await full.evaluate(() => window.gyrorotor.state());
  assert.equal(fullState.embedded, false);
  assert.equal(fullState.link, s.link, 'the same state');
  assert.ok(!full.url().includes('embed'), full.url());
  assert.deepEqual(errors, []);
  await context.close();
});

test('the reveal.js slides page (docs/slides) embeds two states and both render', async () => {
  // reveal.js from tests/web/node_modules (pinned, offline), the slides from docs/, the app
  // from its own origin, as a lecturer's hosted copy would be.
  const slides = await staticServer({ root: repoRoot, allowed: ['docs/slides', 'tests/web/node_modules/reveal.js/dist'] });
  const app = await staticServer({ root: dist });
  const { context, page, errors } = await newPage();
  await page.goto(`${slides.origin}/docs/slides/index.html?app=${encodeURIComponent(`${app.origin}/index.html`)}`);
  await page.waitForFunction(() => window.Reveal?.isReady(), null, { timeout: 30_000 });
  const srcs = await page.evaluate(() => [...document.querySelectorAll('iframe.gyrorotor')].map((f) => f.src));
  assert.equal(srcs.length, 2, 'two embedded states');
  for (const [k, src] of srcs.entries()) {
    assert.ok(src.startsWith(`${app.origin}/index.html?`) && src.endsWith('&embed=1'), src);
    await page.evaluate((h) => window.Reveal.slide(h), k + 1);
    await page.waitForTimeout(500);
    // Each iframe is its own app, at its own state (an embedded page keeps its address).
    const frame = await appFrame(page, src);
    const st = await frame.evaluate(() => window.gyrorotor.state());
    assert.equal(st.embedded, true);
    assert.equal(frame.url(), src);
    assert.ok(src.includes(st.link.split('&')[0]), `slide ${k + 1} at its own state: ${st.link}`);
    const box = await page.locator('iframe.gyrorotor').nth(k).boundingBox();
    assert.ok(box && box.width > 300 && box.height > 200, `slide ${k + 1}'s iframe on screen: ${JSON.stringify(box)}`);
    const inner = await frame.evaluate(() => window.gyrorotor.layout());
    const pp = inner.phase_plane;
    // The slide is scaled to the window: the frame's CSS pixels map onto its box.
    const scale = box.width / (await frame.evaluate(() => innerWidth));
    await drawn(page, { x: box.x + pp.x * scale, y: box.y + pp.y * scale, width: pp.width * scale, height: pp.height * scale }, `slide ${k + 1}'s phase plane`);
  }
  assert.ok(slides.requests.some((u) => u.includes('reveal.js/dist/reveal.js')), 'reveal.js served locally');
  assert.deepEqual(errors, []);
  await context.close();
});

test('screen readers: the aria-live region announces a pitchfork crossed while ω2 moves once, the description follows', async () => {
  const { context, page, errors } = await newPage();
  await open(page, '?preset=figure-eight');
  const text = (id) => page.evaluate((i) => document.getElementById(i).textContent, id);
  const live = page.locator('#gyrorotor_live');
  assert.equal(await live.getAttribute('aria-live'), 'polite');
  // Visually hidden, in the DOM outside the canvas.
  const box = await live.boundingBox();
  assert.ok(box === null || (box.width <= 1 && box.height <= 1), JSON.stringify(box));
  // No trajectories (their kinds would be announced as they change too), below the pitchfork.
  assert.deepEqual(await setAndWait(page, { trajectories: [], params: { omega2: 30 } }), []);
  await page.waitForFunction(
    () => document.getElementById('gyrorotor_live').textContent.includes('Portrait: two equilibria'),
    null,
    { timeout: 10_000 },
  );
  const before = await text('gyrorotor_live');
  assert.match(before, /^Portrait: two equilibria \(pendulum\): centre at 0, saddle at π; outside the astroid/);
  // Every text the region takes from now on.
  await page.evaluate(() => {
    const region = document.getElementById('gyrorotor_live');
    window.liveTexts = [];
    new MutationObserver(() => window.liveTexts.push(region.textContent)).observe(region, {
      childList: true,
      characterData: true,
      subtree: true,
    });
  });
  // ω2 dragged from 30 to 38 rad/s, one step a frame: across the pitchfork at 33.66 rad/s.
  for (let omega2 = 30.5; omega2 <= 38; omega2 += 0.5) {
    assert.deepEqual(await setAndWait(page, { params: { omega2 } }), []);
  }
  await page.waitForFunction(
    () => document.getElementById('gyrorotor_description').textContent.includes('ω2 = 38 rad/s'),
    null,
    { timeout: 10_000 },
  );
  const after = await text('gyrorotor_live');
  const centre = (await state(page)).equilibria.find((e) => e.kind === 'center' && e.phi > 0).phi;
  // Announced when crossed (the centres then close to 0, not yet at ω2 = 38's ±arccos λ).
  const announced = after.match(
    /^Portrait: four equilibria \(figure eight\): centres at ±(\d\.\d{3}) rad, saddles at 0 and π; inside the astroid; /,
  );
  assert.ok(announced, after);
  assert.ok(Number(announced[1]) > 0 && Number(announced[1]) < centre, `${announced[1]} vs ${centre}`);
  assert.deepEqual(await page.evaluate(() => window.liveTexts), [after], 'announced once');
  // The description: every part, the parameters with their units, the portrait now.
  const description = await text('gyrorotor_description');
  const parts = [
    'Parameters: e = 0.04 m',
    'ω2 = 38 rad/s',
    'β = 60°',
    `four equilibria (figure eight): centres at ±${centre.toFixed(3)} rad`,
    'No trajectories.',
    'Support: driven at a constant ω2 = 38 rad/s.',
  ];
  for (const part of parts) {
    assert.ok(description.includes(part), `${part} not in ${description}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});
