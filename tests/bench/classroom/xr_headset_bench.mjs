// Headset figures in the emulated Quest 3 (docs/benchmarks.md, "Classroom (headset)"):
// (1) latency from setting a controller pose to the first XR frame that shows the server's highlight
//     it caused (both read from performance.now() in the page: the pose set, then the frame after
//     whose render the own user's highlight changed, which needs the server's echo), and to the
//     arrival of the server's message with that highlight;
// (2) what an XR frame costs in the page (tracking, sending, both eyes' render calls) and the frames'
//     spacing, with the 6 objects of the helix exercise and with a 200-object construction.
// Under emulation the spacing is bound by SwiftShader: IWER's frame loop starts each frame with a
// WebGL getParameter, which waits until the software rasteriser has finished the previous frame.
// Usage: node tests/bench/classroom/xr_headset_bench.mjs [--rounds N] [--seconds S]
// (C3D_CLASS_BINARY and C3D_WEB_ROOT as for the browser tests).
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir, loadavg } from 'node:os';
import { join } from 'node:path';
import { checkPrerequisites, HELIX_CURVATURE } from '../../classroom/web/lib/paths.mjs';
import { startServer } from '../../classroom/web/lib/server.mjs';
import { TeacherApi } from '../../classroom/web/lib/api.mjs';
import { launchBrowser } from '../../classroom/web/lib/browser.mjs';
import { waitFor } from '../../classroom/web/lib/harness.mjs';
import { waitForObjects } from '../../classroom/web/lib/student.mjs';
import { THREE, PlacementRef, openHeadset, setDevice, controllerForTip } from '../../classroom/web/lib/headset.mjs';

const arg = (name, fallback) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const ROUNDS = arg('--rounds', 40);
const SECONDS = arg('--seconds', 8);

/** An exercise whose given construction has 200 objects of every drawn kind. */
function twoHundredObjects() {
  const given = [];
  const id = (i) => `X${i}`;
  for (let i = 0; i < 80; ++i) {
    given.push({ op: 'point', id: id(i), at: [((i % 10) - 4.5) * 0.08, (Math.floor(i / 10) - 3.5) * 0.08, 0.05 + 0.04 * (i % 3)] });
  }
  for (let i = 0; i < 40; ++i) given.push({ op: 'line', id: `L${i}`, through: [id(2 * i), id(2 * i + 1)] });
  for (let i = 0; i < 30; ++i) given.push({ op: 'midpoint', id: `M${i}`, of: [id(i), id(i + 41)] });   // half a cell off the grid: no midpoint on a grid point
  for (let i = 0; i < 20; ++i) given.push({ op: 'circle', id: `C${i}`, through: [id(i), id(i + 21), id(i + 52)] });
  for (let i = 0; i < 10; ++i) given.push({ op: 'sphere', id: `S${i}`, center: id(70 + i), radius: 0.03 });
  for (let i = 0; i < 10; ++i) given.push({ op: 'plane', id: `E${i}`, through: [id(i), id(i + 11), id(i + 30)] });
  for (let i = 0; i < 10; ++i) given.push({ op: 'interpolate', id: `K${i}`, through: [id(i), id(i + 10), id(i + 20), id(i + 31), id(i + 42)] });
  const exercise = {
    exercise: 'two-hundred', title: '200 objects (benchmark)', description: 'A construction of 200 objects for frame costs.',
    given, tasks: [{ name: 'a line', points: 1, expect: { op: 'line', through: ['X0', 'X1'] } }],
    tolerance: { absolute: 1e-3, relative: 1e-3 }, vary: [], trials: 1, seed: 1,
  };
  const path = join(mkdtempSync(join(tmpdir(), 'c3d-xr-bench-')), 'two-hundred.json');
  writeFileSync(path, JSON.stringify(exercise));
  return { path, ids: given.map((g) => g.id), points: given.filter((g) => g.op === 'point') };
}

const quantiles = (values) => {
  const v = [...values].sort((a, b) => a - b);
  const q = (p) => v[Math.min(v.length - 1, Math.floor(p * v.length))];
  return { n: v.length, mean: v.reduce((a, b) => a + b, 0) / v.length, p50: q(0.5), p95: q(0.95), max: v.at(-1) };
};
const ms = (x) => (x === null || x === undefined ? '-' : x.toFixed(2));

async function frameCost(page, seconds) {
  await page.evaluate(() => window.c3dXR.resetStats());
  await new Promise((r) => setTimeout(r, seconds * 1000));
  return page.evaluate(() => window.c3dXR.stats());
}

/** Pose-to-highlight: the tip alternately on a point (highlighted) and in empty space (none). */
async function highlightLatency(page, points, rounds) {
  const placement = new PlacementRef();
  const q = new THREE.Quaternion();
  const empty = controllerForTip(placement.worldToXr([0, 0, 1.5]), q);
  const out = [];
  const echo = [];
  for (let i = 0; i < rounds; ++i) {
    const p = points[(i * 7) % points.length];
    await setDevice(page, 'right', empty, q);
    await waitFor(page, 'no highlight', () => window.c3dXR.shown.highlight === null, [], 120000);
    const tip = controllerForTip(placement.worldToXr(p.at), q).toArray();
    const t0 = await page.evaluate((tip) => {
      const c = window.c3dXR.device.controllers.right;
      const t = performance.now();
      c.position.set(tip[0], tip[1], tip[2]);
      return t;
    }, tip);
    const seen = await waitFor(page, `the highlight on ${p.id}`, (id) => window.c3dXR.shown.highlight === id && window.c3dXR.arrived.highlight === id
      && { shown: window.c3dXR.shown.at, arrived: window.c3dXR.arrived.at }, [p.id], 120000);
    out.push(seen.shown - t0);
    echo.push(seen.arrived - t0);
  }
  return { shown: quantiles(out), echo: quantiles(echo) };
}

checkPrerequisites();
const big = twoHundredObjects();
const server = await startServer({ exercises: [HELIX_CURVATURE, big.path] });
const browser = await launchBrowser();
const results = { load_before: loadavg()[0] };
try {
  const api = new TeacherApi(server);
  const helixPoints = [{ id: 'A', at: [0, 0, 0] }, { id: 'B', at: [0, 0, 0.1] }, { id: 'Q', at: [0.15, 0, 0] }];
  for (const [label, exercise, ids, points] of [['helix (6 objects)', 'helix-curvature', ['A', 'B', 'ax', 'Q', 'h', 'P'], helixPoints], ['200 objects', 'two-hundred', big.ids, big.points]]) {
    const room = await api.createRoom(label, exercise);
    const page = await browser.newPage((...a) => console.log(...a));
    await openHeadset(page, server, room.code, 'bench');
    await waitForObjects(page, ids);
    await setDevice(page, 'head', new THREE.Vector3(0, 1.2, 0.6), new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), -0.5));
    results[label] = { frames: await frameCost(page, SECONDS) };
    results[label].latency = await highlightLatency(page, points, ROUNDS);
    console.log(label, JSON.stringify(results[label]));
    await page.close();
  }
} finally {
  await browser.close();
  await server.stop();
}
results.load_after = loadavg()[0];
console.log(JSON.stringify(results, null, 1));
for (const [label, r] of Object.entries(results)) {
  if (!r?.frames) continue;
  const f = r.frames;
  console.log(`${label}: ${f.frames} frames, cost mean ${ms(f.cost.mean)} p50 ${ms(f.cost.p50)} p95 ${ms(f.cost.p95)} max ${ms(f.cost.max)} ms; interval mean ${ms(f.interval.mean)} p95 ${ms(f.interval.p95)} ms`);
  for (const [what, l] of Object.entries(r.latency ?? {})) {
    console.log(`${label}: pose -> highlight ${what === 'echo' ? 'message arrived' : 'shown'} over ${l.n} rounds: mean ${ms(l.mean)} p50 ${ms(l.p50)} p95 ${ms(l.p95)} max ${ms(l.max)} ms`);
  }
}
