// Poses on the wire (session.md): pos [x, y, z] in metres, rot a unit quaternion [w, x, y, z] from the
// device to the world (z up). three.js keeps quaternions as (x, y, z, w), so the order is swapped here
// and nowhere else. Everything read from the server is checked: a malformed pose gives null, never NaN.
import * as THREE from 'three';

export function isFiniteNumber(v) {
  return typeof v === 'number' && Number.isFinite(v);
}

/** A THREE.Vector3 from [x, y, z], or null when it is not three finite numbers. */
export function vectorFrom(value) {
  if (!Array.isArray(value) || value.length !== 3 || !value.every(isFiniteNumber)) return null;
  return new THREE.Vector3(value[0], value[1], value[2]);
}

/** A normalised THREE.Quaternion from [w, x, y, z], or null. */
export function quaternionFrom(value) {
  if (!Array.isArray(value) || value.length !== 4 || !value.every(isFiniteNumber)) return null;
  const q = new THREE.Quaternion(value[1], value[2], value[3], value[0]);
  if (q.lengthSq() < 1e-12) return null;
  return q.normalize();
}

/** {position, quaternion} from a pose object {pos, rot} (either may be missing: identity / origin). */
export function poseFrom(value) {
  if (!value || typeof value !== 'object') return null;
  const position = vectorFrom(value.pos ?? value.position);
  if (!position) return null;
  const quaternion = quaternionFrom(value.rot ?? value.rotation) ?? new THREE.Quaternion();
  return { position, quaternion };
}

export function wireVector(v) {
  return [v.x, v.y, v.z];
}

export function wireQuaternion(q) {
  return [q.w, q.x, q.y, q.z];
}

/** The pen's rotation for a pointing direction: its +x along `direction` (session.md's pen convention). */
export function penRotationAlong(direction) {
  return new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(1, 0, 0), direction.clone().normalize());
}
