// The teacher's 3D view of one room (live: /ws/teacher?token=..&watch=ROOM) or of one journal
// (replay: ..&replay=NAME). Same messages as a student gets, drawn by the shared SceneView with every
// user's pen, head and panel; the camera from above or from a chosen user's head.
import { SceneView } from '../scene/scene_view.js';
import { ReconnectingSocket, socketUrl } from '../net/reconnecting_socket.js';
import { nameOf } from '../scene/user_state.js';
import { fromAbove, fromHead } from './teacher_camera.js';
import { ReplayTimeline } from './replay_timeline.js';
import { el } from './dom.js';

export class WatchView {
  constructor(root, token) {
    this.root = root;
    this.token = token;
    this.canvas = root.querySelector('canvas');
    this.title = root.querySelector('.watch-title');
    this.cameraSelect = root.querySelector('select.camera');
    this.view = new SceneView(this.canvas, { viewerUser: null, drawAllPips: true, preserveDrawingBuffer: true });
    this.timeline = new ReplayTimeline(root.querySelector('.timeline'), (m) => this.socket?.send(m));
    this.socket = null;
    this.mode = null;
    this.target = null;
    this.cameraSelect.onchange = () => this.placeCamera();
    this.view.onChange((what) => {
      if (what === 'users') this.refreshCameraChoices();
      if (['object', 'removed', 'geometry', 'users', 'clear'].includes(what)) this.placeCamera();
    });
  }

  open(mode, target) {
    this.socket?.close();
    this.view.clear();
    this.mode = mode;
    this.target = target;
    this.title.textContent = mode === 'replay' ? `replay of ${target}` : `room ${target} (live)`;
    this.timeline.root.hidden = mode !== 'replay';
    // Frames of a socket that has been replaced (another room chosen) are ignored.
    const current = () => this.socket === socket;
    const socket = new ReconnectingSocket(socketUrl('/ws/teacher', { token: this.token, [mode]: target }), {
      onOpen: () => { if (current()) { this.view.clear(); this.root.dataset.state = 'open'; } },
      onClose: () => { if (current()) this.root.dataset.state = 'reconnecting'; },
      onMessage: (message) => {
        if (!current()) return;
        if (message?.type === 'replay') this.timeline.show(message);
        else this.view.handleMessage(message);
      },
      onBinary: (buffer) => { if (current()) this.view.handleBinary(buffer); },
    });
    this.socket = socket;
  }

  refreshCameraChoices() {
    const current = this.cameraSelect.value;
    const options = [el('option', { value: 'above' }, 'from above')];
    for (const [index, user] of [...this.view.users].sort((a, b) => a[0] - b[0])) {
      options.push(el('option', { value: String(index) }, `${nameOf(user) || `user ${index}`}'s head`));
    }
    if (options.length === this.cameraSelect.options.length) return;
    this.cameraSelect.replaceChildren(...options);
    this.cameraSelect.value = [...this.cameraSelect.options].some((o) => o.value === current) ? current : 'above';
  }

  placeCamera() {
    const choice = this.cameraSelect.value || 'above';
    if (choice !== 'above') {
      const index = Number(choice);
      this.view.setViewer(index, index);   // their selection, highlight and hidden layers, as they see it
      if (fromHead(this.view, index)) return;
    } else if (this.view.viewerUser !== null) {
      this.view.setViewer(null, null);
    }
    fromAbove(this.view);
  }
}
