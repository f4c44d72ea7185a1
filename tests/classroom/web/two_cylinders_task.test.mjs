// (b) The two-cylinder task with mouse and keys: the student selects the curve i and the point P,
// opens the Diffgeo menu on the PIP (scrolling the bar with its arrows) and presses curvature_center,
// curvature_circle and curvature_radius; the room's journal, downloaded from the API and graded by
// c3d-grade, gives those tasks `correct`.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runTest, waitFor } from './lib/harness.mjs';
import { checkPrerequisites, GRADE_BINARY, TWO_CYLINDERS } from './lib/paths.mjs';
import { startServerFor } from './lib/server.mjs';
import { TeacherApi } from './lib/api.mjs';
import { launchBrowser } from './lib/browser.mjs';
import { openStudent, waitForObjects } from './lib/student.mjs';
import { GIVEN, constructWithPip } from './lib/two_cylinders.mjs';

const TASKS = {
  curvature_center: 'centre of curvature at P',
  curvature_circle: 'circle of curvature at P',
  curvature_radius: 'radius of curvature at P',
};

/** The tasks of the one session in c3d-grade's --json output. */
function gradedTasks(result) {
  const sessions = result.sessions ?? result.results ?? [];
  return sessions[0]?.tasks ?? [];
}

await runTest('student: the two-cylinder task with mouse, keys and PIP, graded from the journal', async (t) => {
  checkPrerequisites({ grader: true });
  const server = await startServerFor(t);
  const api = new TeacherApi(server);
  const room = await api.createRoom('two cylinders');
  const browser = await launchBrowser();
  t.cleanup(() => browser.close());
  const page = await browser.newPage(t.log);
  await openStudent(page, server, room.code, 'bea');
  await waitForObjects(page, GIVEN);

  const made = await constructWithPip(page, Object.keys(TASKS), t);
  t.check(made.curvature_center?.kind === 'point', 'curvature_center made a point', JSON.stringify(made.curvature_center));
  t.check(made.curvature_circle?.kind === 'circle', 'curvature_circle made a circle', JSON.stringify(made.curvature_circle));
  t.check(made.curvature_radius?.kind === 'scalar' && Math.abs(made.curvature_radius?.value - 0.4852167) < 1e-4,
    'curvature_radius is 0.4852 m', JSON.stringify(made.curvature_radius?.value));
  const preview = await page.evaluate(() => document.querySelector('#preview').textContent);
  t.check(/curvature_radius/.test(preview), 'the page showed the layer\'s preview of the hovered operation', preview);
  const status = await page.evaluate(() => window.c3d.status());
  t.check(/created/.test(status.text) && !status.error, 'the status line says what was created', JSON.stringify(status));

  // The journal as the teacher downloads it, graded.
  const dir = mkdtempSync(join(tmpdir(), 'c3d-grade-'));
  const journal = join(dir, `${room.room}.sqlite`);
  writeFileSync(journal, await api.journal(room.room));
  const out = join(dir, 'grade.json');
  execFileSync(GRADE_BINARY, [TWO_CYLINDERS, journal, '--json', out], { stdio: ['ignore', 'pipe', 'pipe'] });
  const tasks = gradedTasks(JSON.parse(readFileSync(out, 'utf8')));
  for (const [op, name] of Object.entries(TASKS)) {
    const task = tasks.find((x) => x.name === name);
    t.check(task?.status === 'correct', `c3d-grade: "${name}" is correct`, JSON.stringify(task));
    if (task?.object?.id) t.check(task.object.id === made[op]?.id, `"${name}" is judged on ${made[op]?.id}`, JSON.stringify(task.object));
  }
  // The live statuses the server sends agree.
  const live = await waitFor(page, 'the room\'s live task statuses correct', (names) => {
    const tasks = window.c3d.tasks();
    return names.every((n) => tasks.find((x) => x.name === n)?.status === 'correct') && tasks;
  }, [Object.values(TASKS)], 30000);
  t.check(Array.isArray(live), 'the student\'s page shows every task correct');
});
