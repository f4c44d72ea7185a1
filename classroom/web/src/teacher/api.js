// The teacher's API (docs/classroom.md): every call carries `Authorization: Bearer TOKEN`. The token
// is kept in sessionStorage: it survives a reload of the tab, not the closing of the browser.
const TOKEN_KEY = 'c3d-teacher-token';

export function storedToken() {
  return sessionStorage.getItem(TOKEN_KEY) ?? '';
}

export function storeToken(token) {
  if (token) sessionStorage.setItem(TOKEN_KEY, token);
  else sessionStorage.removeItem(TOKEN_KEY);
}

export class ApiError extends Error {
  constructor(status, message) {
    super(message);
    this.status = status;
  }
}

export class Api {
  constructor(token) {
    this.token = token;
  }

  async request(method, path, body) {
    const headers = { Authorization: `Bearer ${this.token}` };
    if (body !== undefined) headers['Content-Type'] = 'application/json';
    const response = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
    if (!response.ok) {
      let text = await response.text().catch(() => '');
      try { text = JSON.parse(text).error ?? text; } catch { /* plain text */ }
      throw new ApiError(response.status, `${method} ${path}: ${response.status} ${text}`.trim());
    }
    return response;
  }

  async json(method, path, body) {
    return (await this.request(method, path, body)).json();
  }

  rooms() { return this.json('GET', '/api/rooms').then((j) => listOf(j, 'rooms')); }
  exercises() { return this.json('GET', '/api/exercises').then((j) => listOf(j, 'exercises')); }
  journals() { return this.json('GET', '/api/journals').then((j) => listOf(j, 'journals')); }
  createRoom(spec) { return this.json('POST', '/api/rooms', spec); }
  journalBlob(room) { return this.request('GET', `/api/rooms/${encodeURIComponent(room)}/journal`).then((r) => r.blob()); }
}

/** A list answer: either an array or {key: array}; anything else is an empty list. */
function listOf(json, key) {
  if (Array.isArray(json)) return json;
  if (Array.isArray(json?.[key])) return json[key];
  return [];
}
