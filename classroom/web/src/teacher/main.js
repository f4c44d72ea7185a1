// The teacher's page: the token, the rooms live, making rooms, watching one in 3D, downloading and
// replaying journals.
import { Api, storedToken, storeToken } from './api.js';
import { RoomsTable } from './rooms_table.js';
import { setUpCreateRoom } from './create_room.js';
import { refreshJournals, downloadJournal } from './journals_list.js';
import { WatchView } from './watch_view.js';

const tokenForm = document.querySelector('#token-form');
const dashboard = document.querySelector('main');
const message = document.querySelector('#message');
const app = { api: null, rooms: null, watch: null, journals: [] };

function showError(text) {
  message.textContent = text;
}

function start(token) {
  storeToken(token);
  tokenForm.hidden = true;
  dashboard.hidden = false;
  app.api = new Api(token);
  app.watch = new WatchView(document.querySelector('#watch-area'), token);
  const replay = (name) => app.watch.open('replay', name);
  const reloadJournals = async () => {
    try {
      app.journals = await refreshJournals(document.querySelector('#journals'), app.api, replay);
    } catch (error) {
      showError(error.message);
    }
  };
  app.rooms = new RoomsTable(document.querySelector('#rooms'), app.api, {
    onWatch: (room) => app.watch.open('watch', room),
    onDownload: (room) => downloadJournal(app.api, room).catch((e) => showError(e.message)),
    onError: (text) => {
      showError(text);
      if (/401/.test(text)) {
        storeToken('');
        tokenForm.hidden = false;
        tokenForm.querySelector('.token-message').textContent = 'The server did not accept that token.';
      }
    },
  });
  setUpCreateRoom(document.querySelector('#create-room'), app.api, { onCreated: reloadJournals, onError: showError });
  document.querySelector('#reload-journals').onclick = reloadJournals;
  reloadJournals();
}

tokenForm.onsubmit = (event) => {
  event.preventDefault();
  const token = tokenForm.elements.token.value.trim();
  if (!token) return;
  app.rooms?.stop();
  start(token);
};

window.c3dTeacher = {
  get rooms() { return app.rooms?.rooms ?? []; },
  get polls() { return app.rooms?.polls ?? 0; },
  get journals() { return app.journals; },
  get watching() { return app.watch ? { mode: app.watch.mode, target: app.watch.target, state: app.watch.socket?.state ?? null } : null; },
  get replay() { return app.watch?.timeline.state ?? null; },
  objects() { return app.watch ? Object.fromEntries([...app.watch.view.objects].map(([id, e]) => [id, e.message.rev ?? null])) : {}; },
  drawn(id) { return Boolean(app.watch?.view.objects.get(id)?.group); },
  users() { return app.watch ? [...app.watch.view.users].map(([index, u]) => ({ index, ...u })) : []; },
  get frames() { return app.watch?.view.frames ?? 0; },
  renderNow() { app.watch?.view.renderNow(); },
  snapshot() { app.watch.view.renderNow(); return app.watch.view.canvas.toDataURL('image/png'); },
  get camera() { return app.watch ? app.watch.cameraSelect.value : null; },
  cameraPose() {
    const c = app.watch?.view.camera;
    return c ? { pos: c.position.toArray(), rot: [c.quaternion.w, c.quaternion.x, c.quaternion.y, c.quaternion.z] } : null;
  },
};

const token = storedToken();
if (token) start(token);
else tokenForm.hidden = false;
