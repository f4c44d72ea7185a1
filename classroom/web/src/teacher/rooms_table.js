// The rooms, live: GET /api/rooms every second - who is in, the counts of samples and commands, each
// task's status, how each student works (time on task, commands, undos, drags, PIP errors, idle
// time) - with a button to watch a room and a link to download its journal.
import * as F from './room_fields.js';
import { el } from './dom.js';

const POLL_MS = 1000;

export class RoomsTable {
  constructor(root, api, { onWatch, onDownload, onError }) {
    this.body = root.querySelector('tbody');
    this.api = api;
    this.onWatch = onWatch;
    this.onDownload = onDownload;
    this.onError = onError;
    this.rooms = [];
    this.polls = 0;
    this.poll();
  }

  async poll() {
    try {
      this.rooms = await this.api.rooms();
      this.polls += 1;
      this.render();
      this.onError('');
    } catch (error) {
      this.onError(error.message);
      if (error.status === 401) return;   // a wrong token: stop until a new one is entered
    }
    this.timer = setTimeout(() => this.poll(), POLL_MS);
  }

  stop() {
    clearTimeout(this.timer);
  }

  render() {
    this.body.replaceChildren(...this.rooms.map((room) => {
      const id = F.roomId(room);
      const counts = F.roomCounts(room);
      const users = F.roomUsers(room).map((u) => el('span', { className: u.connected === false ? 'away' : 'in' },
        u.name, u.connected === false ? ' (away)' : '', ' '));
      const tasks = F.roomTasks(room).map((t) => el('div', { className: `task status-${t.status}`, dataset: { task: t.name, status: t.status } },
        `${t.name}: ${t.status}`));
      const seconds = (v) => (v === null ? '–' : `${Math.round(v)} s`);
      const activity = F.roomActivity(room).map((a) => el('div', { className: 'activity', dataset: { user: a.name } },
        `${a.name}: ${seconds(a.time)}, ${a.commands ?? '–'} commands, ${a.undos ?? '–'} undos, ` +
        `${a.drags ?? '–'} drags, ${a.errors ?? '–'} PIP errors, ${a.checks ?? '–'} checks, idle ${seconds(a.idle)}`));
      return el('tr', { dataset: { room: id } },
        el('td', {}, el('b', {}, F.roomName(room)), el('br'), el('small', {}, id)),
        el('td', { className: 'code' }, F.roomCode(room)),
        el('td', {}, F.roomExercise(room)),
        el('td', { className: 'users' }, users),
        el('td', { className: 'counts' }, `${counts.samples ?? '–'} / ${counts.commands ?? '–'}`),
        el('td', { className: 'tasks' }, tasks),
        el('td', { className: 'activity' }, activity),
        el('td', {},
          el('button', { type: 'button', className: 'watch', onclick: () => this.onWatch(id) }, 'watch'), ' ',
          el('a', { href: `/api/rooms/${encodeURIComponent(id)}/journal`, className: 'download',
            onclick: (e) => { e.preventDefault(); this.onDownload(id); } }, 'journal')));
    }));
  }
}
