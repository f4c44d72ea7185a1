// The student's page: join a room, draw it, and be its pen, PIP and head with mouse and keyboard
// (desktop mode). The server runs the construction; this page only shows what it is told and sends
// samples and keys.
import { SceneView } from '../scene/scene_view.js';
import { ReconnectingSocket, socketUrl } from '../net/reconnecting_socket.js';
import * as U from '../scene/user_state.js';
import { joinParamsFromUrl, showJoinForm } from './join_form.js';
import { Sender } from './sender.js';
import { attachKeys } from './key_map.js';
import { PointerPen } from './pointer_pen.js';
import { ViewCamera, isOrbitGesture, homePipSample } from './view_camera.js';
import { Hud } from './hud.js';
import { installTestHook } from './test_hook.js';
import { installEmulation } from '../xr/emulation.js';
import { XrSession, supportedMode } from '../xr/xr_session.js';
import { initialHand, attachHandToggle } from '../xr/handedness.js';

const GIVE_UP_AFTER = 3;   // refused attempts before a first connection: a wrong code, most likely

const canvas = document.querySelector('#view');
const form = document.querySelector('#join');
const hud = new Hud(document.body);
const view = new SceneView(canvas, { viewerUser: null, preserveDrawingBuffer: true });
const app = { view, socket: null, sender: null, pointer: null, camera: null, user: null, room: null, name: null };
installTestHook(app);
// One sender for the page's life, to whichever connection is current (false while there is none).
app.sender = new Sender((m) => app.socket?.send(m) ?? false);

function join({ code, name }) {
  app.name = name;
  hud.setConnection(`joining as ${name}…`, 'connecting');
  const socket = new ReconnectingSocket(socketUrl('/ws', { code, name }), {
    onOpen: () => {
      app.sender.reset();
      hud.setConnection(`connected as ${name}`, 'open');
    },
    onClose: ({ code: closeCode, reason }) => {
      if (socket.connections === 0 && socket.failures >= GIVE_UP_AFTER) {
        socket.close();
        hud.setConnection('not joined', 'closed');
        showJoinForm(form, join, 'Could not join: check the code (or is the server running?).');
        return;
      }
      hud.setConnection(`connection lost${reason ? ` (${reason})` : closeCode ? ` (${closeCode})` : ''}, reconnecting…`, 'reconnecting');
    },
    onMessage: (message) => app.onMessage(message),
    onBinary: (buffer) => app.onBinary(buffer),
  });
  app.socket = socket;
  app.camera ??= new ViewCamera(canvas, view, app.sender);
  app.pointer ??= new PointerPen(canvas, view, app.sender, { isOrbitGesture });
  app.detachKeys ??= attachKeys(window, (key, down) => app.sender.discrete({ key, down }), (e) => e.target instanceof HTMLInputElement);
}

const inHeadset = () => Boolean(app.xr?.session);

function onMessage(message) {
  if (message?.type === 'welcome') {
    // A fresh connection: the server sends its whole state again, so everything old goes.
    view.clear();
    if (Number.isInteger(message.user)) app.user = message.user;
    if (typeof message.room === 'string') app.room = message.room;
    view.setViewer(app.user);
    hud.setConnection(`${app.name} (user ${app.user}) in ${app.room ?? '?'}`, 'open');
    view.handleMessage(message);
    app.xr?.onWelcome(message.placement);
    // In a headset the head and the PIP are tracked; on a desktop the server learns where this
    // student looks from the start.
    app.pipPlaced = inHeadset();
    if (!inHeadset()) app.camera.sendPose();
    return;
  }
  view.handleMessage(message);
  if (message?.type === 'users') {
    const own = view.users.get(app.user);
    if (own && !app.pipPlaced) {
      // A desktop student has no tracked PIP: until the keys move it, it is held where the desktop
      // rig keeps it (its home pose), so the panel is there for the mouse from the start.
      app.pipPlaced = true;
      if (!U.poseOf(own, 'pip')) app.sender.pose('pip', homePipSample());
    }
    if (own) {
      hud.setStatus(U.statusOf(own));
      hud.setHelp(U.helpOf(own));
      app.camera.followServer(U.poseOf(own, 'hmd'));
    }
  } else if (message?.type === 'preview') {
    if (message.user === app.user) hud.setPreview(message);
  } else if (message?.type === 'tasks') {
    hud.setTasks(view.tasks);
  } else if (typeof message?.error === 'string') {
    hud.setError(message.error);
    clearTimeout(app.errorTimer);
    app.errorTimer = setTimeout(() => hud.setError(''), 5000);
  }
}

app.onMessage = (message) => {
  try {
    onMessage(message);
  } catch (error) {
    // Nothing the server (or anyone in between) sends may stop the page.
    console.warn('c3d: message not used:', error);
  }
};
app.onBinary = (buffer) => view.handleBinary(buffer);

/** WebXR where the browser offers it: a button (immersive-ar first, else immersive-vr). */
async function offerXr(device) {
  const xr = app.xr;
  if (device) installXrTestHook(device, xr);
  const mode = await supportedMode();
  if (!mode) return;
  const button = document.querySelector('#enter-xr');
  button.textContent = mode === 'immersive-ar' ? 'Enter AR' : 'Enter VR';
  button.hidden = false;
  button.onclick = () => xr.enter(mode).catch((e) => hud.setError(`WebXR: ${e.message}`));
  attachHandToggle(document.querySelector('#hand'), () => xr.hand, (hand) => xr.setHand(hand));
}

/** window.c3dXR (classroom.md, test mode): the emulated device and what the headset session does. */
function installXrTestHook(device, xr) {
  window.c3dXR = {
    device,
    enter: (mode) => xr.enter(mode),
    get frames() { return xr.frames; },
    get mode() { return xr.session ? xr.mode : null; },
    get hand() { return xr.hand; },
    setHand: (hand) => xr.setHand(hand),
    /** The placement in use ({pos, rot}: the world frame in the turned XR frame) and how often placed here. */
    get placement() { return xr.placement.toWire(); },
    get placements() { return xr.placements; },
    /** The hands as the last frame read them: {pen: {pos, rot, buttons, hand}, pip: {..., modifier}} in the world. */
    get input() {
      const out = {};
      for (const [k, v] of Object.entries(xr.input)) {
        if (!v) continue;
        const w = xr.placement.toWorld(v.pose);
        out[k] = { pos: w.position.toArray(), rot: [w.quaternion.w, w.quaternion.x, w.quaternion.y, w.quaternion.z], buttons: v.buttons, modifier: v.modifier, hand: v.hand };
      }
      return out;
    },
    /** The own highlight the last frames showed, and when (performance.now(), ms) the first of them was rendered. */
    get shown() { return { ...xr.shown }; },
    /** The own highlight in the server's last messages, and when (performance.now(), ms) the message changing it arrived. */
    get arrived() { return { ...xr.arrived }; },
    /**
     * Where this page draws user `index`'s pen tip and head, in the scene's frame (the XR reference
     * space while in a session): {pen, head}, each [x, y, z] or null when not shown.
     */
    drawnAvatar(index) {
      const avatar = view.avatars.get(index);
      if (!avatar) return null;
      const at = (mesh) => (mesh.visible ? mesh.getWorldPosition(mesh.position.clone()).toArray() : null);
      view.world.updateMatrixWorld(true);
      return { pen: at(avatar.pen), head: at(avatar.head) };
    },
    eyePixelsOf: (xyz) => xr.eyePixelsOf(xyz),
    stats: () => xr.stats.summary(),
    resetStats: () => xr.stats.reset(),
  };
}

// The emulated headset (test mode) must be in place before anything asks for navigator.xr.
const emulated = await installEmulation();
if (navigator.xr) app.xr = new XrSession(view, app.sender, { hand: initialHand(), ownUser: () => app.user });
const params = joinParamsFromUrl();
if (params) {
  form.hidden = true;
  join(params);
} else {
  showJoinForm(form, join);
}
offerXr(emulated).catch((e) => console.warn('c3d: WebXR not offered:', e));
