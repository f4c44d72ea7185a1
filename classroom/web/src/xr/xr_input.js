// What the hands do in one XR frame (classroom.md, "Coordinates in a headset"): the pen hand gives
// the pen - a controller's target ray (trigger = primary, squeeze = secondary) or, with hand
// tracking, the index fingertip (a pinch = primary) - and the other hand holds the PIP (a
// controller's grip, or the tracked hand's grip). The PIP hand's own trigger or pinch is the
// placing modifier (placement.js). Poses are in the turned frame (xr_mapping.js), not yet placed.
import { penPose, fingertipPenPose, pipPose } from './xr_mapping.js';
import { otherHand } from './handedness.js';

const pressed = (gamepad, i) => Boolean(gamepad?.buttons[i]?.pressed);

function penOf(frame, space, source) {
  if (source.hand) {
    const tip = source.hand.get('index-finger-tip');
    const joint = tip && frame.getJointPose(tip, space);
    if (!joint) return null;
    return { pose: fingertipPenPose(joint.transform), buttons: pressed(source.gamepad, 0) ? 1 : 0, hand: true };
  }
  const ray = source.targetRaySpace && frame.getPose(source.targetRaySpace, space);
  if (!ray) return null;
  const buttons = (pressed(source.gamepad, 0) ? 1 : 0) | (pressed(source.gamepad, 1) ? 2 : 0);
  return { pose: penPose(ray.transform), buttons, hand: false };
}

function pipOf(frame, space, source) {
  const grip = source.gripSpace && frame.getPose(source.gripSpace, space);
  if (!grip) return null;
  // A controller's trigger or a hand's pinch: both are the source's first button.
  return { pose: pipPose(grip.transform), modifier: pressed(source.gamepad, 0), hand: Boolean(source.hand) };
}

/**
 * {pen, pip}: each null when its hand is not tracked in this frame. Only tracked pointers (a
 * controller, a tracked hand) give poses; a gaze or a screen touch is not a pen. A transient pointer
 * (visionOS: it exists while the hand pinches, aimed along the gaze) is taken as its hand's press.
 */
export function readHands(frame, space, penHand) {
  const pipHand = otherHand(penHand);
  let pen = null;
  let pip = null;
  const transient = new Set();
  for (const source of frame.session.inputSources) {
    if (source.targetRayMode === 'transient-pointer') transient.add(source.handedness);
    if (source.targetRayMode !== 'tracked-pointer') continue;
    if (source.handedness === penHand && !pen) pen = penOf(frame, space, source);
    else if (source.handedness === pipHand && !pip) pip = pipOf(frame, space, source);
  }
  if (pen && transient.has(penHand)) pen.buttons |= 1;
  if (pip && transient.has(pipHand)) pip.modifier = true;
  return { pen, pip };
}
