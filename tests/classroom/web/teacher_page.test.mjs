// (c) The teacher's page: the token, a room made with the form, the room listed with its task statuses
// turning correct while a student does the two-cylinder task, the room watched live, and its journal
// replayed (seeking to the start shows only the given objects, to the end the student's objects too).
import { existsSync, mkdtempSync, readFileSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runTest, waitFor } from './lib/harness.mjs';
import { checkPrerequisites } from './lib/paths.mjs';
import { startServerFor } from './lib/server.mjs';
import { launchBrowser } from './lib/browser.mjs';
import { openStudent, waitForObjects } from './lib/student.mjs';
import { GIVEN, constructWithPip } from './lib/two_cylinders.mjs';
import { openTeacher, shownStatuses, seekReplay } from './lib/teacher.mjs';

await runTest('teacher: rooms live, statuses turn correct, watch and replay', async (t) => {
  checkPrerequisites();
  const server = await startServerFor(t);
  const browser = await launchBrowser();
  t.cleanup(() => browser.close());
  const teacher = await browser.newPage(t.log);
  await openTeacher(teacher, server);
  const stored = await teacher.evaluate(() => sessionStorage.getItem('c3d-teacher-token'));
  t.check(stored === server.token, 'the token is kept in sessionStorage');

  // A room made with the form, for the exercise the server offers.
  await waitFor(teacher, 'the exercise offered', () => [...document.querySelectorAll('#create-room select option')].some((o) => o.value === 'two-cylinders'));
  await teacher.type('#create-room input[name=name]', 'Class 5b');
  await teacher.select('#create-room select[name=exercise]', 'two-cylinders');
  await teacher.click('#create-room button[type=submit]');
  const created = await waitFor(teacher, 'the new room\'s join code', () => /join code (\S+)/.exec(document.querySelector('#create-room .created').textContent)?.[1]);
  const listed = await waitFor(teacher, 'the room in the table', (code) => window.c3dTeacher.rooms.find((r) => r.code === code), [created]);
  t.check(listed.name === 'Class 5b' && listed.exercise === 'two-cylinders', 'the table lists the room with its name and exercise', JSON.stringify(listed));
  const room = listed.room;
  const before = await waitFor(teacher, 'task statuses shown', (room) => {
    const row = [...document.querySelectorAll('#rooms tbody tr')].find((r) => r.dataset.room === room);
    return row && row.querySelectorAll('.task').length === 3;
  }, [room]);
  const initial = await shownStatuses(teacher, room);
  t.check(before && Object.values(initial).every((s) => s !== 'correct'), 'no task is correct before the student works', JSON.stringify(initial));

  // Watch it live while a student works.
  await teacher.evaluate((room) => [...document.querySelectorAll('#rooms tbody tr')].find((r) => r.dataset.room === room).querySelector('button.watch').click(), room);
  await waitFor(teacher, 'the watched room drawn', (ids) => ids.every((id) => window.c3dTeacher.drawn(id)), [GIVEN]);

  const student = await browser.newPage(t.log);
  await openStudent(student, server, created, 'dora');
  await waitForObjects(student, GIVEN);
  await waitFor(teacher, 'the student listed in the room', (room) => {
    const row = [...document.querySelectorAll('#rooms tbody tr')].find((r) => r.dataset.room === room);
    return row?.querySelector('.users')?.textContent.includes('dora');
  }, [room]);
  await student.bringToFront();
  const made = await constructWithPip(student, ['curvature_center', 'curvature_circle', 'curvature_radius'], t);
  const ids = Object.values(made).map((o) => o.id);

  const statuses = await waitFor(teacher, 'every status correct in the table', (room) => {
    const row = [...document.querySelectorAll('#rooms tbody tr')].find((r) => r.dataset.room === room);
    const tasks = [...(row?.querySelectorAll('.task') ?? [])];
    return tasks.length === 3 && tasks.every((d) => d.dataset.status === 'correct') && tasks.map((d) => d.textContent);
  }, [room], 30000);
  t.check(statuses.length === 3, 'the table shows the three tasks correct', JSON.stringify(statuses));
  // How the student worked: the process metrics of the latest grading, with the commands made.
  const activity = await waitFor(teacher, 'the student\'s process metrics in the table', (room) => {
    const row = [...document.querySelectorAll('#rooms tbody tr')].find((r) => r.dataset.room === room);
    const line = row?.querySelector('.activity [data-user="dora"]')?.textContent ?? '';
    const m = /(\d+) commands/.exec(line);
    return m && Number(m[1]) >= 3 ? line : false;
  }, [room], 30000);
  t.check(/dora: \d+ s, \d+ commands, \d+ undos/.test(activity), 'the metrics name time, commands and undos', activity);
  const watchedIds = ids.filter((id) => made.curvature_radius.id !== id);   // a scalar is not drawn
  await waitFor(teacher, 'the student\'s objects in the live view', (ids) => ids.every((id) => window.c3dTeacher.drawn(id)), [watchedIds]);
  const users = await teacher.evaluate(() => window.c3dTeacher.users().map((u) => ({ index: u.index, name: u.name, pen: Boolean(u.pen), hmd: Boolean(u.hmd) })));
  t.check(users.some((u) => u.name === 'dora' && u.pen && u.hmd), 'the live view has the student\'s pen and head', JSON.stringify(users));

  await teacher.bringToFront();
  // The journal link downloads the room's SQLite journal (with the token, which a plain link lacks).
  const downloads = mkdtempSync(join(tmpdir(), 'c3d-downloads-'));
  const cdp = await teacher.createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads });
  await teacher.evaluate((room) => [...document.querySelectorAll('#rooms tbody tr')].find((r) => r.dataset.room === room).querySelector('a.download').click(), room);
  const file = join(downloads, `${room}.sqlite`);
  const deadline = Date.now() + 15000;
  while (!(existsSync(file) && statSync(file).size > 0) && Date.now() < deadline) await new Promise((r) => setTimeout(r, 100));   // a file, not page state: polled
  t.check(existsSync(file) && readFileSync(file).subarray(0, 15).toString() === 'SQLite format 3', 'the journal link downloads ROOM.sqlite, an SQLite file', file);

  // The camera through the student's head: the teacher sees what the student sees.
  const dora = users.find((u) => u.name === 'dora');
  await teacher.select('#watch-area select.camera', String(dora.index));
  const head = await waitFor(teacher, 'the camera at dora\'s head', (index) => {
    const u = window.c3dTeacher.users().find((x) => x.index === index);
    const c = window.c3dTeacher.cameraPose();
    const close = (a, b) => a.every((v, k) => Math.abs(v - b[k]) < 1e-6);
    return u?.hmd && close(c.pos, u.hmd.pos) && (close(c.rot, u.hmd.rot) || close(c.rot, u.hmd.rot.map((v) => -v))) && { camera: c, hmd: u.hmd };
  }, [dora.index]);
  t.check(Boolean(head), 'the teacher\'s camera takes the student\'s head pose', JSON.stringify(head));
  await teacher.select('#watch-area select.camera', 'above');
  const above = await teacher.evaluate(() => window.c3dTeacher.cameraPose());
  t.check(Math.abs(above.rot[0]) > 0.999999, 'from above: looking straight down (identity rotation)', JSON.stringify(above));

  // The replay of the room's journal.
  await teacher.click('#reload-journals');
  await waitFor(teacher, 'the room\'s journal listed', (room) => [...document.querySelectorAll('#journals li')].some((li) => li.dataset.journal === room), [room]);
  await teacher.evaluate((room) => [...document.querySelectorAll('#journals li')].find((li) => li.dataset.journal === room).querySelector('button.replay').click(), room);
  const replay = await waitFor(teacher, 'the replay\'s timeline', () => window.c3dTeacher.watching?.mode === 'replay' && window.c3dTeacher.replay?.duration > 0 && window.c3dTeacher.replay);
  t.check(replay.duration > 0, 'the replay has a duration', JSON.stringify(replay));
  await seekReplay(teacher, 0);
  await waitFor(teacher, 'at the start: the given objects only', (given, ids) =>
    window.c3dTeacher.replay.t === 0 && given.every((id) => window.c3dTeacher.drawn(id)) && ids.every((id) => !(id in window.c3dTeacher.objects())), [GIVEN, ids]);
  t.check(true, 'seek to 0 shows the given objects and none of the student\'s');
  await seekReplay(teacher, replay.duration);
  const end = await waitFor(teacher, 'at the end: the student\'s objects', (ids, watched) =>
    ids.every((id) => id in window.c3dTeacher.objects()) && watched.every((id) => window.c3dTeacher.drawn(id)) && window.c3dTeacher.replay, [ids, watchedIds]);
  t.check(Math.abs(end.t - replay.duration) < 1e-6, 'the timeline is at the end', JSON.stringify(end));
  const slider = await teacher.evaluate(() => Number(document.querySelector('.timeline input[type=range]').value));
  t.check(Math.abs(slider - replay.duration) < 1e-3, 'the slider shows the end', String(slider));
  // Play from the start at 8x: the timeline moves.
  await seekReplay(teacher, 0);
  await waitFor(teacher, 'back at the start', () => window.c3dTeacher.replay.t === 0);
  await teacher.select('.timeline select.rate', '8');
  await teacher.click('.timeline button.play');
  const playing = await waitFor(teacher, 'the replay playing', () => window.c3dTeacher.replay.playing && window.c3dTeacher.replay.t > 0 && window.c3dTeacher.replay);
  t.check(playing.rate === 8, 'it plays at the chosen rate', JSON.stringify(playing));
  await teacher.click('.timeline button.pause');
  await waitFor(teacher, 'the replay paused', () => window.c3dTeacher.replay.playing === false);
});
