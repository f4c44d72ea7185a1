// Driving the student's page in the emulated Quest 3 (`/?emulate=quest3`, IWER) as a student in a
// headset would: head and controller poses and button values on window.c3dXR.device, nothing else.
// Where to put a controller comes from this file's own copy of classroom.md's mapping (the test's
// reference, written apart from the page's xr_mapping.js): XR (x, y, z) -> turned (x, -z, y), the pen
// tip 8 cm along the controller's ray (its -z), the pen's +x along the ray, then the placement.
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { waitFor } from './harness.mjs';
import { WEB_DIR } from './paths.mjs';

export const THREE = await import(pathToFileURL(join(WEB_DIR, 'node_modules', 'three', 'build', 'three.module.js')).href);
const { Vector3, Quaternion } = THREE;

export const TIP_DISTANCE = 0.08;
const XR_TO_TURNED = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), Math.PI / 2);
export const PEN_IN_RAY = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), Math.PI / 2);

export const quatXyzw = (q) => [q.x, q.y, q.z, q.w];
export const quatWire = (q) => [q.w, q.x, q.y, q.z];
export const fromWire = (rot) => new Quaternion(rot[1], rot[2], rot[3], rot[0]);
export const yawAboutUp = (degrees) => new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), (degrees * Math.PI) / 180);

/** A placement {pos, rot} (the world frame in the turned frame) as numbers the test computes with. */
export class PlacementRef {
  constructor(wire = { pos: [0, 0, 0], rot: [1, 0, 0, 0] }) {
    this.pos = new Vector3(...wire.pos);
    this.rot = fromWire(wire.rot).normalize();
  }

  /** A world point in the XR reference space. */
  worldToXr(world) {
    const t = new Vector3(...world).applyQuaternion(this.rot).add(this.pos);
    return new Vector3(t.x, t.z, -t.y);
  }

  /** An XR pose {position, quaternion} as the world pose the page must send. */
  xrToWorld(position, quaternion) {
    const turned = position.clone().applyQuaternion(XR_TO_TURNED);
    const inv = this.rot.clone().invert();
    return {
      position: turned.sub(this.pos).applyQuaternion(inv),
      quaternion: inv.multiply(XR_TO_TURNED.clone().multiply(quaternion)).normalize(),
    };
  }
}

/** Where the pen of a controller at this XR pose is, as a world pose. */
export function expectedPen(placement, controllerPos, controllerQuat) {
  const tip = controllerPos.clone().add(new Vector3(0, 0, -TIP_DISTANCE).applyQuaternion(controllerQuat));
  return placement.xrToWorld(tip, controllerQuat.clone().multiply(PEN_IN_RAY));
}

/** The controller position that puts the pen tip on an XR point, for a controller rotation. */
export function controllerForTip(tipXr, controllerQuat) {
  return tipXr.clone().sub(new Vector3(0, 0, -TIP_DISTANCE).applyQuaternion(controllerQuat));
}

/** Opens the student's page in the emulated headset and enters immersive-ar. */
export async function openHeadset(page, server, code, name, { hand = null } = {}) {
  const url = new URL(server.url);
  url.searchParams.set('code', code);
  url.searchParams.set('name', name);
  url.searchParams.set('emulate', 'quest3');
  if (hand) url.searchParams.set('hand', hand);
  await page.goto(url.href, { waitUntil: 'load' });
  await waitFor(page, `${name}: the emulated headset and the connection`, () => window.c3dXR?.device && window.c3d.state === 'open' && Number.isInteger(window.c3d.user));
  const mode = await page.evaluate(async () => { await window.c3dXR.enter('immersive-ar'); return window.c3dXR.mode; });
  if (mode !== 'immersive-ar') throw new Error(`${name}: the session is ${mode}, not immersive-ar`);
  await waitFor(page, `${name}: XR frames`, () => window.c3dXR.frames > 5, [], 60000);
  return page.evaluate(() => window.c3d.user);
}

/** Sets the head, a controller (or hand) pose, in XR coordinates; quaternions as THREE.Quaternion. */
export async function setDevice(page, which, position, quaternion) {
  await page.evaluate((which, p, q) => {
    const d = window.c3dXR.device;
    const target = which === 'head' ? d : which.startsWith('hand:') ? d.hands[which.slice(5)] : d.controllers[which];
    target.position.set(p[0], p[1], p[2]);
    target.quaternion.set(q[0], q[1], q[2], q[3]);
  }, which, position.toArray(), quatXyzw(quaternion));
}

/** A controller button's value (trigger, squeeze, ...), applied from the next XR frame on. */
export async function setButton(page, hand, button, value) {
  await page.evaluate((hand, button, value) => window.c3dXR.device.controllers[hand].updateButtonValue(button, value), hand, button, value);
}

/** The own user's entry as the server last sent it. */
export const ownEntry = () => window.c3d.users().find((u) => u.index === window.c3d.user) ?? null;

/** Waits until the server's echo of the own pen is at `world` (within 1e-6 m) with these buttons. */
export async function waitForPen(page, world, buttons = null, what = 'the pen') {
  return waitFor(page, `the server's ${what} at ${world.map((v) => v.toFixed(4)).join(', ')}`, (w, b) => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    const pen = own?.pen;
    if (!pen || pen.pos.some((v, i) => Math.abs(v - w[i]) > 1e-6)) return null;
    if (b !== null && (own.buttons ?? pen.buttons) !== b) return null;
    return own;
  }, [world, buttons]);
}

/** The world centre of a widget of the own PIP from the server's pip pose and the widget's rect. */
export async function widgetWorld(page, name, lift = 0.005) {
  const found = await waitFor(page, `widget ${name} on the PIP`, (name) => {
    const own = window.c3d.users().find((u) => u.index === window.c3d.user);
    const rect = window.c3d.widgetRect(name);
    return own?.pip && rect ? { pip: own.pip, rect } : null;
  }, [name]);
  const { pip, rect } = found;
  const local = new Vector3((rect[0] + rect[2]) / 2, (rect[1] + rect[3]) / 2, lift);
  return local.applyQuaternion(fromWire(pip.rot)).add(new Vector3(...pip.pos)).toArray();
}
