// A WebSocket that comes back: after a dropped connection it reconnects with a growing delay
// (0.25 s doubling to 5 s, reset by a connection that lived), so a restarted server or a lost Wi-Fi
// costs the class nothing. Text frames are parsed as JSON (a frame that is not JSON is dropped),
// binary frames come as ArrayBuffers. A refused upgrade (a wrong join code: 403) looks like any
// failed connection to a browser; the caller may stop retrying by calling close().
export class ReconnectingSocket {
  constructor(url, { onOpen, onClose, onMessage, onBinary, minDelay = 250, maxDelay = 5000 } = {}) {
    this.url = url;
    this.handlers = { onOpen, onClose, onMessage, onBinary };
    this.minDelay = minDelay;
    this.maxDelay = maxDelay;
    this.delay = minDelay;
    this.state = 'connecting';
    this.closedByUser = false;
    this.connections = 0;   // successful opens
    this.failures = 0;      // consecutive attempts that never opened
    this.socket = null;
    this.connect();
  }

  connect() {
    this.state = 'connecting';
    let opened = false;
    const socket = new WebSocket(this.url);
    socket.binaryType = 'arraybuffer';
    this.socket = socket;
    socket.onopen = () => {
      opened = true;
      this.failures = 0;
      this.connections += 1;
      this.openedAt = performance.now();
      this.state = 'open';
      this.handlers.onOpen?.();
    };
    socket.onmessage = (event) => {
      if (typeof event.data === 'string') {
        let message;
        try {
          message = JSON.parse(event.data);
        } catch {
          console.warn('c3d: a text frame that is not JSON was dropped');
          return;
        }
        this.handlers.onMessage?.(message);
      } else if (event.data instanceof ArrayBuffer) {
        this.handlers.onBinary?.(event.data);
      }
    };
    socket.onclose = (event) => {
      if (this.socket !== socket) return;
      this.state = this.closedByUser ? 'closed' : 'reconnecting';
      if (!opened) this.failures += 1;
      this.handlers.onClose?.({ code: event.code, reason: event.reason, opened });
      if (this.closedByUser) return;
      // A connection that lived a while starts the backoff afresh; quick failures back off further.
      const lived = opened && performance.now() - this.openedAt > 10000;
      this.delay = lived ? this.minDelay : Math.min(this.delay * (opened ? 1 : 2), this.maxDelay);
      this.retryTimer = setTimeout(() => this.connect(), this.delay);
    };
  }

  get isOpen() {
    return this.socket?.readyState === WebSocket.OPEN;
  }

  send(object) {
    if (!this.isOpen) return false;
    this.socket.send(JSON.stringify(object));
    return true;
  }

  /** Drops the current connection as a network would (tests): the socket reconnects by itself. */
  drop() {
    this.socket?.close(4000, 'dropped by the client');
  }

  close() {
    this.closedByUser = true;
    this.state = 'closed';
    clearTimeout(this.retryTimer);
    this.socket?.close(1000, 'client closed');
  }
}

/** ws: or wss: for a path on this page's host (wss: under https). */
export function socketUrl(path, params) {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  const query = new URLSearchParams(params).toString();
  return `${scheme}//${location.host}${path}?${query}`;
}
