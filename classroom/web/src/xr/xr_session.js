// The student's headset session: three.js renders the room in WebXR (the world turned from z up to
// XR's y up) and every frame the head, the pen (right controller's ray; trigger = primary button,
// squeeze = secondary) and the PIP (left grip) go to the server as samples in the world frame.
// Immersive AR first (passthrough), VR otherwise (classroom.md, "Pages").
import { hmdPose, penPose, pipPose, WORLD_TO_XR } from './xr_mapping.js';
import { wireVector, wireQuaternion } from '../scene/poses.js';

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

function buttonsOf(gamepad) {
  if (!gamepad) return 0;
  return (gamepad.buttons[0]?.pressed ? 1 : 0) | (gamepad.buttons[1]?.pressed ? 2 : 0);
}

export class XrSession {
  constructor(view, sender) {
    this.view = view;
    this.sender = sender;
    this.session = null;
    this.penButtons = 0;
    this.frames = 0;
  }

  async enter(mode) {
    const session = await navigator.xr.requestSession(mode, { requiredFeatures: ['local-floor'] });
    const renderer = this.view.renderer;
    renderer.xr.enabled = true;
    renderer.xr.setReferenceSpaceType('local-floor');
    await renderer.xr.setSession(session);
    this.session = session;
    this.mode = mode;
    this.view.world.quaternion.copy(WORLD_TO_XR);
    if (mode === 'immersive-ar') this.view.scene.background = null;   // passthrough
    this.view.suspendLoop = true;   // the XR frame loop renders now
    renderer.setAnimationLoop((time, frame) => this.onFrame(frame));
    session.addEventListener('end', () => this.onEnd());
    return session;
  }

  onFrame(frame) {
    const renderer = this.view.renderer;
    const space = renderer.xr.getReferenceSpace();
    if (frame && space) {
      const viewer = frame.getViewerPose(space);
      if (viewer) this.sender.pose('hmd', sample('hmd', hmdPose(viewer.transform)));
      for (const source of frame.session.inputSources) {
        if (source.handedness === 'right' && source.targetRaySpace) {
          const ray = frame.getPose(source.targetRaySpace, space);
          if (!ray) continue;
          const buttons = buttonsOf(source.gamepad);
          const s = sample('pen', penPose(ray.transform), buttons);
          // A press or release must arrive; poses in between may be coalesced.
          if (buttons !== this.penButtons) this.sender.discrete({ sample: s }, 'pen');
          else this.sender.pose('pen', s);
          this.penButtons = buttons;
        } else if (source.handedness === 'left' && source.gripSpace) {
          const grip = frame.getPose(source.gripSpace, space);
          if (grip) this.sender.pose('pip', sample('pip', pipPose(grip.transform)));
        }
      }
    }
    this.frames += 1;
    renderer.render(this.view.scene, this.view.camera);
  }

  onEnd() {
    const renderer = this.view.renderer;
    renderer.setAnimationLoop(null);
    renderer.xr.enabled = false;
    this.view.world.quaternion.identity();
    this.view.scene.background = this.view.background;
    this.view.suspendLoop = false;
    this.view.dirty = true;
    this.session = null;
  }
}
