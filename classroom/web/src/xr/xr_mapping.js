// WebXR's reference spaces are y up, construction.md's world z up. classroom.md: an XR pose maps to
// the world by (x, y, z)_xr -> (x, -z, y) (a +90 degree turn about x: "the turned frame"), then the
// room's placement (placement.js; the identity until the user places the world). The functions here
// give poses in the turned frame. Device conventions (session.md):
// the HMD looks along its -z with +y up, as XR's viewer does, so its rotation maps as it is; the pen's
// +x is the target ray's direction (XR's ray runs along -z); the PIP's panel is its xy plane.
import * as THREE from 'three';

export const XR_TO_WORLD = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);
export const WORLD_TO_XR = XR_TO_WORLD.clone().invert();
// The pen's +x onto the ray's -z: a +90 degree turn about y.
const PEN_IN_RAY = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 1, 0), Math.PI / 2);
// The panel in the left grip: lying on the hand like a tray, its writing side (+z) up along the grip's
// +y, its top edge (+y) forward along the grip's -z, its centre 12 cm ahead of the hand.
const PANEL_IN_GRIP = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), -Math.PI / 2);
const PANEL_OFFSET = new THREE.Vector3(0, 0, -0.12);
export const PEN_TIP_DISTANCE = 0.08;   // metres in front of the controller along its ray

/** A pose {position, quaternion} of the turned frame from an XRRigidTransform (or anything with position/orientation). */
export function worldPoseOf(transform, { offset = null, turn = null } = {}) {
  const p = transform.position;
  const o = transform.orientation;
  const q = new THREE.Quaternion(o.x, o.y, o.z, o.w);
  const position = new THREE.Vector3(p.x, p.y, p.z);
  if (offset) position.add(offset.clone().applyQuaternion(q));
  if (turn) q.multiply(turn);
  return { position: position.applyQuaternion(XR_TO_WORLD), quaternion: XR_TO_WORLD.clone().multiply(q).normalize() };
}

export function hmdPose(viewerTransform) {
  return worldPoseOf(viewerTransform);
}

/** The pen from the pen hand's controller's target ray: the tip PEN_TIP_DISTANCE along the ray. */
export function penPose(targetRayTransform) {
  return worldPoseOf(targetRayTransform, { offset: new THREE.Vector3(0, 0, -PEN_TIP_DISTANCE), turn: PEN_IN_RAY });
}

/**
 * The pen from a tracked hand's index fingertip: the tip at the joint, its +x along the finger (a
 * joint's -z runs along its bone towards the tip, as a target ray's does).
 */
export function fingertipPenPose(jointTransform) {
  return worldPoseOf(jointTransform, { turn: PEN_IN_RAY });
}

/** The PIP from the PIP hand's grip. */
export function pipPose(gripTransform) {
  return worldPoseOf(gripTransform, { offset: PANEL_OFFSET, turn: PANEL_IN_GRIP });
}
