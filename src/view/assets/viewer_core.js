// The viewer's logic, without the page (docs/viewer.md): decoding the embedded columns, finding
// the record and the signal states at a time, the map-to-screen transform, hit tests and a
// vehicle's speed over time. The page (viewer_ui.js) draws with it; node's test runner tests it
// (tests/view/viewer_core.test.js).
(function (root) {
  'use strict';

  // Base64 text to a typed array of `Type` (a fresh, aligned buffer).
  function decode(b64, Type) {
    let bytes;
    if (typeof atob === 'function') {
      const s = atob(b64);
      bytes = new Uint8Array(s.length);
      for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
    } else {
      bytes = new Uint8Array(Buffer.from(b64, 'base64'));
    }
    return new Type(bytes.buffer, 0, bytes.byteLength / Type.BYTES_PER_ELEMENT);
  }

  // The index of the last element of the sorted array `ts` that is <= t (0 before the first).
  function lastAtOrBefore(ts, t) {
    let lo = 0, hi = ts.length - 1;
    if (hi < 0 || t < ts[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (ts[mid] <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  // Each signal's state at time t from its changes (sorted by time): an array of strings.
  function signalStatesAt(changes, signalCount, t) {
    const states = new Array(signalCount).fill('');
    for (let k = 0; k < changes.t.length && changes.t[k] <= t + 1e-9; k++) states[changes.id[k]] = changes.state[k];
    return states;
  }

  // The colour of one link's signal state (SUMO's letters).
  function stateColor(ch) {
    switch (ch) {
      case 'G': return '#00b000';
      case 'g': return '#80e080';
      case 'y': case 'Y': return '#f0c000';
      case 'r': case 'R': return '#e00000';
      case 'u': return '#ff8000';
      default: return '#808080';  // off, or no state
    }
  }

  // Vehicle colours by class index: ordinary grey-blue, then distinct hues.
  const CLASS_COLORS = ['#4060a0', '#e07020', '#20a040', '#a030c0', '#c0a000', '#00a0c0', '#c03060', '#606060'];
  function classColor(k) { return CLASS_COLORS[k % CLASS_COLORS.length]; }

  // The bounding box of the lane shapes.
  function bounds(lanes) {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const l of lanes)
      for (const [x, y] of l.shape) {
        x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
      }
    if (!isFinite(x0)) return { x0: 0, y0: 0, x1: 1, y1: 1 };
    return { x0, y0, x1, y1 };
  }

  // The transform that fits the box into width x height pixels with `margin` pixels around it,
  // centred: screen x = ox + scale * x, screen y = oy - scale * y (north up).
  function fitView(b, width, height, margin) {
    const w = Math.max(b.x1 - b.x0, 1), h = Math.max(b.y1 - b.y0, 1);
    const scale = Math.min((width - 2 * margin) / w, (height - 2 * margin) / h);
    const ox = width / 2 - scale * (b.x0 + b.x1) / 2;
    const oy = height / 2 + scale * (b.y0 + b.y1) / 2;
    return { scale, ox, oy };
  }
  function toScreen(v, x, y) { return [v.ox + v.scale * x, v.oy - v.scale * y]; }
  function toMap(v, sx, sy) { return [(sx - v.ox) / v.scale, (v.oy - sy) / v.scale]; }

  // The view zoomed by `factor` about the screen point (sx, sy), which stays where it is.
  function zoomAt(v, factor, sx, sy) {
    return { scale: v.scale * factor, ox: sx - factor * (sx - v.ox), oy: sy - factor * (sy - v.oy) };
  }

  // The row of record [begin, end) whose vehicle is nearest the screen point, within `radius`
  // pixels; -1 if none.
  function hitTest(cols, begin, end, v, sx, sy, radius) {
    let best = -1, bestD = radius * radius;
    for (let r = begin; r < end; r++) {
      const [px, py] = toScreen(v, cols.x[r], cols.y[r]);
      const d = (px - sx) * (px - sx) + (py - sy) * (py - sy);
      if (d <= bestD) { bestD = d; best = r; }
    }
    return best;
  }

  // Rows of each vehicle, in time order: { start, rows } with the rows of vehicle k at
  // rows[start[k] .. start[k + 1]) (a counting sort, once).
  function rowsByVehicle(vehicle, vehicleCount) {
    const start = new Int32Array(vehicleCount + 1);
    for (let r = 0; r < vehicle.length; r++) start[vehicle[r] + 1]++;
    for (let k = 0; k < vehicleCount; k++) start[k + 1] += start[k];
    const fill = start.slice(0, vehicleCount), rows = new Int32Array(vehicle.length);
    for (let r = 0; r < vehicle.length; r++) rows[fill[vehicle[r]]++] = r;
    return { start, rows };
  }

  // Vehicle k's times and speeds.
  function speedSeries(index, cols, k) {
    const t = [], v = [];
    for (let q = index.start[k]; q < index.start[k + 1]; q++) {
      const r = index.rows[q];
      t.push(cols.t[r]); v.push(cols.speed[r]);
    }
    return { t, v };
  }

  // The outline of a vehicle whose front is at (x, y), heading `a` radians clockwise from north,
  // `length` long and `width` wide (map units), added to `path` (a Path2D, or anything with
  // moveTo, lineTo and closePath) in screen coordinates of view `v`: front right, front left,
  // rear left, rear right. No allocation: it runs for every vehicle of every frame.
  function bodyPath(path, v, x, y, a, length, width) {
    const dx = Math.sin(a), dy = Math.cos(a), hw = width / 2;   // heading
    const nx = dy * hw, ny = -dx * hw;                            // half its width, to its right
    const bx = x - dx * length, by = y - dy * length;              // the rear
    path.moveTo(v.ox + v.scale * (x + nx), v.oy - v.scale * (y + ny));
    path.lineTo(v.ox + v.scale * (x - nx), v.oy - v.scale * (y - ny));
    path.lineTo(v.ox + v.scale * (bx - nx), v.oy - v.scale * (by - ny));
    path.lineTo(v.ox + v.scale * (bx + nx), v.oy - v.scale * (by + ny));
    path.closePath();
  }

  // Options from the page's address: #t=12.5&speed=2&bench=10000.
  function parseHash(hash) {
    const out = {};
    for (const part of String(hash || '').replace(/^#/, '').split('&')) {
      const [k, val] = part.split('=');
      if (k && val !== undefined && isFinite(Number(val))) out[k] = Number(val);
    }
    return out;
  }

  const api = { decode, lastAtOrBefore, signalStatesAt, stateColor, classColor, bounds, fitView, toScreen, toMap,
                zoomAt, hitTest, rowsByVehicle, speedSeries, bodyPath, parseHash };
  if (typeof module !== 'undefined' && module.exports) module.exports = api;
  else root.PsimView = api;
})(this);
