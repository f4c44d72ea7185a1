// Hands and handedness in the emulated Quest 3 (classroom.md: "With hand tracking: the pen is the
// right index fingertip, pinch presses"; either handedness a setting). (1) IWER's tracked hands: the
// server's pen is the right index fingertip's joint pose (read apart, from the session's own frame)
// mapped, not the hand's ray; a pinch is the primary button and selects the helix. (2) ?hand=left with
// controllers: the left controller is the pen, the right grip holds the PIP; the page's toggle
// switches the hand and the page remembers it across reloads.
import { runTest, waitFor, near } from './lib/harness.mjs';
import { checkPrerequisites, HELIX_CURVATURE } from './lib/paths.mjs';
import { startServerFor } from './lib/server.mjs';
import { TeacherApi } from './lib/api.mjs';
import { launchBrowser } from './lib/browser.mjs';
import { waitForObjects } from './lib/student.mjs';
import { THREE, PlacementRef, PEN_IN_RAY, openHeadset, setDevice, expectedPen, waitForPen } from './lib/headset.mjs';

const { Vector3, Quaternion } = THREE;
const IDENTITY = new PlacementRef();
const GIVEN = ['A', 'B', 'ax', 'Q', 'h', 'P'];

/** The right hand's index fingertip and target ray, read in one XR frame of the page's session. */
async function readRightHand(page) {
  return page.evaluate(async () => {
    const session = window.c3dXR.device.activeSession;
    const space = await session.requestReferenceSpace('local-floor');
    return new Promise((resolve) => session.requestAnimationFrame((time, frame) => {
      const source = [...frame.session.inputSources].find((s) => s.handedness === 'right' && s.hand);
      if (!source) { resolve(null); return; }
      const pose = (space0, base) => {
        const p = base === 'joint' ? frame.getJointPose(space0, space) : frame.getPose(space0, space);
        const { position: a, orientation: o } = p.transform;
        return { position: [a.x, a.y, a.z], quaternion: [o.x, o.y, o.z, o.w] };
      };
      const tip = source.hand.get('index-finger-tip');
      const local = frame.getJointPose(tip, source.targetRaySpace).transform.position;
      resolve({ tip: pose(tip, 'joint'), ray: pose(source.targetRaySpace), tipInRay: [local.x, local.y, local.z] });
    }));
  });
}

const penOfTip = (tip) => IDENTITY.xrToWorld(new Vector3(...tip.position), new Quaternion(...tip.quaternion).multiply(PEN_IN_RAY));

await runTest('headset: hand tracking (the index fingertip is the pen, a pinch presses) and the left hand as the pen', async (t) => {
  checkPrerequisites();
  const server = await startServerFor(t, { exercises: [HELIX_CURVATURE] });
  const api = new TeacherApi(server);
  const room = await api.createRoom('hands', 'helix-curvature');
  const browser = await launchBrowser();
  t.cleanup(() => browser.close());

  // (1) Tracked hands, right-handed.
  const page = await browser.newPage(t.log);
  await openHeadset(page, server, room.code, 'kim');
  await waitForObjects(page, GIVEN);
  await page.evaluate(() => { window.c3dXR.device.primaryInputMode = 'hand'; });
  await waitFor(page, 'the page reading a tracked hand as the pen', () => window.c3dXR.input.pen?.hand === true && window.c3dXR.input.pip?.hand === true);
  const handAt = new Vector3(0.05, 1.1, -0.35);
  await setDevice(page, 'hand:right', handAt, new Quaternion());
  await setDevice(page, 'hand:left', new Vector3(-0.4, 1.0, -0.3), new Quaternion());
  const read = await waitFor(page, 'the hand at its new place', (x) => {
    const p = window.c3dXR.input.pen?.pos;
    return p && Math.abs(p[0] - x) < 0.2 && p;
  }, [handAt.x]);
  t.check(Array.isArray(read), 'the pen follows the right hand');
  const hand = await readRightHand(page);
  t.check(hand !== null, 'the session has a tracked right hand');
  const tipToRay = Math.hypot(...hand.tip.position.map((v, i) => v - hand.ray.position[i]));
  t.check(tipToRay > 0.02, 'the index fingertip is not the hand\'s ray origin (what the pen must not be)', `${tipToRay} m apart`);
  const expected = penOfTip(hand.tip);
  const own = await waitForPen(page, expected.position.toArray(), 0, 'fingertip pen');
  const e = expected.quaternion;
  t.check(near(own.pen.rot, [e.w, e.x, e.y, e.z], 1e-6) || near(own.pen.rot, [-e.w, -e.x, -e.y, -e.z], 1e-6),
    'the pen\'s +x along the finger (the joint\'s -z)', JSON.stringify(own.pen.rot));

  // A pinch is the primary button.
  await page.evaluate(() => window.c3dXR.device.hands.right.updatePinchValue(1));
  await waitFor(page, 'the pinch at the server as button 1', () => window.c3d.users().find((u) => u.index === window.c3d.user)?.buttons === 1);
  const pinched = await readRightHand(page);
  await page.evaluate(() => window.c3dXR.device.hands.right.updatePinchValue(0));
  await waitFor(page, 'the pinch let go', () => window.c3d.users().find((u) => u.index === window.c3d.user)?.buttons === 0);
  t.check(await page.evaluate(() => window.c3d.selection().length === 0), 'a pinch in empty space selects nothing');

  // Pinch-select the helix: the pinched fingertip on a point of h clear of the given points.
  const target = await page.evaluate(() => {
    const c3d = window.c3d;
    const avoid = ['A', 'B', 'Q', 'P'].map((p) => c3d.samplePoints(p)[0]);
    const d = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    return c3d.samplePoints('h').slice(1).find((p) => avoid.every((q) => d(p, q) > 0.06));
  });
  const targetXr = IDENTITY.worldToXr(target);   // not placed: the identity
  const handForPinch = targetXr.clone().sub(new Vector3(...pinched.tipInRay));
  await setDevice(page, 'hand:right', handForPinch, new Quaternion());
  await waitFor(page, 'the hand over h', (x) => Math.abs((window.c3dXR.input.pen?.pos[0] ?? 1e9) - x) < 0.1, [target[0]]);
  await page.evaluate(() => window.c3dXR.device.hands.right.updatePinchValue(1));
  await waitFor(page, 'the pinch pressed on h', () => window.c3d.users().find((u) => u.index === window.c3d.user)?.buttons === 1);
  await page.evaluate(() => window.c3dXR.device.hands.right.updatePinchValue(0));
  const selection = await waitFor(page, 'h selected by the pinch', () => window.c3d.selection().includes('h') && window.c3d.selection());
  t.check(JSON.stringify(selection) === '["h"]', 'the pinch on h selected h', JSON.stringify(selection));
  await page.close();

  // (2) Left-handed, controllers.
  const left = await browser.newPage(t.log);
  await openHeadset(left, server, room.code, 'lea', { hand: 'left' });
  t.check(await left.evaluate(() => window.c3dXR.hand) === 'left', '?hand=left: the pen is in the left hand');
  const penAt = new Vector3(-0.2, 1.2, -0.4);
  const penQuat = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), 0.3);
  await setDevice(left, 'left', penAt, penQuat);
  await setDevice(left, 'right', new Vector3(0.4, 1.0, -0.3), new Quaternion());
  const pen = expectedPen(IDENTITY, penAt, penQuat);
  const leftOwn = await waitForPen(left, pen.position.toArray(), null, 'left controller\'s pen');
  const lq = pen.quaternion;
  t.check(near(leftOwn.pen.rot, [lq.w, lq.x, lq.y, lq.z], 1e-6) || near(leftOwn.pen.rot, [-lq.w, -lq.x, -lq.y, -lq.z], 1e-6),
    'the server\'s pen is the left controller\'s ray mapped, rotation too (1e-6)', JSON.stringify(leftOwn.pen.rot));
  const pipBefore = await waitFor(left, 'the PIP from the right grip', () => window.c3d.users().find((u) => u.index === window.c3d.user)?.pip?.pos);
  await setDevice(left, 'right', new Vector3(0.5, 1.0, -0.3), new Quaternion());
  const pipAfter = await waitFor(left, 'the PIP following the right grip', (x) => {
    const p = window.c3d.users().find((u) => u.index === window.c3d.user)?.pip?.pos;
    return p && Math.abs(p[0] - x) < 1e-6 && p;
  }, [pipBefore[0] + 0.1]);
  t.check(near(pipAfter, [pipBefore[0] + 0.1, pipBefore[1], pipBefore[2]], 1e-6), 'moving the right controller 10 cm along x moves the PIP 10 cm along world x', JSON.stringify([pipBefore, pipAfter]));

  // The page remembers the hand (no ?hand in the address now); its toggle (on the page, before
  // entering: an immersive session covers the page) switches it, and that is remembered too.
  const plain = new URL(server.url);
  plain.searchParams.set('code', room.code);
  plain.searchParams.set('name', 'lea');
  plain.searchParams.set('emulate', 'quest3');
  const reload = async () => {
    await left.goto(plain.href, { waitUntil: 'load' });
    await waitFor(left, 'the page again, its hand toggle shown', () => window.c3dXR?.device && window.c3d.state === 'open' && !document.querySelector('#hand').hidden);
    return left.evaluate(() => ({ hand: window.c3dXR.hand, button: document.querySelector('#hand').textContent }));
  };
  const remembered = await reload();
  t.check(remembered.hand === 'left' && /left/.test(remembered.button), 'reloaded without ?hand: still left, and the button says so', JSON.stringify(remembered));
  await left.bringToFront();
  await left.click('#hand');
  const switched = await left.evaluate(() => ({ hand: window.c3dXR.hand, button: document.querySelector('#hand').textContent }));
  t.check(switched.hand === 'right' && /right/.test(switched.button), 'the toggle puts the pen in the right hand, and says so', JSON.stringify(switched));
  const again = await reload();
  t.check(again.hand === 'right', 'reloaded: right (remembered)', JSON.stringify(again));
  await left.evaluate(async () => { await window.c3dXR.enter('immersive-ar'); });
  await setDevice(left, 'right', penAt, penQuat);
  const after = await waitForPen(left, pen.position.toArray(), null, 'right controller\'s pen after the toggle');
  t.check(near(after.pen.pos, pen.position.toArray(), 1e-6), 'after the toggle the right controller is the pen', JSON.stringify(after.pen.pos));
  t.check(left.errors.length === 0, 'no uncaught error in the page', left.errors.join('; '));
});
