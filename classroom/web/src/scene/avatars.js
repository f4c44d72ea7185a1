// Other users' pens and heads, in their colours: a pen is a cone whose apex is the tip, pointing along
// its +x (session.md); a head is a sphere with a visor on its -z side (the HMD looks along -z), and the
// user's name over it. The viewer's own head is not drawn (the camera is there); its own pen is, so the
// keys' effect is seen.
import * as THREE from 'three';
import { makeLabel } from './labels.js';

function penMesh(color) {
  const group = new THREE.Group();
  const cone = new THREE.Mesh(new THREE.ConeGeometry(0.006, 0.07, 12), new THREE.MeshPhongMaterial({ color }));
  // Cone along +y with its apex at +h/2: turn the apex onto +x and put it at the origin (the tip).
  cone.rotation.z = -Math.PI / 2;
  cone.position.x = -0.035;
  group.add(cone);
  return group;
}

function headMesh(color, name) {
  const group = new THREE.Group();
  const skull = new THREE.Mesh(new THREE.SphereGeometry(0.07, 20, 14),
    new THREE.MeshPhongMaterial({ color, transparent: true, opacity: 0.8 }));
  const visor = new THREE.Mesh(new THREE.BoxGeometry(0.12, 0.05, 0.03), new THREE.MeshPhongMaterial({ color: '#222222' }));
  visor.position.z = -0.065;
  group.add(skull, visor);
  if (name) {
    const label = makeLabel(name, color);
    label.position.set(0, 0.1, 0);
    group.add(label);
  }
  return group;
}

export class Avatar {
  constructor(color, name) {
    this.pen = penMesh(color);
    this.head = headMesh(color, name);
    this.pen.visible = false;
    this.head.visible = false;
  }

  update(penPose, headPose, { showHead, connected }) {
    for (const [mesh, pose, show] of [[this.pen, penPose, true], [this.head, headPose, showHead]]) {
      mesh.visible = Boolean(pose && show && connected);
      if (pose) {
        mesh.position.copy(pose.position);
        mesh.quaternion.copy(pose.quaternion);
      }
    }
  }
}
