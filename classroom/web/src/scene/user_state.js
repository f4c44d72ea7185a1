// A user's view as the `users` message gives it (docs/classroom.md: name, colour, connected, pen/pip/hmd
// poses, buttons, selection, highlight, point mode, status line and error, help note, hovered widget,
// dragged object, open menu, active and hidden layers). A message carries the users whose view changed,
// possibly only some fields: entries are merged into what is known. Readers go through the accessors
// below, which accept the field spellings the protocol's prose allows and never throw on odd values.
import { poseFrom } from './poses.js';

export function userIndexOf(entry) {
  for (const key of ['user', 'index', 'id']) if (Number.isInteger(entry?.[key]) && entry[key] >= 0) return entry[key];
  return null;
}

export function mergeUser(known, entry) {
  return { ...(known ?? {}), ...entry };
}

const text = (v) => (typeof v === 'string' ? v : '');
const idOrNull = (v) => (typeof v === 'string' ? v : v && typeof v.id === 'string' ? v.id : null);

export function poseOf(user, device) {
  return poseFrom(user?.[device] ?? user?.poses?.[device] ?? user?.[`${device}_pose`]);
}

export function selectionOf(user) {
  const s = user?.selection;
  const ids = Array.isArray(s) ? s : Array.isArray(s?.ids) ? s.ids : [];
  return ids.filter((id) => typeof id === 'string');
}

export function highlightOf(user) {
  return idOrNull(user?.highlight);
}

export function statusOf(user) {
  const s = user?.status ?? user?.status_line;
  if (s && typeof s === 'object') return { text: text(s.text), error: Boolean(s.error) };
  return { text: text(s), error: Boolean(user?.status_error ?? user?.error) };
}

export function helpOf(user) {
  return text(user?.help ?? user?.help_note ?? user?.hover?.help);
}

export function hoveredWidgetOf(user) {
  const h = user?.hover ?? user?.hovered ?? user?.widget;
  if (typeof h === 'string') return h;
  return typeof h?.widget === 'string' ? h.widget : null;
}

export function menuOf(user) {
  const m = user?.menu;
  const open = typeof m?.open === 'string' ? m.open : typeof user?.open_menu === 'string' ? user.open_menu : null;
  const visible = Array.isArray(m?.visible) ? m.visible.filter((v) => typeof v === 'string') : [];
  return { open, visible, offset: Number.isInteger(m?.offset) ? m.offset : 0 };
}

export function pointModeOf(user) {
  return Boolean(user?.point_mode ?? user?.mode?.point_mode);
}

export function hiddenLayersOf(user) {
  const h = user?.layer?.hidden ?? user?.layers?.hidden ?? user?.hidden_layers ?? user?.hidden;
  if (Array.isArray(h)) return h.filter(Number.isInteger);
  return [];
}

export function connectedOf(user) {
  return user?.connected !== false;
}

export function nameOf(user) {
  return text(user?.name);
}
