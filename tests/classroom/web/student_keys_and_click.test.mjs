// (a) A desktop student joins, presses keys and the pen moves (the server's `users` message shows the
// new pose), and a mouse click on a drawn point selects it (the `users` selection shows its id).
import { runTest, waitFor, near } from './lib/harness.mjs';
import { checkPrerequisites } from './lib/paths.mjs';
import { startServerFor } from './lib/server.mjs';
import { TeacherApi } from './lib/api.mjs';
import { launchBrowser } from './lib/browser.mjs';
import { openStudent, waitForObjects, ownUser, selectObject } from './lib/student.mjs';

// DesktopRig::home_pen and kStep (1 cm per key).
const HOME_PEN = [0, -0.4, 0.3];
const GIVEN = ['X0', 'X1', 'Z0', 'Z1', 'Rx', 'Rz', 'cx', 'cz', 'i', 'P'];

await runTest('student: keys move the pen, a click selects a point', async (t) => {
  checkPrerequisites();
  const server = await startServerFor(t);
  const api = new TeacherApi(server);
  const room = await api.createRoom('keys and click');
  const browser = await launchBrowser();
  t.cleanup(() => browser.close());
  const page = await browser.newPage(t.log);

  const user = await openStudent(page, server, room.code, 'alice');
  t.check(user === 0, 'the first student is user 0', `user ${user}`);
  await waitForObjects(page, GIVEN);
  t.check(true, 'the exercise\'s given objects are drawn');

  // Keys: the first starts the rig at its home poses; left moves the pen -1 cm in x, up +1 cm in y,
  // page up +1 cm in z.
  await page.focus('#view');
  await page.keyboard.press('ArrowLeft');
  const afterLeft = await waitFor(page, 'the pen 1 cm left of home', (p) => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    const pos = own?.pen?.pos;
    return pos && Math.abs(pos[0] - p[0]) < 1e-9 && Math.abs(pos[1] - p[1]) < 1e-9 && Math.abs(pos[2] - p[2]) < 1e-9 && pos;
  }, [[HOME_PEN[0] - 0.01, HOME_PEN[1], HOME_PEN[2]]]);
  t.check(near(afterLeft, [-0.01, -0.4, 0.3], 1e-9), 'left: the server\'s pen pose is (-0.01, -0.4, 0.3)', JSON.stringify(afterLeft));
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('PageUp');
  await page.keyboard.press('PageUp');
  const afterMore = await waitFor(page, 'the pen moved by up and 2 x page up', () => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    const pos = own?.pen?.pos;
    return pos && Math.abs(pos[2] - 0.32) < 1e-9 && pos;
  });
  t.check(near(afterMore, [-0.01, -0.39, 0.32], 1e-9), 'up, page up x2: the pen at (-0.01, -0.39, 0.32)', JSON.stringify(afterMore));
  const own = await ownUser(page);
  t.check(own?.pip !== null && own?.hmd !== null, 'the user has pip and hmd poses', JSON.stringify({ pip: own?.pip, hmd: own?.hmd }));

  // The mouse: a click on a drawn point selects it.
  const points = ['P', 'Rz', 'X0', 'X1', 'Z0', 'Z1', 'Rx'];
  let target = null;
  for (const id of points) {
    const hit = await page.evaluate((id) => {
      const p = window.c3d.samplePoints(id)[0];
      const s = p && window.c3d.screenOf(p);
      if (!s || s[0] < 0 || s[1] < 0 || s[0] > innerWidth || s[1] > innerHeight) return null;
      return window.c3d.pickAt(s[0], s[1])?.id ?? null;
    }, id);
    if (hit === id) { target = id; break; }
  }
  t.check(target !== null, 'a given point is visible and pickable from the home view', String(target));
  if (target) {
    await selectObject(page, target, { avoid: points.filter((p) => p !== target) });
    const selection = (await ownUser(page))?.selection;
    t.check(JSON.stringify(selection) === JSON.stringify([target]), `the server's selection is [${target}]`, JSON.stringify(selection));
    const status = await page.evaluate(() => window.c3d.status());
    t.check(!status.error, 'no error on the status line', JSON.stringify(status));
  }
  // Untrusted input: odd messages and frames do not stop the page, which goes on working.
  const junk = [null, 42, 'text', [], { type: 'object' }, { type: 'object', id: 5 }, { type: 'object', id: 'j1', draw: { point: [NaN, 0, 0] } },
    { type: 'object', id: 'j2', draw: { segment: [[0, 0], 'x'] } }, { type: 'object', id: 'j3', draw: { disc: { center: [0, 0, 0], normal: [0, 0, 0], radius: 1 } } },
    { type: 'object', id: 'j4', draw: { sphere: { center: [0, 0, 0], radius: -1 } } }, { type: 'object', id: 'j5', draw: { arrows: { origin: [0, 0, 0], axes: 'no' } } },
    { type: 'object', id: 'j6', rev: 1, draw: { binary: true } }, { type: 'object', id: 'j7', draw: { unknown: 1 } },
    { type: 'users', users: 'x' }, { type: 'users', users: [null, { user: -1 }, { user: 0, pen: { pos: [1, 2], rot: 'r' } }] },
    { type: 'pip', user: 0, widgets: [{ name: 1 }, { name: 'x', rect: [0, 0] }, null] }, { type: 'removed', ids: null },
    { type: 'removed', ids: [1, null, 'nothing'] }, { type: 'tasks', tasks: 'x' }, { type: 'welcome-not' }, { error: 'injected error' },
    { binary: btoa('C3DG') }, { binary: btoa('\x43\x33\x44\x47\x01\x00\x00\x00\xff\xff\x01\x00') }];
  // Where the server has the pen now (read before the junk, which includes a bogus pose of this user).
  const penBefore = await page.evaluate(() => window.c3d.users().find((u) => u.index === window.c3d.user)?.pen?.pos ?? null);
  await page.evaluate((junk) => { for (const m of junk) window.c3d.inject(m); }, junk);
  t.check(page.errors.length === 0, 'no uncaught error in the page after odd messages', page.errors.join('; '));
  t.check(await page.evaluate(() => window.c3d.drawn('P') && window.c3d.lastError === 'injected error'), 'the scene is still there; an {"error"} is shown');
  // The server's pen is where the mouse put it; the desktop rig follows the user's samples, so the
  // key moves the pen 1 cm towards the user from there.
  await page.evaluate(() => window.c3d.inject({ type: 'noise' }));
  await page.keyboard.press('ArrowDown');
  const afterJunk = await waitFor(page, 'the pen moving again after the odd messages', (before) => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    const pos = own?.pen?.pos;
    return Array.isArray(pos) && pos.length === 3 && JSON.stringify(pos) !== JSON.stringify(before) && pos;
  }, [penBefore]);
  const fromRig = near(afterJunk, [-0.01, -0.4, 0.32], 1e-9);
  const fromMouse = Array.isArray(penBefore) && near(afterJunk, [penBefore[0], penBefore[1] - 0.01, penBefore[2]], 1e-9);
  t.check(fromMouse && !fromRig, 'down: the pen 1 cm towards the user from where the mouse left it', `${JSON.stringify(afterJunk)} (before ${JSON.stringify(penBefore)}, the rig's (-0.01, -0.4, 0.32))`);
  t.log(fromRig ? 'the key moved the rig\'s own pen (the server keeps it apart from the mouse\'s samples)' : 'the key moved the pen from where the mouse left it');

  // The view: a right-drag turns it about a point ahead; the server gets it as the user's hmd pose.
  const cameraBefore = await page.evaluate(() => window.c3d.camera());
  await page.mouse.move(480, 200);
  await page.mouse.down({ button: 'right' });
  for (let x = 490; x <= 560; x += 10) await page.mouse.move(x, 200);
  await page.mouse.up({ button: 'right' });
  const cameraAfter = await page.evaluate(() => window.c3d.camera());
  t.check(!near(cameraAfter.position, cameraBefore.position, 1e-3), 'the right-drag moved the camera', JSON.stringify(cameraAfter));
  const hmd = await waitFor(page, 'the server\'s hmd pose at the turned camera', (c) => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    const pos = own?.hmd?.pos;
    return pos && pos.every((v, k) => Math.abs(v - c.position[k]) < 1e-9) && own.hmd;
  }, [cameraAfter]);
  const [qx, qy, qz, qw] = cameraAfter.quaternion;
  t.check(near(hmd.rot, [qw, qx, qy, qz], 1e-9), 'the hmd rotation is the camera\'s ([w, x, y, z])', JSON.stringify(hmd.rot));
  t.check(Math.abs(hmd.pos[2] - 0.35) < 1e-9, 'a horizontal drag turns about the world\'s z: the eye height stays', JSON.stringify(hmd.pos));

  const sent = await page.evaluate(() => window.c3d.sent);
  t.check(sent > 0 && sent < 500, 'the page sent a sane number of messages', String(sent));
});
