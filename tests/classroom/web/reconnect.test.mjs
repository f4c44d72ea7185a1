// (d) A dropped connection comes back as the same user: once dropped from the page (the network
// going away), once with the server stopped and started again on the same data directory and port.
// Each time the page redraws from the server's fresh state and the server's view of the user (its
// selection) continues.
import { runTest, waitFor } from './lib/harness.mjs';
import { checkPrerequisites } from './lib/paths.mjs';
import { startServer } from './lib/server.mjs';
import { TeacherApi } from './lib/api.mjs';
import { launchBrowser } from './lib/browser.mjs';
import { openStudent, waitForObjects, selectObject } from './lib/student.mjs';
import { GIVEN } from './lib/two_cylinders.mjs';

await runTest('student: reconnects as the same user after a dropped connection and a server restart', async (t) => {
  checkPrerequisites();
  let server = await startServer();
  t.cleanup(async () => {
    const { code } = await server.stop();
    t.check(code === 0, 'the (restarted) server exits 0 after SIGTERM', `exit code ${code}`);
  });
  const api = new TeacherApi(server);
  const room = await api.createRoom('reconnect');
  const browser = await launchBrowser();
  t.cleanup(() => browser.close());
  const first = await browser.newPage(t.log);
  const page = await browser.newPage(t.log);
  t.check(await openStudent(first, server, room.code, 'emil') === 0, 'emil is user 0');
  t.check(await openStudent(page, server, room.code, 'fay') === 1, 'fay is user 1');
  await waitForObjects(page, GIVEN);
  await page.bringToFront();
  await selectObject(page, 'P', { avoid: ['X0', 'X1', 'Z0', 'Z1', 'Rx', 'Rz'] });

  // Dropped by the client.
  await page.evaluate(() => window.c3d.dropConnection());
  await waitFor(page, 'the second connection open', () => window.c3d.connections === 2 && window.c3d.state === 'open');
  t.check(await page.evaluate(() => window.c3d.user) === 1, 'after the drop fay is user 1 again');
  await waitForObjects(page, GIVEN);
  const selection = await waitFor(page, 'the selection from the server', () => window.c3d.selection().length > 0 && window.c3d.selection());
  t.check(JSON.stringify(selection) === '["P"]', 'the server kept fay\'s selection', JSON.stringify(selection));

  // The server stopped (journals closed, exit 0) and started again on the same directory and port.
  const port = Number(new URL(server.url).port);
  const { code } = await server.stop();
  t.check(code === 0, 'the first server exits 0 after SIGTERM', `exit code ${code}`);
  await waitFor(page, 'the page noticing the server is gone', () => window.c3d.state !== 'open');
  server = await startServer({ dataDir: server.dataDir, port });
  t.check(Number(new URL(server.url).port) === port, 'the restarted server listens on the same port');
  await waitFor(page, 'the page connected to the restarted server', () => window.c3d.connections === 3 && window.c3d.state === 'open', [], 30000);
  t.check(await page.evaluate(() => window.c3d.user) === 1, 'after the restart fay is user 1 again');
  await waitForObjects(page, GIVEN);
  const resumed = await waitFor(page, 'the selection after the restart', () => window.c3d.selection().length > 0 && window.c3d.selection());
  t.check(JSON.stringify(resumed) === '["P"]', 'the restarted room kept fay\'s selection', JSON.stringify(resumed));
  await waitFor(first, 'emil back too', () => window.c3d.state === 'open' && window.c3d.connections >= 2, [], 30000);
  t.check(await first.evaluate(() => window.c3d.user) === 0, 'emil is still user 0');

  // A wrong code is refused (403); the page stops retrying after a few attempts and asks again (last:
  // the server blocks an address after 20 failed joins a minute).
  const wrong = await browser.newPage(t.log);
  await wrong.goto(new URL('/?code=NOT-A-CODE&name=gil', server.url).href, { waitUntil: 'load' });
  const message = await waitFor(wrong, 'the join form back with a message', () =>
    !document.querySelector('#join').hidden && window.c3d.state === 'closed' && document.querySelector('.join-message').textContent);
  t.check(/check the code/.test(message), 'a wrong code brings the join form back, saying so', message);
  // The form: the right code and a name join (and the address then carries them for a reload).
  await wrong.bringToFront();
  await wrong.evaluate(() => { document.querySelector('#join input[name=code]').value = ''; });
  await wrong.type('#join input[name=code]', room.code);
  await wrong.click('#join button[type=submit]');
  const joined = await waitFor(wrong, 'gil joined through the form', () => window.c3d.state === 'open' && Number.isInteger(window.c3d.user) && { user: window.c3d.user, url: location.search });
  t.check(joined.user === 2 && joined.url.includes(`code=${encodeURIComponent(room.code)}`) && joined.url.includes('name=gil'),
    'the form joins gil as user 2; the address carries code and name', JSON.stringify(joined));
  await wrong.close();
});
