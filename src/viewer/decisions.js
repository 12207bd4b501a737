// The learners' pass decisions of one game, read from the midfielders' logs (see
// src/learning/decision_log.h and episode_log.h), put in field coordinates and indexed by cycle.
//   decisions/mf_<unum>.csv           one row per decision (the chosen action's U1..U5)
//   decisions/options/mf_<unum>.csv   one row per option of each decision (pi, U1..U5, chosen)
//   decisions/episodes/mf_<unum>.csv  the game's possession episodes (begin, end, L, r)
// The logs are in the passer's own frame (+x attacks); a team on the right attacks -x, so its
// points are turned by 180 degrees. Which side a midfielder played is found from the game itself:
// the side whose player of that number stood where the log says the passer was.

import { P, slotOf } from './model.js';

export class CsvError extends Error {}

// Rows of a CSV with a header, as objects of numbers (text where a value is no number). A torn last
// line (no newline, wrong column count) is dropped, as a killed run can leave one.
export function parseCsv(text, required, name) {
  const lines = text.split('\n').map((l) => (l.endsWith('\r') ? l.slice(0, -1) : l));
  const header = (lines[0] ?? '').split(',');
  for (const column of required) {
    if (!header.includes(column)) throw new CsvError(`${name}: no column '${column}' in the header '${lines[0] ?? ''}'`);
  }
  const rows = [];
  const torn = text.endsWith('\n') ? -1 : lines.length - 1; // a last line without its newline
  for (let n = 1; n < lines.length; n++) {
    const line = lines[n];
    if (line === '') continue;
    const fields = line.split(',');
    if (fields.length !== header.length) {
      if (n === torn) continue;
      throw new CsvError(`${name}: line ${n + 1} has ${fields.length} fields, the header ${header.length}`);
    }
    const row = {};
    header.forEach((column, k) => {
      const v = Number(fields[k]);
      row[column] = fields[k] !== '' && Number.isFinite(v) ? v : fields[k];
    });
    rows.push(row);
  }
  return rows;
}

const DECISION_COLUMNS = ['cycle', 'options', 'action', 'receiver', 'passer_x', 'passer_y', 'target_x', 'target_y',
  'probability', 'u1', 'u2', 'u3', 'u4', 'u5'];
const OPTION_COLUMNS = ['cycle', 'option', 'receiver', 'target_x', 'target_y', 'probability', 'chosen',
  'u1', 'u2', 'u3', 'u4', 'u5'];
const EPISODE_COLUMNS = ['episode', 'begin', 'end', 'L', 'r', 'decisions'];

const heuristics = (row) => [row.u1, row.u2, row.u3, row.u4, row.u5];

function unumOfFile(name) {
  const m = /mf_(\d+)\.csv$/.exec(name);
  return m ? Number(m[1]) : null;
}

// The side (l or r) whose player `unum` stood nearest to where the log puts the passer, summed over
// the decisions (the log holds the passer's own estimate, within a metre or so of the truth).
export function inferSide(model, unum, rows) {
  let left = 0;
  let right = 0;
  let counted = 0;
  for (const row of rows) {
    const frame = model.frameOfCycle(row.cycle);
    if (model.time[frame] !== row.cycle) continue;
    const ol = model.playerOffset(frame, slotOf('l', unum));
    const or = model.playerOffset(frame, slotOf('r', unum));
    const p = model.players;
    left += Math.hypot(p[ol + P.x] - row.passer_x, p[ol + P.y] - row.passer_y);
    right += Math.hypot(p[or + P.x] + row.passer_x, p[or + P.y] + row.passer_y);
    if (++counted >= 50) break;
  }
  if (counted === 0) return null;
  return left <= right ? 'l' : 'r';
}

// Own frame to field: the right side's own +x is the field's -x (and y turns with it).
export function toField(side, x, y) {
  return side === 'r' ? { x: -x, y: -y } : { x, y };
}

// One midfielder's decisions in field coordinates, each with all its options (or the chosen one
// alone when the options log is missing).
function decisionsOf(unum, side, rows, optionText, name, notes) {
  const optionsByCycle = new Map();
  if (optionText !== undefined) {
    for (const o of parseCsv(optionText, OPTION_COLUMNS, `decisions/options/${name}`)) {
      if (!optionsByCycle.has(o.cycle)) optionsByCycle.set(o.cycle, []);
      optionsByCycle.get(o.cycle).push(o);
    }
  } else if (rows.length > 0) {
    notes.push(`decisions/options/${name} is missing: only the chosen option of #${unum} is drawn`);
  }
  // One passer decides at most once a cycle, but should a cycle repeat, its option rows are taken in order.
  const used = new Map();
  return rows.map((row) => {
    const target = toField(side, row.target_x, row.target_y);
    const all = optionsByCycle.get(row.cycle) ?? [];
    const start = used.get(row.cycle) ?? 0;
    const count = all.length > 0 ? row.options : 0;
    used.set(row.cycle, start + count);
    let options = all.slice(start, start + count).map((o) => ({
      receiver: o.receiver,
      target: toField(side, o.target_x, o.target_y),
      probability: o.probability,
      chosen: o.chosen === 1,
      u: heuristics(o),
      dribble: o.receiver === unum && o.option === count - 1,
    }));
    if (options.length === 0) {
      options = [{ receiver: row.receiver, target, probability: row.probability, chosen: true, u: heuristics(row),
        dribble: row.action === 'dribble' }];
    }
    return { cycle: row.cycle, unum, side, action: row.action, receiver: row.receiver,
      passer: toField(side, row.passer_x, row.passer_y), target, probability: row.probability, options,
      complete: all.length > 0 };
  });
}

// files: {decisions: {name: text}, options: {name: text}, episodes: {name: text}} (names mf_N.csv);
// sides: optional {unum: 'l'|'r'} for logs whose side cannot be inferred.
export function buildDecisions(model, files, sides = {}) {
  const decisions = [];
  const episodes = [];
  const notes = [];
  const logs = [];
  for (const [name, text] of Object.entries(files.decisions ?? {})) {
    const unum = unumOfFile(name);
    if (unum !== null) logs.push({ name, unum, rows: parseCsv(text, DECISION_COLUMNS, `decisions/${name}`) });
  }
  for (const log of logs) log.side = sides[log.unum] ?? inferSide(model, log.unum, log.rows);
  // The midfielders of one folder are one team: one without decisions plays where the others do.
  const found = logs.map((l) => l.side).filter(Boolean);
  const teamSide = found.length > 0 && found.every((s) => s === found[0]) ? found[0] : null;
  for (const { name, unum, rows, side: own } of logs) {
    const side = own ?? teamSide;
    if (!side) {
      notes.push(`decisions/${name}: no decision at a cycle of this game, so it is not shown`);
      continue;
    }
    decisions.push(...decisionsOf(unum, side, rows, files.options?.[name], name, notes));
    const episodeText = files.episodes?.[name];
    if (episodeText !== undefined) {
      for (const e of parseCsv(episodeText, EPISODE_COLUMNS, `decisions/episodes/${name}`)) {
        episodes.push({ unum, side, begin: e.begin, end: e.end, length: e.L, reward: e.r, decisions: e.decisions });
      }
    }
  }
  decisions.sort((a, b) => a.cycle - b.cycle || a.unum - b.unum);
  episodes.sort((a, b) => a.begin - b.begin || a.unum - b.unum);
  return new DecisionSet(decisions, episodes, notes);
}

export class DecisionSet {
  constructor(decisions, episodes, notes) {
    this.decisions = decisions;
    this.episodes = episodes;
    this.notes = notes;
  }

  get size() {
    return this.decisions.length;
  }

  // The decisions made at `cycle`, or within the `linger` cycles before it (so that they stay on
  // the field long enough to be seen while the game plays).
  activeAt(cycle, linger = 0) {
    const out = [];
    let i = this.firstAtOrAfter(cycle - linger);
    for (; i < this.decisions.length && this.decisions[i].cycle <= cycle; i++) out.push(this.decisions[i]);
    return out;
  }

  firstAtOrAfter(cycle) {
    let lo = 0;
    let hi = this.decisions.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (this.decisions[mid].cycle < cycle) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  // The next decision after `cycle` (n key) and the last before it (p key); null at the ends.
  next(cycle) {
    const i = this.firstAtOrAfter(cycle + 1);
    return i < this.decisions.length ? this.decisions[i] : null;
  }

  previous(cycle) {
    const i = this.firstAtOrAfter(cycle) - 1;
    return i >= 0 ? this.decisions[i] : null;
  }

  // Range of the rewards, for colouring the episode bands.
  rewardRange() {
    if (this.episodes.length === 0) return null;
    let lo = Infinity;
    let hi = -Infinity;
    for (const e of this.episodes) {
      lo = Math.min(lo, e.reward);
      hi = Math.max(hi, e.reward);
    }
    return { lo, hi };
  }
}

// Colour of a probability (0 blue, through green and yellow, 1 red) as an rgb() text.
export function probabilityColour(p) {
  const t = Math.min(1, Math.max(0, p));
  const stops = [[40, 90, 255], [0, 200, 160], [250, 220, 0], [255, 40, 40]];
  const x = t * (stops.length - 1);
  const k = Math.min(stops.length - 2, Math.floor(x));
  const f = x - k;
  const c = stops[k].map((v, j) => Math.round(v + (stops[k + 1][j] - v) * f));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

// Colour of an episode's reward within the game's range (worst red, best green).
export function rewardColour(reward, range) {
  const span = range && range.hi > range.lo ? range.hi - range.lo : 1;
  const t = range ? (reward - range.lo) / span : 0.5;
  const r = Math.round(220 - 180 * t);
  const g = Math.round(60 + 150 * t);
  return `rgb(${r},${g},60)`;
}
