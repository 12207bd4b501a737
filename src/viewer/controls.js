// Playback (a clock over the records, x0.25 to x16) and the keys and the URL fragment of the
// page, kept free of the DOM where they can be, so they can be tested alone.

export const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];

// The keys, as rcssmonitor has them where it has them: space play/stop, arrows step a cycle,
// Ctrl+arrows change the speed, G / Ctrl+G next / previous goal; n / p jump through the decisions.
export function keyAction(event) {
  const key = event.key;
  const ctrl = event.ctrlKey || event.metaKey;
  if (key === ' ' || key === 'Spacebar') return 'toggle-play';
  if (key === 'ArrowRight') return ctrl ? 'faster' : 'step-forward';
  if (key === 'ArrowLeft') return ctrl ? 'slower' : 'step-back';
  if (key === 'g' || key === 'G') return ctrl ? 'previous-goal' : 'next-goal';
  if (ctrl || event.altKey) return null;
  switch (key) {
    case 'n': return 'next-decision';
    case 'p': return 'previous-decision';
    case 'v': return 'toggle-view-cones';
    case 's': return 'toggle-stamina';
    case 'o': return 'toggle-offside';
    case 'd': return 'toggle-decisions';
    case 'f': return 'unfollow';
    case 'Home': return 'first';
    case 'End': return 'last';
    case '0': return 'reset-zoom';
    default: return null;
  }
}

// #t=CYCLE (also t=CYCLE among other fragment parameters); null when absent or not a number.
export function cycleFromHash(hash) {
  const m = /(?:^#|[#&])t=(\d+)/.exec(hash || '');
  return m ? Number(m[1]) : null;
}

// Advances through the records in real time: 10 cycles per second at x1 (rcssserver's 100 ms step).
export class Playback {
  constructor(frameCount, stepMs = 100) {
    this.frameCount = frameCount;
    this.stepMs = stepMs;
    this.position = 0; // fractional record index
    this.playing = false;
    this.speedIndex = SPEEDS.indexOf(1);
    this.lastTick = null;
  }

  get speed() {
    return SPEEDS[this.speedIndex];
  }

  get frame() {
    return Math.floor(this.position);
  }

  setSpeed(speed) {
    const index = SPEEDS.indexOf(speed);
    if (index >= 0) this.speedIndex = index;
  }

  faster() {
    this.speedIndex = Math.min(SPEEDS.length - 1, this.speedIndex + 1);
  }

  slower() {
    this.speedIndex = Math.max(0, this.speedIndex - 1);
  }

  play() {
    if (this.frame >= this.frameCount - 1) this.position = 0;
    this.playing = true;
    this.lastTick = null;
  }

  pause() {
    this.playing = false;
  }

  seek(frame) {
    this.position = Math.max(0, Math.min(this.frameCount - 1, Math.floor(frame)));
  }

  step(delta) {
    this.pause();
    this.seek(this.frame + delta);
  }

  // Called once per animation frame with the time in ms; returns true when the record changed.
  tick(now) {
    if (!this.playing) return false;
    const before = this.frame;
    if (this.lastTick !== null) {
      const elapsed = Math.min(1000, now - this.lastTick); // a tab hidden for long does not jump ahead
      this.position += (elapsed / this.stepMs) * this.speed;
    }
    this.lastTick = now;
    if (this.position >= this.frameCount - 1) {
      this.position = this.frameCount - 1;
      this.playing = false;
    }
    return this.frame !== before;
  }
}
