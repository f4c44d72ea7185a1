// What the emulated Quest 3 shows (the canvas IWER renders both eyes into, read back as a PNG): each
// eye draws the opaque point A where that eye's camera projects it, with the disparity of a near
// point between the eyes; the point C inside the translucent sphere S shows through it (the sphere's
// pixels are partly transparent, C's opaque); in immersive-ar the background is clear (passthrough:
// alpha 0); the own PIP is drawn at the PIP hand, its widgets where the server laid them out.
import { runTest, waitFor } from './lib/harness.mjs';
import { checkPrerequisites, REPO, requireFromWeb } from './lib/paths.mjs';
import { startServerFor } from './lib/server.mjs';
import { TeacherApi } from './lib/api.mjs';
import { launchBrowser } from './lib/browser.mjs';
import { waitForObjects } from './lib/student.mjs';
import { THREE, openHeadset, setDevice, widgetWorld } from './lib/headset.mjs';
import { join } from 'node:path';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';

const { PNG } = requireFromWeb('pngjs');
const { Vector3, Quaternion } = THREE;
const SCENE = join(REPO, 'tests', 'classroom', 'web', 'exercises', 'xr-drawing.json');

async function snapshot(page) {
  const url = await page.evaluate(() => window.c3d.snapshot());
  return PNG.sync.read(Buffer.from(url.split(',')[1], 'base64'));
}

const pixel = (png, [x, y]) => {
  const i = (Math.round(y) * png.width + Math.round(x)) * 4;
  return [...png.data.slice(i, i + 4)];
};

await runTest('headset: both eyes draw the construction with depth, translucency, passthrough and the PIP', async (t) => {
  checkPrerequisites();
  const server = await startServerFor(t, { exercises: [SCENE] });
  const api = new TeacherApi(server);
  const room = await api.createRoom('drawing', 'xr-drawing');
  const browser = await launchBrowser();
  t.cleanup(() => browser.close());
  const page = await browser.newPage(t.log);
  await openHeadset(page, server, room.code, 'mia');
  await waitForObjects(page, ['A', 'C', 'S']);
  // Eyes 1 m high at the XR origin looking along -z: A and C are 40 cm ahead at eye height
  // (world (x, y, z) is XR (x, z, -y) before any placement).
  await setDevice(page, 'head', new Vector3(0, 1.0, 0), new Quaternion());
  await setDevice(page, 'left', new Vector3(-0.12, 0.8, -0.2), new Quaternion());
  await setDevice(page, 'right', new Vector3(0.3, 0.5, 0.3), new Quaternion());   // the pen out of the way
  await waitFor(page, 'the head and the PIP at the server', () => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    // The PIP's centre is ahead of the grip (and IWER's grip is offset from the controller): near x = -0.12.
    return own?.hmd && Math.abs(own.hmd.pos[2] - 1.0) < 1e-6 && own.pip && Math.abs(own.pip.pos[0] + 0.12) < 0.05;
  });
  await waitFor(page, 'the PIP widgets', () => window.c3d.widgets().includes('menu_right'));
  const png = await snapshot(page);
  const saved = join(mkdtempSync(join(tmpdir(), 'c3d-xr-drawing-')), 'eyes.png');
  writeFileSync(saved, PNG.sync.write(png));
  t.log(`snapshot ${png.width} x ${png.height}: ${saved}`);
  const eyesA = await page.evaluate(() => window.c3dXR.eyePixelsOf([-0.06, 0.4, 1.0]));
  t.check(eyesA?.length === 2, 'two eyes', JSON.stringify(eyesA));
  const half = png.width / 2;
  t.check(eyesA[0][0] < half && eyesA[1][0] >= half, 'A is in the left half for the left eye and in the right half for the right eye', JSON.stringify(eyesA));
  const disparity = eyesA[0][0] - (eyesA[1][0] - half);
  t.check(disparity > 2, 'a near point has a disparity between the eyes (stereo)', `${disparity} px`);
  t.log(`A at ${JSON.stringify(eyesA)}`);
  for (const [i, p] of eyesA.entries()) {
    const c = pixel(png, p);
    t.check(c[3] === 255 && Math.max(c[0], c[1], c[2]) > 60, `eye ${i}: A is drawn, opaque, at its projection`, JSON.stringify(c));
  }
  const corner = pixel(png, [3, 3]);
  t.check(corner[3] === 0, 'immersive-ar: the background is clear (alpha 0, passthrough)', JSON.stringify(corner));

  // C inside the translucent sphere: C opaque; the sphere beside it partly transparent.
  const eyesC = await page.evaluate(() => window.c3dXR.eyePixelsOf([0.08, 0.4, 1.0]));
  const eyesSphere = await page.evaluate(() => window.c3dXR.eyePixelsOf([0.08, 0.4, 1.035]));
  for (let i = 0; i < 2; ++i) {
    const c = pixel(png, eyesC[i]);
    const s = pixel(png, eyesSphere[i]);
    t.check(c[3] === 255, `eye ${i}: C shows through the sphere, opaque`, JSON.stringify(c));
    t.check(s[3] > 0 && s[3] < 255, `eye ${i}: the sphere itself is translucent`, JSON.stringify(s));
  }

  // The PIP at the left hand: a widget's centre (from the server's layout) drawn opaque in both eyes.
  const widget = await widgetWorld(page, 'sys:point', 0);
  const eyesW = await page.evaluate((w) => window.c3dXR.eyePixelsOf(w), widget);
  for (const [i, p] of eyesW.entries()) {
    const inside = p[0] >= (i ? half : 0) && p[0] < (i ? png.width : half) && p[1] >= 0 && p[1] < png.height;
    t.check(inside, `eye ${i}: the PIP's Point button is in view`, JSON.stringify(p));
    if (inside) t.check(pixel(png, p)[3] === 255, `eye ${i}: the PIP is drawn there, opaque`, JSON.stringify(pixel(png, p)));
  }
  t.check(page.errors.length === 0, 'no uncaught error in the page', page.errors.join('; '));
});
