// Reads an rcssserver game log (.rcg) in the text formats 4, 5 and 6 ("ULG4".."ULG6") line by
// line into a GameModel. Bytes arrive in chunks (as they come out of the decompressor), so a page
// can show progress; show records are scanned as bytes (no text decoding, no substrings: a full
// game has some 20 MB of them), the few other records are decoded and matched. The first bad line stops the reading: what came before it is kept, and
// `stopped` says where and why, so a damaged log still shows everything up to the damage.

import { GameModel, P, PLAYER_SLOTS, slotOf } from './model.js';

export const SUPPORTED_VERSIONS = [4, 5, 6];

export class RcgFormatError extends Error {}

// What the first bytes say: {version} for a text log we read, or an RcgFormatError with a message
// for a person (binary logs, other versions, files that are no game log at all).
export function checkHeader(firstLine) {
  if (firstLine.startsWith('ULG')) {
    const code = firstLine.charCodeAt(3);
    if (code >= 1 && code <= 5) {
      return new RcgFormatError(
        `this is a binary .rcg (version ${code}); the viewer reads the text versions 4 to 6 (ULG4-ULG6)`);
    }
    const match = /^ULG(\d+)\s*$/.exec(firstLine);
    if (match) {
      const version = Number(match[1]);
      if (SUPPORTED_VERSIONS.includes(version)) return { version };
      return new RcgFormatError(`this .rcg is version ${version}; the viewer reads versions 4 to 6`);
    }
  }
  const shown = firstLine.slice(0, 40).replace(/[^\x20-\x7e]/g, '?');
  return new RcgFormatError(
    `not an rcssserver game log: it should start with ULG4, ULG5 or ULG6, but starts with "${shown}"`);
}

// A cursor over one show line: bytes b[i..end).
class ShowScanner {
  constructor(bytes, start, end) {
    this.b = bytes;
    this.i = start;
    this.start = start;
    this.end = end;
  }

  fail(what) {
    throw new RcgFormatError(`${what} at column ${this.i - this.start + 1}`);
  }

  skipSpace() {
    const b = this.b;
    const end = this.end;
    let i = this.i;
    while (i < end && b[i] <= 32) i++;
    this.i = i;
  }

  // The next byte after spaces, -1 at the end of the line.
  peek() {
    this.skipSpace();
    return this.i < this.end ? this.b[this.i] : -1;
  }

  expect(ch) {
    if (this.peek() !== ch.charCodeAt(0)) this.fail(`expected '${ch}'`);
    this.i++;
  }

  word() {
    this.skipSpace();
    const b = this.b;
    const start = this.i;
    while (this.i < this.end) {
      const c = b[this.i];
      if (c <= 32 || c === 40 || c === 41) break;
      this.i++;
    }
    if (this.i === start) this.fail('expected a word');
    return String.fromCharCode.apply(null, b.subarray(start, this.i));
  }

  atNumber() {
    const c = this.peek();
    return (c >= 48 && c <= 57) || c === 45 || c === 43 || c === 46;
  }

  number() {
    this.skipSpace();
    const b = this.b;
    const end = this.end;
    let i = this.i;
    let sign = 1;
    if (i < end && b[i] === 45) {
      sign = -1;
      i++;
    } else if (i < end && b[i] === 43) i++;
    let value = 0;
    let digits = 0;
    let c = i < end ? b[i] : -1;
    while (c >= 48 && c <= 57) {
      value = value * 10 + (c - 48);
      digits++;
      c = ++i < end ? b[i] : -1;
    }
    if (c === 46) {
      let scale = 0.1;
      c = ++i < end ? b[i] : -1;
      while (c >= 48 && c <= 57) {
        value += (c - 48) * scale;
        scale *= 0.1;
        digits++;
        c = ++i < end ? b[i] : -1;
      }
    }
    if (digits === 0) this.fail('expected a number');
    if (c === 101 || c === 69) {
      // exponent: rare, so let the library do it
      let j = i + 1;
      if (j < end && (b[j] === 45 || b[j] === 43)) j++;
      while (j < end && b[j] >= 48 && b[j] <= 57) j++;
      value = Number(String.fromCharCode.apply(null, b.subarray(this.i, j)));
      if (!Number.isFinite(value)) this.fail('expected a number');
      this.i = j;
      return value;
    }
    if (!(c <= 32 || c === 40 || c === 41)) this.fail('expected a number');
    this.i = i;
    return sign * value;
  }

  // Skips a list whose '(' was already read, up to and including its ')'.
  skipRest() {
    let depth = 1;
    const b = this.b;
    while (this.i < this.end && depth > 0) {
      const c = b[this.i++];
      if (c === 40) depth++;
      else if (c === 41) depth--;
    }
    if (depth > 0) this.fail('unclosed list');
  }
}

// Reads "0x1f" or "0" (the player state) without making a substring.
function readState(sc) {
  sc.skipSpace();
  const b = sc.b;
  let i = sc.i;
  let value = 0;
  if (i + 1 < sc.end && b[i] === 48 && b[i + 1] === 120) {
    i += 2;
    const start = i;
    for (;;) {
      const c = i < sc.end ? b[i] : -1;
      const digit = c >= 48 && c <= 57 ? c - 48 : c >= 97 && c <= 102 ? c - 87 : c >= 65 && c <= 70 ? c - 55 : -1;
      if (digit < 0) break;
      value = value * 16 + digit;
      i++;
    }
    if (i === start) sc.fail('player state');
    sc.i = i;
    return value;
  }
  return sc.number();
}

function readPlayer(sc, model, frame) {
  // ((l 1) TYPE STATE X Y VX VY BODY NECK [POINT_X POINT_Y] (v h 90) [(fp D DIR)] (s ...) [(f l 1)] (c ...))
  sc.expect('(');
  const sideCode = sc.peek();
  if (sideCode !== 108 && sideCode !== 114) sc.fail('player side');
  sc.i++;
  const unum = sc.number();
  if (!(unum >= 1 && unum <= 11 && Number.isInteger(unum))) sc.fail(`player number ${unum}`);
  sc.expect(')');
  const slot = slotOf(sideCode === 108 ? 'l' : 'r', unum);
  const o = model.playerOffset(frame, slot);
  const p = model.players;
  p[o + P.type] = sc.number();
  model.state[frame * PLAYER_SLOTS + slot] = readState(sc);
  p[o + P.x] = sc.number();
  p[o + P.y] = sc.number();
  p[o + P.vx] = sc.number();
  p[o + P.vy] = sc.number();
  p[o + P.body] = sc.number();
  p[o + P.neck] = sc.number();
  if (sc.atNumber()) {
    p[o + P.pointX] = sc.number();
    p[o + P.pointY] = sc.number();
  } else {
    p[o + P.pointX] = NaN;
    p[o + P.pointY] = NaN;
  }
  const bytes = sc.b;
  while (sc.peek() === 40) {
    sc.i++;
    sc.skipSpace();
    // the tag: v, s, f (one letter and a space) or another (fp, c, ...) that is skipped
    const tag = sc.i + 1 < sc.end && bytes[sc.i + 1] === 32 ? bytes[sc.i] : 0;
    if (tag !== 0) sc.i++;
    if (tag === 118) {
      p[o + P.viewHigh] = sc.peek() === 104 ? 1 : 0; // h(igh) or l(ow)
      sc.word();
      p[o + P.viewAngle] = sc.number();
      sc.expect(')');
    } else if (tag === 115) {
      p[o + P.stamina] = sc.number();
      p[o + P.effort] = sc.number();
      p[o + P.recovery] = sc.number();
      p[o + P.capacity] = sc.atNumber() ? sc.number() : NaN;
      sc.expect(')');
    } else if (tag === 102) {
      const focusSide = sc.word();
      const focusUnum = sc.number();
      p[o + P.focus] = focusSide === 'l' ? focusUnum : -focusUnum;
      sc.expect(')');
    } else {
      sc.skipRest(); // (fp ...), (c ...) and whatever a later version adds
    }
  }
  sc.expect(')');
}

function readShow(bytes, start, end, model) {
  const sc = new ShowScanner(bytes, start, end);
  sc.expect('(');
  if (sc.word() !== 'show') sc.fail('expected show');
  const time = sc.number();
  const frame = model.addFrame(time);
  try {
    sc.expect('(');
    sc.expect('(');
    if (sc.word() !== 'b') sc.fail('expected the ball');
    sc.expect(')');
    for (let k = 0; k < 4; k++) model.ball[4 * frame + k] = sc.number();
    sc.expect(')');
    while (sc.peek() === 40) {
      sc.i++;
      readPlayer(sc, model, frame);
    }
    sc.expect(')');
  } catch (error) {
    model.dropLastFrame(); // a half-read record is not shown
    throw error;
  }
}

// (server_param (name value)(name value)...) and the like, values kept as text.
export function readParams(line) {
  const params = {};
  const re = /\(([A-Za-z_0-9]+) ("[^"]*"|[^()\s]+)\)/g;
  let m;
  while ((m = re.exec(line)) !== null) params[m[1]] = m[2].startsWith('"') ? m[2].slice(1, -1) : m[2];
  return params;
}

function readLine(line, model) {
  let m;
  if ((m = /^\(playmode (\d+) ([A-Za-z_0-9]+)\)\s*$/.exec(line))) {
    model.setPlayMode(Number(m[1]), m[2]);
  } else if ((m = /^\(team (\d+) (\S+) (\S+) (\d+) (\d+)(?: \d+ \d+ \d+ \d+)?\)\s*$/.exec(line))) {
    model.setTeams(Number(m[1]), [m[2] === 'null' ? '' : m[2], m[3] === 'null' ? '' : m[3]], [Number(m[4]), Number(m[5])]);
  } else if ((m = /^\(msg (\d+) (\d+) "(.*)"\)\s*$/.exec(line))) {
    model.addMessage(Number(m[1]), Number(m[2]), m[3]);
  } else if (line.startsWith('(server_param ')) {
    model.serverParam = readParams(line);
  } else if (line.startsWith('(player_param ')) {
    model.playerParam = readParams(line);
  } else if (line.startsWith('(player_type ')) {
    const t = readParams(line);
    model.playerTypes[Number(t.id)] = t;
  } else if (line.startsWith('(')) {
    // a record of a kind we do not show (e.g. draw commands): skipped on purpose
  } else if (line.trim() !== '') {
    throw new RcgFormatError('not an .rcg record');
  }
  return undefined;
}

// About 2.5 kB of text per show record (ours and rcssserver's write 2.3-3.3 kB), plus a margin.
export function estimateFrames(textBytes) {
  return Math.ceil(textBytes / 2300) + 64;
}

const NEWLINE = 10;
const SHOW = [40, 115, 104, 111, 119, 32]; // "(show "
const latin1 = (bytes) => String.fromCharCode.apply(null, bytes);
const utf8 = new TextDecoder('utf-8');

function startsWithShow(bytes, start, end) {
  if (end - start < SHOW.length) return false;
  for (let k = 0; k < SHOW.length; k++) if (bytes[start + k] !== SHOW[k]) return false;
  return true;
}

function concatBytes(a, b) {
  const out = new Uint8Array(a.length + b.length);
  out.set(a, 0);
  out.set(b, a.length);
  return out;
}

export class RcgReader {
  // expectedFrames: a guess of the record count, so the arrays are allocated once.
  constructor({ expectedFrames = 1024 } = {}) {
    this.model = new GameModel(Math.max(16, expectedFrames));
    this.lineNumber = 0;
    this.pending = new Uint8Array(0); // the start of a line that goes on in the next chunk
    this.stopped = null; // {line, time, reason} once a bad line stopped the reading
    this.headerError = null;
  }

  get failed() {
    return this.headerError !== null;
  }

  // A chunk of the log's bytes (Uint8Array).
  push(chunk) {
    if (this.stopped || this.headerError) return;
    let from = 0;
    if (this.pending.length > 0) {
      const newline = chunk.indexOf(NEWLINE);
      if (newline < 0) {
        this.pending = concatBytes(this.pending, chunk);
        this.checkEarlyHeader();
        return;
      }
      const line = concatBytes(this.pending, chunk.subarray(0, newline));
      this.pending = new Uint8Array(0);
      this.handle(line, 0, line.length);
      from = newline + 1;
    }
    while (!this.stopped && !this.headerError) {
      const newline = chunk.indexOf(NEWLINE, from);
      if (newline < 0) break;
      this.handle(chunk, from, newline);
      from = newline + 1;
    }
    if (this.stopped || this.headerError) return;
    this.pending = chunk.slice(from);
    this.checkEarlyHeader();
  }

  // The header comes first: a file that is no game log is refused after its first bytes.
  checkEarlyHeader() {
    if (this.lineNumber === 0 && this.pending.length >= 64) {
      const header = checkHeader(latin1(this.pending.subarray(0, 64)));
      if (header instanceof RcgFormatError) this.headerError = header;
    }
  }

  handle(bytes, start, rawEnd) {
    const end = rawEnd > start && bytes[rawEnd - 1] === 13 ? rawEnd - 1 : rawEnd;
    this.lineNumber++;
    if (this.lineNumber === 1) {
      const header = checkHeader(latin1(bytes.subarray(start, Math.min(end, start + 200))));
      if (header instanceof RcgFormatError) this.headerError = header;
      else this.model.version = header.version;
      return;
    }
    try {
      if (startsWithShow(bytes, start, end)) readShow(bytes, start, end, this.model);
      else readLine(utf8.decode(bytes.subarray(start, end)), this.model);
    } catch (error) {
      if (!(error instanceof RcgFormatError)) throw error;
      this.stop(`line ${this.lineNumber}: ${error.message}`);
    }
  }

  stop(reason) {
    const m = this.model;
    const time = m.frameCount > 0 ? m.time[m.frameCount - 1] : null;
    this.stopped = { line: this.lineNumber, time, reason };
  }

  // The end of the text: a last line without its newline is read too; `endedEarly` (e.g. the
  // decompressor found the data cut short) is reported when nothing else was wrong.
  finish(endedEarly = null) {
    if (!this.stopped && !this.headerError && this.pending.length > 0) {
      const last = this.pending;
      this.pending = new Uint8Array(0);
      this.handle(last, 0, last.length);
    }
    if (!this.headerError && this.lineNumber === 0) this.headerError = new RcgFormatError('the file is empty');
    if (!this.stopped && !this.headerError && endedEarly) this.stop(endedEarly);
    if (!this.stopped && !this.headerError && this.model.frameCount === 0) this.stop('the log has no show record');
    return this.result();
  }

  result() {
    const m = this.model;
    let warning = null;
    if (this.stopped) {
      const at = this.stopped.time === null ? 'before the first show record' : `after cycle ${this.stopped.time}`;
      warning = `the log is damaged or cut short: reading stopped at ${this.stopped.reason}; showing ${m.frameCount} records, up to ${at}`;
    }
    return {
      model: this.headerError ? null : m,
      error: this.headerError ? this.headerError.message : null,
      warning,
      stopped: this.stopped,
    };
  }
}

// The whole log at once (tests, the page builder), cut into chunks like a stream would be.
export function readRcgBytes(bytes, endedEarly = null, chunkSize = 1 << 16) {
  const reader = new RcgReader({ expectedFrames: estimateFrames(bytes.length) });
  for (let i = 0; i < bytes.length && !reader.stopped && !reader.failed; i += chunkSize) {
    reader.push(bytes.subarray(i, i + chunkSize));
  }
  return reader.finish(endedEarly);
}

export function readRcgText(text, endedEarly = null, chunkSize = 1 << 16) {
  return readRcgBytes(new TextEncoder().encode(text), endedEarly, chunkSize);
}
