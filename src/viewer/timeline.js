// The time line under the field: one pixel column per stretch of records, with goal and half-time
// marks, the possession episodes of the learners as bands coloured by their reward r, a tick per
// decision, and the cursor. Clicking or dragging on it seeks.

import { rewardColour } from './decisions.js';

export class Timeline {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.model = null;
    this.decisions = null;
    this.background = null;
    this.backgroundKey = '';
  }

  setGame(model, decisions) {
    this.model = model;
    this.decisions = decisions;
    this.backgroundKey = '';
  }

  frameAtX(x) {
    const n = this.model ? this.model.frameCount : 0;
    if (n === 0) return 0;
    return Math.max(0, Math.min(n - 1, Math.round((x / this.canvas.width) * (n - 1))));
  }

  xOfFrame(frame) {
    const n = this.model ? this.model.frameCount : 1;
    return n > 1 ? (frame / (n - 1)) * this.canvas.width : 0;
  }

  draw(frame) {
    const ctx = this.ctx;
    const key = `${this.canvas.width}x${this.canvas.height}/${this.model?.frameCount}`;
    if (this.backgroundKey !== key) this.drawBackground(key);
    ctx.drawImage(this.background, 0, 0);
    const x = this.xOfFrame(frame);
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(Math.round(x) - 1, 0, 3, this.canvas.height);
  }

  drawBackground(key) {
    const c = (this.background = this.background ?? document.createElement('canvas'));
    c.width = this.canvas.width;
    c.height = this.canvas.height;
    const ctx = c.getContext('2d');
    const h = c.height;
    const m = this.model;
    ctx.fillStyle = '#263238';
    ctx.fillRect(0, 0, c.width, h);
    this.backgroundKey = key;
    if (!m || m.frameCount === 0) return;
    // play modes other than play_on, faintly
    ctx.fillStyle = '#37474f';
    const playOn = m.playModeNames.indexOf('play_on');
    for (let f = 0; f < m.frameCount; f++) {
      if (m.mode[f] !== playOn) ctx.fillRect(this.xOfFrame(f), h * 0.55, Math.max(1, c.width / m.frameCount), h * 0.45);
    }
    const d = this.decisions;
    if (d) {
      const range = d.rewardRange();
      for (const e of d.episodes) {
        const x0 = this.xOfFrame(m.frameOfCycle(e.begin));
        const x1 = this.xOfFrame(m.frameOfCycle(e.end));
        ctx.fillStyle = rewardColour(e.reward, range);
        ctx.fillRect(x0, e.side === 'l' ? 2 : 12, Math.max(1, x1 - x0), 8);
      }
      ctx.fillStyle = '#ffffff';
      for (const dec of d.decisions) ctx.fillRect(Math.round(this.xOfFrame(m.frameOfCycle(dec.cycle))), 22, 1, 6);
    }
    const half = m.halfTimeCycle();
    if (half !== null && half <= m.time[m.frameCount - 1]) {
      const x = this.xOfFrame(m.frameOfCycle(half));
      ctx.fillStyle = '#90caf9';
      ctx.fillRect(Math.round(x) - 1, 0, 2, h);
      ctx.font = '10px sans-serif';
      ctx.fillText('half time', x + 3, h - 3);
    }
    for (const g of m.goalFrames()) {
      const x = this.xOfFrame(g.frame);
      ctx.fillStyle = g.side === 'l' ? '#f5d000' : '#e8384f';
      ctx.fillRect(Math.round(x) - 1, 0, 3, h);
      ctx.font = 'bold 11px sans-serif';
      ctx.fillText('goal', x + 4, h * 0.55 + 11);
    }
  }
}
