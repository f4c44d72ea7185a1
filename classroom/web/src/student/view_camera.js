// The student's view: the camera is the user's HMD (session.md: it looks along its -z, +y up; the
// world's z is up). It starts at the desktop rig's home viewpoint and follows what the server says the
// user's HMD is (the home and end keys move it there); dragging with the right button (or shift and
// the left) orbits it about a point 1 m ahead, shift + wheel moves it along the view, and every change
// the user makes is sent as an hmd sample (coalesced to 30 Hz by the Sender).
import * as THREE from 'three';
import { wireVector, wireQuaternion } from '../scene/poses.js';

// DesktopRig::home_hmd: at (0, -0.9, 0.35) looking along +y, z up - a +90 degree turn about x.
export const HOME_POSITION = new THREE.Vector3(0, -0.9, 0.35);
export const HOME_QUATERNION = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);
// DesktopRig::home_pip: at (-0.25, -0.45, 0.25) with the same turn, its panel facing the user.
export const HOME_PIP_POSITION = new THREE.Vector3(-0.25, -0.45, 0.25);

export function homePipSample() {
  return { device: 'pip', pos: wireVector(HOME_PIP_POSITION), rot: wireQuaternion(HOME_QUATERNION), buttons: 0 };
}
const PIVOT_DISTANCE = 1.0;
const RADIANS_PER_PIXEL = 0.005;
const WORLD_UP = new THREE.Vector3(0, 0, 1);

export function isOrbitGesture(event) {
  return (event.buttons & 2) !== 0 || event.button === 2 || (event.shiftKey && ((event.buttons & 1) || event.button === 0));
}

export class ViewCamera {
  constructor(canvas, view, sender) {
    this.view = view;
    this.sender = sender;
    this.position = HOME_POSITION.clone();
    this.quaternion = HOME_QUATERNION.clone();
    this.userMovedAt = -Infinity;
    this.lastSent = null;
    this.dragFrom = null;
    this.apply();
    canvas.addEventListener('pointerdown', (e) => {
      if (!isOrbitGesture(e)) return;
      this.dragFrom = [e.clientX, e.clientY];
      canvas.setPointerCapture?.(e.pointerId);
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!this.dragFrom || !isOrbitGesture(e)) return;
      this.orbit(e.clientX - this.dragFrom[0], e.clientY - this.dragFrom[1]);
      this.dragFrom = [e.clientX, e.clientY];
    });
    canvas.addEventListener('pointerup', () => { this.dragFrom = null; });
    canvas.addEventListener('wheel', (e) => {
      if (!e.shiftKey) return;
      e.preventDefault();
      this.dolly(-(e.deltaY || e.deltaX) * 0.001);
    }, { passive: false });
  }

  forward() {
    return new THREE.Vector3(0, 0, -1).applyQuaternion(this.quaternion);
  }

  orbit(dx, dy) {
    const pivot = this.position.clone().addScaledVector(this.forward(), PIVOT_DISTANCE);
    const yaw = new THREE.Quaternion().setFromAxisAngle(WORLD_UP, -dx * RADIANS_PER_PIXEL);
    const right = new THREE.Vector3(1, 0, 0).applyQuaternion(this.quaternion);
    const pitch = new THREE.Quaternion().setFromAxisAngle(right, -dy * RADIANS_PER_PIXEL);
    const turn = yaw.multiply(pitch);
    const nextQuaternion = turn.clone().multiply(this.quaternion).normalize();
    // Not over the top: the view stays within 85 degrees of the horizon, so z stays up on the screen.
    const nextForward = new THREE.Vector3(0, 0, -1).applyQuaternion(nextQuaternion);
    if (Math.abs(nextForward.z) > Math.sin((85 * Math.PI) / 180)) return;
    this.position.sub(pivot).applyQuaternion(turn).add(pivot);
    this.quaternion.copy(nextQuaternion);
    this.userMoved();
  }

  dolly(metres) {
    this.position.addScaledVector(this.forward(), metres);
    this.userMoved();
  }

  userMoved() {
    this.userMovedAt = performance.now();
    this.apply();
    this.sendPose();
  }

  sendPose() {
    const sample = { device: 'hmd', pos: wireVector(this.position), rot: wireQuaternion(this.quaternion), buttons: 0 };
    this.lastSent = { position: this.position.clone(), quaternion: this.quaternion.clone() };
    this.sender.pose('hmd', sample);
  }

  apply() {
    this.view.setCameraPose(this.position, this.quaternion);
  }

  /**
   * The server's idea of this user's HMD. Taken when it is not an echo of what we sent and the user is
   * not in the middle of moving the view (keys like home and end move it on the server).
   */
  followServer(pose) {
    if (!pose) return;
    if (performance.now() - this.userMovedAt < 1000) return;
    const same = (a) => a && a.position.distanceTo(pose.position) < 1e-4 && Math.abs(a.quaternion.dot(pose.quaternion)) > 1 - 1e-8;
    if (same({ position: this.position, quaternion: this.quaternion })) return;
    if (same(this.lastSent) && this.lastSent) return;
    this.position.copy(pose.position);
    this.quaternion.copy(pose.quaternion);
    this.apply();
  }
}
