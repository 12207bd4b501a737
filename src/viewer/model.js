// The replay held in memory: one row per show record, in flat typed arrays (a full game is
// 6000-8400 records of 22 players, so plain objects per player would cost far more memory and
// time), plus the sparse events of the log (play mode and team changes, messages, parameters).

export const PLAYER_SLOTS = 22; // left 1..11 are slots 0..10, right 1..11 are 11..21

// Per-player numbers of a record, in this order, PLAYER_STRIDE floats per slot.
export const P = Object.freeze({
  x: 0, y: 1, vx: 2, vy: 3, body: 4, neck: 5, pointX: 6, pointY: 7, viewAngle: 8, viewHigh: 9,
  stamina: 10, effort: 11, recovery: 12, capacity: 13, type: 14, focus: 15,
});
export const PLAYER_STRIDE = 16;

// Player state bits of the show records (rcssserver's types.h values).
export const STATE = Object.freeze({
  stand: 0x1, kick: 0x2, kickFault: 0x4, goalie: 0x8, catch: 0x10, catchFault: 0x20,
  ballToPlayer: 0x40, playerToBall: 0x80, discard: 0x100, lost: 0x200, ballCollide: 0x400,
  playerCollide: 0x800, tackle: 0x1000, tackleFault: 0x2000, backPass: 0x4000,
  freeKickFault: 0x8000, postCollide: 0x10000, foulCharged: 0x20000, yellowCard: 0x40000,
  redCard: 0x80000, illegalDefense: 0x100000,
});

export function slotOf(side, unum) {
  return (side === 'l' ? 0 : 11) + unum - 1;
}

export function sideOfSlot(slot) {
  return slot < 11 ? 'l' : 'r';
}

export function unumOfSlot(slot) {
  return (slot % 11) + 1;
}

export class GameModel {
  constructor(initialFrames = 1024) {
    this.version = null;
    this.frameCount = 0;
    this.capacity = 0;
    this.serverParam = {};
    this.playerParam = {};
    this.playerTypes = [];
    this.playModeNames = [];
    this.playModeChanges = []; // {frame, time, mode}
    this.teamChanges = []; // {frame, time, names: [l, r], score: [l, r]}
    this.messages = []; // {frame, time, board, text}
    this.currentMode = 0;
    this.currentScore = [0, 0];
    this.teamNames = ['', ''];
    this.grow(initialFrames);
    this.modeIndex('before_kick_off');
  }

  grow(frames) {
    const copy = (Type, old, size) => {
      const next = new Type(size);
      if (old) next.set(old.subarray(0, Math.min(old.length, size)));
      return next;
    };
    this.time = copy(Int32Array, this.time, frames);
    this.ball = copy(Float32Array, this.ball, frames * 4);
    this.mode = copy(Uint8Array, this.mode, frames);
    this.score = copy(Uint8Array, this.score, frames * 2);
    this.players = copy(Float32Array, this.players, frames * PLAYER_SLOTS * PLAYER_STRIDE);
    this.state = copy(Uint32Array, this.state, frames * PLAYER_SLOTS);
    this.capacity = frames;
  }

  modeIndex(name) {
    let index = this.playModeNames.indexOf(name);
    if (index < 0) {
      index = this.playModeNames.length;
      this.playModeNames.push(name);
    }
    return index;
  }

  // A new record; its players start disabled (state 0) until the reader fills them.
  addFrame(time) {
    if (this.frameCount === this.capacity) this.grow(Math.ceil(this.capacity * 1.5));
    const f = this.frameCount++;
    this.time[f] = time;
    this.mode[f] = this.currentMode;
    this.score[2 * f] = this.currentScore[0];
    this.score[2 * f + 1] = this.currentScore[1];
    return f; // fresh rows are zero (players disabled): rows are only ever appended
  }

  dropLastFrame() {
    const f = --this.frameCount;
    this.players.fill(0, f * PLAYER_SLOTS * PLAYER_STRIDE, (f + 1) * PLAYER_SLOTS * PLAYER_STRIDE);
    this.state.fill(0, f * PLAYER_SLOTS, (f + 1) * PLAYER_SLOTS);
  }

  setPlayMode(time, name) {
    this.currentMode = this.modeIndex(name);
    this.playModeChanges.push({ frame: this.frameCount, time, mode: name });
  }

  setTeams(time, names, score) {
    this.teamNames = names;
    this.currentScore = score;
    this.teamChanges.push({ frame: this.frameCount, time, names, score });
  }

  addMessage(time, board, text) {
    this.messages.push({ frame: this.frameCount, time, board, text });
  }

  playerOffset(frame, slot) {
    return (frame * PLAYER_SLOTS + slot) * PLAYER_STRIDE;
  }

  playerState(frame, slot) {
    return this.state[frame * PLAYER_SLOTS + slot];
  }

  playModeAt(frame) {
    return this.playModeNames[this.mode[frame]];
  }

  // The first record at or after `cycle` (the last one when the game ends before it).
  frameOfCycle(cycle) {
    let lo = 0;
    let hi = this.frameCount;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (this.time[mid] < cycle) lo = mid + 1;
      else hi = mid;
    }
    return Math.min(lo, Math.max(0, this.frameCount - 1));
  }

  // Frames where a goal was scored (the record of the goal_l / goal_r play mode), in order.
  goalFrames() {
    return this.playModeChanges
      .filter((c) => /^goal_[lr]/.test(c.mode) && c.frame < this.frameCount)
      .map((c) => ({ frame: c.frame, time: c.time, side: c.mode[5] }));
  }

  // The cycle at which the first half ends, from the half_time mode or else from server_param
  // half_time (seconds) and simulator_step (milliseconds).
  halfTimeCycle() {
    const change = this.playModeChanges.find((c) => c.mode === 'half_time');
    if (change) return change.time;
    const seconds = Number(this.serverParam.half_time);
    const step = Number(this.serverParam.simulator_step ?? 100);
    return seconds > 0 && step > 0 ? Math.round((seconds * 1000) / step) : null;
  }

  // The messages and mode changes up to `frame`, newest last, for the referee panel.
  refereeLog(frame, count) {
    const items = [];
    for (const c of this.playModeChanges) if (c.frame <= frame) items.push({ time: c.time, text: c.mode });
    for (const m of this.messages) if (m.frame <= frame) items.push({ time: m.time, text: m.text });
    items.sort((a, b) => a.time - b.time);
    return items.slice(-count);
  }

  param(name, fallback) {
    const v = Number(this.serverParam[name]);
    return Number.isFinite(v) ? v : fallback;
  }

  // Kickable distance (centre to centre) of a player type: its margin + size + the ball's size.
  kickableDistance(type) {
    const t = this.playerTypes[type] ?? {};
    const margin = Number(t.kickable_margin ?? this.serverParam.kickable_margin ?? 0.7);
    const size = Number(t.player_size ?? this.serverParam.player_size ?? 0.3);
    return margin + size + this.param('ball_size', 0.085);
  }
}
