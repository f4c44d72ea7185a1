// Driving the teacher's page: the token form, the rooms table, the watch and replay views.
import { waitFor } from './harness.mjs';

export async function openTeacher(page, server) {
  await page.goto(new URL('/teacher', server.url).href, { waitUntil: 'load' });
  await page.waitForSelector('#token-form:not([hidden])');
  await page.type('#token-form input[name=token]', server.token);
  await page.click('#token-form button[type=submit]');
  await waitFor(page, 'the rooms polled', () => window.c3dTeacher.polls > 0);
}

/** The statuses the rooms table shows for a room: {task name: status}. */
export async function shownStatuses(page, room) {
  return page.evaluate((room) => {
    const row = [...document.querySelectorAll('#rooms tbody tr')].find((r) => r.dataset.room === room);
    if (!row) return null;
    return Object.fromEntries([...row.querySelectorAll('.task')].map((d) => [d.dataset.task, d.dataset.status]));
  }, room);
}

/** Moves the replay's slider to `t` as a user would (input, then change). */
export async function seekReplay(page, t) {
  await page.evaluate((t) => {
    const slider = document.querySelector('.timeline input[type=range]');
    slider.value = String(t);
    slider.dispatchEvent(new Event('input'));
    slider.dispatchEvent(new Event('change'));
  }, t);
}
