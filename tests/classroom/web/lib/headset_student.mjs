// A student in the emulated headset doing what the desktop helpers (student.mjs) do with the mouse,
// with the pen controller alone: the tip moved onto an object until the server highlights it, a
// trigger click; the tip on a PIP widget until the server says it hovers it, a trigger click. Every
// controller pose set is kept (`poses`) with the placement it was set under, so a test can compare
// the journal's samples with them.
import { waitFor } from './harness.mjs';
import {
  THREE, PlacementRef, controllerForTip, expectedPen, setDevice, setButton, waitForPen, widgetWorld,
} from './headset.mjs';

export class HeadsetStudent {
  constructor(page, { penHand = 'right', penQuat = new THREE.Quaternion() } = {}) {
    this.page = page;
    this.penHand = penHand;
    this.penQuat = penQuat;
    this.placement = new PlacementRef();
    this.poses = [];   // {position, quaternion} of the pen controller in XR, in the order set
  }

  /** Keeps the pen controller's present pose (where the emulator put it) among the poses set. */
  async noteCurrentPose() {
    const [p, q] = await this.page.evaluate((hand) => {
      const c = window.c3dXR.device.controllers[hand];
      return [[c.position.x, c.position.y, c.position.z], [c.quaternion.x, c.quaternion.y, c.quaternion.z, c.quaternion.w]];
    }, this.penHand);
    this.poses.push({ position: new THREE.Vector3(...p), quaternion: new THREE.Quaternion(...q) });
  }

  /** Puts the pen tip on a world point; resolves when the server has the pen there. */
  async tipTo(world, buttons = null) {
    const tipXr = this.placement.worldToXr(world);
    const position = controllerForTip(tipXr, this.penQuat);
    this.poses.push({ position, quaternion: this.penQuat.clone() });
    await setDevice(this.page, this.penHand, position, this.penQuat);
    const expected = expectedPen(this.placement, position, this.penQuat).position.toArray();
    return waitForPen(this.page, expected, buttons);
  }

  async trigger(value) {
    await setButton(this.page, this.penHand, 'trigger', value);
    await waitFor(this.page, `the pen's buttons ${value ? 1 : 0} at the server`, (b) => {
      const own = window.c3d.users().find((u) => u.index === window.c3d.user);
      return own && own.buttons === b;
    }, [value ? 1 : 0]);
  }

  async click() {
    await this.trigger(1);
    await this.trigger(0);
  }

  /** The tip on an object's point `world` until it is highlighted, then a click: it is selected. */
  async select(id, world) {
    await this.tipTo(world);
    await waitFor(this.page, `the server's highlight on ${id}`, (id) => window.c3d.highlight() === id, [id]);
    await this.click();
    await waitFor(this.page, `${id} selected`, (id) => window.c3d.selection().includes(id), [id]);
  }

  async pressWidget(name) {
    await this.tipTo(await widgetWorld(this.page, name));
    await waitFor(this.page, `the pen hovering ${name}`, (name) => window.c3d.users().find((u) => u.index === window.c3d.user)?.hovered === name, [name]);
    await this.click();
  }

  /** Scrolls the menu bar until `menu`'s tab is on the panel, then opens it. */
  async openMenu(menu) {
    for (let i = 0; i < 8; ++i) {
      const widgets = await this.page.evaluate(() => window.c3d.widgets());
      if (widgets.includes(`tab:${menu}`)) break;
      await this.pressWidget('menu_right');
      await waitFor(this.page, 'the menu bar scrolled', (before) => JSON.stringify(window.c3d.widgets()) !== before, [JSON.stringify(widgets)]);
    }
    await this.pressWidget(`tab:${menu}`);
    await waitFor(this.page, `the ${menu} menu open`, (menu) => window.c3d.users().find((u) => u.index === window.c3d.user)?.open_menu === menu, [menu]);
  }

  /** Presses an operation's button; resolves with the message of the object it made. */
  async pressOperation(op) {
    const before = await this.page.evaluate(() => Object.keys(window.c3d.objects()));
    await this.pressWidget(`op:${op}`);
    return waitFor(this.page, `an object made by ${op}`, (op, before) => {
      for (const id of Object.keys(window.c3d.objects())) {
        const o = window.c3d.object(id);
        if (!before.includes(id) && o?.op === op) return o;
      }
      return null;
    }, [op, before]);
  }

  /**
   * Places the world: the pen tip on the mark (XR point) with the pen along `penQuat`, the PIP
   * hand's trigger held, the pen's trigger pressed and released. Resolves with the placement the
   * server journaled ({pos, rot}).
   */
  async place(markXr, pipHand) {
    const before = await this.page.evaluate(() => window.c3dXR.placements);
    const position = controllerForTip(markXr, this.penQuat);
    this.poses.push({ position, quaternion: this.penQuat.clone() });
    await setDevice(this.page, this.penHand, position, this.penQuat);
    await setButton(this.page, pipHand, 'trigger', 1);
    await waitFor(this.page, 'the PIP hand\'s trigger read', () => window.c3dXR.input.pip?.modifier === true);
    await setButton(this.page, this.penHand, 'trigger', 1);
    await waitFor(this.page, 'placed', (n) => window.c3dXR.placements === n + 1, [before]);
    await setButton(this.page, this.penHand, 'trigger', 0);
    await setButton(this.page, pipHand, 'trigger', 0);
    await waitFor(this.page, 'both triggers released', () => window.c3dXR.input.pen?.buttons === 0 && window.c3dXR.input.pip?.modifier === false);
    const placed = await waitFor(this.page, 'the server\'s placement', () => {
      const own = window.c3d.users().find((u) => u.index === window.c3d.user);
      const mine = window.c3dXR.placement;
      return own?.placement && JSON.stringify(own.placement.pos) === JSON.stringify(mine.pos) && own.placement;
    });
    this.placement = new PlacementRef(placed);
    return placed;
  }
}
