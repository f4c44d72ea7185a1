// The student's headset session: three.js renders the room in WebXR (the world hung in the XR
// reference space by the y-up turn and the user's placement) and every frame the head, the pen and
// the PIP (xr_input.js: controllers or tracked hands, either handedness) go to the server as world
// samples. The own pen and PIP are drawn where the hands are this frame, not where the server's
// echo last put them. Immersive AR first (passthrough), VR otherwise (classroom.md, "Pages").
//
// Placing the world: hold the PIP hand's trigger (or pinch) and press the pen's trigger (or pinch)
// with the tip on the table's mark. While the PIP hand's trigger is held the pen's buttons do not
// reach the room (a placing press selects nothing), nor do they until the pen's press is released.
import { hmdPose, WORLD_TO_XR } from './xr_mapping.js';
import { readHands } from './xr_input.js';
import { Placement } from './placement.js';
import { FrameStats } from './frame_stats.js';
import { wireVector, wireQuaternion } from '../scene/poses.js';
import * as U from '../scene/user_state.js';
import * as THREE from 'three';
import { HEADSET_LIMITS, DESKTOP_LIMITS } from '../student/sender.js';

export async function supportedMode() {
  if (!navigator.xr) return null;
  for (const mode of ['immersive-ar', 'immersive-vr']) {
    try {
      if (await navigator.xr.isSessionSupported(mode)) return mode;
    } catch { /* not this one */ }
  }
  return null;
}

function sample(device, pose, buttons = 0) {
  return { device, pos: wireVector(pose.position), rot: wireQuaternion(pose.quaternion), buttons };
}

const samePlacement = (a, b) => JSON.stringify(a?.toWire() ?? null) === JSON.stringify(b?.toWire() ?? null);

export class XrSession {
  /**
   * @param view the SceneView
   * @param sender the page's Sender
   * @param options.hand 'right' or 'left': the pen hand
   * @param options.ownUser () => the page's user index (null before the welcome)
   */
  constructor(view, sender, { hand = 'right', ownUser = () => null } = {}) {
    this.view = view;
    this.sender = sender;
    this.hand = hand;
    this.ownUser = ownUser;
    this.session = null;
    this.placement = Placement.identity();
    this.placedHere = false;   // placed in this page (then the page's placement wins over the server's)
    this.placements = 0;
    this.penButtons = 0;      // as sent to the room
    this.rawPenButtons = 0;   // as the hand pressed them
    this.holdUntilRelease = false;
    this.input = { pen: null, pip: null };
    this.frames = 0;
    this.stats = new FrameStats();
    this.shown = { highlight: null, at: 0, frame: 0 };
    this.arrived = { highlight: null, at: 0 };   // when the server's message changing it arrived
    view.onChange((what) => {
      if (what !== 'users') return;
      const own = view.users.get(this.ownUser());
      const highlight = own ? U.highlightOf(own) : null;
      if (highlight !== this.arrived.highlight) this.arrived = { highlight, at: performance.now() };
    });
  }

  setHand(hand) {
    this.hand = hand;
  }

  /**
   * The server's word on this user's placement (`welcome`, after a reconnection or a reload): kept
   * unless this page placed the world itself, whose placement is then sent again (a placement made
   * while the connection was down would otherwise be lost).
   */
  onWelcome(wirePlacement) {
    const server = wirePlacement ? Placement.fromWire(wirePlacement) : Placement.identity();
    if (this.placedHere) {
      if (!samePlacement(server, this.placement)) this.sender.discrete({ place: this.placement.toWire() });
      return;
    }
    if (server) this.usePlacement(server);
  }

  usePlacement(placement) {
    this.placement = placement;
    // The world in the XR reference space: the turn back to y up after the placement.
    const world = this.view.world;
    if (this.session) {
      world.position.copy(placement.position).applyQuaternion(WORLD_TO_XR);
      world.quaternion.copy(WORLD_TO_XR).multiply(placement.quaternion);
      world.updateMatrixWorld(true);
    }
  }

  place(penInTurned) {
    const placement = Placement.fromPen(penInTurned);
    if (!placement) return false;
    // Poses mapped with the old placement must not follow the new one to the room.
    this.sender.dropPoses();
    this.sender.discrete({ place: placement.toWire() });
    this.usePlacement(placement);
    this.placedHere = true;
    this.placements += 1;
    return true;
  }

  async enter(mode) {
    const session = await navigator.xr.requestSession(mode, { requiredFeatures: ['local-floor'], optionalFeatures: ['hand-tracking'] });
    const renderer = this.view.renderer;
    renderer.xr.enabled = true;
    renderer.xr.setReferenceSpaceType('local-floor');
    await renderer.xr.setSession(session);
    this.session = session;
    this.mode = mode;
    this.usePlacement(this.placement);
    this.sender.setLimits(HEADSET_LIMITS);
    if (mode === 'immersive-ar') this.view.scene.background = null;   // passthrough
    this.view.suspendLoop = true;   // the XR frame loop renders now
    renderer.setAnimationLoop((time, frame) => this.onFrame(frame));
    session.addEventListener('end', () => this.onEnd());
    return session;
  }

  onFrame(frame) {
    const started = performance.now();
    const renderer = this.view.renderer;
    const space = renderer.xr.getReferenceSpace();
    if (frame && space) this.track(frame, space);
    renderer.render(this.view.scene, this.view.camera);
    this.frames += 1;
    const rendered = performance.now();
    this.noteShown(rendered);
    this.stats.add(started, rendered - started);
  }

  track(frame, space) {
    const viewer = frame.getViewerPose(space);
    if (viewer) this.sender.pose('hmd', sample('hmd', this.placement.toWorld(hmdPose(viewer.transform))));
    const { pen, pip } = readHands(frame, space, this.hand);
    this.input = { pen, pip };
    const modifier = Boolean(pip?.modifier);
    let penWorld = null;
    if (pen) {
      const primaryDown = (pen.buttons & 1) !== 0 && (this.rawPenButtons & 1) === 0;
      this.rawPenButtons = pen.buttons;
      if (modifier && primaryDown && this.place(pen.pose)) this.holdUntilRelease = true;
      if (this.holdUntilRelease && pen.buttons === 0) this.holdUntilRelease = false;
      const buttons = modifier || this.holdUntilRelease ? 0 : pen.buttons;
      penWorld = this.placement.toWorld(pen.pose);
      const s = sample('pen', penWorld, buttons);
      // A press or release must arrive; poses in between may be coalesced.
      if (buttons !== this.penButtons) this.sender.discrete({ sample: s }, 'pen');
      else this.sender.pose('pen', s);
      this.penButtons = buttons;
    }
    let pipWorld = null;
    if (pip) {
      pipWorld = this.placement.toWorld(pip.pose);
      this.sender.pose('pip', sample('pip', pipWorld));
    }
    this.view.setLocalDevicePoses({ pen: penWorld, pip: pipWorld });
  }

  /** When the frame first showed the own user's current highlight (latency measurements). */
  noteShown(now) {
    const own = this.view.users.get(this.ownUser());
    const highlight = own ? U.highlightOf(own) : null;
    if (highlight !== this.shown.highlight) this.shown = { highlight, at: now, frame: this.frames };
  }

  /**
   * Where a world point is drawn in each eye of the last XR frame: [[x, y] per eye] in pixels of
   * the drawing buffer, y down (as a snapshot PNG has them), or null outside a session.
   */
  eyePixelsOf(worldPoint) {
    if (!this.session) return null;
    const renderer = this.view.renderer;
    const height = renderer.getContext().drawingBufferHeight;
    const scenePoint = new THREE.Vector3(...worldPoint).applyMatrix4(this.view.world.matrixWorld);
    return renderer.xr.getCamera().cameras.map((eye) => {
      const v = scenePoint.clone().project(eye);
      const vp = eye.viewport;
      return [vp.x + ((v.x + 1) / 2) * vp.z, height - (vp.y + ((v.y + 1) / 2) * vp.w)];
    });
  }

  onEnd() {
    const renderer = this.view.renderer;
    renderer.setAnimationLoop(null);
    renderer.xr.enabled = false;
    this.sender.setLimits(DESKTOP_LIMITS);
    this.view.world.position.set(0, 0, 0);
    this.view.world.quaternion.identity();
    this.view.setLocalDevicePoses({ pen: null, pip: null });
    this.view.scene.background = this.view.background;
    this.view.suspendLoop = false;
    this.view.dirty = true;
    this.session = null;
  }
}
