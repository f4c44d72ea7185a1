// A tube around a polyline (a curve's binary frame), so curves are seen as well as segments are: a
// ring of vertices at every polyline vertex, its frame carried along by parallel transport (no twist
// where the curve turns), the rings joined by quads. Closed loops join the last ring to the first.
import * as THREE from 'three';

const RADIAL = 6;

export function polylineTube(positions, radius, closed) {
  const count = positions.length / 3;
  const points = [];
  for (let i = 0; i < count; ++i) {
    const p = new THREE.Vector3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    if (points.length === 0 || p.distanceToSquared(points[points.length - 1]) > 1e-14) points.push(p);
  }
  if (closed && points.length > 2 && points[0].distanceToSquared(points[points.length - 1]) < 1e-14) points.pop();
  const n = points.length;
  if (n < 2) return null;
  const tangentAt = (i) => {
    const prev = points[closed ? (i - 1 + n) % n : Math.max(i - 1, 0)];
    const next = points[closed ? (i + 1) % n : Math.min(i + 1, n - 1)];
    return next.clone().sub(prev).normalize();
  };
  let tangent = tangentAt(0);
  // Any normal to start with: the axis least aligned with the tangent, made perpendicular.
  const seed = Math.abs(tangent.x) < 0.9 ? new THREE.Vector3(1, 0, 0) : new THREE.Vector3(0, 1, 0);
  let normal = seed.sub(tangent.clone().multiplyScalar(seed.dot(tangent))).normalize();
  const vertices = new Float32Array(n * RADIAL * 3);
  const normals = new Float32Array(n * RADIAL * 3);
  const turn = new THREE.Quaternion();
  for (let i = 0; i < n; ++i) {
    const t = tangentAt(i);
    turn.setFromUnitVectors(tangent, t);
    normal.applyQuaternion(turn).normalize();
    tangent = t;
    const binormal = new THREE.Vector3().crossVectors(tangent, normal);
    for (let k = 0; k < RADIAL; ++k) {
      const a = (2 * Math.PI * k) / RADIAL;
      const dir = normal.clone().multiplyScalar(Math.cos(a)).addScaledVector(binormal, Math.sin(a));
      const o = 3 * (i * RADIAL + k);
      vertices[o] = points[i].x + radius * dir.x;
      vertices[o + 1] = points[i].y + radius * dir.y;
      vertices[o + 2] = points[i].z + radius * dir.z;
      normals[o] = dir.x;
      normals[o + 1] = dir.y;
      normals[o + 2] = dir.z;
    }
  }
  const segments = closed ? n : n - 1;
  const indices = new Uint32Array(segments * RADIAL * 6);
  let j = 0;
  for (let i = 0; i < segments; ++i) {
    const a = i * RADIAL;
    const b = ((i + 1) % n) * RADIAL;
    for (let k = 0; k < RADIAL; ++k) {
      const k1 = (k + 1) % RADIAL;
      indices.set([a + k, b + k, a + k1, a + k1, b + k, b + k1], j);
      j += 6;
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(vertices, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
  geometry.setIndex(new THREE.BufferAttribute(indices, 1));
  return geometry;
}
