// The room's placement of the world in a headset (classroom.md, "Coordinates in a headset";
// docs/classroom.md, "Headsets: placement"): the pose of the world frame in the XR reference space
// after its y-up to z-up turn ("the turned frame"). A pose p in the turned frame is the world pose
// placement⁻¹ · p, so two headsets whose reference spaces differ but which placed the world on the
// same physical mark send the same world pose for the same physical pose.
//
// Placing: the student holds the pen tip on the mark with the pen pointing along the mark's arrow
// and presses. The world's origin goes to the tip, its z axis straight up (the reference space's +y:
// gravity), its x axis along the pen's direction levelled onto the horizontal, so a tilt of the
// pen does not tilt the world.
import * as THREE from 'three';
import { wireVector, wireQuaternion, poseFrom } from '../scene/poses.js';

const Z = new THREE.Vector3(0, 0, 1);

export class Placement {
  constructor(position = new THREE.Vector3(), quaternion = new THREE.Quaternion()) {
    this.position = position.clone();
    this.quaternion = quaternion.clone().normalize();
    this.inverse = this.quaternion.clone().invert();
  }

  static identity() {
    return new Placement();
  }

  /** From the wire ({pos, rot}, as `welcome` and `users` carry it); null when malformed. */
  static fromWire(value) {
    const pose = poseFrom(value);
    return pose ? new Placement(pose.position, pose.quaternion) : null;
  }

  /**
   * The placement a pen pose (in the turned frame) gives: origin at the tip, z up, x along the
   * pen's +x levelled. Null when the pen points (within 1 degree) straight up or down: then no
   * direction on the table is meant.
   */
  static fromPen(penInTurned) {
    const along = new THREE.Vector3(1, 0, 0).applyQuaternion(penInTurned.quaternion);
    along.z = 0;
    if (along.length() < Math.sin(Math.PI / 180)) return null;
    const yaw = Math.atan2(along.y, along.x);
    return new Placement(penInTurned.position, new THREE.Quaternion().setFromAxisAngle(Z, yaw));
  }

  get isIdentity() {
    return this.position.lengthSq() === 0 && this.quaternion.equals(new THREE.Quaternion());
  }

  /** A pose {position, quaternion} of the turned frame as a world pose. */
  toWorld(pose) {
    return {
      position: pose.position.clone().sub(this.position).applyQuaternion(this.inverse),
      quaternion: this.inverse.clone().multiply(pose.quaternion).normalize(),
    };
  }

  toWire() {
    return { pos: wireVector(this.position), rot: wireQuaternion(this.quaternion) };
  }
}
