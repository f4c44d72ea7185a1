// The replay's timeline: play, pause, rate, a seek slider. It shows the server's `replay` messages
// ({t, duration, playing, rate}) and sends {"play": RATE}, {"pause": true}, {"seek": T}.
export class ReplayTimeline {
  constructor(root, send) {
    this.root = root;
    this.send = send;
    this.slider = root.querySelector('input[type=range]');
    this.clock = root.querySelector('.clock');
    this.rate = root.querySelector('select.rate');
    this.state = { t: 0, duration: 0, playing: false, rate: 1 };
    this.seeking = false;
    root.querySelector('button.play').onclick = () => this.send({ play: Number(this.rate.value) || 1 });
    root.querySelector('button.pause').onclick = () => this.send({ pause: true });
    this.rate.onchange = () => { if (this.state.playing) this.send({ play: Number(this.rate.value) || 1 }); };
    this.slider.oninput = () => { this.seeking = true; this.showClock(Number(this.slider.value)); };
    this.slider.onchange = () => {
      this.seeking = false;
      this.seek(Number(this.slider.value));
    };
  }

  seek(t) {
    this.send({ seek: t });
  }

  show(message) {
    const n = (v, d) => (typeof v === 'number' && Number.isFinite(v) ? v : d);
    this.state = {
      t: n(message.t, this.state.t), duration: n(message.duration, this.state.duration),
      playing: typeof message.playing === 'boolean' ? message.playing : this.state.playing,
      rate: n(message.rate, this.state.rate),
    };
    this.slider.max = String(this.state.duration);
    this.slider.step = 'any';
    if (!this.seeking) this.slider.value = String(this.state.t);
    this.showClock(this.state.t);
    this.root.dataset.playing = String(this.state.playing);
  }

  showClock(t) {
    this.clock.textContent = `${t.toFixed(1)} s / ${this.state.duration.toFixed(1)} s${this.state.playing ? ` ▶ ×${this.state.rate}` : ''}`;
  }
}
