// Reading the entries of GET /api/rooms, /api/exercises and /api/journals without trusting their
// shape: names may be plain strings or objects, counts may be missing.
const str = (v) => (typeof v === 'string' ? v : typeof v === 'number' ? String(v) : '');
const num = (v) => (typeof v === 'number' && Number.isFinite(v) ? v : null);

export function roomId(room) { return str(room?.room ?? room?.id); }
export function roomName(room) { return str(room?.name) || roomId(room); }
export function roomCode(room) { return str(room?.code ?? room?.join_code); }
export function roomExercise(room) { return str(room?.exercise); }

export function roomUsers(room) {
  const users = Array.isArray(room?.users) ? room.users : [];
  return users.map((u, index) => (typeof u === 'string'
    ? { name: u, connected: null, index }
    : { name: str(u?.name) || `user ${index}`, connected: typeof u?.connected === 'boolean' ? u.connected : null, index: Number.isInteger(u?.user) ? u.user : index }));
}

export function roomCounts(room) {
  return {
    samples: num(room?.samples ?? room?.counts?.samples),
    commands: num(room?.commands ?? room?.counts?.commands),
  };
}

export function roomTasks(room) {
  // {graded, error, score, max_score, tasks: [...]} as the server gives it (null before a first grade).
  const tasks = Array.isArray(room?.tasks?.tasks) ? room.tasks.tasks : Array.isArray(room?.tasks) ? room.tasks : [];
  return tasks.filter((t) => t && typeof t.name === 'string').map((t) => ({ name: t.name, status: str(t.status) || '?' }));
}

// The process metrics of the room's latest grading, per user: {name, time, commands, undos, redos,
// drags, errors, checks, idle} (time and idle in seconds; checks: self-checks asked and answered), by
// the users' indices.
export function roomActivity(room) {
  const users = Array.isArray(room?.tasks?.process?.users) ? room.tasks.process.users : [];
  const names = new Map(roomUsers(room).map((u) => [u.index, u.name]));
  return users.filter((u) => u && Number.isInteger(u.user)).map((u) => ({
    name: names.get(u.user) ?? `user ${u.user}`,
    time: num(u.time_on_task), commands: num(u.commands), undos: num(u.undos), redos: num(u.redos),
    drags: num(u.drags), errors: num(u.pip_errors), checks: num(u.checks), idle: num(u.idle_time),
  }));
}

export function exerciseId(ex) { return typeof ex === 'string' ? ex : str(ex?.exercise ?? ex?.id ?? ex?.name); }
export function exerciseTitle(ex) { return typeof ex === 'string' ? ex : str(ex?.title) || exerciseId(ex); }

export function journalName(j) { return typeof j === 'string' ? j : str(j?.name ?? j?.journal ?? j?.room); }
export function journalLabel(j) {
  if (typeof j === 'string') return j;
  const name = journalName(j);
  const title = str(j?.title);
  return title && title !== name ? `${title} (${name})` : name;
}
