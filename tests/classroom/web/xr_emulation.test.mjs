// The headset path in test mode: `/?emulate=quest3` (IWER's emulated Meta Quest 3), the session
// entered through window.c3dXR.enter('immersive-ar'); the head and the right controller set on the
// emulated device arrive at the server as the user's hmd and pen poses, mapped from XR's y-up space
// to the world by (x, y, z) -> (x, -z, y), the pen's tip 8 cm along the controller's ray and its +x
// along the ray.
import { runTest, waitFor, near } from './lib/harness.mjs';
import { checkPrerequisites } from './lib/paths.mjs';
import { startServerFor } from './lib/server.mjs';
import { TeacherApi } from './lib/api.mjs';
import { launchBrowser } from './lib/browser.mjs';
import { waitForObjects } from './lib/student.mjs';
import { GIVEN } from './lib/two_cylinders.mjs';

const ownPose = (device) => () => {
  const own = window.c3d.users().find((u) => u.index === window.c3d.user);
  return own?.[device] ?? null;
};

await runTest('headset (emulated Quest 3): head and pen poses reach the server in the world frame', async (t) => {
  checkPrerequisites();
  const server = await startServerFor(t);
  const api = new TeacherApi(server);
  const room = await api.createRoom('headset');
  const browser = await launchBrowser();
  t.cleanup(() => browser.close());
  const page = await browser.newPage(t.log);
  const url = new URL(server.url);
  url.searchParams.set('code', room.code);
  url.searchParams.set('name', 'hana');
  url.searchParams.set('emulate', 'quest3');
  await page.goto(url.href, { waitUntil: 'load' });
  await waitFor(page, 'the emulated headset and the connection', () => window.c3dXR?.device && window.c3d.state === 'open');
  await waitForObjects(page, GIVEN);
  const mode = await page.evaluate(async () => { await window.c3dXR.enter('immersive-ar'); return window.c3dXR.mode; });
  t.check(mode === 'immersive-ar', 'the session is immersive-ar', String(mode));
  await waitFor(page, 'XR frames', () => window.c3dXR.frames > 5);

  await page.evaluate(() => {
    const d = window.c3dXR.device;
    d.position.set(0.2, 1.5, 0.3);
    d.quaternion.set(0, 0, 0, 1);
    d.controllers.right.position.set(0.1, 1.2, -0.5);
    d.controllers.right.quaternion.set(0, 0, 0, 1);
  });
  const hmd = await waitFor(page, 'the server\'s hmd pose at the head', () => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    return own?.hmd && Math.abs(own.hmd.pos[2] - 1.5) < 1e-6 && own.hmd;
  });
  t.check(near(hmd.pos, [0.2, -0.3, 1.5], 1e-6), 'head (0.2, 1.5, 0.3) in XR is (0.2, -0.3, 1.5) in the world', JSON.stringify(hmd.pos));
  t.check(near(hmd.rot, [Math.SQRT1_2, Math.SQRT1_2, 0, 0], 1e-6), 'looking along XR -z is looking along world +y (90 degrees about x)', JSON.stringify(hmd.rot));
  const pen = await waitFor(page, 'the server\'s pen pose at the controller', () => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    return own?.pen && Math.abs(own.pen.pos[0] - 0.1) < 1e-6 && own.pen;
  });
  t.check(near(pen.pos, [0.1, 0.58, 1.2], 1e-6), 'the tip 8 cm along the ray: (0.1, 0.58, 1.2)', JSON.stringify(pen.pos));
  t.check(near(pen.rot, [0.5, 0.5, 0.5, 0.5], 1e-6), 'the pen\'s +x along the ray (world +y)', JSON.stringify(pen.rot));
  t.check(page.errors.length === 0, 'no uncaught error in the page', page.errors.join('; '));
});
