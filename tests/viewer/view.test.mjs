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
function readCsv(file) {
  const [head, ...rows] = fs.readFileSync(file, 'utf8').trim().split('\n');
  const names = head.split(',');
  const cols = Object.fromEntries(names.map((n) => [n, []]));
  for (const r of rows) r.split(',').forEach((v, i) => cols[names[i]].push(Number(v)));
  return cols;
}

async function canvasPng(page) {
  return PNG.sync.read(await page.locator('#view3d').screenshot());
}

// Pixels that match `pred(r, g, b)`: count and centroid.
function mask(png, pred) {
  let n = 0, sx = 0, sy = 0;
  const set = new Uint8Array(png.width * png.height);
  for (let y = 0; y < png.height; y++) {
    for (let x = 0; x < png.width; x++) {
      const i = (y * png.width + x) * 4;
      if (pred(png.data[i], png.data[i + 1], png.data[i + 2])) { n++; sx += x; sy += y; set[y * png.width + x] = 1; }
    }
  }
  return { n, cx: sx / n, cy: sy / n, set };
}
const isPlatform = (r, g, b) => g > r + 40 && g > b + 25; // the green plate (no leg colour is green)
const isStopMarker = (r, g, b) => r > 200 && b > 200 && g < 90; // magenta ring
const runIndex = (name) => data.runs.findIndex((r) => r.name === name);

async function selectRun(page, name) {
  await page.selectOption('#run', String(runIndex(name)));
  await settled(page);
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

test('the canvas is not blank', async () => {
  const png = await canvasPng(view.page);
  const bg = [png.data[0], png.data[1], png.data[2]];
  const differs = mask(png, (r, g, b) => Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > 30);
  assert.ok(differs.n > 0.1 * png.width * png.height, `only ${differs.n} pixels differ from the background`);
  assert.ok(mask(png, isPlatform).n > 2000, 'the platform is not drawn');
});

test('the platform moves between two slider positions (slam run: it tilts by tens of degrees)', async () => {
  const { page } = view;
  await selectRun(page, 'plant_slam');
  await slide(page, 0);
  const a = mask(await canvasPng(page), isPlatform);
  const run = data.runs[runIndex('plant_slam')];
  await slide(page, run.n - 1);
  const b = mask(await canvasPng(page), isPlatform);
  const moved = Math.hypot(a.cx - b.cx, a.cy - b.cy);
  assert.ok(a.n > 2000 && b.n > 1000, `platform pixels ${a.n}, ${b.n}`);
  assert.ok(moved > 20, `platform centroid moved ${moved.toFixed(1)} px`);
});

test('the platform moves in a closed-loop run (AFLC yaw, 5 degrees)', async () => {
  const { page } = view;
  await selectRun(page, 'AFLC_yaw');
  const run = data.runs[runIndex('AFLC_yaw')];
  // A quarter period of 2 Hz after the fade-in: the yaw is near its peak.
  const k1 = Math.round(1.0 / run.dt), k2 = Math.round(1.125 / run.dt);
  await slide(page, k1);
  const a = mask(await canvasPng(page), isPlatform);
  await slide(page, k2);
  const b = mask(await canvasPng(page), isPlatform);
  let changed = 0;
  for (let i = 0; i < a.set.length; i++) changed += a.set[i] !== b.set[i];
  assert.ok(changed > 200, `only ${changed} platform pixels changed`);
  assert.equal(await page.inputValue('#time'), String(k2));
});

test('the run selector switches runs and the legend follows', async () => {
  const { page } = view;
  for (const name of ['PDFC_heave', 'AFLC_yaw', 'plant_slam']) {
    await selectRun(page, name);
    const run = data.runs[runIndex(name)];
    assert.equal(await page.textContent('#legend-run'), run.label);
    assert.match(await page.textContent('#legend-info'), new RegExp(run.source.replace('.', '\\.')));
    assert.equal(await page.getAttribute('#time', 'max'), String(run.n - 1));
    assert.equal(await page.evaluate(() => window.__view.run), runIndex(name));
  }
  // The plot follows too: the slam run has no reference, so no pose-error plot.
  assert.equal(await page.locator('#plots .uplot').count(), 1);
  await selectRun(page, 'PDFC_heave');
  assert.equal(await page.locator('#plots .uplot').count(), 3);
});

test('a leg in its end stop in the slam run shows its marker; the others do not', async () => {
  const { page } = view;
  const l0 = plantStart('l0'), S = plantStart('stroke');
  const csv = readCsv(path.join(OUT, 'runs', 'plant_slam.csv'));
  const run = data.runs[runIndex('plant_slam')];
  // From the recorded lengths and the plant's own l0 and stroke: when each leg's
  // piston x = l - (l0 - S/2) first leaves [0, S].
  const first = [1, 2, 3, 4, 5, 6].map((i) => {
    const k = csv[`platform.length[${i}]`].findIndex((l) => l - (l0 - S / 2) < 0 || l - (l0 - S / 2) > S);
    return k < 0 ? null : csv.time[k];
  });
  const hit = first.map((t, i) => (t === null ? null : i + 1)).filter((i) => i !== null);
  const free = [1, 2, 3, 4, 5, 6].filter((i) => !hit.includes(i));
  assert.ok(hit.length > 0 && free.length > 0, `legs in a stop: ${hit}, free: ${free}`);
  await selectRun(page, 'plant_slam');
  await slide(page, 0);
  assert.equal(mask(await canvasPng(page), isStopMarker).n, 0, 'a stop marker is drawn at t = 0');
  for (let i = 1; i <= 6; i++) assert.ok(!(await page.locator(`#leg-status-${i} .marker.stop`).isVisible()));
  // The first contact: one displayed sample after it.
  const tHit = Math.min(...first.filter((t) => t !== null));
  const legs = first.map((t, i) => (t === tHit ? i + 1 : null)).filter((i) => i !== null);
  await slide(page, Math.min(run.n - 1, Math.ceil(tHit / run.dt) + 1));
  const marked = mask(await canvasPng(page), isStopMarker);
  assert.ok(marked.n > 30, `stop marker pixels ${marked.n} after the contact of legs ${legs}`);
  for (const i of legs) assert.ok(await page.locator(`#leg-status-${i} .marker.stop`).isVisible(), `leg ${i} has no marker`);
  // At the end every leg that touched is still pressed into its stop, the others are free.
  await slide(page, run.n - 1);
  for (const i of hit) assert.ok(await page.locator(`#leg-status-${i} .marker.stop`).isVisible(), `leg ${i}`);
  for (const i of free) assert.ok(!(await page.locator(`#leg-status-${i} .marker.stop`).isVisible()), `leg ${i}`);
  assert.match(await page.textContent('#legend-info'), new RegExp(`end stop: leg ${hit.join(', ')}`));
});

test('the plot cursor follows the time slider', async () => {
  const { page } = view;
  await selectRun(page, 'PDFC_heave');
  const run = data.runs[runIndex('PDFC_heave')];
  // The columns of the first plot's canvas that hold the cursor's red (#d0021b).
  const cursorX = async () => {
    const png = PNG.sync.read(await page.locator('#plots .uplot').first().locator('canvas').screenshot());
    const m = mask(png, (r, g, b) => r > 180 && g < 40 && b < 60);
    return m.n ? m.cx / png.width : null;
  };
  await slide(page, Math.round(0.25 * (run.n - 1)));
  const a = await cursorX();
  await slide(page, Math.round(0.75 * (run.n - 1)));
  const b = await cursorX();
  assert.ok(a !== null && b !== null, 'no cursor drawn');
  // Half the run apart: about half the plot's width apart (the axis takes some room).
  assert.ok(b - a > 0.3 && b - a < 0.6, `cursor at ${a?.toFixed(2)} then ${b?.toFixed(2)} of the width`);
});

test('play advances the time slider; pause stops it', async () => {
  const { page } = view;
  await selectRun(page, 'PDFC_heave');
  await slide(page, 0);
  await page.selectOption('#speed', '1');
  await page.click('#play');
  await page.waitForFunction(() => window.__view.k > 10, null, { timeout: 5000 });
  await page.click('#play');
  const k = Number(await page.inputValue('#time'));
  await page.waitForTimeout(200);
  assert.ok(k > 10);
  assert.equal(Number(await page.inputValue('#time')), k);
});

test('a screenshot of the page', async () => {
  const { page } = view;
  await selectRun(page, 'plant_slam');
  const run = data.runs[runIndex('plant_slam')];
  await slide(page, Math.round(0.8 / run.dt));
  const file = path.join(OUT, 'view.png');
  await page.screenshot({ path: file });
  assert.ok(fs.statSync(file).size > 10000);
});

test('no console error and no request during all of the above', () => {
  assert.deepEqual(view.log.errors, []);
  assert.deepEqual(view.log.requests, [view.url]);
});
