// The run data the page carries (or receives live): columns of float64,
// looked up by time, decimated for plotting. No three.js or DOM here.

/** Decodes a base64 string of little-endian float64 values. */
export function decodeFloat64(base64) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  return new Float64Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 8);
}

/** A run: named columns over a shared time column, growable for live runs. */
export class Run {
  constructor(spec) {
    this.name = spec.name;
    this.units = spec.units || {};
    this.pose = spec.pose;           // URDF joint -> [[column, factor], ...]
    this.refPose = spec.ref_pose;    // the same from the reference columns, or null
    this.axes = spec.axes;           // [{name, ref, q, cmd, saturated}]
    this.fault = spec.fault || null;
    this.payload = spec.payload || null;
    this.swing = spec.swing || null; // [column x, column y] or null
    this.names = spec.names;
    this.columns = {};
    this.length = 0;
    if (spec.columns) {
      for (const [name, b64] of Object.entries(spec.columns)) this.columns[name] = decodeFloat64(b64);
      this.length = this.columns[spec.names[0]].length;
    } else {
      for (const name of spec.names) this.columns[name] = [];
    }
    this.time = this.columns[spec.names[0]];
  }

  /** Appends rows (arrays in `names` order), as a live run streams them. */
  append(rows) {
    for (const row of rows) {
      this.names.forEach((name, i) => this.columns[name].push(row[i]));
    }
    this.length = this.time.length;
  }

  get duration() {
    return this.length ? this.time[this.length - 1] : 0;
  }

  /** The last row at or before t (a recorded sample is held until the next). */
  rowAt(t) {
    let lo = 0;
    let hi = this.length - 1;
    if (hi < 0) return -1;
    if (t <= this.time[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.time[mid] <= t) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }

  value(column, row) {
    return this.columns[column][row];
  }

  /** Joint values of a pose map at a row. */
  jointValues(pose, row) {
    const out = {};
    for (const [joint, terms] of Object.entries(pose)) {
      let v = 0;
      for (const [column, factor] of terms) v += factor * this.columns[column][row];
      out[joint] = v;
    }
    return out;
  }
}

/**
 * Min/max decimation to at most 2 * buckets points per series, so that a
 * peak in a 60 000-row run still shows in a 1000-pixel plot.
 */
export function decimate(time, series, buckets) {
  const n = time.length;
  if (n <= 2 * buckets) return [Array.from(time), ...series.map((s) => Array.from(s))];
  const t = [];
  const out = series.map(() => []);
  const per = n / buckets;
  for (let b = 0; b < buckets; ++b) {
    const start = Math.floor(b * per);
    const end = Math.min(n, Math.floor((b + 1) * per));
    // The first series decides which two rows stand for the bucket.
    let iMin = start;
    let iMax = start;
    const s0 = series[0];
    for (let i = start; i < end; ++i) {
      if (s0[i] < s0[iMin]) iMin = i;
      if (s0[i] > s0[iMax]) iMax = i;
    }
    for (const i of iMin <= iMax ? [iMin, iMax] : [iMax, iMin]) {
      t.push(time[i]);
      series.forEach((s, k) => out[k].push(s[i]));
    }
  }
  return [t, ...out];
}
