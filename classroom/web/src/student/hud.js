// The page's text around the 3D view: the connection, the room and the user; the status line (red
// when it is an error) and the help note; the exercise's task statuses; a rejected message's error.
// textContent only: nothing from the server becomes markup.
export class Hud {
  constructor(root) {
    this.connection = root.querySelector('#connection');
    this.status = root.querySelector('#status');
    this.help = root.querySelector('#help');
    this.tasks = root.querySelector('#tasks');
    this.error = root.querySelector('#error');
    this.preview = root.querySelector('#preview');
  }

  /**
   * The interaction layer's preview of the hovered operation (docs/interaction.md: the object's kind
   * and whether it is defined, or why it cannot be built from the selection); nothing when it is gone.
   */
  setPreview(p) {
    let text = '';
    if (p && typeof p.widget === 'string') {
      const op = typeof p.op === 'string' ? p.op : p.widget;
      if (typeof p.error === 'string' && p.error) text = `${op}: ${p.error}`;
      else if (p.defined === false) text = `${op}: ${typeof p.kind === 'string' ? p.kind : ''} undefined${typeof p.reason === 'string' ? `, ${p.reason}` : ''}`;
      else if (typeof p.kind === 'string') text = `${op} would make a ${p.kind}`;
    }
    this.preview.textContent = text ? `preview: ${text}` : '';
  }

  setConnection(text, state) {
    this.connection.textContent = text;
    this.connection.dataset.state = state;
  }

  setStatus({ text, error }) {
    this.status.textContent = text;
    this.status.classList.toggle('error', Boolean(error));
  }

  setHelp(text) {
    this.help.textContent = text;
  }

  setTasks(tasks) {
    this.tasks.replaceChildren(...tasks.map((task) => {
      const li = document.createElement('li');
      li.textContent = `${task.name}: ${typeof task.status === 'string' ? task.status : '?'}`;
      li.dataset.status = typeof task.status === 'string' ? task.status : '';
      return li;
    }));
    this.tasks.hidden = tasks.length === 0;
  }

  setError(text) {
    this.error.textContent = text ? `server: ${text}` : '';
    this.error.hidden = !text;
  }
}
