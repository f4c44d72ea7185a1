// The two-cylinder exercise (recordings/exercises/two-cylinders) done as a student does it, with the
// mouse and the panel: select the curve i, then the point P; scroll the menu bar to Diffgeo, open it
// and press the operation; again for each task (a made object clears the selection).
import { selectObject, openMenu, pressOperation } from './student.mjs';
import { waitFor } from './harness.mjs';

export const GIVEN = ['X0', 'X1', 'Z0', 'Z1', 'Rx', 'Rz', 'cx', 'cz', 'i', 'P'];
const POINTS = ['X0', 'X1', 'Z0', 'Z1', 'Rx', 'Rz', 'P'];

export async function selectCurveAndPoint(page) {
  await waitFor(page, 'an empty selection', () => window.c3d.selection().length === 0);
  // Away from P (and every other point: the server picks points first within its 2.5 cm radius).
  await selectObject(page, 'i', { avoid: POINTS, clear: 0.08 });
  await selectObject(page, 'P', { avoid: POINTS.filter((p) => p !== 'P'), clear: 0.05 });
  return page.evaluate(() => window.c3d.selection());
}

/** Makes the objects of `ops` in turn; returns {op: object message}. */
export async function constructWithPip(page, ops, t) {
  // The first key starts the desktop rig (pen, PIP and head at their home poses); '1' keeps the pen home.
  await page.focus('#view');
  await page.keyboard.press('1');
  await waitFor(page, 'the PIP with its widgets', () => window.c3d.widgets().includes('menu_right') && window.c3d.widgetScreen('menu_right'));
  const made = {};
  for (const op of ops) {
    const selection = await selectCurveAndPoint(page);
    t?.check(JSON.stringify(selection) === '["i","P"]', `selected [i, P] for ${op}`, JSON.stringify(selection));
    const menu = await page.evaluate(() => window.c3d.users().find((u) => u.index === window.c3d.user)?.open_menu);
    if (menu !== 'Diffgeo') await openMenu(page, 'Diffgeo');
    made[op] = await pressOperation(page, op);
    t?.log(`${op}: made ${made[op].id} (${made[op].kind})`);
  }
  return made;
}
