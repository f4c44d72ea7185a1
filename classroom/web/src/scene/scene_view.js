// The room as a three.js scene, shared by the student's and the teacher's page: it takes the server's
// messages (object, removed, users, pip, binary geometry frames), keeps the construction and the users,
// and draws them - objects in their colours, the viewer's selection gold and highlight white, pens and
// heads, the viewer's PIP, labels. The world is construction.md's, z up. It renders on demand (after a
// change), not every frame: the machines running a class are small.
import * as THREE from 'three';
import { meshesFor, tint, dispose, RANK_SURFACE } from './object_meshes.js';
import { makeLabel } from './labels.js';
import { parseGeometryFrame } from './geometry_frame.js';
import { PipPanel, PANEL_WIDTH, PANEL_HEIGHT } from './pip_panel.js';
import { Avatar } from './avatars.js';
import { userColor, colorOr, SELECTION_COLOR, HIGHLIGHT_COLOR } from './colors.js';
import * as U from './user_state.js';

// Vertical field of view: 70 degrees shows the whole PIP at its desktop home pose beside the scene.
const DEFAULT_FOV = 70;
const isPositive = (v) => typeof v === 'number' && Number.isFinite(v) && v > 0 && v < 10;

export class SceneView {
  /**
   * @param canvas the canvas to draw into
   * @param options.viewerUser whose selection, highlight, hidden layers and PIP are shown (null: none)
   * @param options.drawAllPips the teacher sees every user's panel
   */
  constructor(canvas, { viewerUser = null, drawAllPips = false, preserveDrawingBuffer = false } = {}) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer });
    this.renderer.setPixelRatio(1);   // the same pixels on every machine (reference screenshots)
    this.scene = new THREE.Scene();
    this.background = new THREE.Color('#15181c');
    this.scene.background = this.background;
    this.camera = new THREE.PerspectiveCamera(DEFAULT_FOV, 1, 0.01, 100);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new THREE.AmbientLight('#ffffff', 1.2));
    const sun = new THREE.DirectionalLight('#ffffff', 1.6);
    sun.position.set(1, -2, 3);
    this.scene.add(sun);
    // Everything of the room hangs under `world` (construction.md's frame, z up). On a screen it is the
    // scene's frame; in WebXR (y up) the headset code turns it (xr_mapping.js).
    this.world = new THREE.Group();
    this.world.name = 'world';
    this.scene.add(this.world);
    this.world.add(this.makeGrid());
    this.objectsRoot = new THREE.Group();
    this.avatarsRoot = new THREE.Group();
    this.pipsRoot = new THREE.Group();
    this.world.add(this.objectsRoot, this.avatarsRoot, this.pipsRoot);

    this.viewerUser = viewerUser;
    this.cameraUser = viewerUser;
    this.drawAllPips = drawAllPips;
    this.objects = new Map();   // id -> {message, geometry, group, meshes}
    this.pendingGeometry = new Map();   // id -> parsed frame that came before its object message
    this.users = new Map();     // index -> merged users entry
    this.avatars = new Map();   // index -> Avatar
    this.pips = new Map();      // index -> PipPanel
    this.panelSize = [PANEL_WIDTH, PANEL_HEIGHT];
    this.localPoses = { pen: null, pip: null };   // the viewer's own devices where this page tracks them
    this.tasks = [];
    this.preview = null;
    this.lastError = null;
    this.listeners = new Set();
    this.dirty = true;
    this.resize();
    this.loop();
  }

  makeGrid() {
    // The table: a 2 m grid in the xy plane, 10 cm cells, so that z up and the scale are visible.
    const grid = new THREE.GridHelper(2, 20, '#3b4350', '#2a3038');
    grid.rotation.x = Math.PI / 2;
    return grid;
  }

  onChange(listener) {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  changed(what) {
    this.dirty = true;
    for (const listener of this.listeners) {
      try { listener(what); } catch (e) { console.error(e); }
    }
  }

  /** Everything from the server is forgotten (a reconnection, a replay that seeks back): redraw fresh. */
  clear() {
    for (const id of [...this.objects.keys()]) this.removeObject(id);
    this.pendingGeometry.clear();
    for (const avatar of this.avatars.values()) this.avatarsRoot.remove(avatar.pen, avatar.head);
    this.avatars.clear();
    this.users.clear();
    for (const pip of this.pips.values()) this.pipsRoot.remove(pip.group);
    this.pips.clear();
    this.tasks = [];
    this.preview = null;
    this.changed('clear');
  }

  setViewer(userIndex, cameraUser = userIndex) {
    this.viewerUser = userIndex;
    this.cameraUser = cameraUser;
    this.refreshUsers();
    this.refreshObjectColors();
    this.changed('viewer');
  }

  /** A text frame's JSON object. Unknown types are ignored; malformed fields never throw. */
  handleMessage(message) {
    if (!message || typeof message !== 'object') return;
    try {
      this.dispatch(message);
    } catch (error) {
      // A message the client cannot use must not stop it (untrusted input): note it and go on.
      console.warn('c3d: message not used', message?.type, error);
    }
  }

  dispatch(message) {
    if (typeof message.error === 'string' && !message.type) {
      this.lastError = message.error;
      this.changed('error');
      return;
    }
    switch (message.type) {
      case 'welcome':
        // The server's panel: {half_width, half_height, below, above} in metres.
        if (isPositive(message.panel?.half_width) && isPositive(message.panel?.half_height)) {
          this.panelSize = [2 * message.panel.half_width, 2 * message.panel.half_height];
        }
        break;
      case 'object': this.upsertObject(message); break;
      case 'removed':
        if (Array.isArray(message.ids)) for (const id of message.ids) if (typeof id === 'string') this.removeObject(id);
        break;
      case 'users': this.updateUsers(message.users); break;
      case 'pip': this.updatePip(message); break;
      case 'tasks':
        if (Array.isArray(message.tasks)) this.tasks = message.tasks.filter((t) => t && typeof t.name === 'string');
        break;
      case 'preview': this.preview = message; break;
      case 'reset': case 'clear': this.clear(); break;
      default: return;
    }
    this.changed(message.type);
  }

  /** A binary frame (ArrayBuffer): the geometry of an object with the same id and rev. */
  handleBinary(buffer) {
    let frame;
    try {
      frame = parseGeometryFrame(buffer);
    } catch (error) {
      console.warn('c3d: geometry frame dropped:', error.message);
      return;
    }
    const entry = this.objects.get(frame.id);
    if (entry && entry.message.rev === frame.rev) {
      entry.geometry = frame;
      this.rebuildObject(entry);
      this.changed('geometry');
    } else if (!entry || (entry.message.rev ?? 0) < frame.rev) {
      this.pendingGeometry.set(frame.id, frame);
    }
  }

  upsertObject(message) {
    if (typeof message.id !== 'string') return;
    const known = this.objects.get(message.id);
    if (known && Number.isInteger(known.message.rev) && Number.isInteger(message.rev) && message.rev < known.message.rev) return;
    const entry = known ?? { message, geometry: null, group: null, meshes: [] };
    entry.message = message;
    const pending = this.pendingGeometry.get(message.id);
    if (pending && pending.rev === message.rev) {
      entry.geometry = pending;
      this.pendingGeometry.delete(message.id);
    } else if (entry.geometry && entry.geometry.rev !== message.rev) {
      // Old geometry is kept until the new frame arrives, so a moving curve does not flicker.
    }
    this.objects.set(message.id, entry);
    this.rebuildObject(entry);
  }

  baseColor(message) {
    return colorOr(message.color, userColor(Number.isInteger(message.user) ? message.user : 0));
  }

  rebuildObject(entry) {
    if (entry.group) {
      this.objectsRoot.remove(entry.group);
      dispose(entry.group);
    }
    entry.group = null;
    entry.meshes = [];
    entry.anchor = null;
    const m = entry.message;
    if (m.visible === false || m.defined === false) return;
    const built = meshesFor(m.id, m.draw, entry.geometry, this.baseColor(m));
    if (!built) return;
    const group = new THREE.Group();
    group.name = m.id;
    group.add(...built.meshes);
    const label = makeLabel(m.id, '#e8e8e8');
    label.position.copy(built.anchor);
    group.add(label);
    entry.group = group;
    entry.meshes = built.meshes;
    entry.anchor = built.anchor;
    this.objectsRoot.add(group);
    this.applyObjectState(entry);
  }

  removeObject(id) {
    const entry = this.objects.get(id);
    if (!entry) return;
    if (entry.group) {
      this.objectsRoot.remove(entry.group);
      dispose(entry.group);
    }
    this.objects.delete(id);
  }

  viewerState() {
    const viewer = this.viewerUser === null ? null : this.users.get(this.viewerUser);
    if (viewer) {
      return { selection: new Set(U.selectionOf(viewer)), highlight: U.highlightOf(viewer), hidden: new Set(U.hiddenLayersOf(viewer)) };
    }
    // No viewer (the teacher from above): every user's selection and highlight.
    const selection = new Set();
    const highlights = new Set();
    for (const user of this.users.values()) {
      for (const id of U.selectionOf(user)) selection.add(id);
      const h = U.highlightOf(user);
      if (h) highlights.add(h);
    }
    return { selection, highlight: null, highlights, hidden: new Set() };
  }

  applyObjectState(entry, state = this.viewerState()) {
    if (!entry.group) return;
    const id = entry.message.id;
    const layer = Number.isInteger(entry.message.layer) ? entry.message.layer : 0;
    entry.group.visible = !state.hidden.has(layer);
    const highlighted = state.highlight === id || state.highlights?.has(id);
    const color = highlighted ? HIGHLIGHT_COLOR : state.selection.has(id) ? SELECTION_COLOR : this.baseColor(entry.message);
    tint(entry.meshes, color);
  }

  refreshObjectColors() {
    const state = this.viewerState();
    for (const entry of this.objects.values()) this.applyObjectState(entry, state);
  }

  updateUsers(entries) {
    if (!Array.isArray(entries)) return;
    for (const entry of entries) {
      const index = U.userIndexOf(entry);
      if (index === null) continue;
      this.users.set(index, U.mergeUser(this.users.get(index), entry));
    }
    this.refreshUsers();
    this.refreshObjectColors();
  }

  refreshUsers() {
    for (const [index, user] of this.users) {
      let avatar = this.avatars.get(index);
      if (!avatar) {
        avatar = new Avatar(colorOr(user.color ?? user.colour, userColor(index)), U.nameOf(user));
        this.avatars.set(index, avatar);
        this.avatarsRoot.add(avatar.pen, avatar.head);
      }
      const own = index === this.viewerUser;
      const local = own ? this.localPoses : {};
      // No head where the camera is (the student's own, or the user the teacher looks through).
      avatar.update(local.pen ?? U.poseOf(user, 'pen'), U.poseOf(user, 'hmd'), { showHead: index !== this.cameraUser, connected: U.connectedOf(user) });
      if (own || this.drawAllPips) {
        const pip = this.pipFor(index);
        pip.setPose(U.connectedOf(user) ? local.pip ?? U.poseOf(user, 'pip') : null);
        pip.setState({
          hovered: U.hoveredWidgetOf(user), open: U.menuOf(user).open, help: U.helpOf(user),
          status: U.statusOf(user), pointMode: U.pointModeOf(user),
        });
      }
    }
  }

  /**
   * The viewer's own pen and PIP where the page tracks them now (a headset), drawn there instead of
   * where the server's last echo put them; null gives the echo back.
   */
  setLocalDevicePoses({ pen = null, pip = null }) {
    this.localPoses = { pen, pip };
    const own = this.viewerUser === null ? null : this.users.get(this.viewerUser);
    if (!own) return;
    const connected = U.connectedOf(own);
    this.avatars.get(this.viewerUser)?.update(pen ?? U.poseOf(own, 'pen'), U.poseOf(own, 'hmd'), { showHead: this.viewerUser !== this.cameraUser, connected });
    this.pips.get(this.viewerUser)?.setPose(connected ? pip ?? U.poseOf(own, 'pip') : null);
  }

  pipFor(index) {
    let pip = this.pips.get(index);
    if (!pip) {
      pip = new PipPanel(this.panelSize[0], this.panelSize[1]);
      this.pips.set(index, pip);
      this.pipsRoot.add(pip.group);
    }
    return pip;
  }

  updatePip(message) {
    const index = Number.isInteger(message.user) ? message.user : this.viewerUser;
    if (index === null || index === undefined) return;
    if (index !== this.viewerUser && !this.drawAllPips) return;
    this.pipFor(index).setWidgets(message.widgets);
    this.refreshUsers();
  }

  // --- the camera and the canvas ---

  resize() {
    const width = this.canvas.clientWidth || this.canvas.width;
    const height = this.canvas.clientHeight || this.canvas.height;
    if (width === this.width && height === this.height) return;
    this.width = width;
    this.height = height;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / Math.max(height, 1);
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  setCameraPose(position, quaternion) {
    this.camera.position.copy(position);
    this.camera.quaternion.copy(quaternion);
    this.camera.updateMatrixWorld();
    this.dirty = true;
  }

  loop() {
    requestAnimationFrame(() => this.loop());
    if (this.suspendLoop) return;   // a WebXR session renders in its own frame loop
    this.resize();
    if (!this.dirty) return;
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
    this.frames = (this.frames ?? 0) + 1;
  }

  /** Renders now (tests call this before a screenshot, so the picture is the current state). */
  renderNow() {
    this.resize();
    this.renderer.render(this.scene, this.camera);
    this.dirty = false;
  }

  /** A world point in CSS pixels of the canvas ([x, y], or null behind the camera). */
  project(world) {
    this.camera.updateMatrixWorld();
    const v = world.clone().project(this.camera);
    if (v.z > 1 || v.z < -1) return null;
    return [((v.x + 1) / 2) * this.width, ((1 - v.y) / 2) * this.height];
  }

  /** The ray through canvas pixel (x, y). */
  rayAt(x, y) {
    const ndc = new THREE.Vector2((x / this.width) * 2 - 1, 1 - (y / this.height) * 2);
    const raycaster = new THREE.Raycaster();
    raycaster.params.Line.threshold = 0.01;
    raycaster.setFromCamera(ndc, this.camera);
    return raycaster;
  }

  /**
   * What the ray through (x, y) points at: {point, distance, id, rank} or {point, distance, pip: true}
   * or null. The viewer's PIP, being opaque, hides what is behind it (and beats surfaces in front of
   * it); otherwise points beat curves beat surfaces (the interaction layer's order), the nearest
   * within a rank.
   */
  pick(x, y) {
    const raycaster = this.rayAt(x, y);
    const viewerPip = this.viewerUser !== null ? this.pips.get(this.viewerUser) : null;
    let pipHit = null;
    if (viewerPip?.group.visible) {
      pipHit = raycaster.intersectObject(viewerPip.front, false)[0] ?? null;
    }
    const targets = [];
    for (const entry of this.objects.values()) {
      if (entry.group?.visible) for (const mesh of entry.meshes) if (mesh.userData.pick) targets.push(mesh);
    }
    // The PIP hides what is behind it; of what is in front of it only points and curves count: a
    // translucent surface between the eye and the panel (the panel held inside a cylinder) does not
    // keep the pen from the buttons seen through it.
    const hits = raycaster.intersectObjects(targets, false)
      .filter((h) => !pipHit || (h.distance < pipHit.distance && h.object.userData.pick.rank !== RANK_SURFACE));
    hits.sort((a, b) => a.object.userData.pick.rank - b.object.userData.pick.rank || a.distance - b.distance);
    if (hits.length > 0) {
      const h = hits[0];
      return { point: h.point.clone(), distance: h.distance, id: h.object.userData.pick.id, rank: h.object.userData.pick.rank };
    }
    if (pipHit) return { point: pipHit.point.clone(), distance: pipHit.distance, pip: true };
    return null;
  }

  /** The world position of a widget's centre on a user's PIP, or null. */
  widgetCenter(index, name) {
    const pip = this.pips.get(index);
    const w = pip?.widget(name);
    if (!w || !pip.group.visible) return null;
    return pip.worldOf((w.rect[0] + w.rect[2]) / 2, (w.rect[1] + w.rect[3]) / 2);
  }

  /** Sample positions of an object (its anchor and its vertices), for tests that aim at it. */
  samplePoints(id, limit = 400) {
    const entry = this.objects.get(id);
    if (!entry?.group) return [];
    const points = [entry.anchor.clone()];
    for (const mesh of entry.meshes) {
      const position = mesh.geometry?.attributes?.position;
      if (!position || !(mesh.isLine || mesh.isMesh) || mesh.geometry.type !== 'BufferGeometry') continue;
      const step = Math.max(1, Math.floor(position.count / limit));
      for (let i = 0; i < position.count; i += step) points.push(new THREE.Vector3().fromBufferAttribute(position, i));
    }
    return points;
  }
}
