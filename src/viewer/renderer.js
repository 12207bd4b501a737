// Draws one record of the game on a canvas: the field, the players (body, neck, kickable area,
// state flags, optional view cones and stamina), the ball with a fading trail, offside lines.

import { P, PLAYER_SLOTS, STATE, sideOfSlot, unumOfSlot } from './model.js';
import { FIELD } from './view.js';

export const COLOURS = Object.freeze({
  grass: '#2e7d32', line: '#f0f0f0', ball: '#ffffff',
  left: '#f5d000', leftGoalie: '#40e0a0', right: '#e8384f', rightGoalie: '#b070ff',
  body: '#101010',
});

// Rings drawn around a player whose record carries a flag, and the letter printed beside it.
const FLAG_MARKS = [
  { bit: STATE.kick, colour: '#ffffff', letter: 'K' },
  { bit: STATE.kickFault, colour: '#ff00ff', letter: 'k', dashed: true },
  { bit: STATE.catch, colour: '#3070ff', letter: 'C' },
  { bit: STATE.catchFault, colour: '#3070ff', letter: 'c', dashed: true },
  { bit: STATE.tackle, colour: '#ff8c00', letter: 'T' },
  { bit: STATE.tackleFault, colour: '#ff8c00', letter: 't', dashed: true },
  { bit: STATE.foulCharged, colour: '#ff4500', letter: 'F' },
  { bit: STATE.backPass, colour: '#00e5ff', letter: 'B' },
];

export function teamColour(slot, state) {
  const goalie = (state & STATE.goalie) !== 0;
  if (sideOfSlot(slot) === 'l') return goalie ? COLOURS.leftGoalie : COLOURS.left;
  return goalie ? COLOURS.rightGoalie : COLOURS.right;
}

const DEG = Math.PI / 180;

export class Renderer {
  constructor(canvas, view) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.view = view;
    this.fieldCache = null;
    this.fieldCacheKey = '';
    this.options = { viewCones: false, stamina: false, offside: false, trail: 12 };
    this.goalWidth = 14.02; // server_param goal_width, set from the log
  }

  // Body radius on screen: the real size when zoomed in, never smaller than a readable disc.
  bodyRadius(kickable) {
    return Math.max(6.5, 0.5 * kickable * this.view.scale);
  }

  drawFrame(model, frame, highlightSlot = -1) {
    const ctx = this.ctx;
    this.drawField();
    if (frame < 0 || frame >= model.frameCount) return;
    if (this.options.offside) this.drawOffsideLines(model, frame);
    if (this.options.viewCones) {
      for (let s = 0; s < PLAYER_SLOTS; s++) if (model.playerState(frame, s) !== 0) this.drawViewCone(model, frame, s);
    }
    this.drawBallTrail(model, frame);
    for (let s = 0; s < PLAYER_SLOTS; s++) {
      if (model.playerState(frame, s) !== 0) this.drawPlayer(model, frame, s, s === highlightSlot);
    }
    this.drawBall(model, frame);
    ctx.globalAlpha = 1;
  }

  drawField() {
    const v = this.view;
    const key = `${v.key()}/${this.goalWidth}`;
    if (!this.fieldCache || this.fieldCacheKey !== key) {
      this.fieldCache = this.fieldCache ?? document.createElement('canvas');
      this.fieldCache.width = v.width;
      this.fieldCache.height = v.height;
      drawPitch(this.fieldCache.getContext('2d'), v, this.goalWidth);
      this.fieldCacheKey = key;
    }
    this.ctx.drawImage(this.fieldCache, 0, 0);
  }

  drawPlayer(model, frame, slot, highlighted) {
    const ctx = this.ctx;
    const v = this.view;
    const o = model.playerOffset(frame, slot);
    const p = model.players;
    const state = model.playerState(frame, slot);
    const x = v.screenX(p[o + P.x]);
    const y = v.screenY(p[o + P.y]);
    const kickable = model.kickableDistance(p[o + P.type]);
    const r = this.bodyRadius(kickable);
    const colour = teamColour(slot, state);
    // kickable area
    ctx.beginPath();
    ctx.arc(x, y, Math.max(r + 2, kickable * v.scale), 0, 2 * Math.PI);
    ctx.strokeStyle = colour;
    ctx.lineWidth = 1;
    ctx.stroke();
    // body
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.fillStyle = colour;
    ctx.fill();
    ctx.lineWidth = highlighted ? 3 : 1;
    ctx.strokeStyle = highlighted ? '#00ffff' : COLOURS.body;
    ctx.stroke();
    const body = p[o + P.body] * DEG;
    const face = (p[o + P.body] + p[o + P.neck]) * DEG;
    // body direction: a radius; neck (face) direction: a line out of the disc
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x + r * Math.cos(body), y + r * Math.sin(body));
    ctx.strokeStyle = COLOURS.body;
    ctx.lineWidth = 2;
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(x + r * Math.cos(face), y + r * Math.sin(face));
    ctx.lineTo(x + 2.2 * r * Math.cos(face), y + 2.2 * r * Math.sin(face));
    ctx.strokeStyle = '#e0e0ff';
    ctx.lineWidth = 1;
    ctx.stroke();
    let letters = '';
    let ring = r + 3;
    for (const mark of FLAG_MARKS) {
      if ((state & mark.bit) === 0) continue;
      ctx.beginPath();
      ctx.arc(x, y, ring, 0, 2 * Math.PI);
      ctx.setLineDash(mark.dashed ? [3, 3] : []);
      ctx.strokeStyle = mark.colour;
      ctx.lineWidth = 2;
      ctx.stroke();
      ctx.setLineDash([]);
      ring += 3;
      letters += mark.letter;
    }
    if (state & (STATE.yellowCard | STATE.redCard)) {
      ctx.fillStyle = state & STATE.redCard ? '#ff0000' : '#ffff00';
      ctx.fillRect(x - r - 6, y - r - 6, 4, 6);
    }
    ctx.font = `bold ${Math.max(10, Math.min(16, r * 1.3))}px sans-serif`;
    ctx.fillStyle = '#ffffff';
    ctx.strokeStyle = '#000000';
    ctx.lineWidth = 3;
    const label = `${unumOfSlot(slot)}${letters ? ' ' + letters : ''}`;
    ctx.strokeText(label, x + r + 2, y - r);
    ctx.fillText(label, x + r + 2, y - r);
    if (this.options.stamina) this.drawStamina(model, x, y, r, p[o + P.stamina]);
  }

  drawStamina(model, x, y, r, stamina) {
    const ctx = this.ctx;
    const max = model.param('stamina_max', 8000);
    const share = Math.max(0, Math.min(1, stamina / max));
    const w = 2.4 * r;
    ctx.fillStyle = '#000000';
    ctx.fillRect(x - w / 2 - 1, y + r + 3, w + 2, 5);
    ctx.fillStyle = share > 0.5 ? '#30d030' : share > 0.25 ? '#f0c000' : '#ff3030';
    ctx.fillRect(x - w / 2, y + r + 4, w * share, 3);
  }

  drawViewCone(model, frame, slot) {
    const ctx = this.ctx;
    const v = this.view;
    const o = model.playerOffset(frame, slot);
    const p = model.players;
    const x = v.screenX(p[o + P.x]);
    const y = v.screenY(p[o + P.y]);
    const face = (p[o + P.body] + p[o + P.neck]) * DEG;
    const half = (p[o + P.viewAngle] / 2) * DEG;
    const reach = 40 * v.scale;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.arc(x, y, reach, face - half, face + half);
    ctx.closePath();
    ctx.fillStyle = sideOfSlot(slot) === 'l' ? 'rgba(245,208,0,0.05)' : 'rgba(232,56,79,0.05)';
    ctx.fill();
    ctx.beginPath();
    ctx.arc(x, y, model.param('visible_distance', 3) * v.scale, 0, 2 * Math.PI);
    ctx.strokeStyle = 'rgba(255,255,255,0.25)';
    ctx.lineWidth = 1;
    ctx.stroke();
  }

  drawBall(model, frame) {
    const ctx = this.ctx;
    const v = this.view;
    const x = v.screenX(model.ball[4 * frame]);
    const y = v.screenY(model.ball[4 * frame + 1]);
    ctx.beginPath();
    ctx.arc(x, y, Math.max(3.5, model.param('ball_size', 0.085) * v.scale), 0, 2 * Math.PI);
    ctx.fillStyle = COLOURS.ball;
    ctx.fill();
    ctx.strokeStyle = '#000000';
    ctx.lineWidth = 1;
    ctx.stroke();
  }

  drawBallTrail(model, frame) {
    const ctx = this.ctx;
    const v = this.view;
    const n = this.options.trail;
    for (let k = n; k >= 1; k--) {
      const f = frame - k;
      if (f < 0) continue;
      ctx.globalAlpha = 0.6 * (1 - k / (n + 1));
      ctx.beginPath();
      ctx.arc(v.screenX(model.ball[4 * f]), v.screenY(model.ball[4 * f + 1]), 2, 0, 2 * Math.PI);
      ctx.fillStyle = '#ffffff';
      ctx.fill();
    }
    ctx.globalAlpha = 1;
  }

  // The offside line of each team's attackers: the second-last defender or the ball if it is
  // nearer the goal, never beyond the half-way line.
  drawOffsideLines(model, frame) {
    const lines = offsideLines(model, frame);
    const ctx = this.ctx;
    const v = this.view;
    ctx.setLineDash([6, 4]);
    ctx.lineWidth = 1.5;
    for (const [side, x] of [['l', lines.againstRight], ['r', lines.againstLeft]]) {
      if (x === null) continue;
      ctx.beginPath();
      ctx.moveTo(v.screenX(x), v.screenY(-FIELD.width / 2));
      ctx.lineTo(v.screenX(x), v.screenY(FIELD.width / 2));
      ctx.strokeStyle = side === 'l' ? COLOURS.left : COLOURS.right;
      ctx.stroke();
    }
    ctx.setLineDash([]);
  }
}

// x of the offside lines in `frame`: the right team's attackers are offside beyond againstRight
// (drawn on the left team's half), the left team's beyond againstLeft.
export function offsideLines(model, frame) {
  const xs = { l: [], r: [] };
  for (let s = 0; s < PLAYER_SLOTS; s++) {
    if (model.playerState(frame, s) === 0) continue;
    xs[sideOfSlot(s)].push(model.players[model.playerOffset(frame, s) + P.x]);
  }
  const ballX = model.ball[4 * frame];
  xs.l.sort((a, b) => a - b);
  xs.r.sort((a, b) => b - a);
  const againstRight = xs.l.length >= 2 ? Math.min(xs.l[1], ballX, 0) : null;
  const againstLeft = xs.r.length >= 2 ? Math.max(xs.r[1], ballX, 0) : null;
  return { againstRight, againstLeft };
}

function drawPitch(ctx, v, goalWidth) {
  const s = v.scale;
  ctx.fillStyle = '#1f5e22';
  ctx.fillRect(0, 0, v.width, v.height);
  const L = FIELD.length / 2;
  const W = FIELD.width / 2;
  ctx.fillStyle = COLOURS.grass;
  ctx.fillRect(v.screenX(-L - 3), v.screenY(-W - 3), (FIELD.length + 6) * s, (FIELD.width + 6) * s);
  ctx.strokeStyle = COLOURS.line;
  ctx.lineWidth = 1;
  const rect = (x0, y0, x1, y1) => ctx.strokeRect(v.screenX(x0), v.screenY(y0), (x1 - x0) * s, (y1 - y0) * s);
  rect(-L, -W, L, W);
  ctx.beginPath();
  ctx.moveTo(v.screenX(0), v.screenY(-W));
  ctx.lineTo(v.screenX(0), v.screenY(W));
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(v.screenX(0), v.screenY(0), FIELD.centreCircle * s, 0, 2 * Math.PI);
  ctx.stroke();
  for (const side of [-1, 1]) {
    const pw = FIELD.penaltyWidth / 2;
    const gw = FIELD.goalAreaWidth / 2;
    const x0 = side * L;
    rect(Math.min(x0, x0 - side * FIELD.penaltyLength), -pw, Math.max(x0, x0 - side * FIELD.penaltyLength), pw);
    rect(Math.min(x0, x0 - side * FIELD.goalAreaLength), -gw, Math.max(x0, x0 - side * FIELD.goalAreaLength), gw);
    const spot = x0 - side * FIELD.penaltySpot;
    ctx.beginPath();
    ctx.arc(v.screenX(spot), v.screenY(0), 1.5, 0, 2 * Math.PI);
    ctx.fillStyle = COLOURS.line;
    ctx.fill();
    // the arc of the penalty area: the part of the 9.15 m circle round the spot outside the area
    const edge = Math.acos((FIELD.penaltyLength - FIELD.penaltySpot) / FIELD.centreCircle);
    ctx.beginPath();
    const towards = side > 0 ? Math.PI : 0;
    ctx.arc(v.screenX(spot), v.screenY(0), FIELD.centreCircle * s, towards - edge, towards + edge);
    ctx.stroke();
    // goal
    const goalHalf = goalWidth / 2;
    ctx.fillStyle = '#202020';
    ctx.fillRect(v.screenX(side > 0 ? L : -L - FIELD.goalDepth), v.screenY(-goalHalf), FIELD.goalDepth * s, 2 * goalHalf * s);
    for (const corner of [-1, 1]) {
      // a quarter circle into the field (screen angles: y grows downward)
      const start = side > 0 ? (corner > 0 ? Math.PI : Math.PI / 2) : corner > 0 ? 1.5 * Math.PI : 0;
      ctx.beginPath();
      ctx.arc(v.screenX(x0), v.screenY(corner * W), FIELD.cornerArc * s, start, start + Math.PI / 2);
      ctx.stroke();
    }
  }
}
