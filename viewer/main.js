// The 3D view of recorded runs (out/view.html). The page carries its data in
// <script id="view-data"> (written by python/stewart_cosim/view.py: joints, parameters,
// decimated int16 channels, per-leg flag bytes); this script only decodes and draws.
// Frames as MODEL.md: L with z up, pose (x, y, z, roll, pitch, yaw), R = Rz·Ry·Rx.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './view.css';
import { decodeRun, loadPressure, divergingColor } from './data.js';

const DATA = JSON.parse(document.getElementById('view-data').textContent);
const G = DATA.geometry;
const RUNS = DATA.runs.map(decodeRun);
const N_RATIO = G.A2 / G.A1;
const L_MIN = G.l0 - G.stroke / 2; // joint-to-joint length with the piston at x = 0
const BAR = 1e5;

// ------------------------------------------------------------------------ layout
document.body.innerHTML = `
<div id="app">
  <div id="stage"></div>
  <aside id="side">
    <div id="legend">
      <div id="legend-run"></div>
      <div id="legend-info"></div>
      <div class="scale"><span id="scale-lo"></span><div class="bar"></div><span id="scale-hi"></span></div>
      <div class="scale-title">leg colour: load pressure p<sub>L</sub> = p<sub>A</sub> − (A2/A1)·p<sub>B</sub></div>
      <div class="keys"><span class="key stop"></span> piston in an end stop
        <span class="key sat"></span> valve saturated <span class="key ghost"></span> reference pose</div>
    </div>
    <table id="legs"><thead><tr><th>leg</th><th>p<sub>L</sub> [bar]</th><th>spool</th><th>x [mm]</th><th></th></tr></thead>
      <tbody></tbody></table>
    <label>plot leg <select id="leg"></select></label>
    <div id="plots"></div>
  </aside>
  <div id="controls">
    <select id="run" title="run"></select>
    <button id="play" type="button">play</button>
    <select id="speed" title="playback speed"></select>
    <select id="scale" title="motion shown magnified about the home pose (1× is true to scale)"></select>
    <input id="time" type="range" min="0" max="0" step="1" value="0">
    <span id="clock"></span>
  </div>
</div>`;
const $ = (id) => document.getElementById(id);

for (const [i, r] of RUNS.entries()) $('run').add(new Option(r.label, String(i)));
for (const s of [0.05, 0.1, 0.25, 0.5, 1, 2]) $('speed').add(new Option(`${s}×`, String(s), s === 0.25, s === 0.25));
for (const s of [1, 5, 20]) $('scale').add(new Option(`motion ${s}×`, String(s)));
for (let i = 1; i <= 6; i++) $('leg').add(new Option(`leg ${i}`, String(i - 1)));
const tbody = $('legs').querySelector('tbody');
for (let i = 0; i < 6; i++) {
  const tr = document.createElement('tr');
  tr.id = `leg-status-${i + 1}`;
  tr.innerHTML = `<td>${i + 1}</td><td class="pl"></td><td class="spool"></td><td class="x"></td>
    <td><span class="marker stop" title="end stop"></span><span class="marker sat" title="valve saturated"></span></td>`;
  tbody.appendChild(tr);
}

// ------------------------------------------------------------------------ scene
const stage = $('stage');
const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.domElement.id = 'view3d';
stage.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f5f7);
const camera = new THREE.PerspectiveCamera(35, 1, 0.05, 50);
camera.up.set(0, 0, 1);
camera.position.set(4.4, -5.2, 1.3);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0, -0.95);
controls.addEventListener('change', () => requestRender());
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
const plate = (joints, margin, thickness, color, opts = {}) => {
  const pts = joints.map((p) => [Math.atan2(p.y, p.x), Math.hypot(p.x, p.y)]).sort((u, v) => u[0] - v[0]);
  const shape = new THREE.Shape(pts.map(([a, r]) => new THREE.Vector2((r + margin) * Math.cos(a), (r + margin) * Math.sin(a))));
  const g = new THREE.ExtrudeGeometry(shape, { depth: thickness, bevelEnabled: false });
  return new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color, roughness: 0.6, metalness: 0.1, ...opts }));
};
const BASE_THICKNESS = 0.05;
const base = plate(B, 0.18, BASE_THICKNESS, 0x5b6270);
base.position.z = -G.H - BASE_THICKNESS;
scene.add(base);

// The platform in its own frame U (origin at its COM), a plate on the upper joints.
const PLATFORM_THICKNESS = 0.05;
const platform = new THREE.Group();
const deck = plate(A, 0.12, PLATFORM_THICKNESS, 0x2fa84f); // green: a hue no leg colour takes
deck.position.z = G.z_a;
platform.add(deck);
scene.add(platform);
const ghost = new THREE.Group();
const ghostPlate = plate(A, 0.12, PLATFORM_THICKNESS, 0x4a6fd0, { transparent: true, opacity: 0.22, depthWrite: false });
ghostPlate.position.z = G.z_a;
const ghostEdges = new THREE.LineSegments(new THREE.EdgesGeometry(ghostPlate.geometry), new THREE.LineBasicMaterial({ color: 0x3355bb }));
ghostEdges.position.z = G.z_a;
ghost.add(ghostPlate, ghostEdges);
scene.add(ghost);

// Leg numbers beside the base joints.
const label = (text) => {
  const c = document.createElement('canvas');
  c.width = c.height = 64;
  const ctx = c.getContext('2d');
  ctx.font = 'bold 44px sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillStyle = '#1d2330';
  ctx.fillText(text, 32, 34);
  const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c), depthTest: false }));
  s.scale.set(0.13, 0.13, 1);
  return s;
};
B.forEach((b, i) => {
  const s = label(String(i + 1));
  s.position.set(b.x * 1.16, b.y * 1.16, b.z + 0.06);
  scene.add(s);
});

const jointGeom = new THREE.SphereGeometry(0.035, 16, 12);
const jointMat = new THREE.MeshStandardMaterial({ color: 0x3b3f47 });
for (const b of B) { const m = new THREE.Mesh(jointGeom, jointMat); m.position.copy(b); scene.add(m); }
for (const a of A) { const m = new THREE.Mesh(jointGeom, jointMat); m.position.copy(a); platform.add(m); }

// A leg: the barrel (cylinder) from the base joint, the rod from the platform joint.
// The piston sits CAP beyond the barrel's bottom at x = 0, so the rod is L_MIN − CAP long.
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
const state = { run: 0, k: 0, playing: false, leg: 0, time: 0, renders: 0, magnify: 1 };
window.__view = state; // read by the headless-browser test
const tmp = { q: new THREE.Quaternion(), e: new THREE.Euler(), n: new THREE.Vector3(), a: new THREE.Vector3() };

// The pose is about the home pose (origin at the platform's COM at home), so magnifying
// the motion scales the pose itself; the legs follow the drawn platform.
function poseTo(obj, run, ch, k) {
  const p = run.ch[ch], m = state.magnify;
  obj.position.set(m * p[0][k], m * p[1][k], m * p[2][k]);
  obj.rotation.set(m * p[3][k], m * p[4][k], m * p[5][k], 'ZYX'); // R = Rz(yaw)·Ry(pitch)·Rx(roll)
  obj.updateMatrixWorld(true);
}

function showFrame() {
  const run = RUNS[state.run];
  const k = state.k;
  poseTo(platform, run, 'pose', k);
  ghost.visible = !!run.ch.pose_ref;
  if (ghost.visible) poseTo(ghost, run, 'pose_ref', k);
  const rows = tbody.children;
  for (let i = 0; i < 6; i++) {
    const leg = legs[i];
    const top = tmp.a.copy(A[i]).applyMatrix4(platform.matrixWorld);
    const n = tmp.n.copy(top).sub(B[i]).normalize();
    const q = tmp.q.setFromUnitVectors(Y, n);
    leg.barrel.quaternion.copy(q);
    leg.barrel.position.copy(B[i]).addScaledVector(n, BARREL / 2);
    leg.rod.quaternion.copy(q);
    leg.rod.position.copy(top).addScaledVector(n, -ROD / 2);
    const pl = loadPressure(run, i, k, N_RATIO);
    leg.barrel.material.color.setRGB(...divergingColor(pl / run.pScale));
    const low = run.flag('stop_low', i, k), high = run.flag('stop_high', i, k), sat = run.flag('saturated', i, k);
    leg.stop.visible = low || high;
    // The ring sits where the piston touches: the gland (top of the barrel) or the cap.
    leg.stop.quaternion.setFromUnitVectors(Z, n);
    leg.stop.position.copy(B[i]).addScaledVector(n, high ? BARREL : 0.02);
    // The valve's marker: beside the barrel's lower part, outwards from the centre.
    leg.sat.visible = sat;
    leg.sat.position.copy(B[i]).addScaledVector(n, 0.3).addScaledVector(tmp.a.set(B[i].x, B[i].y, 0).normalize(), 0.12);
    const row = rows[i];
    row.querySelector('.pl').textContent = (pl / BAR).toFixed(1);
    row.querySelector('.spool').textContent = run.ch.spool ? run.ch.spool[i][k].toFixed(2) : '–';
    row.querySelector('.x').textContent = ((run.ch.length[i][k] - L_MIN) * 1e3).toFixed(1);
    row.classList.toggle('stop', low || high);
    row.classList.toggle('sat', sat);
    row.classList.toggle('selected', i === state.leg);
  }
  $('time').value = String(k);
  $('clock').textContent = `t = ${(run.t0 + k * run.dt).toFixed(3)} s / ${run.duration.toFixed(2)} s`;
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

// ------------------------------------------------------------------------ plots
let plots = [];
function cursorHook(u) {
  const run = RUNS[state.run];
  const x = u.valToPos(run.t0 + state.k * run.dt, 'x', true);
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
function buildPlots() {
  for (const p of plots) p.destroy();
  plots = [];
  const run = RUNS[state.run];
  const i = state.leg;
  const el = $('plots');
  const width = Math.max(260, el.clientWidth || 320);
  const common = (title, unit) => ({
    title, width, height: 112, legend: { show: true, live: false },
    cursor: { drag: { x: false, y: false } }, hooks: { draw: [cursorHook] },
    scales: { x: { time: false } },
    axes: [{ size: 26 }, { label: unit, size: 50, labelSize: 14, space: 18 }],
  });
  const t = run.time;
  plots.push(new uPlot({
    ...common(`leg ${i + 1}: chamber pressures`, 'bar'),
    series: [{}, { label: 'pA', stroke: '#c0392b' }, { label: 'pB', stroke: '#2e6fd1' }],
  }, [t, run.ch.pA[i].map((v) => v / BAR), run.ch.pB[i].map((v) => v / BAR)], el));
  if (run.ch.pose_ref) {
    const err = (j, s) => run.ch.pose[j].map((v, k) => (v - run.ch.pose_ref[j][k]) * s);
    const colors = ['#c0392b', '#27ae60', '#2e6fd1'];
    plots.push(new uPlot({
      ...common('position error (pose − reference)', 'mm'),
      series: [{}, ...['x', 'y', 'z'].map((l, j) => ({ label: l, stroke: colors[j] }))],
    }, [t, err(0, 1e3), err(1, 1e3), err(2, 1e3)], el));
    plots.push(new uPlot({
      ...common('orientation error', 'deg'),
      series: [{}, ...['roll', 'pitch', 'yaw'].map((l, j) => ({ label: l, stroke: colors[j] }))],
    }, [t, err(3, 180 / Math.PI), err(4, 180 / Math.PI), err(5, 180 / Math.PI)], el));
  } else {
    const note = document.createElement('p');
    note.className = 'note';
    note.textContent = 'This run has no reference pose (no trajectory): no pose error to plot.';
    el.appendChild(note);
    plots.push({ redraw() {}, destroy() { note.remove(); } });
  }
}

// ------------------------------------------------------------------------ legend, run
function selectRun(index) {
  state.run = index;
  state.k = 0;
  state.time = 0;
  const run = RUNS[index];
  $('run').value = String(index);
  $('time').max = String(run.n - 1);
  $('legend-run').textContent = run.label;
  const parts = [`${run.source}, ${run.duration.toFixed(2)} s recorded at ${(run.recordedStep * 1e3).toFixed(0)} ms, shown every ${(run.dt * 1e3).toFixed(0)} ms`];
  parts.push(run.legsInStop.length ? `end stop: leg ${run.legsInStop.join(', ')}` : 'no end-stop contact');
  parts.push(run.legsSaturated.length ? `valve saturated: leg ${run.legsSaturated.join(', ')}` : 'no valve saturation');
  $('legend-info').textContent = parts.join(' · ');
  $('scale-lo').textContent = `−${(run.pScale / BAR).toFixed(0)} bar`;
  $('scale-hi').textContent = `+${(run.pScale / BAR).toFixed(0)} bar`;
  buildPlots();
  showFrame();
}

$('run').addEventListener('change', (e) => selectRun(Number(e.target.value)));
$('scale').addEventListener('change', (e) => { state.magnify = Number(e.target.value); showFrame(); });
$('leg').addEventListener('change', (e) => { state.leg = Number(e.target.value); buildPlots(); showFrame(); });
$('time').addEventListener('input', (e) => {
  const run = RUNS[state.run];
  state.k = Number(e.target.value);
  state.time = state.k * run.dt;
  showFrame();
});
$('play').addEventListener('click', () => {
  state.playing = !state.playing;
  const run = RUNS[state.run];
  if (state.playing && state.k >= run.n - 1) { state.k = 0; state.time = 0; }
  $('play').textContent = state.playing ? 'pause' : 'play';
  last = performance.now();
  if (state.playing) requestAnimationFrame(tick);
});
let last = 0;
function tick(now) {
  if (!state.playing) return;
  const run = RUNS[state.run];
  // A frame's timestamp is its start, which can precede the click that started playing.
  state.time += (Math.max(0, now - last) / 1000) * Number($('speed').value);
  last = Math.max(last, now);
  const k = Math.max(0, Math.min(run.n - 1, Math.floor(state.time / run.dt)));
  if (k !== state.k) { state.k = k; showFrame(); }
  if (k >= run.n - 1) { $('play').click(); return; }
  requestAnimationFrame(tick);
}

function resize() {
  const w = stage.clientWidth, h = stage.clientHeight;
  renderer.setSize(w, h, false);
  renderer.domElement.style.width = `${w}px`;
  renderer.domElement.style.height = `${h}px`;
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
  requestRender();
}
window.addEventListener('resize', () => { resize(); buildPlots(); showFrame(); });
resize();
selectRun(0);
state.ready = true;
