// Driving the student's page like a student: keys, and the mouse aimed at what the page draws. Where
// to aim comes from the page's own projection (window.c3d.screenOf / widgetScreen); whether the spot
// shows the object (and not something in front of it) from its own picking (window.c3d.pickAt).
import { waitFor } from './harness.mjs';

export async function openStudent(page, server, code, name) {
  const url = new URL(server.url);
  url.searchParams.set('code', code);
  url.searchParams.set('name', name);
  await page.goto(url.href, { waitUntil: 'load' });
  const { user } = await waitFor(page, `${name} connected with a user index`, () => window.c3d?.state === 'open' && Number.isInteger(window.c3d.user) && { user: window.c3d.user });
  return user;
}

export async function waitForObjects(page, ids) {
  await waitFor(page, `objects ${ids.join(', ')} drawn`, (list) => list.every((id) => window.c3d.drawn(id)), [ids]);
}

/** The user's own entry of the last `users` messages. */
export async function ownUser(page) {
  return page.evaluate(() => window.c3d.users().find((u) => u.index === window.c3d.user) ?? null);
}

/**
 * A page position at which the pointer picks `id` with the tip within `within` m of the object's
 * sample point and at least `clear` m from every point in `avoid` (other objects the server could
 * pick instead: points win within the 2.5 cm pick radius).
 */
export async function aimAt(page, id, { avoid = [], clear = 0.06, within = 0.015 } = {}) {
  const spot = await page.evaluate((id, avoid, clear, within) => {
    const c3d = window.c3d;
    const avoidPoints = avoid.flatMap((a) => c3d.samplePoints(a).slice(0, 1));
    const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    for (const p of c3d.samplePoints(id)) {
      if (avoidPoints.some((q) => dist(p, q) < clear)) continue;
      const s = c3d.screenOf(p);
      if (!s || s[0] < 20 || s[1] < 20 || s[0] > innerWidth - 20 || s[1] > innerHeight - 40) continue;
      const x = Math.round(s[0]);
      const y = Math.round(s[1]);
      const hit = c3d.pickAt(x, y);
      if (hit && hit.id === id && dist(hit.point, p) < within && !avoidPoints.some((q) => dist(hit.point, q) < clear)) return [x, y];
    }
    return null;
  }, id, avoid, clear, within);
  if (!spot) throw new Error(`no place on the screen shows ${id} clear of ${avoid.join(', ') || 'nothing'}`);
  return spot;
}

/** A click of the left button (the pen's primary) at a page position: move, press, release. */
export async function clickAt(page, [x, y]) {
  await page.mouse.move(x, y);
  await page.mouse.down({ button: 'left' });
  await page.mouse.up({ button: 'left' });
}

/** Hovers an object until the server highlights it for this user, then clicks it: it is selected. */
export async function selectObject(page, id, options = {}) {
  const spot = await aimAt(page, id, options);
  await page.mouse.move(spot[0] - 3, spot[1]);
  await page.mouse.move(spot[0], spot[1]);
  await waitFor(page, `the server's highlight on ${id}`, (id) => window.c3d.highlight() === id, [id]);
  const before = await page.evaluate(() => window.c3d.selection());
  await clickAt(page, spot);
  await waitFor(page, `${id} selected`, (id) => window.c3d.selection().includes(id), [id]);
  return { spot, before };
}

/** Clicks a widget of the user's PIP at its centre (the server acts on the press). */
export async function pressWidget(page, name) {
  const spot = await waitFor(page, `widget ${name} on the screen`, (name) => {
    const s = window.c3d.widgetScreen(name);
    if (!s) return null;
    const hit = window.c3d.pickAt(s[0], s[1]);
    return hit?.pip ? [Math.round(s[0]), Math.round(s[1])] : null;
  }, [name]);
  await page.mouse.move(spot[0], spot[1]);
  await waitFor(page, `the pen hovering ${name}`, (name) => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    return own?.hovered === name;
  }, [name]);
  await clickAt(page, spot);
}

/** Scrolls the menu bar with the right arrow until `menu`'s tab is on the panel, then opens it. */
export async function openMenu(page, menu) {
  for (let i = 0; i < 8; ++i) {
    const widgets = await page.evaluate(() => window.c3d.widgets());
    if (widgets.includes(`tab:${menu}`)) break;
    const before = JSON.stringify(widgets);
    await pressWidget(page, 'menu_right');
    await waitFor(page, 'the menu bar scrolled', (before) => JSON.stringify(window.c3d.widgets()) !== before, [before]);
  }
  await pressWidget(page, `tab:${menu}`);
  await waitFor(page, `the ${menu} menu open`, (menu) => window.c3d.users().find((u) => u.index === window.c3d.user)?.open_menu === menu, [menu]);
}

/** Presses an operation's button and waits for the object it makes; returns that object's message. */
export async function pressOperation(page, op) {
  const before = await page.evaluate(() => Object.keys(window.c3d.objects()));
  await pressWidget(page, `op:${op}`);
  return waitFor(page, `an object made by ${op}`, (op, before) => {
    for (const id of Object.keys(window.c3d.objects())) {
      const o = window.c3d.object(id);
      if (!before.includes(id) && o?.op === op) return o;
    }
    return null;
  }, [op, before]);
}
