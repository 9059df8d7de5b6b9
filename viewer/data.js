// Decoding of one run of the page's data block (see python/stewart_cosim/view.py), the
// colour map of the legs and the number formats of the plots. No three.js here.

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
export function niceScale(p) {
  if (!(p > 0)) return 1e5;
  const e = 10 ** Math.floor(Math.log10(p));
  return [1, 2, 5, 10].map((m) => m * e).find((v) => v >= p);
}

// A run's channels and flags are decoded when first drawn: the page opens on one test,
// and decoding every run before the first frame would only delay it.
export function decodeRun(r, index) {
  let ch = null, flags = null, time = null;
  const decodeFlags = () => flags ??= { saturated: bytes(r.saturated), stop_low: bytes(r.stop_low), stop_high: bytes(r.stop_high) };
  const run = {
    index, name: r.name, label: r.label, source: r.source, n: r.n, dt: r.dt, t0: r.t0, duration: r.duration,
    controller: r.controller || r.name, test: r.test || r.name, color: r.color || '#2fa84f',
    reference: r.reference || null, verdict: r.verdict || null, hasRef: !!r.channels.pose_ref,
    recordedStep: r.recorded_step, legsInStop: r.legs_in_stop, legsSaturated: r.legs_saturated,
    pScale: niceScale(r.p_load_max),
    get ch() {
      if (!ch) {
        ch = {};
        for (const [name, cols] of Object.entries(r.channels)) ch[name] = cols.map((c) => channel(c, r.n));
      }
      return ch;
    },
    get time() {
      if (!time) {
        time = new Float64Array(r.n);
        for (let k = 0; k < r.n; k++) time[k] = r.t0 + k * r.dt;
      }
      return time;
    },
    flag: (kind, leg, k) => ((decodeFlags()[kind][k] >> leg) & 1) === 1,
    // The time intervals [from, to] in which `kinds` (any of them) hold for leg `leg`.
    intervals(kinds, leg) {
      const out = [];
      let start = null;
      for (let k = 0; k < r.n; k++) {
        const on = kinds.some((kind) => run.flag(kind, leg, k));
        if (on && start === null) start = k;
        if (!on && start !== null) { out.push([r.t0 + (start - 0.5) * r.dt, r.t0 + (k - 0.5) * r.dt]); start = null; }
      }
      if (start !== null) out.push([r.t0 + (start - 0.5) * r.dt, r.t0 + (r.n - 0.5) * r.dt]);
      return out;
    },
    // The sample nearest to time t, clamped to the run.
    sampleAt(t) { return Math.max(0, Math.min(r.n - 1, Math.round((t - r.t0) / r.dt))); },
  };
  return run;
}

export function loadPressure(run, leg, k, nRatio) {
  return run.ch.pA[leg][k] - nRatio * run.ch.pB[leg][k];
}

// Diverging blue – light grey – red for s in −1..1 (clamped): [r, g, b] in 0..1.
export function divergingColor(s) {
  const x = Math.max(-1, Math.min(1, s));
  const mid = [0.86, 0.86, 0.88], lo = [0.13, 0.33, 0.80], hi = [0.80, 0.13, 0.13];
  const end = x < 0 ? lo : hi, w = Math.abs(x);
  return mid.map((m, i) => m + (end[i] - m) * w);
}

// A value as the plots' legends read it: four significant digits, no "−0".
export function formatValue(v) {
  if (v == null || !Number.isFinite(v)) return '–';
  if (v === 0) return '0';
  const a = Math.abs(v);
  const s = a < 1e-3 || a >= 1e6 ? v.toExponential(3) : String(Number(v.toPrecision(4)));
  return s === '-0' ? '0' : s;
}

// Tick labels with as many decimals as the tick spacing needs (0.0002 → 4), so small
// errors read "−0.0004, 0, 0.0004" and not "−0, 0, 0".
export function tickDecimals(incr) {
  if (!(incr > 0)) return 0;
  const s = String(Number(incr.toPrecision(6)));
  const e = s.indexOf('e-');
  if (e >= 0) return Number(s.slice(e + 2)) + Math.max(0, (s.slice(0, e).split('.')[1] || '').length);
  return (s.split('.')[1] || '').length;
}
export function tickLabels(splits, incr) {
  const d = Math.min(10, tickDecimals(incr));
  return splits.map((v) => {
    if (v == null) return '';
    if (Math.abs(v) < 1e-9 * incr) return '0';
    if (d > 4) return Number(v.toPrecision(3)).toExponential().replace('-', '−'); // 2.5e−7, not 0.00000025
    const s = v.toFixed(d);
    return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s.replace('-', '−');
  });
}
