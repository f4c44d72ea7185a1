// What XR frames cost in the page: the time from the frame callback's start to the end of its
// render call (tracking, sending, drawing both eyes), and the spacing of frames (the frame rate
// the page keeps). The last 600 frames are kept; reset() starts a measurement afresh.
const KEEP = 600;

function quantile(sorted, q) {
  if (sorted.length === 0) return null;
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
}

export class FrameStats {
  constructor() {
    this.reset();
  }

  reset() {
    this.costs = [];
    this.starts = [];
  }

  add(startedMs, costMs) {
    this.costs.push(costMs);
    this.starts.push(startedMs);
    if (this.costs.length > KEEP) {
      this.costs.shift();
      this.starts.shift();
    }
  }

  /** {frames, cost: {mean, p50, p95, max}, interval: {mean, p95}} in milliseconds. */
  summary() {
    const costs = [...this.costs].sort((a, b) => a - b);
    const intervals = this.starts.slice(1).map((s, i) => s - this.starts[i]).sort((a, b) => a - b);
    const mean = (v) => (v.length ? v.reduce((a, b) => a + b, 0) / v.length : null);
    return {
      frames: costs.length,
      cost: { mean: mean(costs), p50: quantile(costs, 0.5), p95: quantile(costs, 0.95), max: costs.at(-1) ?? null },
      interval: { mean: mean(intervals), p95: quantile(intervals, 0.95) },
    };
  }
}
