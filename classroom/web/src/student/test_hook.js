// window.c3d: a small read-only window onto the client for tests (and for curious teachers), so a
// test waits on state instead of sleeping. Positions are world metres; screen positions CSS pixels
// of the page (the canvas fills the window).
import * as THREE from 'three';
import * as U from '../scene/user_state.js';

export function installTestHook(app) {
  const { view } = app;
  const toScreen = (world) => {
    if (!world) return null;
    const p = view.project(world);
    if (!p) return null;
    const r = view.canvas.getBoundingClientRect();
    return [p[0] + r.left, p[1] + r.top];
  };
  const own = () => (app.user === null ? null : view.users.get(app.user) ?? null);
  window.c3d = {
    get state() { return app.socket?.state ?? 'idle'; },
    get connections() { return app.socket?.connections ?? 0; },
    get user() { return app.user; },
    get room() { return app.room; },
    get name() { return app.name; },
    get frames() { return view.frames ?? 0; },
    get sent() { return app.sender?.sentCount ?? 0; },
    get lastError() { return view.lastError; },
    /** {id: rev} of the objects the client holds. */
    objects() {
      return Object.fromEntries([...view.objects].map(([id, e]) => [id, e.message.rev ?? null]));
    },
    drawn(id) { return Boolean(view.objects.get(id)?.group); },
    object(id) { return view.objects.get(id)?.message ?? null; },
    status() { return U.statusOf(own()); },
    selection() { return U.selectionOf(own()); },
    highlight() { return U.highlightOf(own()); },
    menu() { return U.menuOf(own()); },
    users() { return [...view.users].map(([index, u]) => ({ index, ...u })); },
    tasks() { return view.tasks; },
    widgets() { return view.pips.get(app.user)?.widgets.map((w) => w.name) ?? []; },
    /** A widget's rect on the user's PIP, as the server laid it out (panel metres), or null. */
    widgetRect(name) { return view.pips.get(app.user)?.widget(name)?.rect ?? null; },
    /** The page position of a world point, or null behind the camera. */
    screenOf(xyz) { return toScreen(new THREE.Vector3(...xyz)); },
    /** The page position of a widget of the user's PIP (its centre), or null. */
    widgetScreen(name) { return toScreen(view.widgetCenter(app.user, name)); },
    /** World sample points of a drawn object (its label anchor, then vertices). */
    samplePoints(id) { return view.samplePoints(id).map((p) => [p.x, p.y, p.z]); },
    /** What the pointer would hit at a page position: {id, pip, point, distance} or null. */
    pickAt(x, y) {
      const r = view.canvas.getBoundingClientRect();
      const hit = view.pick(x - r.left, y - r.top);
      return hit ? { id: hit.id ?? null, pip: Boolean(hit.pip), point: [hit.point.x, hit.point.y, hit.point.z], distance: hit.distance } : null;
    },
    pen() { return app.pointer?.tip ? [app.pointer.tip.x, app.pointer.tip.y, app.pointer.tip.z] : null; },
    camera() {
      return { position: view.camera.position.toArray(), quaternion: view.camera.quaternion.toArray() };
    },
    /**
     * Hands the client a message as if the server had sent it (tests of untrusted input): a JSON
     * value, or {binary: base64} for a binary frame.
     */
    inject(message) {
      if (message && typeof message.binary === 'string') {
        const bytes = Uint8Array.from(atob(message.binary), (c) => c.charCodeAt(0));
        app.onBinary(bytes.buffer);
      } else {
        app.onMessage(message);
      }
    },
    /** Drops the WebSocket as a network would; the client reconnects by itself. */
    dropConnection() { app.socket?.drop(); },
    renderNow() { view.renderNow(); },
    /** The view as a PNG data URL (the 3D canvas only, without the page's text). */
    snapshot() { view.renderNow(); return view.canvas.toDataURL('image/png'); },
    /** Hides or shows an object locally (tests check that the reference pictures notice). */
    setDrawn(id, drawn) {
      const group = view.objects.get(id)?.group;
      if (group) group.visible = drawn;
      view.renderNow();
    },
  };
}
