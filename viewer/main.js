// The 3D view of recorded runs (out/view.html). The page carries its data in
// <script id="view-data"> (written by python/stewart_cosim/view.py: joints, parameters,
// decimated int16 channels, per-leg flag bytes); this script only decodes and draws.
// Frames as MODEL.md: L with z up, pose (x, y, z, roll, pitch, yaw), R = Rz·Ry·Rx.
//
// One test at a time, up to three of its runs (one per controller) overlaid: each run's
// deck in its controller's colour, drawn at reference + k·(pose − reference) so that the
// error, not the motion, is magnified; the reference itself as a black outline on top.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './view.css';
import { decodeRun, loadPressure, divergingColor, formatValue, tickLabels } from './data.js';

const DATA = JSON.parse(document.getElementById('view-data').textContent);
const G = DATA.geometry;
const RUNS = DATA.runs.map(decodeRun);
const N_RATIO = G.A2 / G.A1;
const L_MIN = G.l0 - G.stroke / 2; // joint-to-joint length with the piston at x = 0
const BAR = 1e5;
const DOFS = ['x', 'y', 'z', 'roll', 'pitch', 'yaw'];
const MAX_RUNS = 3;
const MAGNIFY = [1, 2, 5, 10, 20, 50, 100, 200];
const SPEEDS = [0.05, 0.1, 0.25, 0.5, 1, 2];
const COLOUR_SCALES = [['ps', `±p_s (${(G.p_s / BAR).toFixed(0)} bar), all runs`], ['100', '±100 bar'], ['50', '±50 bar'],
  ['20', '±20 bar'], ['10', '±10 bar'], ['run', 'per run (its largest |p_L|)']];
const TESTS = [...new Set(RUNS.map((r) => r.test))];
const runsOf = (test) => RUNS.filter((r) => r.test === test);
const fixed = (v, d) => { const s = v.toFixed(d); return Number(s) === 0 ? (0).toFixed(d) : s; }; // no "−0.00"
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));

// ------------------------------------------------------------------------ layout
document.body.innerHTML = `
<div id="app">
  <div id="stage">
    <div id="camera-views" role="group" aria-label="camera">
      <button type="button" data-view="reset" title="camera back to where the page opened">reset view</button>
      <button type="button" data-view="front">front</button><button type="button" data-view="side">side</button>
      <button type="button" data-view="top">top</button><button type="button" data-view="iso">iso</button>
    </div>
    <div id="stage-note"></div>
  </div>
  <div id="controls">
    <button id="play" type="button" title="play / pause (Space)">play</button>
    <label class="ctl">speed <select id="speed"></select></label>
    <label class="ctl time">time <input id="time" type="range" min="0" max="0" step="1" value="0"
      title="time (← → step one sample, Shift ×10)"></label>
    <span id="clock"></span>
  </div>
  <aside id="side">
    <fieldset id="compare"><legend>compare</legend>
      <label class="ctl">test <select id="test"></select></label>
      <div id="runs" role="group" aria-label="runs of the test (up to three)"></div>
    </fieldset>
    <div id="display">
      <label class="ctl">error shown × <select id="magnify"></select></label>
      <label class="ctl">leg colour <select id="colour-scale"></select></label>
      <label class="ctl">plot DOF <select id="dof"></select></label>
      <label class="ctl">plot leg <select id="leg"></select></label>
    </div>
    <div id="legend">
      <div id="legend-run"></div>
      <div id="legend-ref"></div>
      <div id="legend-info"></div>
      <div class="scale"><span id="scale-lo"></span><div class="bar"></div><span id="scale-hi"></span></div>
      <div class="scale-title">leg colour: load pressure p<sub>L</sub> = p<sub>A</sub> − (A2/A1)·p<sub>B</sub> (<span id="legend-colour-run"></span>)</div>
      <div class="keys"><span class="key stop"></span> piston in an end stop
        <span class="key sat"></span> valve saturated <span id="key-ghost"><span class="key ghost"></span> reference pose (true size)</span></div>
    </div>
    <table id="legs"><caption>legs of <span id="legs-run"></span> (click a row to plot that leg)</caption>
      <thead><tr><th>leg</th><th>p<sub>L</sub> [bar]</th><th>u/u<sub>max</sub></th><th>spool</th><th>piston [mm]</th><th></th></tr></thead>
      <tbody></tbody></table>
    <div id="plots"></div>
  </aside>
</div>`;
const $ = (id) => document.getElementById(id);

for (const t of TESTS) $('test').add(new Option(t, t));
for (const s of SPEEDS) $('speed').add(new Option(`${s}×`, String(s), s === 0.25, s === 0.25));
for (const m of MAGNIFY) $('magnify').add(new Option(m === 1 ? '1× (true)' : `${m}×`, String(m)));
for (const [v, l] of COLOUR_SCALES) $('colour-scale').add(new Option(l, v));
for (const [j, d] of DOFS.entries()) $('dof').add(new Option(d, String(j)));
for (let i = 1; i <= 6; i++) $('leg').add(new Option(`leg ${i}`, String(i - 1)));
const tbody = $('legs').querySelector('tbody');
for (let i = 0; i < 6; i++) {
  const tr = document.createElement('tr');
  tr.id = `leg-status-${i + 1}`;
  tr.tabIndex = 0;
  tr.innerHTML = `<td>${i + 1}</td><td class="pl"></td><td class="u"></td><td class="spool"></td><td class="x"></td>
    <td><span class="marker stop" title="end stop"></span><span class="marker sat" title="valve saturated"></span></td>`;
  tr.addEventListener('click', () => selectLeg(i));
  tr.addEventListener('keydown', (e) => { if (e.key === 'Enter') selectLeg(i); });
  tbody.appendChild(tr);
}

// ------------------------------------------------------------------------ scene
const stage = $('stage');
const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.domElement.id = 'view3d';
stage.prepend(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f5f7);
const camera = new THREE.PerspectiveCamera(35, 1, 0.05, 50);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, renderer.domElement);
const TARGET = new THREE.Vector3(0, 0, -0.95);
controls.target.copy(TARGET);
controls.addEventListener('change', () => requestRender());
controls.addEventListener('start', () => { if (state.view !== 'custom') { state.view = 'custom'; writeHash(); } });
scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a8a, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(2, -3, 5);
scene.add(sun);

const Rmax = Math.max(G.R_u, G.R_d);
const floor = new THREE.GridHelper(4 * Rmax, 16, 0xb8bcc4, 0xd8dbe0);
floor.rotation.x = Math.PI / 2;
floor.position.z = -G.H - 0.06;
scene.add(floor);

const A = G.a.map((p) => new THREE.Vector3(...p)); // upper joints in U
const B = G.b.map((p) => new THREE.Vector3(...p)); // lower joints in L

// A plate through joints: the polygon of the joints pushed outwards by `margin`,
// extruded `thickness` upwards from z = 0 (the hexagon shows yaw, a disc would not).
const plateGeometry = (joints, margin, thickness) => {
  const pts = joints.map((p) => [Math.atan2(p.y, p.x), Math.hypot(p.x, p.y)]).sort((u, v) => u[0] - v[0]);
  const shape = new THREE.Shape(pts.map(([a, r]) => new THREE.Vector2((r + margin) * Math.cos(a), (r + margin) * Math.sin(a))));
  return new THREE.ExtrudeGeometry(shape, { depth: thickness, bevelEnabled: false });
};
const BASE_THICKNESS = 0.05;
const base = new THREE.Mesh(plateGeometry(B, 0.18, BASE_THICKNESS),
  new THREE.MeshStandardMaterial({ color: 0x5b6270, roughness: 0.6, metalness: 0.1 }));
base.position.z = -G.H - BASE_THICKNESS;
scene.add(base);

// The deck in its own frame U (origin at its COM): one per run shown, flat in its
// controller's colour (the report's), with darker edges. Later runs are pushed back a
// little in depth so that coinciding decks do not flicker.
const PLATFORM_THICKNESS = 0.05;
const deckGeom = plateGeometry(A, 0.12, PLATFORM_THICKNESS);
const deckEdges = new THREE.EdgesGeometry(deckGeom);
const jointGeom = new THREE.SphereGeometry(0.035, 16, 12);
const jointMat = new THREE.MeshStandardMaterial({ color: 0x3b3f47 });
const slots = [];
for (let s = 0; s < MAX_RUNS; s++) {
  const group = new THREE.Group();
  const deck = new THREE.Mesh(deckGeom, new THREE.MeshBasicMaterial({ polygonOffset: true, polygonOffsetFactor: 2 * s, polygonOffsetUnits: 2 * s }));
  deck.position.z = G.z_a;
  const edges = new THREE.LineSegments(deckEdges, new THREE.LineBasicMaterial());
  edges.position.z = G.z_a;
  group.add(deck, edges);
  if (s === 0) for (const a of A) { const m = new THREE.Mesh(jointGeom, jointMat); m.position.copy(a); group.add(m); }
  scene.add(group);
  // The other runs' legs: thin lines in their colour, joint to joint.
  const lines = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial());
  lines.geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(36), 3));
  lines.frustumCulled = false;
  scene.add(lines);
  slots.push({ group, deck, edges, lines });
}

// The reference pose: the deck's edges as a black outline of constant pixel width,
// drawn over everything (a few mm of error must not hide it inside the deck).
const ghostGeom = new LineSegmentsGeometry().setPositions(
  deckEdges.attributes.position.array.map((v, i) => (i % 3 === 2 ? v + G.z_a : v)));
const ghostMat = new LineMaterial({ color: 0x000000, linewidth: 2.5, depthTest: false, depthWrite: false, transparent: true });
const ghost = new LineSegments2(ghostGeom, ghostMat);
ghost.renderOrder = 10;
scene.add(ghost);

// Leg numbers beside the base joints: white with a dark outline, legible on the base and the floor.
const label = (text) => {
  const c = document.createElement('canvas');
  c.width = c.height = 64;
  const ctx = c.getContext('2d');
  ctx.font = 'bold 42px sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.lineWidth = 8;
  ctx.strokeStyle = '#1d2330';
  ctx.strokeText(text, 32, 34);
  ctx.fillStyle = '#ffffff';
  ctx.fillText(text, 32, 34);
  const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c), depthTest: false }));
  s.scale.set(0.14, 0.14, 1);
  return s;
};
B.forEach((b, i) => {
  const s = label(String(i + 1));
  s.position.set(b.x * 1.2, b.y * 1.2, b.z + 0.06);
  scene.add(s);
});
for (const b of B) { const m = new THREE.Mesh(jointGeom, jointMat); m.position.copy(b); scene.add(m); }

// The first run's legs: the barrel (cylinder) from the base joint, the rod from the
// platform joint. The piston sits CAP beyond the barrel's bottom at x = 0, so the rod
// is L_MIN − CAP long.
const CAP = 0.08;
const BARREL = CAP + G.stroke + 0.06;
const ROD = L_MIN - CAP;
const Y = new THREE.Vector3(0, 1, 0); // three's cylinder axis
const Z = new THREE.Vector3(0, 0, 1); // three's torus axis
const legs = [];
const barrelGeom = new THREE.CylinderGeometry(0.045, 0.045, BARREL, 24);
const rodGeom = new THREE.CylinderGeometry(0.02, 0.02, ROD, 16);
const rodMat = new THREE.MeshStandardMaterial({ color: 0xc8ccd2, metalness: 0.6, roughness: 0.3 });
const stopGeom = new THREE.TorusGeometry(0.085, 0.022, 12, 32);
const stopMat = new THREE.MeshBasicMaterial({ color: 0xff00ff });
const satGeom = new THREE.OctahedronGeometry(0.07);
const satMat = new THREE.MeshBasicMaterial({ color: 0xffc400 });
for (let i = 0; i < 6; i++) {
  const barrel = new THREE.Mesh(barrelGeom, new THREE.MeshStandardMaterial({ roughness: 0.5 }));
  const rod = new THREE.Mesh(rodGeom, rodMat);
  const stop = new THREE.Mesh(stopGeom, stopMat);
  const sat = new THREE.Mesh(satGeom, satMat);
  scene.add(barrel, rod, stop, sat);
  legs.push({ barrel, rod, stop, sat });
}

// ------------------------------------------------------------------------ state
// runs: indices into RUNS of the runs shown (the first one's legs, table and bands);
// t: the time shown, s; magnify: k of reference + k·(pose − reference).
const state = {
  runs: [0], run: 0, t: RUNS[0].t0, k: 0, leg: 0, dof: 0, magnify: 1, colour: 'ps', view: 'iso',
  playing: false, renders: 0,
};
state.camera = camera.position;
state.nRuns = RUNS.length;
window.__view = state; // read by the headless-browser tests
const tmp = { q: new THREE.Quaternion(), n: new THREE.Vector3(), a: new THREE.Vector3(), top: new THREE.Vector3() };
const shown = () => state.runs.map((i) => RUNS[i]);
const primary = () => RUNS[state.runs[0]];
const effectiveMagnify = () => (primary().hasRef ? state.magnify : 1);

// The drawn pose: the reference plus k times the error (translations and angles alike);
// a run without a reference is drawn at its true pose.
function poseTo(obj, run, k, m) {
  const p = run.ch.pose, r = run.ch.pose_ref;
  const v = [0, 1, 2, 3, 4, 5].map((j) => (r ? r[j][k] + m * (p[j][k] - r[j][k]) : p[j][k]));
  obj.position.set(v[0], v[1], v[2]);
  obj.rotation.set(v[3], v[4], v[5], 'ZYX'); // R = Rz(yaw)·Ry(pitch)·Rx(roll)
  obj.updateMatrixWorld(true);
}

function colourScale(run) {
  if (state.colour === 'ps') return G.p_s;
  if (state.colour === 'run') return run.pScale;
  return Number(state.colour) * BAR;
}

function showFrame() {
  const runs = shown(), P = runs[0], m = effectiveMagnify();
  state.k = P.sampleAt(state.t);
  slots.forEach((slot, s) => {
    const run = runs[s];
    slot.group.visible = slot.lines.visible = !!run;
    if (!run) return;
    const k = run.sampleAt(state.t);
    if (slot.color !== run.color) {
      slot.color = run.color;
      slot.deck.material.color.set(run.color);
      slot.edges.material.color.set(run.color).multiplyScalar(0.55);
      slot.lines.material.color.set(run.color);
    }
    poseTo(slot.group, run, k, m);
    slot.lines.visible = s > 0;
    if (s > 0) {
      const pos = slot.lines.geometry.attributes.position;
      for (let i = 0; i < 6; i++) {
        const top = tmp.top.copy(A[i]).applyMatrix4(slot.group.matrixWorld);
        pos.setXYZ(2 * i, B[i].x, B[i].y, B[i].z);
        pos.setXYZ(2 * i + 1, top.x, top.y, top.z);
      }
      pos.needsUpdate = true;
    }
  });
  ghost.visible = P.hasRef;
  if (ghost.visible) poseTo(ghost, P, state.k, 0);
  const k = state.k, scale = colourScale(P), rows = tbody.children, group = slots[0].group;
  for (let i = 0; i < 6; i++) {
    const leg = legs[i];
    const top = tmp.top.copy(A[i]).applyMatrix4(group.matrixWorld);
    const n = tmp.n.copy(top).sub(B[i]).normalize();
    const q = tmp.q.setFromUnitVectors(Y, n);
    leg.barrel.quaternion.copy(q);
    leg.barrel.position.copy(B[i]).addScaledVector(n, BARREL / 2);
    leg.rod.quaternion.copy(q);
    leg.rod.position.copy(top).addScaledVector(n, -ROD / 2);
    const pl = loadPressure(P, i, k, N_RATIO);
    leg.barrel.material.color.setRGB(...divergingColor(pl / scale));
    const low = P.flag('stop_low', i, k), high = P.flag('stop_high', i, k), sat = P.flag('saturated', i, k);
    leg.stop.visible = low || high;
    // The ring sits where the piston touches: the gland (top of the barrel) or the cap.
    leg.stop.quaternion.setFromUnitVectors(Z, n);
    leg.stop.position.copy(B[i]).addScaledVector(n, high ? BARREL : 0.02);
    // The valve's marker: beside the barrel's lower part, outwards from the centre.
    leg.sat.visible = sat;
    leg.sat.position.copy(B[i]).addScaledVector(n, 0.3).addScaledVector(tmp.a.set(B[i].x, B[i].y, 0).normalize(), 0.12);
    const row = rows[i];
    row.querySelector('.pl').textContent = fixed(pl / BAR, 1);
    row.querySelector('.u').textContent = P.ch.u ? fixed(P.ch.u[i][k] / G.u_max, 2) : '–';
    row.querySelector('.spool').textContent = P.ch.spool ? fixed(P.ch.spool[i][k], 2) : '–';
    row.querySelector('.x').textContent = ((P.ch.length[i][k] - L_MIN) * 1e3).toFixed(1);
    row.classList.toggle('stop', low || high);
    row.classList.toggle('sat', sat);
    row.classList.toggle('selected', i === state.leg);
  }
  $('time').value = String(k);
  $('clock').textContent = `t = ${(P.t0 + k * P.dt).toFixed(3)} s / ${P.duration.toFixed(2)} s`;
  for (const p of plots) p.redraw(false, false);
  requestRender();
}

let renderPending = false;
function requestRender() {
  if (renderPending) return;
  renderPending = true;
  requestAnimationFrame(() => {
    renderPending = false;
    renderer.render(scene, camera);
    if (!state.renders) state.firstFrameMs = performance.now(); // since navigation start
    state.renders++;
  });
}

// ------------------------------------------------------------------------ camera
// Presets look at the platform's middle from a distance that fits it in the canvas.
const VIEWS = {
  iso: [4.4, -5.2, 2.25], front: [0, -1, 0.3], side: [1, 0, 0.3], top: [0, -0.0001, 1],
};
function setView(name) {
  const dir = new THREE.Vector3(...VIEWS[name === 'reset' ? 'iso' : name]).normalize();
  const aspect = camera.aspect || 1;
  const dist = 7.2 * Math.max(1, 1.1 / aspect);
  controls.target.copy(TARGET);
  camera.position.copy(TARGET).addScaledVector(dir, dist);
  camera.lookAt(TARGET);
  controls.update();
  state.view = name === 'reset' ? 'iso' : name;
  writeHash();
  requestRender();
}
for (const b of $('camera-views').querySelectorAll('button')) b.addEventListener('click', () => setView(b.dataset.view));

// ------------------------------------------------------------------------ plots
let plots = [];
const DASH = [null, [6, 3], [2, 3]]; // per component (or chamber) when runs are overlaid
const COMPONENT_COLORS = ['#c0392b', '#27ae60', '#2e6fd1'];

// Values of `run` on the primary's time grid (runs of one test usually share it).
function onGrid(run, arr, P) {
  if (run === P || (run.n === P.n && run.dt === P.dt && run.t0 === P.t0)) return arr;
  return Array.from(P.time, (t) => {
    const k = Math.round((t - run.t0) / run.dt);
    return k >= 0 && k < run.n ? arr[k] : null;
  });
}

function cursorHook(u) {
  const P = primary();
  const x = u.valToPos(P.t0 + state.k * P.dt, 'x', true);
  const ctx = u.ctx;
  ctx.save();
  ctx.strokeStyle = '#d0021b';
  ctx.lineWidth = 1.5 * (window.devicePixelRatio || 1);
  ctx.beginPath();
  ctx.moveTo(x, u.bbox.top);
  ctx.lineTo(x, u.bbox.top + u.bbox.height);
  ctx.stroke();
  ctx.restore();
}
// Shaded intervals of the primary run's selected leg: valve saturated (amber), piston
// in an end stop (magenta), under the traces.
function bandHook(kinds) {
  return (u) => {
    const P = primary(), ctx = u.ctx, { top, height } = u.bbox;
    ctx.save();
    for (const [kindList, fill] of kinds) {
      ctx.fillStyle = fill;
      for (const [a, b] of P.intervals(kindList, state.leg)) {
        const x0 = u.valToPos(a, 'x', true), x1 = u.valToPos(b, 'x', true);
        ctx.fillRect(x0, top, Math.max(1, x1 - x0), height);
      }
    }
    ctx.restore();
  };
}
const SAT_BAND = [['saturated'], 'rgba(255,196,0,0.30)'];
const STOP_BAND = [['stop_low', 'stop_high'], 'rgba(255,0,255,0.18)'];

function plotSize() {
  const el = $('plots');
  const width = Math.max(200, Math.floor(el.clientWidth || 320));
  const wide = window.innerWidth >= 900;
  const height = wide ? Math.round(Math.max(110, Math.min(240, (window.innerHeight - 360) / 4))) : 150;
  return { width, height };
}

function buildPlots() {
  for (const p of plots) p.destroy();
  plots = [];
  const runs = shown(), P = runs[0], i = state.leg, j = state.dof;
  const el = $('plots');
  el.textContent = '';
  const { width, height } = plotSize();
  const many = runs.length > 1;
  const axisValues = (u, splits, ax, space, incr) => tickLabels(splits, incr);
  const make = (id, title, unit, series, data, hooks = {}) => {
    const box = document.createElement('div');
    box.className = 'plot';
    box.id = `plot-${id}`;
    el.appendChild(box);
    const u = new uPlot({
      title, width, height, legend: { show: true, live: true },
      cursor: { sync: { key: 'stewart-view' }, drag: { x: false, y: false } },
      hooks: { draw: [cursorHook], ...hooks },
      scales: { x: { time: false } },
      axes: [
        { label: 'time [s]', labelSize: 14, size: 30, values: axisValues, space: 50 },
        { label: unit, labelSize: 14, size: 58, space: 22, values: axisValues },
      ],
      series: [{ label: 't [s]', value: (uu, v) => (v == null ? '–' : v.toFixed(3)) },
        ...series.map((s) => ({ width: 1.4, value: (uu, v) => formatValue(v), ...s }))],
    }, [P.time, ...data], box);
    // A click seeks: the view and every plot's cursor go to that sample.
    u.over.addEventListener('click', () => { if (u.cursor.idx != null) seek(P.time[u.cursor.idx]); });
    plots.push(u);
  };
  const who = (r) => (many ? r.controller : '');
  const lbl = (r, what) => [who(r), what].filter(Boolean).join(' ');
  const dofScale = (d) => (d < 3 ? [1e3, 'mm'] : [180 / Math.PI, 'deg']);
  if (P.hasRef) {
    const [s, unit] = dofScale(j);
    make('pose', `${DOFS[j]}: pose and reference`, unit,
      [{ label: 'reference', stroke: '#000', dash: [5, 4] }, ...runs.map((r) => ({ label: lbl(r, 'pose') || 'pose', stroke: r.color }))],
      [Array.from(P.ch.pose_ref[j], (v) => v * s), ...runs.map((r) => onGrid(r, Array.from(r.ch.pose[j], (v) => v * s), P))]);
    for (const [id, title, comps] of [['position-error', 'position error (pose − reference)', [0, 1, 2]],
      ['orientation-error', 'orientation error (pose − reference)', [3, 4, 5]]]) {
      const [sc, un] = dofScale(comps[0]);
      const series = [], data = [];
      for (const r of runs) {
        comps.forEach((c, n) => {
          series.push({ label: lbl(r, DOFS[c]), stroke: many ? r.color : COMPONENT_COLORS[n], dash: many ? DASH[n] : null });
          data.push(onGrid(r, Array.from(r.ch.pose[c], (v, k) => (v - r.ch.pose_ref[c][k]) * sc), P));
        });
      }
      make(id, title, un, series, data);
    }
  } else {
    for (const [id, title, comps] of [['position', 'position (no reference)', [0, 1, 2]], ['orientation', 'orientation (no reference)', [3, 4, 5]]]) {
      const [sc, un] = dofScale(comps[0]);
      const series = [], data = [];
      for (const r of runs) {
        comps.forEach((c, n) => {
          series.push({ label: lbl(r, DOFS[c]), stroke: many ? r.color : COMPONENT_COLORS[n], dash: many ? DASH[n] : null });
          data.push(onGrid(r, Array.from(r.ch.pose[c], (v) => v * sc), P));
        });
      }
      make(id, title, un, series, data);
    }
  }
  {
    const series = [], data = [];
    for (const r of runs) {
      series.push({ label: lbl(r, 'pA'), stroke: many ? r.color : '#c0392b' });
      series.push({ label: lbl(r, 'pB'), stroke: many ? r.color : '#2e6fd1', dash: DASH[1] });
      data.push(onGrid(r, Array.from(r.ch.pA[i], (v) => v / BAR), P), onGrid(r, Array.from(r.ch.pB[i], (v) => v / BAR), P));
    }
    make('pressure', `leg ${i + 1}: chamber pressures`, 'bar', series, data, { drawClear: [bandHook([STOP_BAND, SAT_BAND])] });
  }
  {
    const series = [], data = [];
    for (const r of runs) {
      if (r.ch.u) {
        series.push({ label: lbl(r, 'u/u_max'), stroke: many ? r.color : '#8e44ad' });
        data.push(onGrid(r, Array.from(r.ch.u[i], (v) => v / G.u_max), P));
      }
      if (r.ch.spool) {
        series.push({ label: lbl(r, 'spool'), stroke: many ? r.color : '#16a085', dash: DASH[1] });
        data.push(onGrid(r, Array.from(r.ch.spool[i]), P));
      }
    }
    if (series.length) {
      make('valve', `leg ${i + 1}: valve command and spool`, 'u/u_max, spool', series, data,
        { drawClear: [bandHook([STOP_BAND, SAT_BAND])] });
      plots.at(-1).setScale('y', { min: -1.1, max: 1.1 });
    }
  }
  const note = document.createElement('p');
  note.className = 'note';
  note.innerHTML = `Shaded: <span class="band sat"></span> valve saturated, <span class="band stop"></span> piston in an end stop
    (leg ${i + 1} of ${esc(P.label)}). Hover a plot for values, click it to go to that time.`;
  el.appendChild(note);
}

// ------------------------------------------------------------------------ legend, selection
function verdictBadge(run) {
  if (!run.verdict) return '';
  const ok = !!run.verdict.healthy, fails = run.verdict.failures || [];
  return ` <span class="badge ${ok ? 'ok' : 'bad'}" title="${esc(fails.join('; ') || 'healthy')}">${ok ? 'healthy' : 'not healthy'}</span>`;
}

function fillRunChoices() {
  const box = $('runs');
  box.textContent = '';
  for (const r of runsOf(primary().test)) {
    const l = document.createElement('label');
    l.className = 'run-choice';
    l.innerHTML = `<input type="checkbox" value="${r.index}" data-name="${esc(r.name)}"> <span class="swatch" style="background:${r.color}"></span> ${esc(r.controller)}${verdictBadge(r)}`;
    box.appendChild(l);
  }
  for (const c of box.querySelectorAll('input')) {
    c.checked = state.runs.includes(Number(c.value));
    c.addEventListener('change', () => {
      const picked = [...box.querySelectorAll('input')].filter((x) => x.checked).map((x) => Number(x.value));
      if (!picked.length) { c.checked = true; return; } // at least one run
      setRuns(picked);
    });
  }
  limitChoices();
}
function limitChoices() {
  for (const c of $('runs').querySelectorAll('input')) c.disabled = !c.checked && state.runs.length >= MAX_RUNS;
}

function updateLegend() {
  const runs = shown(), P = runs[0];
  $('legend-run').innerHTML = runs.map((r) => `<span class="swatch" style="background:${r.color}"></span>${esc(r.label)}${verdictBadge(r)}`).join(' &nbsp;');
  $('legend-ref').textContent = P.hasRef
    ? `reference: ${P.reference?.text || 'recorded'}; deck drawn at reference + ${effectiveMagnify()} × (pose − reference)`
    : 'no reference (no trajectory): the true pose is drawn, no error to magnify';
  const info = [`${P.source}, ${P.duration.toFixed(2)} s recorded at ${(P.recordedStep * 1e3).toFixed(0)} ms, shown every ${(P.dt * 1e3).toFixed(0)} ms`];
  for (const r of runs) {
    const who = runs.length > 1 ? `${r.controller}: ` : '';
    info.push(who + [r.legsInStop.length ? `end stop: leg ${r.legsInStop.join(', ')}` : 'no end-stop contact',
      r.legsSaturated.length ? `valve saturated: leg ${r.legsSaturated.join(', ')}` : 'no valve saturation'].join(', '));
    if (r.verdict && !r.verdict.healthy && r.verdict.failures?.length) info.push(`${r.controller} not healthy: ${r.verdict.failures.join('; ')}`);
  }
  $('legend-info').textContent = info.join(' · ');
  const scale = colourScale(P);
  $('scale-lo').textContent = `−${(scale / BAR).toFixed(0)} bar`;
  $('scale-hi').textContent = `+${(scale / BAR).toFixed(0)} bar`;
  $('legend-colour-run').textContent = `legs of ${P.label}`;
  $('legs-run').textContent = P.label;
  $('key-ghost').style.display = P.hasRef ? '' : 'none';
  $('magnify').disabled = !P.hasRef;
  $('magnify').title = P.hasRef ? 'the deck is drawn at reference + k·(pose − reference)' : 'this run has no reference: nothing to magnify';
  $('stage-note').textContent = P.hasRef && effectiveMagnify() > 1 ? `error × ${effectiveMagnify()}` : '';
}

// Show the runs `indices` (of one test; the first one's legs and table).
function setRuns(indices, { keepTime = true } = {}) {
  const test = RUNS[indices[0]].test;
  const picked = [...new Set(indices)].filter((i) => RUNS[i] && RUNS[i].test === test).slice(0, MAX_RUNS);
  const before = primary();
  state.runs = picked;
  state.run = picked[0];
  const P = primary();
  if (!keepTime || state.t > P.t0 + P.duration) state.t = P.t0;
  if (state.dof < 0 || before.test !== P.test || !keepTime) {
    const driven = P.reference?.driven;
    if (driven?.length && !driven.includes(state.dof)) state.dof = driven[0];
    if (state.dof < 0) state.dof = 0;
  }
  $('test').value = P.test;
  $('dof').value = String(state.dof);
  $('time').max = String(P.n - 1);
  fillRunChoices();
  updateLegend();
  buildPlots();
  showFrame();
  writeHash();
}

// Another test: the same controllers where it has their runs, else its first run.
function selectTest(test) {
  const wanted = shown().map((r) => r.controller);
  const candidates = runsOf(test);
  const picked = candidates.filter((r) => wanted.includes(r.controller)).map((r) => r.index);
  setRuns(picked.length ? picked : [candidates[0].index], { keepTime: false });
}

function selectLeg(i) {
  state.leg = i;
  $('leg').value = String(i);
  buildPlots();
  showFrame();
  writeHash();
}

function seek(t) {
  const P = primary();
  state.t = P.t0 + P.sampleAt(t) * P.dt;
  showFrame();
  if (!state.playing) writeHash();
}

// ------------------------------------------------------------------------ URL hash
// #runs=AFLC_heave,PDFC_heave&t=1.75&leg=1&k=50&view=iso&dof=z&colour=ps
let lastHash = '';
function writeHash() {
  if (!state.ready) return;
  const h = new URLSearchParams({
    runs: shown().map((r) => r.name).join(','), t: (state.t).toFixed(3), leg: String(state.leg + 1),
    k: String(state.magnify), view: state.view, dof: DOFS[state.dof], colour: state.colour,
  }).toString().replace(/%2C/g, ',');
  if (h === lastHash) return;
  lastHash = h;
  try { history.replaceState(null, '', `#${h}`); } catch { location.replace(`#${h}`); }
}
function readHash() {
  const h = new URLSearchParams(location.hash.slice(1));
  const names = (h.get('runs') || '').split(',').filter(Boolean);
  const idx = names.map((n) => RUNS.findIndex((r) => r.name === n)).filter((i) => i >= 0);
  const num = (key, ok) => { const v = Number(h.get(key)); return h.has(key) && Number.isFinite(v) && ok(v) ? v : null; };
  const leg = num('leg', (v) => v >= 1 && v <= 6 && Number.isInteger(v));
  if (leg !== null) { state.leg = leg - 1; $('leg').value = String(state.leg); }
  const k = num('k', (v) => MAGNIFY.includes(v));
  if (k !== null) { state.magnify = k; $('magnify').value = String(k); }
  if (h.get('colour') && COLOUR_SCALES.some(([v]) => v === h.get('colour'))) { state.colour = h.get('colour'); $('colour-scale').value = state.colour; }
  state.dof = DOFS.includes(h.get('dof')) ? DOFS.indexOf(h.get('dof')) : -1; // -1: the test's driven DOF
  const view = VIEWS[h.get('view')] || h.get('view') === 'reset' ? h.get('view') : 'iso';
  return { runs: idx.length ? idx : null, t: num('t', (v) => v >= 0), view };
}
function applyHash() {
  const h = readHash();
  if (h.runs) setRuns(h.runs, { keepTime: true });
  else setRuns([0], { keepTime: false });
  if (h.t !== null) seek(h.t);
  setView(h.view);
}
window.addEventListener('hashchange', () => { if (location.hash.slice(1) !== lastHash) { applyHash(); } });

// ------------------------------------------------------------------------ controls
$('test').addEventListener('change', (e) => selectTest(e.target.value));
$('magnify').addEventListener('change', (e) => { state.magnify = Number(e.target.value); updateLegend(); showFrame(); writeHash(); });
$('colour-scale').addEventListener('change', (e) => { state.colour = e.target.value; updateLegend(); showFrame(); writeHash(); });
$('dof').addEventListener('change', (e) => { state.dof = Number(e.target.value); buildPlots(); showFrame(); writeHash(); });
$('leg').addEventListener('change', (e) => selectLeg(Number(e.target.value)));
$('time').addEventListener('input', (e) => { const P = primary(); seek(P.t0 + Number(e.target.value) * P.dt); });
function togglePlay() {
  const P = primary();
  state.playing = !state.playing;
  if (state.playing && state.k >= P.n - 1) state.t = P.t0;
  $('play').textContent = state.playing ? 'pause' : 'play';
  last = performance.now();
  if (state.playing) requestAnimationFrame(tick);
  else writeHash();
}
$('play').addEventListener('click', togglePlay);
let last = 0;
function tick(now) {
  if (!state.playing) return;
  const P = primary();
  // A frame's timestamp is its start, which can precede the click that started playing.
  state.t = Math.min(P.t0 + (P.n - 1) * P.dt, state.t + (Math.max(0, now - last) / 1000) * Number($('speed').value));
  last = Math.max(last, now);
  if (P.sampleAt(state.t) !== state.k) showFrame();
  if (state.k >= P.n - 1) { togglePlay(); return; }
  requestAnimationFrame(tick);
}
// Space plays and pauses, the arrows step one displayed sample (Shift: ten).
window.addEventListener('keydown', (e) => {
  const tag = e.target?.tagName;
  if (tag === 'SELECT' || (tag === 'INPUT' && e.target.type !== 'checkbox' && e.target.type !== 'range')) return;
  if (e.key === ' ' || e.code === 'Space') {
    e.preventDefault();
    togglePlay();
  } else if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
    if (tag === 'INPUT' && e.target.type === 'range') return; // the slider steps by itself
    e.preventDefault();
    const P = primary();
    seek(state.t + (e.key === 'ArrowRight' ? 1 : -1) * (e.shiftKey ? 10 : 1) * P.dt);
  }
});

function resize() {
  const w = stage.clientWidth, h = stage.clientHeight;
  renderer.setSize(w, h, false);
  renderer.domElement.style.width = `${w}px`;
  renderer.domElement.style.height = `${h}px`;
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
  ghostMat.resolution.set(w, h);
  requestRender();
}
let resizeTimer = 0;
window.addEventListener('resize', () => {
  clearTimeout(resizeTimer);
  resizeTimer = setTimeout(() => { resize(); if (state.view !== 'custom') setView(state.view); buildPlots(); showFrame(); }, 60);
});
resize();
state.ready = true;
applyHash();
