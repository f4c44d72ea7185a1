// The mouse as the pen (desktop mode): the pen's tip lies on the ray under the cursor - where the ray
// first meets an object or the PIP (SceneView.pick's order), else at a depth the wheel sets - and its
// +x points along the ray (session.md's pen axis). The left button is the pen's primary button
// (bit 0), the middle button its secondary (bit 1). While a button is held the tip stays at the depth
// it had at the press, so a dragged point follows the cursor instead of the ray catching the point
// itself. The right button (or shift with the left) is the view's, not the pen's.
import { penRotationAlong, wireVector, wireQuaternion } from '../scene/poses.js';

const MIN_DEPTH = 0.05;
const MAX_DEPTH = 20;

export class PointerPen {
  constructor(canvas, view, sender, { isOrbitGesture }) {
    this.canvas = canvas;
    this.view = view;
    this.sender = sender;
    this.isOrbitGesture = isOrbitGesture;
    this.depth = 0.6;          // metres along the ray when nothing is hit (the wheel changes it)
    this.buttons = 0;
    this.pressDepth = null;
    this.cursor = null;        // [x, y] in canvas pixels
    this.tip = null;
    this.lastHit = null;
    canvas.addEventListener('pointermove', (e) => this.onMove(e));
    canvas.addEventListener('pointerdown', (e) => this.onDown(e));
    canvas.addEventListener('pointerup', (e) => this.onUp(e));
    canvas.addEventListener('wheel', (e) => this.onWheel(e), { passive: false });
    canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  }

  cursorOf(event) {
    const r = this.canvas.getBoundingClientRect();
    return [event.clientX - r.left, event.clientY - r.top];
  }

  /** The pen's sample for the cursor: at the pressed depth while held, else at what the ray hits. */
  sampleAt([x, y]) {
    const ray = this.view.rayAt(x, y).ray;
    let distance;
    if (this.pressDepth !== null) {
      distance = this.pressDepth;
      this.lastHit = null;
    } else {
      const hit = this.view.pick(x, y);
      this.lastHit = hit ? { id: hit.id ?? null, pip: Boolean(hit.pip), distance: hit.distance } : null;
      distance = hit ? hit.distance : this.depth;
    }
    const tip = ray.origin.clone().addScaledVector(ray.direction, distance);
    this.tip = tip;
    this.tipDistance = distance;
    return {
      device: 'pen',
      pos: wireVector(tip),
      rot: wireQuaternion(penRotationAlong(ray.direction)),
      buttons: this.buttons,
    };
  }

  onMove(event) {
    if (this.isOrbitGesture(event)) return;
    this.cursor = this.cursorOf(event);
    this.sender.pose('pen', this.sampleAt(this.cursor));
  }

  static bitOf(button) {
    return button === 0 ? 1 : button === 1 ? 2 : 0;
  }

  onDown(event) {
    if (this.isOrbitGesture(event)) return;
    const bit = PointerPen.bitOf(event.button);
    if (!bit) return;
    event.preventDefault();
    this.canvas.setPointerCapture?.(event.pointerId);
    this.cursor = this.cursorOf(event);
    // Where the press lands is decided by what is under the cursor now; then the depth holds.
    const before = this.sampleAt(this.cursor);
    if (this.buttons === 0) this.pressDepth = this.tipDistance;
    this.buttons |= bit;
    this.sender.discrete({ sample: { ...before, buttons: this.buttons } }, 'pen');
  }

  onUp(event) {
    const bit = PointerPen.bitOf(event.button);
    if (!bit || !(this.buttons & bit)) return;
    this.cursor = this.cursorOf(event);
    this.buttons &= ~bit;
    const sample = this.sampleAt(this.cursor);
    if (this.buttons === 0) this.pressDepth = null;
    this.sender.discrete({ sample }, 'pen');
  }

  onWheel(event) {
    if (event.shiftKey) return;   // shift + wheel moves the view (ViewCamera)
    event.preventDefault();
    const factor = Math.exp(-event.deltaY * 0.001);
    this.depth = Math.min(MAX_DEPTH, Math.max(MIN_DEPTH, this.depth * factor));
    if (this.pressDepth !== null) this.pressDepth = Math.min(MAX_DEPTH, Math.max(MIN_DEPTH, this.pressDepth * factor));
    if (this.cursor) this.sender.pose('pen', this.sampleAt(this.cursor));
  }
}
