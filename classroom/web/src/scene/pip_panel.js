// The user's PIP drawn as a panel in 3D at its pose: the widgets of the `pip` message (panel
// coordinates in metres, x right, y up, +z out of the writing side: docs/interaction.md) painted into
// one canvas texture, the hovered widget, the open menu's tab and toggles that are on marked, the help
// note and the status line in their strips. The front plane is pickable (rank "pip").
import * as THREE from 'three';

export const PANEL_WIDTH = 0.34;
export const PANEL_HEIGHT = 0.24;
const PIXELS_PER_METRE = 3000;
const HELP_STRIP = [-0.17, 0.08, 0.17, 0.12];
const STATUS_STRIP = [-0.17, -0.12, -0.04, -0.09];  // right of it: Slower, Faster, Animate, Run once, Check

function validRect(r) {
  return Array.isArray(r) && r.length === 4 && r.every((v) => typeof v === 'number' && Number.isFinite(v));
}

export class PipPanel {
  constructor(width = PANEL_WIDTH, height = PANEL_HEIGHT) {
    this.width = width;
    this.height = height;
    this.canvas = document.createElement('canvas');
    this.canvas.width = Math.round(width * PIXELS_PER_METRE);
    this.canvas.height = Math.round(height * PIXELS_PER_METRE);
    this.texture = new THREE.CanvasTexture(this.canvas);
    this.texture.colorSpace = THREE.SRGBColorSpace;
    this.texture.anisotropy = 4;
    this.group = new THREE.Group();
    this.group.name = 'pip';
    const front = new THREE.Mesh(new THREE.PlaneGeometry(width, height),
      new THREE.MeshBasicMaterial({ map: this.texture, side: THREE.FrontSide }));
    front.userData.pip = true;
    const back = new THREE.Mesh(new THREE.PlaneGeometry(width, height),
      new THREE.MeshBasicMaterial({ color: '#303338', side: THREE.FrontSide }));
    back.rotation.y = Math.PI;
    back.userData.pip = true;
    this.group.add(front, back);
    this.front = front;
    this.group.visible = false;
    this.widgets = [];
    this.state = { hovered: null, open: null, help: '', status: { text: '', error: false }, pointMode: false };
    this.paint();
  }

  /** Widgets from a `pip` message; odd entries are skipped. */
  setWidgets(widgets) {
    this.widgets = (Array.isArray(widgets) ? widgets : []).filter((w) => w && typeof w.name === 'string' && validRect(w.rect));
    this.paint();
  }

  setState(state) {
    const next = { ...this.state, ...state };
    if (JSON.stringify(next) === JSON.stringify(this.state)) return;
    this.state = next;
    this.paint();
  }

  setPose(pose) {
    if (!pose) {
      this.group.visible = false;
      return;
    }
    this.group.visible = true;
    this.group.position.copy(pose.position);
    this.group.quaternion.copy(pose.quaternion);
  }

  /** The world position of a panel point (x, y) metres, z out of the panel. */
  worldOf(x, y, z = 0) {
    this.group.updateMatrixWorld();
    return new THREE.Vector3(x, y, z).applyMatrix4(this.group.matrixWorld);
  }

  widget(name) {
    return this.widgets.find((w) => w.name === name) ?? null;
  }

  toCanvas(x, y) {
    return [(x + this.width / 2) * PIXELS_PER_METRE, (this.height / 2 - y) * PIXELS_PER_METRE];
  }

  paintRect(rect, fill, stroke) {
    const c = this.canvas.getContext('2d');
    const [x0, y0] = this.toCanvas(rect[0], rect[3]);
    const [x1, y1] = this.toCanvas(rect[2], rect[1]);
    c.fillStyle = fill;
    c.fillRect(x0 + 2, y0 + 2, x1 - x0 - 4, y1 - y0 - 4);
    if (stroke) {
      c.strokeStyle = stroke;
      c.lineWidth = 4;
      c.strokeRect(x0 + 2, y0 + 2, x1 - x0 - 4, y1 - y0 - 4);
    }
    return [x0, y0, x1, y1];
  }

  paintText(box, text, color, size, align = 'center') {
    const c = this.canvas.getContext('2d');
    const [x0, y0, x1, y1] = box;
    c.save();
    c.beginPath();
    c.rect(x0, y0, x1 - x0, y1 - y0);
    c.clip();
    c.fillStyle = color;
    c.font = `${size}px sans-serif`;
    c.textBaseline = 'middle';
    c.textAlign = align;
    let fitted = text;
    while (fitted.length > 1 && c.measureText(fitted).width > x1 - x0 - 12) fitted = fitted.slice(0, -2) + '…';
    c.fillText(fitted, align === 'center' ? (x0 + x1) / 2 : x0 + 8, (y0 + y1) / 2);
    c.restore();
  }

  paint() {
    const c = this.canvas.getContext('2d');
    c.fillStyle = '#1d2024';
    c.fillRect(0, 0, this.canvas.width, this.canvas.height);
    const { hovered, open, help, status, pointMode } = this.state;
    for (const w of this.widgets) {
      const isOpenTab = open && w.name === `tab:${open}`;
      const on = w.on === true || (w.name === 'sys:point' && pointMode);
      const fill = on ? '#2f7d3a' : isOpenTab ? '#4a6fa5' : w.name.startsWith('op:') ? '#3a3f47' : '#2b2f35';
      const stroke = w.name === hovered ? '#ffffff' : '#596170';
      const box = this.paintRect(w.rect, fill, stroke);
      let label = typeof w.label === 'string' ? w.label : w.name;
      if (typeof w.value === 'number') label += ` ${w.value}`;
      this.paintText(box, label, '#f0f0f0', 24);
    }
    const helpBox = this.paintRect(HELP_STRIP, '#24272c', null);
    this.paintText(helpBox, help || '', '#d8d8a0', 22, 'left');
    const statusBox = this.paintRect(STATUS_STRIP, '#24272c', null);
    this.paintText(statusBox, status.text || '', status.error ? '#ff6b6b' : '#b8e0b8', 24, 'left');
    this.texture.needsUpdate = true;
  }
}
