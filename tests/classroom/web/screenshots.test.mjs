// (e) The student's and the teacher's pictures of a fresh two-cylinder room, compared with committed
// references (tests/classroom/web/reference/*.png) with a small tolerance. The views are fixed: a
// 960 x 600 window, the student at the desktop rig's home viewpoint with the PIP at its home pose,
// the teacher from above; pixel ratio 1, SwiftShader. The test also shows that the comparison is
// strict enough: the same view without the curve i must not pass.
// C3D_UPDATE_REFERENCE=1 writes the references anew (look at them before committing).
import { join } from 'node:path';
import { tmpdir } from 'node:os';
import { runTest, waitFor } from './lib/harness.mjs';
import { checkPrerequisites, REFERENCE_DIR } from './lib/paths.mjs';
import { startServerFor } from './lib/server.mjs';
import { TeacherApi } from './lib/api.mjs';
import { launchBrowser } from './lib/browser.mjs';
import { openStudent, waitForObjects } from './lib/student.mjs';
import { openTeacher } from './lib/teacher.mjs';
import { GIVEN } from './lib/two_cylinders.mjs';
import { comparePng, pixelAt } from './lib/png_compare.mjs';

const OUT = join(tmpdir(), 'c3d-web-screenshots');

async function snapshot(page, hook) {
  const url = await page.evaluate((hook) => window[hook].snapshot(), hook);
  return Buffer.from(url.replace(/^data:image\/png;base64,/, ''), 'base64');
}

function compare(t, name, png) {
  const result = comparePng(png, join(REFERENCE_DIR, `${name}.png`), { outDir: OUT });
  if (result.updated) {
    t.log(`reference ${name}.png written`);
    return result;
  }
  t.log(`${name}: ${result.differing} pixels (${(result.share * 100).toFixed(3)}%) differ from the reference`);
  t.check(result.ok, `${name}: within the tolerance of its reference`, `${(result.share * 100).toFixed(3)}% of the pixels differ (${result.differing}) ${result.message ?? ''}`);
  return result;
}

await runTest('screenshots: the student\'s and the teacher\'s view match their references', async (t) => {
  checkPrerequisites();
  const server = await startServerFor(t);
  const api = new TeacherApi(server);
  const room = await api.createRoom('pictures');
  const browser = await launchBrowser();
  t.cleanup(() => browser.close());

  const student = await browser.newPage(t.log);
  await openStudent(student, server, room.code, 'gus');
  await waitForObjects(student, GIVEN);
  await waitFor(student, 'the PIP drawn with its widgets', () => window.c3d.widgets().includes('sys:point') && window.c3d.widgetScreen('sys:point'));
  const studentPng = await snapshot(student, 'c3d');
  // The point P is drawn where the camera projects it (not the background colour).
  const p = await student.evaluate(() => window.c3d.screenOf(window.c3d.samplePoints('P')[0]));
  const atP = pixelAt(studentPng, p[0], p[1]);
  const background = pixelAt(studentPng, 2, 2);
  t.check(Math.max(...atP.map((c, k) => Math.abs(c - background[k]))) > 60, 'the point P shows at its projection', `${atP} vs background ${background}`);
  compare(t, 'student-home', studentPng);

  // Strict enough: without the curve i the picture must not pass.
  await student.evaluate(() => window.c3d.setDrawn('i', false));
  const broken = comparePng(await snapshot(student, 'c3d'), join(REFERENCE_DIR, 'student-home.png'), { mayUpdate: false });
  t.check(!broken.ok && broken.differing > 0, 'the student\'s view without the curve i fails the comparison', `${(broken.share * 100).toFixed(3)}% differ`);
  await student.evaluate(() => window.c3d.setDrawn('i', true));

  const teacher = await browser.newPage(t.log);
  await teacher.bringToFront();
  await openTeacher(teacher, server);
  await waitFor(teacher, 'the room listed', (room) => window.c3dTeacher.rooms.some((r) => r.room === room), [room.room]);
  await teacher.evaluate((room) => [...document.querySelectorAll('#rooms tbody tr')].find((r) => r.dataset.room === room).querySelector('button.watch').click(), room.room);
  await waitFor(teacher, 'the watched room drawn with the student', (ids) => ids.every((id) => window.c3dTeacher.drawn(id))
    && window.c3dTeacher.users().some((u) => u.name === 'gus' && u.pip && u.hmd), [GIVEN]);
  t.check(await teacher.evaluate(() => window.c3dTeacher.camera) === 'above', 'the teacher looks from above');
  compare(t, 'teacher-above', await snapshot(teacher, 'c3dTeacher'));
});
