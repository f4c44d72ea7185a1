// Text labels that always face the viewer: sprites (three.js turns them to the camera) with a canvas
// texture, a constant size on the screen (sizeAttenuation off) so far objects stay readable.
import * as THREE from 'three';

const FONT_PX = 28;

export function makeLabel(text, color = '#ffffff') {
  const canvas = document.createElement('canvas');
  const context = canvas.getContext('2d');
  context.font = `bold ${FONT_PX}px sans-serif`;
  const width = Math.ceil(context.measureText(text).width) + 12;
  canvas.width = width;
  canvas.height = FONT_PX + 12;
  context.font = `bold ${FONT_PX}px sans-serif`;
  context.textBaseline = 'middle';
  context.lineWidth = 5;
  context.strokeStyle = 'rgba(0, 0, 0, 0.8)';
  context.strokeText(text, 6, canvas.height / 2);
  context.fillStyle = color;
  context.fillText(text, 6, canvas.height / 2);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  // Depth-tested: the opaque PIP and points hide labels behind them; translucent surfaces write no
  // depth, so labels show through them.
  const material = new THREE.SpriteMaterial({ map: texture, depthTest: true, depthWrite: false, sizeAttenuation: false });
  const sprite = new THREE.Sprite(material);
  const height = 0.035;   // of the viewport's height
  sprite.scale.set((height * canvas.width) / canvas.height, height, 1);
  sprite.center.set(-0.15, -0.15);   // beside the anchor, not over it
  sprite.renderOrder = 10;
  return sprite;
}
