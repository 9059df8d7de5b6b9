// The 3D view (out/view.html) in Debian's headless chromium: runs recorded with the
// packaged FMUs (tests/viewer/make_fixture.py), then what a person would check by eye,
// checked on the page's pixels and its DOM.
//   node --test tests/viewer/
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { launch, open, pageData, settled, slide } from './browser.mjs';
import { tickLabels } from '../../viewer/data.js';

// The repository: STEWART_ROOT, or the working directory (scripts/test.sh runs from its top).
const ROOT = path.resolve(process.env.STEWART_ROOT || process.cwd());
const OUT = path.join(ROOT, 'target', 'view-test');
const PAGE = path.join(OUT, 'view.html');
let browser, view, data;

// A start value of the plant's checked-in modelDescription.xml: independent of the page.
function plantStart(name) {
  const xml = fs.readFileSync(path.join(ROOT, 'modelDescription', 'StewartPlatform.xml'), 'utf8');
  const m = xml.match(new RegExp(`<ScalarVariable[^>]*name="${name.replace(/[[\]]/g, '\\$&')}"[\\s\\S]*?start="([^"]+)"`));
  return Number(m[1]);
}

// A recorded CSV: {time: [...], column: [...]}.
const csvCache = new Map();
function readCsv(name) {
  if (csvCache.has(name)) return csvCache.get(name);
  const [head, ...rows] = fs.readFileSync(path.join(OUT, 'runs', `${name}.csv`), 'utf8').trim().split('\n');
  const names = head.split(',');
  const cols = Object.fromEntries(names.map((n) => [n, []]));
  for (const r of rows) r.split(',').forEach((v, i) => cols[names[i]].push(Number(v)));
  csvCache.set(name, cols);
  return cols;
}

// The 3D canvas alone: the buttons and the note laid over it are hidden for the shot.
async function canvasPng(page) {
  return PNG.sync.read(await page.locator('#view3d').screenshot({ style: '#camera-views, #stage-note { visibility: hidden; }' }));
}

// Pixels that match `pred(r, g, b)`: count, centroid and bounding box.
function mask(png, pred) {
  let n = 0, sx = 0, sy = 0, x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  const set = new Uint8Array(png.width * png.height);
  for (let y = 0; y < png.height; y++) {
    for (let x = 0; x < png.width; x++) {
      const i = (y * png.width + x) * 4;
      if (pred(png.data[i], png.data[i + 1], png.data[i + 2])) {
        n++; sx += x; sy += y; set[y * png.width + x] = 1;
        x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
      }
    }
  }
  return { n, cx: sx / n, cy: sy / n, set, box: [x0, y0, x1, y1] };
}
const inside = (a, b, margin) => a[0] >= b[0] - margin && a[1] >= b[1] - margin && a[2] <= b[2] + margin && a[3] <= b[3] + margin;
// A run's deck is drawn flat in its controller's colour: pixels within a few levels of it.
const hexRgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
const isColour = (hex, tol = 6) => { const c = hexRgb(hex); return (r, g, b) => Math.abs(r - c[0]) <= tol && Math.abs(g - c[1]) <= tol && Math.abs(b - c[2]) <= tol; };
const isStopMarker = (r, g, b) => r > 200 && b > 200 && g < 90; // magenta ring
const isOutline = (r, g, b) => Math.max(r, g, b) < 12; // the reference's black outline
const run = (name) => data.runs.find((r) => r.name === name);
const deck = (name) => isColour(run(name).color);

// Show the runs `names` (of one test) as a user does: the test, then the runs' boxes.
async function show(page, ...names) {
  const test = run(names[0]).test;
  await page.selectOption('#test', test);
  for (const box of await page.locator('#runs input').all()) {
    if (names.includes(await box.getAttribute('data-name'))) await box.check();
  }
  for (const box of await page.locator('#runs input').all()) {
    if (!names.includes(await box.getAttribute('data-name'))) await box.uncheck();
  }
  await settled(page);
  assert.deepEqual(await page.evaluate(() => window.__view.runs.length), names.length);
}
async function seekTime(page, name, t) {
  await slide(page, Math.round((t - run(name).t0) / run(name).dt));
}
async function magnify(page, k) {
  await page.selectOption('#magnify', String(k));
  await settled(page);
}
// The time after the fade-in where |pose − reference| of DOF j is largest in a CSV.
function worstErrorTime(name, j) {
  const c = readCsv(name);
  let best = 0, tBest = 1;
  c.time.forEach((t, i) => {
    const e = Math.abs(c[`platform.pose[${j + 1}]`][i] - c[`trajectory.pose_ref[${j + 1}]`][i]);
    if (t > 1.0 && e > best) { best = e; tBest = t; }
  });
  return { t: tBest, e: best };
}

before(async () => {
  execFileSync(path.join(ROOT, '.venv', 'bin', 'python'), [path.join(ROOT, 'tests', 'viewer', 'make_fixture.py'), OUT],
    { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'] });
  data = pageData(PAGE);
  browser = await launch();
  view = await open(browser.context, PAGE);
});
after(async () => { await browser?.close(); });

test('the page loads with no console error and no request but its own file', async () => {
  await settled(view.page);
  assert.deepEqual(view.log.errors, []);
  assert.deepEqual(view.log.requests, [view.url]);
});

test('the page is self-contained: no external script, stylesheet or URL to fetch', () => {
  const html = fs.readFileSync(PAGE, 'utf8');
  assert.doesNotMatch(html, /<script[^>]+src=/);
  assert.doesNotMatch(html, /<link[^>]+href=/);
});

test('one spelling per controller, its colour the report\'s', () => {
  for (const r of data.runs) {
    assert.ok(!r.controller.includes('-'), r.controller);
    assert.equal(r.label.split(' · ')[0], r.controller);
  }
  assert.equal(run('AFLC_heave').color, '#1f77b4'); // matplotlib tab:blue, the report's AFLC
  assert.equal(run('PDFC_heave').color, '#d62728'); // tab:red
});

test('the canvas is not blank', async () => {
  await show(view.page, 'PDFC_heave');
  const png = await canvasPng(view.page);
  const bg = [png.data[0], png.data[1], png.data[2]];
  const differs = mask(png, (r, g, b) => Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > 30);
  assert.ok(differs.n > 0.1 * png.width * png.height, `only ${differs.n} pixels differ from the background`);
  assert.ok(mask(png, deck('PDFC_heave')).n > 2000, 'the platform is not drawn');
});

test('the platform moves between two slider positions (slam run: it tilts by tens of degrees)', async () => {
  const { page } = view;
  await show(page, 'plant_slam');
  await slide(page, 0);
  const a = mask(await canvasPng(page), deck('plant_slam'));
  await slide(page, run('plant_slam').n - 1);
  const b = mask(await canvasPng(page), deck('plant_slam'));
  const moved = Math.hypot(a.cx - b.cx, a.cy - b.cy);
  assert.ok(a.n > 2000 && b.n > 1000, `platform pixels ${a.n}, ${b.n}`);
  assert.ok(moved > 20, `platform centroid moved ${moved.toFixed(1)} px`);
});

test('the platform moves in a closed-loop run (AFLC yaw, 5 degrees)', async () => {
  const { page } = view;
  await show(page, 'AFLC_yaw');
  const r = run('AFLC_yaw');
  // A quarter period of 2 Hz after the fade-in: the yaw is near its peak.
  const k1 = Math.round(1.0 / r.dt), k2 = Math.round(1.125 / r.dt);
  await slide(page, k1);
  const a = mask(await canvasPng(page), deck('AFLC_yaw'));
  await slide(page, k2);
  const b = mask(await canvasPng(page), deck('AFLC_yaw'));
  let changed = 0;
  for (let i = 0; i < a.set.length; i++) changed += a.set[i] !== b.set[i];
  assert.ok(changed > 200, `only ${changed} platform pixels changed`);
  assert.equal(await page.inputValue('#time'), String(k2));
});

test('the test selector switches runs; the legend states the run and its reference', async () => {
  const { page } = view;
  for (const name of ['PDFC_heave', 'AFLC_yaw', 'plant_slam']) {
    await show(page, name);
    const r = run(name);
    assert.match(await page.textContent('#legend-run'), new RegExp(r.label));
    assert.match(await page.textContent('#legend-info'), new RegExp(r.source.replace('.', '\\.')));
    assert.equal(await page.getAttribute('#time', 'max'), String(r.n - 1));
    assert.equal(await page.evaluate(() => window.__view.run), data.runs.indexOf(r));
  }
  // The reference as the CSV has it: heave (z) 10 mm at 3 Hz in the protocol.
  await show(page, 'PDFC_heave');
  const z = readCsv('PDFC_heave')['trajectory.pose_ref[3]'];
  const amp = Math.max(...z.map(Math.abs)) * 1e3;
  assert.match(await page.textContent('#legend-ref'), new RegExp(`z ${Number(amp.toPrecision(3))} mm at 3 Hz`));
  assert.ok(await page.locator('#key-ghost').isVisible());
  // The slam run has no reference: no ghost key, magnification off, the true pose plotted.
  await show(page, 'plant_slam');
  assert.match(await page.textContent('#legend-ref'), /no reference/);
  assert.ok(!(await page.locator('#key-ghost').isVisible()));
  assert.ok(await page.locator('#magnify').isDisabled());
  assert.equal(await page.locator('#plot-position .uplot').count(), 1);
});

test('a leg in its end stop in the slam run shows its marker; the others do not', async () => {
  const { page } = view;
  const l0 = plantStart('l0'), S = plantStart('stroke');
  const csv = readCsv('plant_slam');
  const r = run('plant_slam');
  // From the recorded lengths and the plant's own l0 and stroke: when each leg's
  // piston x = l - (l0 - S/2) first leaves [0, S].
  const first = [1, 2, 3, 4, 5, 6].map((i) => {
    const k = csv[`platform.length[${i}]`].findIndex((l) => l - (l0 - S / 2) < 0 || l - (l0 - S / 2) > S);
    return k < 0 ? null : csv.time[k];
  });
  const hit = first.map((t, i) => (t === null ? null : i + 1)).filter((i) => i !== null);
  const free = [1, 2, 3, 4, 5, 6].filter((i) => !hit.includes(i));
  assert.ok(hit.length > 0 && free.length > 0, `legs in a stop: ${hit}, free: ${free}`);
  await show(page, 'plant_slam');
  await slide(page, 0);
  assert.equal(mask(await canvasPng(page), isStopMarker).n, 0, 'a stop marker is drawn at t = 0');
  for (let i = 1; i <= 6; i++) assert.ok(!(await page.locator(`#leg-status-${i} .marker.stop`).isVisible()));
  const tHit = Math.min(...first.filter((t) => t !== null));
  const legs = first.map((t, i) => (t === tHit ? i + 1 : null)).filter((i) => i !== null);
  await slide(page, Math.min(r.n - 1, Math.ceil(tHit / r.dt) + 1));
  const marked = mask(await canvasPng(page), isStopMarker);
  assert.ok(marked.n > 30, `stop marker pixels ${marked.n} after the contact of legs ${legs}`);
  for (const i of legs) assert.ok(await page.locator(`#leg-status-${i} .marker.stop`).isVisible(), `leg ${i} has no marker`);
  await slide(page, r.n - 1);
  for (const i of hit) assert.ok(await page.locator(`#leg-status-${i} .marker.stop`).isVisible(), `leg ${i}`);
  for (const i of free) assert.ok(!(await page.locator(`#leg-status-${i} .marker.stop`).isVisible()), `leg ${i}`);
  assert.match(await page.textContent('#legend-info'), new RegExp(`end stop: leg ${hit.join(', ')}`));
});

test('magnification moves the deck by k times the error; the reference outline stays put', async () => {
  const { page } = view;
  await show(page, 'AFLC_heave');
  await page.click('#camera-views button[data-view="front"]');
  const { t, e } = worstErrorTime('AFLC_heave', 2);
  const c = readCsv('AFLC_heave');
  const i = c.time.findIndex((x) => Math.abs(x - t) < 1e-9);
  const sign = Math.sign(c['platform.pose[3]'][i] - c['trajectory.pose_ref[3]'][i]);
  await seekTime(page, 'AFLC_heave', t);
  await magnify(page, 1);
  const png1 = await canvasPng(page);
  const deck1 = mask(png1, deck('AFLC_heave')), ghost1 = mask(png1, isOutline);
  await magnify(page, 50);
  const png50 = await canvasPng(page);
  const deck50 = mask(png50, deck('AFLC_heave')), ghost50 = mask(png50, isOutline);
  // The outline is the reference at its true pose: the same pixels whatever k.
  assert.ok(ghost1.n > 200 && ghost50.n > 200, `outline pixels ${ghost1.n}, ${ghost50.n}`);
  assert.ok(Math.hypot(ghost1.cx - ghost50.cx, ghost1.cy - ghost50.cy) < 2,
    `the outline moved from (${ghost1.cx.toFixed(1)}, ${ghost1.cy.toFixed(1)}) to (${ghost50.cx.toFixed(1)}, ${ghost50.cy.toFixed(1)})`);
  // At 1× the deck sits on its reference (an error of e m is a pixel or two); at 50× it
  // is 50·e away, up the screen for a positive heave error (front view: z is up).
  const dy = deck1.cy - deck50.cy;
  assert.ok(inside(deck1.box, ghost1.box, 4), `deck at 1× in ${deck1.box}, outline in ${ghost1.box}`);
  assert.ok(!inside(deck50.box, ghost50.box, 4), `deck at 50× in ${deck50.box}, still inside the outline's ${ghost50.box}`);
  assert.ok(sign * dy > 10, `a heave error of ${(e * 1e3).toFixed(2)} mm moved the deck ${dy.toFixed(1)} px at 50×`);
  assert.ok(Math.abs(deck50.cx - deck1.cx) < 0.3 * Math.abs(dy), `the deck moved sideways ${(deck50.cx - deck1.cx).toFixed(1)} px, up ${dy.toFixed(1)} px`);
  // The drawn deck is the reference plus 50× the error: its offset over the true error is
  // the pixel scale (m per px) at the deck, the same at 2× the magnification within a pixel.
  await magnify(page, 100);
  const deck100 = mask(await canvasPng(page), deck('AFLC_heave'));
  const dy100 = deck1.cy - deck100.cy;
  assert.ok(Math.abs(dy100 - 2 * dy) < 0.2 * Math.abs(dy) + 3, `50×: ${dy.toFixed(1)} px, 100×: ${dy100.toFixed(1)} px`);
  await magnify(page, 1);
  await page.click('#camera-views button[data-view="iso"]');
});

test('the reference outline is visible at 1× and absent from a run without a reference', async () => {
  const { page } = view;
  await show(page, 'AFLC_heave');
  await magnify(page, 1);
  await seekTime(page, 'AFLC_heave', 1.75);
  const withRef = mask(await canvasPng(page), isOutline);
  assert.ok(withRef.n > 300, `only ${withRef.n} outline pixels at 1×`);
  await show(page, 'plant_slam');
  const without = mask(await canvasPng(page), isOutline);
  assert.ok(without.n < 0.05 * withRef.n, `${without.n} outline-coloured pixels in the slam run, ${withRef.n} with the reference`);
});

test('two runs of one test overlaid: two decks in their colours, both runs in the plots', async () => {
  const { page } = view;
  await show(page, 'AFLC_heave', 'PDFC_heave');
  await magnify(page, 50);
  await seekTime(page, 'PDFC_heave', worstErrorTime('PDFC_heave', 2).t);
  const png = await canvasPng(page);
  const a = mask(png, deck('AFLC_heave')), p = mask(png, deck('PDFC_heave'));
  assert.ok(a.n > 1000 && p.n > 1000, `deck pixels: AFLC ${a.n}, PDFC ${p.n}`);
  const labels = await page.locator('#plot-pose .u-legend .u-label').allTextContents();
  assert.ok(labels.includes('AFLC pose') && labels.includes('PDFC pose'), labels.join(', '));
  await show(page, 'AFLC_heave');
  const alone = mask(await canvasPng(page), deck('PDFC_heave'));
  assert.ok(alone.n < 50, `${alone.n} PDFC-coloured pixels with PDFC not shown`);
  await magnify(page, 1);
});

test('hovering a plot shows the CSV\'s value at that time in every plot; a click seeks there', async () => {
  const { page } = view;
  await show(page, 'AFLC_heave', 'PDFC_heave');
  const over = page.locator('#plot-pose .u-over');
  const box = await over.boundingBox();
  await page.mouse.move(box.x + 0.62 * box.width, box.y + 0.5 * box.height);
  await settled(page);
  const legend = async (id) => {
    const rows = await page.locator(`#plot-${id} .u-legend .u-series`).all();
    const out = {};
    for (const r of rows) out[await r.locator('.u-label').textContent()] = await r.locator('.u-value').textContent();
    return out;
  };
  const pose = await legend('pose');
  const t = Number(pose['t [s]']);
  assert.ok(t > 0.5 && t < 2, `hovered time ${pose['t [s]']}`);
  const c = readCsv('PDFC_heave');
  const i = c.time.findIndex((x) => Math.abs(x - t) < 5e-4);
  assert.ok(i >= 0, `no row at t = ${t}`);
  const ch = (signal) => run('PDFC_heave').channels[signal][2]; // its int16 step: the quantization
  const close = (shown, value, q) => Math.abs(Number(shown) - value) <= q + 5e-4 * Math.abs(value) + 1e-9;
  const z = 1e3 * c['platform.pose[3]'][i], zr = 1e3 * c['trajectory.pose_ref[3]'][i];
  assert.ok(close(pose['PDFC pose'], z, 1e3 * ch('pose').scale), `shown ${pose['PDFC pose']} mm, CSV ${z} mm`);
  assert.ok(close(pose.reference, zr, 1e3 * ch('pose_ref').scale), `shown ${pose.reference} mm, CSV ${zr} mm`);
  // One cursor for all plots: the error plot and the leg's plots show the same time.
  const err = await legend('position-error');
  assert.equal(err['t [s]'], pose['t [s]']);
  assert.ok(close(err['PDFC z'], z - zr, 1e3 * (ch('pose').scale + ch('pose_ref').scale)), `${err['PDFC z']} vs ${z - zr}`);
  const pA = 1e-5 * c['platform.pA[1]'][i];
  assert.ok(close((await legend('pressure'))['PDFC pA'], pA, 1e-5 * run('PDFC_heave').channels.pA[0].scale));
  // A click takes the 3D view (and the slider) to that time.
  await page.mouse.click(box.x + 0.62 * box.width, box.y + 0.5 * box.height);
  await settled(page);
  assert.ok(Math.abs((await page.evaluate(() => window.__view.t)) - t) < 1e-6);
  assert.match(await page.textContent('#clock'), new RegExp(`t = ${t.toFixed(3)} s`));
});

test('clicking a leg\'s row plots that leg', async () => {
  const { page } = view;
  await show(page, 'PDFC_heave');
  await page.click('#leg-status-4');
  await settled(page);
  assert.equal(await page.evaluate(() => window.__view.leg), 3);
  assert.match(await page.textContent('#plot-pressure .u-title'), /leg 4/);
  assert.match(await page.textContent('#plot-valve .u-title'), /leg 4/);
  assert.ok(await page.locator('#leg-status-4.selected').count() === 1);
  await page.click('#leg-status-1');
});

test('tick labels of small errors are distinct numbers, not "0, 0, −0"', () => {
  const labels = tickLabels([-0.0004, -0.0002, 0, 0.0002, 0.0004], 0.0002);
  assert.equal(new Set(labels).size, labels.length, labels.join(', '));
  assert.equal(labels[2], '0');
  assert.deepEqual(tickLabels([0, 0.25, 0.5], 0.25), ['0', '0.25', '0.50']);
});

test('the plot cursor follows the time slider', async () => {
  const { page } = view;
  await show(page, 'PDFC_heave');
  const r = run('PDFC_heave');
  const cursorX = async () => {
    const png = PNG.sync.read(await page.locator('#plots .uplot').first().locator('canvas').screenshot());
    const m = mask(png, (R, g, b) => R > 180 && g < 12 && b > 12 && b < 45); // #d0021b, not PDFC's #d62728
    return m.n ? m.cx / png.width : null;
  };
  await page.mouse.move(0, 0);
  await slide(page, Math.round(0.25 * (r.n - 1)));
  const a = await cursorX();
  await slide(page, Math.round(0.75 * (r.n - 1)));
  const b = await cursorX();
  assert.ok(a !== null && b !== null, 'no cursor drawn');
  assert.ok(b - a > 0.3 && b - a < 0.6, `cursor at ${a?.toFixed(2)} then ${b?.toFixed(2)} of the width`);
});

test('play advances the time slider; pause stops it; Space and the arrows do the same', async () => {
  const { page } = view;
  await show(page, 'PDFC_heave');
  await slide(page, 0);
  // Slow enough that the run (2 s) does not end before a click lands on a loaded machine.
  await page.selectOption('#speed', '0.25');
  await page.click('#play');
  await page.waitForFunction(() => window.__view.k > 10, null, { timeout: 5000 });
  await page.click('#play');
  const k = Number(await page.inputValue('#time'));
  await page.waitForTimeout(200);
  assert.ok(k > 10);
  assert.equal(Number(await page.inputValue('#time')), k);
  await page.locator('#legend').click(); // focus off the button
  await page.keyboard.press('Space');
  await page.waitForFunction((k0) => window.__view.k > k0 + 5, k, { timeout: 5000 });
  await page.keyboard.press('Space');
  assert.equal(await page.evaluate(() => window.__view.playing), false);
  const k2 = await page.evaluate(() => window.__view.k);
  await page.keyboard.press('ArrowLeft');
  await settled(page);
  assert.equal(await page.evaluate(() => window.__view.k), k2 - 1);
  await page.keyboard.press('Shift+ArrowRight');
  await settled(page);
  assert.equal(await page.evaluate(() => window.__view.k), k2 + 9);
});

test('the URL hash holds runs, time, leg, magnification and camera: a link reopens the same view', async () => {
  const { page } = view;
  await show(page, 'PDFC_heave', 'AFLC_heave');
  await seekTime(page, 'PDFC_heave', 1.5);
  await page.click('#leg-status-3');
  await magnify(page, 20);
  await page.selectOption('#colour-scale', '50');
  await page.click('#camera-views button[data-view="top"]');
  await settled(page);
  const hash = await page.evaluate(() => location.hash);
  const pick = () => {
    const s = window.__view;
    return { runs: s.runs.slice(), t: s.t, leg: s.leg, magnify: s.magnify, colour: s.colour, view: s.view,
      cam: [window.__view.camera.x, window.__view.camera.y, window.__view.camera.z].map((v) => v.toFixed(3)) };
  };
  const here = await page.evaluate(pick);
  assert.deepEqual([here.leg, here.magnify, here.colour, here.view], [2, 20, '50', 'top']);
  const again = await browser.context.newPage();
  try {
    await again.goto(`file://${PAGE}${hash}`);
    await again.waitForFunction(() => window.__view && window.__view.ready && window.__view.renders > 0);
    await settled(again);
    const there = await again.evaluate(pick);
    assert.deepEqual(there, here);
    assert.equal(await again.inputValue('#magnify'), '20');
    assert.equal(await again.inputValue('#time'), await page.inputValue('#time'));
    assert.equal(await again.locator('#runs input:checked').count(), 2);
    assert.equal(await again.evaluate(() => location.hash), hash);
  } finally {
    await again.close();
  }
  await page.click('#camera-views button[data-view="iso"]');
  await page.click('#leg-status-1');
  await magnify(page, 1);
  await page.selectOption('#colour-scale', 'ps');
});

test('at 390 × 844 every control is on screen (scrolled to), nothing wider than the phone', async () => {
  const page = await browser.context.newPage();
  try {
    await page.setViewportSize({ width: 390, height: 844 });
    await page.goto(`file://${PAGE}#runs=AFLC_heave,PDFC_heave`);
    await page.waitForFunction(() => window.__view && window.__view.ready && window.__view.renders > 0);
    await settled(page);
    assert.ok(await page.evaluate(() => document.documentElement.scrollWidth) <= 390, 'the page scrolls sideways');
    // Stacked: the 3D view takes the phone's width, the plots theirs below it.
    const stage = await page.locator('#view3d').boundingBox(), plot = await page.locator('#plot-pose .uplot').boundingBox();
    assert.ok(stage.width >= 380 && stage.height >= 250, `3D view ${stage.width} × ${stage.height} px`);
    assert.ok(plot.width >= 340 && plot.y > stage.y + stage.height, `plot ${JSON.stringify(plot)}`);
    const controls = await page.locator('button, select, input, #legs tbody tr, .uplot').all();
    assert.ok(controls.length > 15, `${controls.length} controls`);
    for (const c of controls) {
      await c.scrollIntoViewIfNeeded();
      const b = await c.boundingBox();
      const what = await c.evaluate((el) => el.id || el.textContent.trim().slice(0, 20) || el.tagName);
      assert.ok(b && b.x >= 0 && b.y >= 0 && b.x + b.width <= 390 + 0.5 && b.y + b.height <= 844 + 0.5,
        `${what}: ${JSON.stringify(b)}`);
    }
    // Each control has a visible label (its own text or a label around it).
    for (const id of ['speed', 'time', 'test', 'magnify', 'colour-scale', 'dof', 'leg']) {
      const text = await page.locator(`label:has(#${id})`).textContent();
      assert.ok(text.trim().length > 2, id);
    }
  } finally {
    await page.close();
  }
});

test('wide windows get wider plots', async () => {
  const page = await browser.context.newPage();
  try {
    const width = async (w, h) => {
      await page.setViewportSize({ width: w, height: h });
      await page.goto(`file://${PAGE}`);
      await page.waitForFunction(() => window.__view && window.__view.ready && window.__view.renders > 0);
      return (await page.locator('#plot-pose .uplot').boundingBox()).width;
    };
    const w1280 = await width(1280, 800), w1920 = await width(1920, 1080);
    assert.ok(w1920 > 1.3 * w1280, `plots ${w1280} px wide at 1280, ${w1920} px at 1920`);
  } finally {
    await page.close();
  }
});

test('a screenshot of the page', async () => {
  const { page } = view;
  await show(page, 'plant_slam');
  await slide(page, Math.round(0.8 / run('plant_slam').dt));
  const file = path.join(OUT, 'view.png');
  await page.screenshot({ path: file });
  assert.ok(fs.statSync(file).size > 10000);
});

test('no console error and no request during all of the above', () => {
  assert.deepEqual(view.log.errors, []);
  assert.deepEqual(view.log.requests, [view.url]);
});
