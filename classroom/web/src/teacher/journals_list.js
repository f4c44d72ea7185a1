// The journals that can be replayed (GET /api/journals), each with a replay button.
import * as F from './room_fields.js';
import { el } from './dom.js';

export async function refreshJournals(list, api, onReplay) {
  const journals = await api.journals();
  list.replaceChildren(...journals.map((j) => {
    const name = F.journalName(j);
    return el('li', { dataset: { journal: name } }, F.journalLabel(j), ' ',
      el('button', { type: 'button', className: 'replay', onclick: () => onReplay(name) }, 'replay'));
  }));
  return journals;
}

/** Downloads a room's journal (the API needs the token, so not a plain link). */
export async function downloadJournal(api, room) {
  const blob = await api.journalBlob(room);
  const url = URL.createObjectURL(blob);
  const a = el('a', { href: url, download: `${room}.sqlite` });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}
