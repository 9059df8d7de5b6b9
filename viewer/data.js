// Decoding of one run of the page's data block (see python/stewart_cosim/view.py) and
// the colour map of the legs. No three.js here.

function bytes(b64) {
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

// One int16-quantized channel: value = offset + scale·q.
function channel(c, n) {
  const q = new Int16Array(bytes(c.q).buffer);
  if (q.length !== n) throw new Error(`a channel has ${q.length} samples, the run ${n}`);
  const out = new Float64Array(n);
  for (let k = 0; k < n; k++) out[k] = c.offset + c.scale * q[k];
  return out;
}

// Round a pressure scale up to 1, 2 or 5 × 10^k Pa, so the legend reads well.
function niceScale(p) {
  if (!(p > 0)) return 1e5;
  const e = 10 ** Math.floor(Math.log10(p));
  return [1, 2, 5, 10].map((m) => m * e).find((v) => v >= p);
}

export function decodeRun(r) {
  const ch = {};
  for (const [name, cols] of Object.entries(r.channels)) ch[name] = cols.map((c) => channel(c, r.n));
  const flags = { saturated: bytes(r.saturated), stop_low: bytes(r.stop_low), stop_high: bytes(r.stop_high) };
  const time = new Float64Array(r.n);
  for (let k = 0; k < r.n; k++) time[k] = r.t0 + k * r.dt;
  return {
    name: r.name, label: r.label, source: r.source, n: r.n, dt: r.dt, t0: r.t0, duration: r.duration,
    recordedStep: r.recorded_step, legsInStop: r.legs_in_stop, legsSaturated: r.legs_saturated,
    pScale: niceScale(r.p_load_max), ch, time,
    flag: (kind, leg, k) => (flags[kind][k] >> leg) & 1 ? true : false,
  };
}

export function loadPressure(run, leg, k, nRatio) {
  return run.ch.pA[leg][k] - nRatio * run.ch.pB[leg][k];
}

// Diverging blue – light grey – red for s in −1..1 (clamped): [r, g, b] in 0..1.
// Green stays below red or blue everywhere, so the green platform is told apart.
export function divergingColor(s) {
  const x = Math.max(-1, Math.min(1, s));
  const mid = [0.86, 0.86, 0.88], lo = [0.13, 0.33, 0.80], hi = [0.80, 0.13, 0.13];
  const end = x < 0 ? lo : hi, w = Math.abs(x);
  return mid.map((m, i) => m + (end[i] - m) * w);
}
