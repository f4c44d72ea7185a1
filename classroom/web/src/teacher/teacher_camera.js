// Where the teacher looks from: straight down onto the whole construction (the camera's -z along the
// world's -z, +y along the world's +y, far enough that the objects' box fits), or through any user's
// head (their HMD pose, as they see it).
import * as THREE from 'three';
import { poseOf } from '../scene/user_state.js';

const DEFAULT_BOX = new THREE.Box3(new THREE.Vector3(-0.5, -0.5, 0), new THREE.Vector3(0.5, 0.5, 0.3));

export function fromAbove(view) {
  const box = new THREE.Box3();
  for (const entry of view.objects.values()) if (entry.group) box.expandByObject(entry.group);
  const fitted = box.isEmpty() ? DEFAULT_BOX : box;
  const center = fitted.getCenter(new THREE.Vector3());
  const size = fitted.getSize(new THREE.Vector3());
  const halfFov = THREE.MathUtils.degToRad(view.camera.fov / 2);
  const halfExtent = Math.max(size.y / 2, size.x / 2 / Math.max(view.camera.aspect, 1e-3), 0.05);
  const height = (halfExtent * 1.15) / Math.tan(halfFov);
  view.setCameraPose(new THREE.Vector3(center.x, center.y, fitted.max.z + height), new THREE.Quaternion());
}

/** The camera at a user's head; false when that user has no head pose yet. */
export function fromHead(view, userIndex) {
  const pose = poseOf(view.users.get(userIndex), 'hmd');
  if (!pose) return false;
  view.setCameraPose(pose.position, pose.quaternion);
  return true;
}
