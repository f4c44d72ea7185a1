// Meshes for one construction object from its `draw` field (docs/classroom.md) or its binary geometry.
// Every mesh that can be pointed at carries userData.pick = {id, rank}: rank 0 points, 1 curves,
// 2 surfaces - the interaction layer's own picking order (docs/interaction.md, "Picking"), which the
// pointer uses so that a point seen through a translucent surface is the one the mouse gets.
import * as THREE from 'three';
import { vectorFrom, isFiniteNumber } from './poses.js';
import { PART_TRIANGLES, PART_CLOSED_LOOP } from './geometry_frame.js';
import { polylineTube } from './polyline_tube.js';

export const POINT_RADIUS = 0.012;   // under the 2.5 cm pick radius: a hit on the sphere picks the point
const SEGMENT_RADIUS = 0.004;
// Faint enough that a student inside a big cylinder still sees the curves and points on it.
const SURFACE_OPACITY = 0.2;
export const RANK_POINT = 0;
export const RANK_CURVE = 1;
export const RANK_SURFACE = 2;

const Z = new THREE.Vector3(0, 0, 1);

function solid(color) {
  return new THREE.MeshPhongMaterial({ color, shininess: 40 });
}

function translucent(color) {
  return new THREE.MeshPhongMaterial({
    color, transparent: true, opacity: SURFACE_OPACITY, side: THREE.DoubleSide, depthWrite: false, shininess: 20,
  });
}

function lineMaterial(color) {
  return new THREE.LineBasicMaterial({ color });
}

function tagged(mesh, id, rank) {
  mesh.userData.pick = { id, rank };
  return mesh;
}

/** A cylinder from a to b (three's cylinder runs along +y: rotate it onto b - a). */
function tube(a, b, radius, material) {
  const axis = new THREE.Vector3().subVectors(b, a);
  const length = axis.length();
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, Math.max(length, 1e-6), 12, 1), material);
  mesh.position.copy(a).addScaledVector(axis, 0.5);
  if (length > 0) mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.divideScalar(length));
  return mesh;
}

function pointMesh(id, at, color) {
  const mesh = new THREE.Mesh(new THREE.SphereGeometry(POINT_RADIUS, 20, 14), solid(color));
  mesh.position.copy(at);
  return { meshes: [tagged(mesh, id, RANK_POINT)], anchor: at.clone() };
}

function segmentMesh(id, a, b, color) {
  return { meshes: [tagged(tube(a, b, SEGMENT_RADIUS, solid(color)), id, RANK_CURVE)], anchor: a.clone().lerp(b, 0.5) };
}

function discMesh(id, d, color) {
  const center = vectorFrom(d?.center);
  const normal = vectorFrom(d?.normal);
  const radius = d?.radius;
  if (!center || !normal || !isFiniteNumber(radius) || radius <= 0 || normal.lengthSq() === 0) return null;
  const disc = new THREE.Mesh(new THREE.CircleGeometry(radius, 64), translucent(color));
  disc.position.copy(center);
  disc.quaternion.setFromUnitVectors(Z, normal.normalize());
  const rim = new THREE.LineLoop(new THREE.EdgesGeometry(new THREE.CircleGeometry(radius, 64)), lineMaterial(color));
  rim.position.copy(center);
  rim.quaternion.copy(disc.quaternion);
  return { meshes: [tagged(disc, null, RANK_SURFACE), rim], anchor: center.clone() };
}

function sphereMesh(id, s, color) {
  const center = vectorFrom(s?.center);
  const radius = s?.radius;
  if (!center || !isFiniteNumber(radius) || radius <= 0) return null;
  const mesh = new THREE.Mesh(new THREE.SphereGeometry(radius, 48, 32), translucent(color));
  mesh.position.copy(center);
  return { meshes: [tagged(mesh, id, RANK_SURFACE)], anchor: center.clone().addScaledVector(Z, radius) };
}

function arrowsMesh(id, a, color) {
  const origin = vectorFrom(a?.origin);
  if (!origin || !Array.isArray(a.axes)) return null;
  const meshes = [];
  a.axes.slice(0, 3).forEach((axisValue, k) => {
    const axis = vectorFrom(axisValue);
    if (!axis || axis.lengthSq() === 0) return;
    const axisColor = typeof a.colors?.[k] === 'string' ? a.colors[k] : color;
    const length = axis.length();
    const end = origin.clone().add(axis);
    const material = solid(axisColor);
    const shaft = tagged(tube(origin, end, SEGMENT_RADIUS * 0.75, material), id, RANK_CURVE);
    const head = new THREE.Mesh(new THREE.ConeGeometry(0.008, Math.min(0.025, length * 0.3), 12), material);
    // An axis with its own colour (a frame's t, n, b) keeps it when selected; the label shows the state.
    shaft.userData.fixedColor = head.userData.fixedColor = axisColor !== color;
    meshes.push(shaft);
    head.position.copy(end);
    head.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.clone().normalize());
    meshes.push(head);
  });
  if (meshes.length === 0) return null;
  return { meshes, anchor: origin.clone() };
}

function binaryMeshes(id, geometry, color) {
  const meshes = [];
  let anchor = null;
  for (const part of geometry.parts) {
    const buffer = new THREE.BufferGeometry();
    buffer.setAttribute('position', new THREE.BufferAttribute(part.positions, 3));
    const vertices = part.positions.length / 3;
    if (vertices === 0) continue;
    if (part.kind === PART_TRIANGLES) {
      buffer.setAttribute('normal', new THREE.BufferAttribute(part.normals, 3));
      buffer.setIndex(new THREE.BufferAttribute(part.indices, 1));
      meshes.push(tagged(new THREE.Mesh(buffer, translucent(color)), id, RANK_SURFACE));
    } else {
      const tubeGeometry = polylineTube(part.positions, SEGMENT_RADIUS * 0.75, part.kind === PART_CLOSED_LOOP);
      if (tubeGeometry) {
        meshes.push(tagged(new THREE.Mesh(tubeGeometry, solid(color)), id, RANK_CURVE));
      } else {
        const LineType = part.kind === PART_CLOSED_LOOP ? THREE.LineLoop : THREE.Line;
        meshes.push(tagged(new LineType(buffer, lineMaterial(color)), id, RANK_CURVE));
      }
    }
    if (!anchor) {
      const k = Math.floor(vertices / 2) * 3;
      anchor = new THREE.Vector3(part.positions[k], part.positions[k + 1], part.positions[k + 2]);
    }
  }
  if (meshes.length === 0) return null;
  return { meshes, anchor };
}

/**
 * The meshes of an object: {meshes, anchor} (the anchor is where its label goes), or null when there is
 * nothing to draw (a scalar, an undefined object, a draw the client does not know, binary not yet here).
 */
export function meshesFor(id, draw, geometry, color) {
  if (!draw || typeof draw !== 'object') return null;
  if (draw.binary) return geometry ? binaryMeshes(id, geometry, color) : null;
  if ('point' in draw) {
    const at = vectorFrom(draw.point);
    return at ? pointMesh(id, at, color) : null;
  }
  if ('segment' in draw) {
    const a = vectorFrom(draw.segment?.[0]);
    const b = vectorFrom(draw.segment?.[1]);
    return a && b ? segmentMesh(id, a, b, color) : null;
  }
  if ('disc' in draw) return fixIds(discMesh(id, draw.disc, color), id);
  if ('sphere' in draw) return sphereMesh(id, draw.sphere, color);
  if ('arrows' in draw) return arrowsMesh(id, draw.arrows, color);
  return null;
}

function fixIds(result, id) {
  if (result) for (const m of result.meshes) if (m.userData.pick) m.userData.pick.id = id;
  return result;
}

/** Recolours an object's meshes (selection, highlight) without rebuilding them. */
export function tint(meshes, color) {
  for (const mesh of meshes) {
    if (mesh.userData.fixedColor) continue;
    mesh.material.color.set(color);
  }
}

export function dispose(object3d) {
  object3d.traverse((node) => {
    node.geometry?.dispose();
    if (node.material) {
      node.material.map?.dispose();
      node.material.dispose();
    }
  });
}
