// The headset's whole task (issue: "the end-to-end test"): in the emulated Quest 3 a student enters
// immersive-ar, places the world on the table's mark, and with controller poses and trigger presses
// alone selects the helix h and its point P, opens Diffgeo on the PIP, presses curvature_circle and
// drags P along h; the connection drops in the middle and the session goes on as the same user. Then
// the room's journal grades `correct`, replays with --verify, renders from hmd0, and every journaled
// pen and head sample is the emulated pose mapped to the world (within 1e-6 m and 1e-6 in the
// quaternion).
import { runTest, waitFor, near } from './lib/harness.mjs';
import { checkPrerequisites, HELIX_CURVATURE } from './lib/paths.mjs';
import { startServerFor } from './lib/server.mjs';
import { TeacherApi } from './lib/api.mjs';
import { launchBrowser } from './lib/browser.mjs';
import { waitForObjects } from './lib/student.mjs';
import { THREE, PlacementRef, expectedPen, setDevice, ownEntry, openHeadset } from './lib/headset.mjs';
import { HeadsetStudent } from './lib/headset_student.mjs';
import { downloadJournal, gradeTasks, replayVerify, exportRecords, eventData, renderSnapshot, drawnPixels } from './lib/journal_tools.mjs';

const { Vector3, Quaternion } = THREE;
const GIVEN = ['A', 'B', 'ax', 'Q', 'h', 'P'];
const POINTS = ['A', 'B', 'Q', 'P'];
// The room (XR coordinates of the emulated headset, y up): the table's mark 75 cm high and 50 cm
// ahead, the student's eyes 70 cm above the table, the PIP held at the left.
const MARK = new Vector3(0, 0.75, -0.5);
const HEAD = { position: new Vector3(0, 1.45, 0.05), quaternion: new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), -0.6) };
const PIP_GRIP = { position: new Vector3(-0.45, 1.0, -0.3), quaternion: new Quaternion() };

const helixAt = (sigma) => [0.15 * Math.cos(sigma), 0.15 * Math.sin(sigma), 0.04 * sigma];
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const quatError = (a, b) => Math.min(Math.max(...a.map((v, i) => Math.abs(v - b[i]))), Math.max(...a.map((v, i) => Math.abs(v + b[i]))));

/** A vertex of h's drawing clear of every point (the server picks points first). */
async function helixSpot(page, clear) {
  return page.evaluate((points, clear) => {
    const c3d = window.c3d;
    const avoid = points.map((p) => c3d.samplePoints(p)[0]);
    const d = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    return c3d.samplePoints('h').slice(1).find((p) => avoid.every((q) => d(p, q) > clear)) ?? null;
  }, POINTS, clear);
}

await runTest('headset: the helix curvature circle with controllers alone, placed, dropped, graded, replayed, rendered', async (t) => {
  checkPrerequisites({ grader: true, tools: true });
  const server = await startServerFor(t, { exercises: [HELIX_CURVATURE] });
  const api = new TeacherApi(server);
  const room = await api.createRoom('helix in AR', 'helix-curvature');
  const browser = await launchBrowser();
  t.cleanup(() => browser.close());
  const page = await browser.newPage(t.log);
  const user = await openHeadset(page, server, room.code, 'hana');   // immersive-ar, or it throws
  t.check(user === 0, 'hana is user 0 (hmd0, pen0, pip0)', String(user));
  await waitForObjects(page, GIVEN);

  await setDevice(page, 'head', HEAD.position, HEAD.quaternion);
  await setDevice(page, 'left', PIP_GRIP.position, PIP_GRIP.quaternion);
  const student = new HeadsetStudent(page);
  await student.noteCurrentPose();   // the controller where IWER starts it, until the test moves it

  // Placing: the tip on the mark, the pen (ray) pointing away from the student along XR -z.
  const placed = await student.place(MARK, 'left');
  t.check(near(placed.pos, [0, 0.5, 0.75], 1e-6), 'the world\'s origin is the mark: XR (0, 0.75, -0.5) turned to (0, 0.5, 0.75)', JSON.stringify(placed.pos));
  t.check(near(placed.rot, [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 1e-6), 'the world\'s x axis along the pen (the turned frame\'s +y: 90 degrees about z)', JSON.stringify(placed.rot));
  t.check(JSON.stringify(await page.evaluate(() => window.c3d.selection())) === '[]', 'the placing press selected nothing');
  const commandsBefore = Object.keys(await page.evaluate(() => window.c3d.objects())).length;
  t.check(commandsBefore === GIVEN.length, 'the placing press made nothing', String(commandsBefore));

  // The head after the placement: where the server has it is the emulated head mapped.
  const head = student.placement.xrToWorld(HEAD.position, HEAD.quaternion);
  const hmd = await waitFor(page, 'the server\'s head after the placement', (p) => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    return own?.hmd && own.hmd.pos.every((v, i) => Math.abs(v - p[i]) < 1e-6) && own.hmd;
  }, [head.position.toArray()]);
  t.check(near(hmd.pos, [-0.55, 0, 0.7], 1e-6), 'the head is 55 cm behind the mark (world x back along the pen), 70 cm above it', JSON.stringify(hmd.pos));

  // Select h, drop the connection, then P.
  const onHelix = await helixSpot(page, 0.06);
  t.check(Array.isArray(onHelix), 'a spot on h clear of the points', JSON.stringify(onHelix));
  await student.select('h', onHelix);
  await page.evaluate(() => window.c3d.dropConnection());
  await waitFor(page, 'the second connection open', () => window.c3d.connections === 2 && window.c3d.state === 'open');
  const framesAtDrop = await page.evaluate(() => window.c3dXR.frames);
  await waitFor(page, 'XR frames going on after the drop', (n) => window.c3dXR.frames > n + 5 && window.c3dXR.mode === 'immersive-ar', [framesAtDrop]);
  t.check(await page.evaluate(() => window.c3d.user) === 0, 'after the drop hana is user 0 again');
  const kept = await waitFor(page, 'the selection and placement after the drop', () => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    return own?.placement && window.c3d.selection().length > 0 && { selection: window.c3d.selection(), placement: own.placement };
  });
  t.check(JSON.stringify(kept.selection) === '["h"]', 'the server kept the selection [h]', JSON.stringify(kept.selection));
  t.check(JSON.stringify(kept.placement) === JSON.stringify(placed), 'the server kept the placement', JSON.stringify(kept.placement));
  const pAt = await page.evaluate(() => window.c3d.object('P').draw.point);
  await student.select('P', pAt);
  t.check(JSON.stringify(await page.evaluate(() => window.c3d.selection())) === '["h","P"]', 'selected [h, P]');

  // The PIP: Diffgeo, curvature_circle.
  await student.openMenu('Diffgeo');
  const circle = await student.pressOperation('curvature_circle');
  t.check(circle.kind === 'circle', 'curvature_circle made a circle', JSON.stringify(circle));
  const status = await page.evaluate(() => window.c3d.status());
  t.check(/created/.test(status.text) && !status.error, 'the status line says what was created', JSON.stringify(status));

  // Drag P along h: pressed right on P, the tip moved along h (its closed form: Q = (0.15, 0, 0)
  // turned by sigma about z and raised 0.04 sigma), released.
  const sigma0 = Math.atan2(pAt[1], pAt[0]);
  t.check(dist(pAt, helixAt(sigma0)) < 1e-6, 'P is on h at sigma = atan2(y, x)', `${JSON.stringify(pAt)} vs ${JSON.stringify(helixAt(sigma0))}`);
  const path = [1, 2, 3, 4, 5].map((s) => helixAt(sigma0 + 0.15 * s));
  await student.tipTo(pAt);
  await waitFor(page, 'the highlight on P', () => window.c3d.highlight() === 'P');
  await student.trigger(1);
  for (const target of path) {
    await student.tipTo(target, 1);
    await waitFor(page, 'P following the pen along h', (w) => {
      const p = window.c3d.object('P')?.draw?.point;
      return p && Math.hypot(p[0] - w[0], p[1] - w[1], p[2] - w[2]) < 1e-3;
    }, [target], 10000).catch(async (e) => { throw new Error(`${e.message}; P at ${JSON.stringify(await page.evaluate(() => window.c3d.object('P')?.draw?.point))}`); });
  }
  await student.trigger(0);
  const pEnd = await page.evaluate(() => window.c3d.object('P').draw.point);
  t.check(dist(pEnd, path.at(-1)) < 1e-3 && dist(pEnd, pAt) > 0.05, 'P was dragged along h', `${JSON.stringify(pAt)} -> ${JSON.stringify(pEnd)}`);
  t.check(page.errors.length === 0, 'no uncaught error in the page', page.errors.join('; '));
  const pose = await page.evaluate(() => window.c3dXR.input.pen);
  t.check(pose && near(pose.pos, expectedPen(student.placement, student.poses.at(-1).position, student.poses.at(-1).quaternion).position.toArray(), 1e-6),
    'the page\'s own pen is the last emulated pose mapped');

  // After class: the journal.
  const journal = await downloadJournal(api, room.room);
  const tasks = gradeTasks(HELIX_CURVATURE, journal);
  const task = tasks.find((x) => x.name === 'circle of curvature at P');
  t.check(task?.status === 'correct', 'c3d-grade: "circle of curvature at P" is correct', JSON.stringify(task));
  t.check(task?.object?.id === undefined || task.object.id === circle.id, `judged on ${circle.id}`, JSON.stringify(task?.object));
  const replay = replayVerify(journal);
  t.check(replay.status === 0, 'c3d replay --verify passes on the room\'s journal', replay.output.slice(-400));
  const { png, path: pngPath } = renderSnapshot(journal, 'hmd0');
  t.log(`hmd0 at the end: ${pngPath}`);
  t.check(png.width === 320 && png.height === 200 && drawnPixels(png) > 500, 'c3d-sim replay --view hmd0 renders what hana saw', `${png.width}x${png.height}, ${drawnPixels(png)} drawn pixels`);

  // Every journaled pen0 and hmd0 sample is an emulated pose mapped with the placement in force.
  const records = exportRecords(journal);
  const placeAt = records.find((r) => eventData(r, 'class_placement'))?.t;
  t.check(Number.isFinite(placeAt), 'the journal holds the placement event', String(placeAt));
  const identity = new PlacementRef();
  const candidates = (t0, map) => (t0 < placeAt ? [identity] : t0 > placeAt ? [student.placement] : [identity, student.placement]).map(map);
  let worstPen = 0;
  let worstHead = 0;
  let pens = 0;
  let heads = 0;
  for (const r of records) {
    const s = r.sample;
    if (!s) continue;
    if (s.device === 'pen0') {
      pens += 1;
      const errors = candidates(r.t, (pl) => student.poses.map(({ position, quaternion }) => {
        const e = expectedPen(pl, position, quaternion);
        return Math.max(dist(s.pos, e.position.toArray()), quatError(s.rot, [e.quaternion.w, e.quaternion.x, e.quaternion.y, e.quaternion.z]));
      })).flat();
      worstPen = Math.max(worstPen, Math.min(...errors));
    } else if (s.device === 'hmd0' && r.t > placeAt) {
      heads += 1;
      const e = student.placement.xrToWorld(HEAD.position, HEAD.quaternion);
      // The head before setDevice moved it is IWER's default pose; after it, HEAD.
      worstHead = Math.max(worstHead, Math.max(dist(s.pos, e.position.toArray()), quatError(s.rot, [e.quaternion.w, e.quaternion.x, e.quaternion.y, e.quaternion.z])));
    }
  }
  t.log(`journal: ${pens} pen0 samples, ${heads} hmd0 samples after the placement; worst errors ${worstPen.toExponential(2)}, ${worstHead.toExponential(2)}`);
  t.check(pens > 20 && worstPen <= 1e-6, 'every journaled pen0 sample is an emulated controller pose mapped (1e-6)', `${pens} samples, worst ${worstPen}`);
  t.check(heads > 20 && worstHead <= 1e-6, 'every journaled hmd0 sample after the placement is the emulated head mapped (1e-6)', `${heads} samples, worst ${worstHead}`);
  const own = await page.evaluate(ownEntry);
  t.check(own?.connected === true, 'hana is connected at the end');
});
