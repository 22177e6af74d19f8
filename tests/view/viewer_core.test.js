// The viewer's logic (src/view/assets/viewer_core.js), with node's test runner:
//   node --test tests/view/
// Values come from the definitions: a transform that fits a box, binary search over record
// times, the last signal change at or before a time, a hit test by distance.
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const P = require('../../src/view/assets/viewer_core.js');

test('decode gives back the typed array that was encoded', () => {
  const f = new Float32Array([1.5, -2.25, 1e6]);
  const b64 = Buffer.from(f.buffer).toString('base64');
  assert.deepEqual(Array.from(P.decode(b64, Float32Array)), [1.5, -2.25, 1e6]);
  const i = new Int16Array([-3, 7]);
  assert.deepEqual(Array.from(P.decode(Buffer.from(i.buffer).toString('base64'), Int16Array)), [-3, 7]);
});

test('lastAtOrBefore finds the record in force at a time', () => {
  const ts = [1, 2, 3, 5];
  assert.equal(P.lastAtOrBefore(ts, 0.5), 0);  // before the first: the first
  assert.equal(P.lastAtOrBefore(ts, 1), 0);
  assert.equal(P.lastAtOrBefore(ts, 2.9), 1);
  assert.equal(P.lastAtOrBefore(ts, 4.99), 2);
  assert.equal(P.lastAtOrBefore(ts, 5), 3);
  assert.equal(P.lastAtOrBefore(ts, 100), 3);
  assert.equal(P.lastAtOrBefore([], 3), 0);
});

test('signalStatesAt takes the last change of each signal at or before t', () => {
  const changes = { t: [0, 0, 26, 30, 60], id: [0, 1, 0, 1, 0], state: ['Gr', 'rG', 'yr', 'Gy', 'Gr'] };
  assert.deepEqual(P.signalStatesAt(changes, 2, 0), ['Gr', 'rG']);
  assert.deepEqual(P.signalStatesAt(changes, 2, 29.9), ['yr', 'rG']);
  assert.deepEqual(P.signalStatesAt(changes, 2, 30), ['yr', 'Gy']);
  assert.deepEqual(P.signalStatesAt(changes, 3, 61), ['Gr', 'Gy', '']);
});

test('stateColor follows SUMO letters', () => {
  assert.equal(P.stateColor('G'), '#00b000');
  assert.equal(P.stateColor('r'), '#e00000');
  assert.equal(P.stateColor('y'), '#f0c000');
  assert.equal(P.stateColor('O'), '#808080');
  assert.equal(P.stateColor(''), '#808080');
});

test('fitView fits the box, centred, north up', () => {
  const b = { x0: 0, y0: 0, x1: 100, y1: 50 };
  const v = P.fitView(b, 220, 220, 10);
  assert.equal(v.scale, 2);  // 200 px for 100 m wide; 50 m high fits
  assert.deepEqual(P.toScreen(v, 0, 0), [10, 160]);
  assert.deepEqual(P.toScreen(v, 100, 50), [210, 60]);
  const [x, y] = P.toMap(v, 110, 110);
  assert.ok(Math.abs(x - 50) < 1e-12 && Math.abs(y - 25) < 1e-12);
});

test('zoomAt keeps the point under the cursor', () => {
  const v = { scale: 2, ox: 10, oy: 160 };
  const z = P.zoomAt(v, 3, 50, 80);
  const before = P.toMap(v, 50, 80), after = P.toMap(z, 50, 80);
  assert.ok(Math.abs(before[0] - after[0]) < 1e-12 && Math.abs(before[1] - after[1]) < 1e-12);
  assert.equal(z.scale, 6);
});

test('hitTest picks the nearest vehicle within the radius', () => {
  const v = { scale: 1, ox: 0, oy: 100 };
  const cols = { x: [10, 20, 50], y: [90, 90, 50] };  // screen (10, 10), (20, 10), (50, 50)
  assert.equal(P.hitTest(cols, 0, 3, v, 18, 11, 10), 1);
  assert.equal(P.hitTest(cols, 0, 3, v, 11, 10, 10), 0);
  assert.equal(P.hitTest(cols, 0, 3, v, 90, 90, 10), -1);
  assert.equal(P.hitTest(cols, 0, 1, v, 18, 11, 10), 0);  // only the rows of the record
});

test('rowsByVehicle and speedSeries give each vehicle its records in time order', () => {
  const vehicle = new Int32Array([0, 1, 0, 2, 1, 0]);
  const cols = { t: [1, 1, 2, 2, 3, 3], speed: [10, 5, 11, 7, 6, 12] };
  const index = P.rowsByVehicle(vehicle, 3);
  assert.deepEqual(P.speedSeries(index, cols, 0), { t: [1, 2, 3], v: [10, 11, 12] });
  assert.deepEqual(P.speedSeries(index, cols, 1), { t: [1, 3], v: [5, 6] });
  assert.deepEqual(P.speedSeries(index, cols, 2), { t: [2], v: [7] });
});

test('bodyPath outlines the body behind the front along the heading, on the screen', () => {
  // heading east (pi / 2): the rear is 5 m west of the front, the width across north-south;
  // view: 2 px per m, map (0, 0) at screen (100, 100)
  const points = [];
  const path = { moveTo: (x, y) => points.push([x, y]), lineTo: (x, y) => points.push([x, y]), closePath: () => points.push('close') };
  P.bodyPath(path, { scale: 2, ox: 100, oy: 100 }, 100, 0, Math.PI / 2, 5, 2);
  const r = (p) => [Math.round(p[0] * 1e9) / 1e9, Math.round(p[1] * 1e9) / 1e9];
  assert.deepEqual(points.slice(0, 4).map(r), [[300, 102], [300, 98], [290, 98], [290, 102]]);
  assert.equal(points[4], 'close');
});

test('parseHash reads numbers and ignores the rest', () => {
  assert.deepEqual(P.parseHash('#t=12.5&speed=2&x=abc&bench=10000'), { t: 12.5, speed: 2, bench: 10000 });
  assert.deepEqual(P.parseHash(''), {});
});
