// The page of `platoonsim view` (docs/viewer.md): the network, the vehicles of the record at the
// current time coloured by class (platoon members with a black core, leaders a white one), the stop lines in
// their signal's colour; play, pause, speed, a time slider, zoom (wheel) and pan (drag); a click
// on a vehicle shows its record and its speed over time.
(function () {
  'use strict';
  const P = PsimView;
  const data = JSON.parse(document.getElementById('psim-data').textContent);
  const C = data.columns;
  const cols = {
    vehicle: P.decode(C.vehicle, Int32Array), x: P.decode(C.x, Float32Array), y: P.decode(C.y, Float32Array),
    angle: P.decode(C.angle, Float32Array), speed: P.decode(C.speed, Float32Array),
    accel: P.decode(C.accel, Float32Array), gap: P.decode(C.gap, Float32Array), cls: P.decode(C.cls, Int16Array),
    role: P.decode(C.role, Int8Array), platoon: P.decode(C.platoon, Int32Array),
  };
  const frames = data.frames;  // t[k], begin[k] .. begin[k + 1]: the rows of record k
  cols.t = new Float64Array(cols.x.length);
  for (let k = 0; k < frames.t.length; k++) cols.t.fill(frames.t[k], frames.begin[k], frames.begin[k + 1]);

  const canvas = document.getElementById('map');
  let ctx = canvas.getContext('2d');
  const chart = document.getElementById('chart'), cctx = chart.getContext('2d');
  const slider = document.getElementById('time'), label = document.getElementById('clock');
  const playButton = document.getElementById('play'), speedSelect = document.getElementById('speed');
  const info = document.getElementById('info');
  const hash = P.parseHash(location.hash);
  let view = null, frame = 0, simTime = frames.t.length ? frames.t[0] : 0, playing = false, last = 0;
  let selected = -1, index = null;
  let synthetic = null;  // the benchmark's record

  function resize() {
    canvas.width = window.innerWidth;
    canvas.height = window.innerHeight;
    view = P.fitView(P.bounds(data.lanes), canvas.width, canvas.height, 20);
    if (hash.zoom) {  // #zoom=Z&x=X&y=Y: Z times closer, centred on the map point (X, Y)
      const b = P.bounds(data.lanes);
      const cx = hash.x !== undefined ? hash.x : (b.x0 + b.x1) / 2, cy = hash.y !== undefined ? hash.y : (b.y0 + b.y1) / 2;
      const scale = view.scale * hash.zoom;
      view = { scale, ox: canvas.width / 2 - scale * cx, oy: canvas.height / 2 + scale * cy };
    }
    canvas.dataset.view = JSON.stringify(view);
  }

  function polyline(shape) {
    for (let i = 0; i < shape.length; i++) {
      const [sx, sy] = P.toScreen(view, shape[i][0], shape[i][1]);
      if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
    }
  }

  // The lanes, drawn once per view into an offscreen canvas and copied at every frame.
  let networkCache = null, networkView = '';
  function drawNetwork() {
    const key = JSON.stringify(view) + canvas.width + 'x' + canvas.height;
    if (networkView !== key) {
      networkCache = networkCache || document.createElement('canvas');
      networkCache.width = canvas.width;
      networkCache.height = canvas.height;
      const target = ctx;
      ctx = networkCache.getContext('2d');
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      drawLanes();
      ctx = target;
      networkView = key;
    }
    ctx.drawImage(networkCache, 0, 0);
  }

  function drawLanes() {
    ctx.lineCap = 'butt';
    for (const internal of [false, true]) {
      ctx.beginPath();
      for (const l of data.lanes) if (l.internal === internal && l.shape.length > 1) polyline(l.shape);
      ctx.strokeStyle = internal ? '#e4e4e4' : '#cfcfcf';
      ctx.lineWidth = Math.max(1, 3.0 * view.scale);
      ctx.stroke();
    }
  }

  // Each stop line across the end of its lane in its link's colour; the stop lines of one lane
  // (a lane with several movements) share its width, side by side.
  function drawSignals(t) {
    const states = P.signalStatesAt(data.signal_changes, data.signals.length, t);
    const perLane = new Map();
    for (const s of data.stop_lines) {
      if (!perLane.has(s.lane)) perLane.set(s.lane, []);
      perLane.get(s.lane).push(s);
    }
    const byColor = new Map();
    for (const [lane, lines] of perLane) {
      const shape = data.lanes[lane].shape;
      if (shape.length < 2) continue;
      lines.forEach((s, i) => {
        const color = P.stateColor(states[s.signal].charAt(s.link_index));
        if (!byColor.has(color)) byColor.set(color, []);
        byColor.get(color).push([shape, -1.6 + 3.2 * i / lines.length, -1.6 + 3.2 * (i + 1) / lines.length]);
      });
    }
    ctx.lineWidth = Math.max(3, 1.2 * view.scale);
    for (const [color, parts] of byColor) {
      ctx.beginPath();
      for (const [shape, from, to] of parts) {
        const [x1, y1] = shape[shape.length - 1], [x0, y0] = shape[shape.length - 2];
        const d = Math.hypot(x1 - x0, y1 - y0) || 1, nx = (y1 - y0) / d, ny = -(x1 - x0) / d;
        const a = P.toScreen(view, x1 + from * nx, y1 + from * ny), b = P.toScreen(view, x1 + to * nx, y1 + to * ny);
        ctx.moveTo(a[0], a[1]);
        ctx.lineTo(b[0], b[1]);
      }
      ctx.strokeStyle = color;
      ctx.stroke();
    }
  }

  // The vehicles of rows [begin, end): bodies filled in their class colour; a platoon member
  // has a black core, a leader a white one. The paths are filled 256 bodies at a time: one path
  // of thousands of bodies costs the rasterizer far more than its parts.
  function drawVehicles(c, begin, end) {
    const minLength = 5 / view.scale, minWidth = 3 / view.scale;
    const classes = Math.max(1, data.class_names.length);
    const body = (p, x, y, a, length, width) => P.bodyPath(p, view, x, y, a, length, width);
    const width = Math.max(1.8, minWidth);
    const lengths = [];
    for (let k = 0; k < classes; k++) lengths.push(Math.max(data.class_length[k] || 5, minLength));
    for (let from = begin; from < end; from += 256) {
      const to = Math.min(end, from + 256);
      const fills = [], members = new Path2D(), leaders = new Path2D();
      for (let k = 0; k < classes; k++) fills.push(new Path2D());
      for (let r = from; r < to; r++) {
        const k = c.cls[r] % classes, length = lengths[k];
        const a = c.angle[r] * Math.PI / 180;
        body(fills[k], c.x[r], c.y[r], a, length, width);
        const role = c.role[r];
        if (role > 0)  // the core: half the body's length and width, centred in it
          body(role === 1 ? leaders : members, c.x[r] - Math.sin(a) * length / 4, c.y[r] - Math.cos(a) * length / 4, a,
               length / 2, width / 2);
      }
      for (let k = 0; k < classes; k++) {
        ctx.fillStyle = P.classColor(k);
        ctx.fill(fills[k]);
      }
      ctx.fillStyle = '#000000';
      ctx.fill(members);
      ctx.fillStyle = '#ffffff';
      ctx.fill(leaders);
    }
  }

  function draw() {
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    drawNetwork();
    const t = synthetic ? 0 : simTime;
    drawSignals(t);
    if (synthetic) {
      drawVehicles(synthetic, 0, synthetic.x.length);
      return;
    }
    if (!frames.t.length) return;
    drawVehicles(cols, frames.begin[frame], frames.begin[frame + 1]);
    if (selected >= 0) {
      const row = rowOf(selected);
      if (row >= 0) {
        const [sx, sy] = P.toScreen(view, cols.x[row], cols.y[row]);
        ctx.beginPath();
        ctx.arc(sx, sy, 9, 0, 2 * Math.PI);
        ctx.strokeStyle = '#ff0000';
        ctx.lineWidth = 2;
        ctx.stroke();
      }
    }
    label.textContent = 't = ' + simTime.toFixed(1) + ' s, ' + (frames.begin[frame + 1] - frames.begin[frame]) + ' vehicles';
    slider.value = String(frame);
    showInfo();
  }

  // The row of vehicle k in the current record, -1 if it is not in it.
  function rowOf(k) {
    for (let r = frames.begin[frame]; r < frames.begin[frame + 1]; r++) if (cols.vehicle[r] === k) return r;
    return -1;
  }

  function seek(t) {
    simTime = t;
    frame = P.lastAtOrBefore(frames.t, t);
  }

  function showInfo() {
    if (selected < 0) { info.style.display = 'none'; return; }
    info.style.display = 'block';
    const row = rowOf(selected);
    const id = data.vehicle_ids[selected];
    const text = document.getElementById('info-text');
    if (row < 0) {
      text.textContent = id + ': not in the network at this time';
    } else {
      const gap = cols.gap[row];
      const role = data.role_names[cols.role[row]];
      text.textContent = id + ' (' + data.class_names[cols.cls[row]] + '): ' + cols.speed[row].toFixed(2) + ' m/s, ' +
        cols.accel[row].toFixed(2) + ' m/s², gap ' + (isNaN(gap) ? '-' : gap.toFixed(1) + ' m') +
        (cols.platoon[row] >= 0 ? ', platoon ' + cols.platoon[row] + ' (' + role + ')' : '');
    }
    drawChart();
  }

  function drawChart() {
    if (!index) index = P.rowsByVehicle(cols.vehicle, data.vehicle_ids.length);
    const s = P.speedSeries(index, cols, selected);
    const w = chart.width, h = chart.height;
    cctx.fillStyle = '#ffffff';
    cctx.fillRect(0, 0, w, h);
    if (!s.t.length) return;
    const t0 = s.t[0], t1 = Math.max(s.t[s.t.length - 1], t0 + 1);
    const vmax = Math.max(1, ...s.v);
    cctx.beginPath();
    for (let i = 0; i < s.t.length; i++) {
      const x = 30 + (w - 40) * (s.t[i] - t0) / (t1 - t0), y = h - 20 - (h - 30) * s.v[i] / vmax;
      if (i === 0) cctx.moveTo(x, y); else cctx.lineTo(x, y);
    }
    cctx.strokeStyle = '#4060a0';
    cctx.lineWidth = 1.5;
    cctx.stroke();
    const xt = 30 + (w - 40) * (simTime - t0) / (t1 - t0);
    cctx.beginPath();
    cctx.moveTo(xt, 10);
    cctx.lineTo(xt, h - 20);
    cctx.strokeStyle = '#e00000';
    cctx.lineWidth = 1;
    cctx.stroke();
    cctx.fillStyle = '#000000';
    cctx.font = '10px sans-serif';
    cctx.fillText(vmax.toFixed(1) + ' m/s', 2, 12);
    cctx.fillText(t0.toFixed(0) + ' s', 30, h - 6);
    cctx.fillText(t1.toFixed(0) + ' s', w - 40, h - 6);
  }

  function tick(now) {
    if (!playing) return;
    const dt = last ? (now - last) / 1000 : 0;
    last = now;
    const end = frames.t[frames.t.length - 1];
    seek(Math.min(simTime + dt * Number(speedSelect.value), end));
    draw();
    if (simTime >= end) { setPlaying(false); return; }
    requestAnimationFrame(tick);
  }

  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? 'pause' : 'play';
    last = 0;
    if (on) requestAnimationFrame(tick);
  }

  // A benchmark (docs/performance.md): n vehicles spread over the lanes, drawn `frames` times.
  function bench(n, count) {
    const lanes = data.lanes.filter((l) => l.shape.length > 1 && !l.internal);
    synthetic = { x: new Float32Array(n), y: new Float32Array(n), angle: new Float32Array(n), cls: new Int16Array(n),
                  role: new Int8Array(n) };
    for (let i = 0; i < n; i++) {
      const l = lanes[i % lanes.length], f = (Math.floor(i / lanes.length) * 0.618) % 1;
      const [x0, y0] = l.shape[0], [x1, y1] = l.shape[l.shape.length - 1];
      synthetic.x[i] = x0 + f * (x1 - x0);
      synthetic.y[i] = y0 + f * (y1 - y0);
      synthetic.angle[i] = (Math.atan2(x1 - x0, y1 - y0) * 180 / Math.PI + 360) % 360;
      synthetic.cls[i] = i % Math.max(1, data.class_names.length);
      synthetic.role[i] = i % 3;
    }
    const start = performance.now();
    for (let k = 0; k < count; k++) {
      draw();
      ctx.getImageData(0, 0, 1, 1);  // wait until the frame is drawn
    }
    const ms = (performance.now() - start) / count;
    document.body.dataset.benchMs = ms.toFixed(3);
    document.title = 'bench ' + n + ' vehicles: ' + ms.toFixed(3) + ' ms per frame';
  }

  // Controls.
  slider.max = String(Math.max(0, frames.t.length - 1));
  slider.addEventListener('input', () => { frame = Number(slider.value); simTime = frames.t[frame]; draw(); });
  playButton.addEventListener('click', () => setPlaying(!playing));
  speedSelect.addEventListener('change', () => { last = 0; });
  let drag = null;
  canvas.addEventListener('mousedown', (e) => { drag = { x: e.clientX, y: e.clientY, moved: false }; });
  window.addEventListener('mouseup', (e) => {
    if (drag && !drag.moved && frames.t.length) {
      const r = P.hitTest(cols, frames.begin[frame], frames.begin[frame + 1], view, e.clientX, e.clientY, 10);
      selected = r >= 0 ? cols.vehicle[r] : -1;
      draw();
    }
    drag = null;
  });
  window.addEventListener('mousemove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) > 2) drag.moved = true;
    if (!drag.moved) return;
    view = { scale: view.scale, ox: view.ox + dx, oy: view.oy + dy };
    drag.x = e.clientX;
    drag.y = e.clientY;
    draw();
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    view = P.zoomAt(view, Math.exp(-e.deltaY * 0.0015), e.clientX, e.clientY);
    draw();
  }, { passive: false });
  window.addEventListener('resize', () => { resize(); draw(); });

  resize();
  if (hash.speed) speedSelect.value = String(hash.speed);
  if (hash.t !== undefined) seek(hash.t);
  if (hash.vehicle !== undefined) selected = hash.vehicle;
  if (hash.bench) bench(hash.bench, hash.frames || 60);
  else draw();
  document.body.dataset.ready = '1';
})();
