// The teacher's API from node (the same calls as the teacher's page), for setting rooms up and for
// downloading journals.
export class TeacherApi {
  constructor(server) {
    this.base = server.url;
    this.token = server.token;
  }

  async call(method, path, body) {
    const response = await fetch(new URL(path, this.base), {
      method,
      headers: { Authorization: `Bearer ${this.token}`, ...(body ? { 'Content-Type': 'application/json' } : {}) },
      body: body ? JSON.stringify(body) : undefined,
    });
    if (!response.ok) throw new Error(`${method} ${path}: ${response.status} ${await response.text()}`);
    return response;
  }

  async createRoom(name, exercise = 'two-cylinders', extra = {}) {
    return (await this.call('POST', '/api/rooms', { name, exercise, ...extra })).json();
  }

  async rooms() { return (await this.call('GET', '/api/rooms')).json(); }

  async journal(room) {
    return Buffer.from(await (await this.call('GET', `/api/rooms/${encodeURIComponent(room)}/journal`)).arrayBuffer());
  }
}
