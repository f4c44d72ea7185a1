// What the student's page sends, kept well under the server's flood limit (at least 1,000 messages/s
// are allowed; a desktop sends at most 200, a headset 500): pose samples are coalesced per device
// (only the newest pose is sent; on a desktop the pen at most 60 times a second, the head 30), discrete messages (keys, button changes)
// go out in order through a token bucket. Every message is stamped with `t` when it is sent, so the
// server sees the client's clock strictly in order.
const RATE_PER_SECOND = 200;
const BURST = 50;
const MIN_INTERVAL = { pen: 1 / 60, pip: 1 / 60, hmd: 1 / 30 };
// A headset sends every device at its frame rate (classroom.md: a headset at 120 Hz sends 360
// messages a second), up to 150 Hz a device: XrSession sets these while it runs.
export const HEADSET_LIMITS = { ratePerSecond: 500, minInterval: { pen: 1 / 150, pip: 1 / 150, hmd: 1 / 150 } };
export const DESKTOP_LIMITS = { ratePerSecond: RATE_PER_SECOND, minInterval: MIN_INTERVAL };

export class Sender {
  constructor(send, now = () => performance.now() / 1000) {
    this.send = send;        // (object) => boolean
    this.now = now;
    this.tokens = BURST;
    this.refilledAt = now();
    this.queue = [];         // discrete messages, in order
    this.latest = new Map(); // device -> sample waiting to be sent
    this.sentAt = new Map(); // device -> when its last sample went out
    this.sentCount = 0;
    this.setLimits(DESKTOP_LIMITS);
    this.timer = setInterval(() => this.flush(), 1000 / 120);
  }

  setLimits({ ratePerSecond, minInterval }) {
    this.ratePerSecond = ratePerSecond;
    this.minInterval = minInterval;
  }

  refill() {
    const t = this.now();
    this.tokens = Math.min(BURST, this.tokens + (t - this.refilledAt) * this.ratePerSecond);
    this.refilledAt = t;
  }

  /** The newest pose of a device; an older one still waiting is replaced. */
  pose(device, sample) {
    this.latest.set(device, sample);
    this.flush();
  }

  /** A message that must arrive (a key, a button press or release), after any waiting pose of its device. */
  discrete(message, device = null) {
    if (device && message.sample) this.latest.delete(device);   // the new sample carries the newest pose
    this.queue.push(message);
    this.flush();
  }

  /** Forgets the poses that wait (they were mapped in a frame that no longer holds). */
  dropPoses() {
    this.latest.clear();
  }

  /** Forgets what waits (a new connection starts from the present). */
  reset() {
    this.queue = [];
    this.latest.clear();
  }

  flush() {
    this.refill();
    while (this.queue.length > 0 && this.tokens >= 1) {
      if (!this.emit(this.queue[0])) return;
      this.queue.shift();
    }
    if (this.queue.length > 0) return;   // poses wait behind discrete messages
    const t = this.now();
    for (const [device, sample] of this.latest) {
      if (this.tokens < 1) return;
      if (t - (this.sentAt.get(device) ?? -Infinity) < this.minInterval[device]) continue;
      if (!this.emit({ sample })) return;
      this.latest.delete(device);
      this.sentAt.set(device, t);
    }
  }

  emit(message) {
    const stamped = { t: this.now(), ...message };
    if (!this.send(stamped)) return false;
    this.tokens -= 1;
    this.sentCount += 1;
    return true;
  }

  stop() {
    clearInterval(this.timer);
  }
}
