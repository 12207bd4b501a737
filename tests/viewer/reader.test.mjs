// The .rcg reader against real logs: rcssserver 19's (agent2d, 600 cycles) and our server's. Every
// player position of every record is checked against a second, deliberately simple reading of the
// same text (a regular expression per player), so the fast scanner cannot drift.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import zlib from 'node:zlib';
import { readRcgText, checkHeader, RcgFormatError } from '../../src/viewer/reader.js';
import { P, STATE, slotOf } from '../../src/viewer/model.js';

const data = new URL('../data/', import.meta.url);
const realLog = fs.readFileSync(new URL('rcssserver-19/agent2d-600-cycles.rcg', data), 'utf8');
const ourLog = zlib.gunzipSync(fs.readFileSync(new URL('viewer/pg-eval-right/game.rcg.gz', data))).toString('utf8');

// The simple reading: time, ball and (side, unum, state, x, y) of each player of each show line.
function simpleShows(text) {
  return text.split('\n').filter((l) => l.startsWith('(show ')).map((line) => {
    const time = Number(/^\(show (\d+)/.exec(line)[1]);
    const ball = /\(\(b\) (\S+) (\S+) (\S+) (\S+)\)/.exec(line).slice(1, 5).map(Number);
    const players = [...line.matchAll(/\(\(([lr]) (\d+)\) (\d+) (\S+) (\S+) (\S+)/g)]
      .map((m) => ({ side: m[1], unum: Number(m[2]), type: Number(m[3]), state: Number(m[4]), x: Number(m[5]), y: Number(m[6]) }));
    return { time, ball, players };
  });
}

// every `step`-th record (all by default)
function assertSameAsSimple(model, text, step = 1) {
  const shows = simpleShows(text);
  assert.equal(model.frameCount, shows.length);
  shows.forEach((s, f) => {
    if (f % step !== 0) return;
    assert.equal(model.time[f], s.time);
    for (let k = 0; k < 4; k++) assert.ok(Math.abs(model.ball[4 * f + k] - s.ball[k]) < 1e-4, `ball of record ${f}`);
    for (const p of s.players) {
      const slot = slotOf(p.side, p.unum);
      const o = model.playerOffset(f, slot);
      assert.equal(model.playerState(f, slot), p.state, `state of ${p.side}${p.unum} in record ${f}`);
      assert.equal(model.players[o + P.type], p.type);
      assert.ok(Math.abs(model.players[o + P.x] - p.x) < 1e-3, `x of ${p.side}${p.unum} in record ${f}`);
      assert.ok(Math.abs(model.players[o + P.y] - p.y) < 1e-3, `y of ${p.side}${p.unum} in record ${f}`);
    }
  });
}

test('the real rcssserver 19 log: every record, the teams, the score, the goal and half time', () => {
  const { model, error, warning } = readRcgText(realLog);
  assert.equal(error, null);
  assert.equal(warning, null);
  assert.equal(model.version, 6);
  assert.equal(model.frameCount, 649);
  assert.deepEqual(model.teamNames, ['HB_left', 'HB_right']);
  assert.deepEqual(model.currentScore, [0, 1]);
  assert.deepEqual(model.goalFrames().map((g) => [g.time, g.side]), [[206, 'r']]);
  assert.equal(model.halfTimeCycle(), 300); // half_time 30 s of 100 ms steps
  assert.equal(model.serverParam.goal_width, '14.02');
  assert.equal(model.playerTypes.length, 18);
  assertSameAsSimple(model, realLog);
  // the first record as the log writes it: ((l 1) 0 0x9 -49 0 0 0 -163.938 -90 (v h 180) ... (s 8000 1 1 130600)
  const goalie = model.playerOffset(0, slotOf('l', 1));
  assert.ok(model.playerState(0, slotOf('l', 1)) & STATE.goalie);
  assert.ok(Math.abs(model.players[goalie + P.body] - -163.938) < 1e-3);
  assert.equal(model.players[goalie + P.neck], -90);
  assert.equal(model.players[goalie + P.viewAngle], 180);
  assert.equal(model.players[goalie + P.stamina], 8000);
  assert.equal(model.players[goalie + P.capacity], 130600);
  const r8 = model.playerOffset(0, slotOf('r', 8));
  assert.equal(model.players[r8 + P.viewAngle], 120);
  assert.ok(Math.abs(model.players[r8 + P.stamina] - 7978.51) < 1e-2);
  // the score is that of each record: 0-0 before the goal, 0-1 from it on
  const goal = model.goalFrames()[0].frame;
  assert.deepEqual([model.score[2 * (goal - 1)], model.score[2 * (goal - 1) + 1]], [0, 0]);
  assert.deepEqual([model.score[2 * goal], model.score[2 * goal + 1]], [0, 1]);
  assert.equal(model.playModeAt(goal), 'goal_r');
});

test('our server log: every record and the final result', () => {
  const { model, error, warning } = readRcgText(ourLog);
  assert.equal(error, null);
  assert.equal(warning, null);
  assert.equal(model.version, 6);
  assertSameAsSimple(model, ourLog);
  const last = /\(team \d+ (\S+) (\S+) (\d+) (\d+)\)\s*$/.exec(ourLog.trimEnd());
  assert.deepEqual(model.teamNames, [last[1], last[2]]);
  assert.deepEqual(model.currentScore, [Number(last[3]), Number(last[4])]);
  assert.equal(model.playModeAt(model.frameCount - 1), 'time_over');
  assert.ok(model.messages.some((m) => m.text.startsWith('(result ')));
});

test('the chunking of the text does not matter', () => {
  const whole = readRcgText(realLog, null, realLog.length).model;
  const small = readRcgText(realLog, null, 977).model;
  assert.equal(small.frameCount, whole.frameCount);
  assert.deepEqual(small.players.subarray(0, whole.frameCount * 22 * 16), whole.players.subarray(0, whole.frameCount * 22 * 16));
  assert.deepEqual(small.playModeChanges, whole.playModeChanges);
});

test('versions 5 and 4: no (fp), 11 counters, and in v4 no capacity', () => {
  const v5 = realLog.replace(/^ULG6/, 'ULG5').replace(/ \(fp [^)]*\)/g, '').replace(/\(c((?: \d+){11}) \d+\)/g, '(c$1)');
  const v4 = v5.replace(/^ULG5/, 'ULG4').replace(/\(s (\S+) (\S+) (\S+) \S+\)/g, '(s $1 $2 $3)');
  for (const [text, version] of [[v5, 5], [v4, 4]]) {
    const { model, error, warning } = readRcgText(text);
    assert.equal(error, null);
    assert.equal(warning, null);
    assert.equal(model.version, version);
    assertSameAsSimple(model, text, 7);
  }
  const { model } = readRcgText(v4);
  assert.ok(Number.isNaN(model.players[model.playerOffset(0, 0) + P.capacity]));
});

test('a log cut in the middle of a record keeps the records before it and says where it stopped', () => {
  const cut = realLog.slice(0, Math.floor(realLog.length * 0.6));
  const complete = simpleShows(cut.slice(0, cut.lastIndexOf('\n')));
  const { model, error, warning, stopped } = readRcgText(cut);
  assert.equal(error, null);
  assert.equal(model.frameCount, complete.length);
  assert.equal(stopped.time, complete[complete.length - 1].time);
  assert.equal(stopped.line, cut.split('\n').length);
  assert.match(warning, new RegExp(`stopped at line ${stopped.line}: .*up to after cycle ${stopped.time}`));
});

test('a damaged record in the middle stops the reading there', () => {
  const lines = realLog.split('\n');
  const bad = lines.findIndex((l, i) => i > 100 && l.startsWith('(show '));
  lines[bad] = lines[bad].replace(/\(\(l 5\) (\d+) (\S+) (\S+)/, '((l 5) $1 $2 x$3');
  const { model, warning, stopped } = readRcgText(lines.join('\n'));
  assert.equal(stopped.line, bad + 1);
  assert.equal(model.frameCount, simpleShows(lines.slice(0, bad).join('\n')).length);
  assert.match(warning, /expected a number/);
});

test('files that are no text .rcg v4-v6 are refused with a message saying why', () => {
  const cases = [
    ['hello world\n', /not an rcssserver game log.*"hello world"/],
    ['ULG\u0003\u0000\u0001binary', /binary \.rcg \(version 3\)/],
    ['ULG7\n(show 1 ((b) 0 0 0 0))\n', /version 7/],
    ['', /empty/],
    ['x'.repeat(200), /not an rcssserver game log/],
  ];
  for (const [text, message] of cases) {
    const { model, error } = readRcgText(text);
    assert.equal(model, null);
    assert.match(error, message);
  }
  assert.ok(checkHeader('ULG3') instanceof RcgFormatError);
  assert.deepEqual(checkHeader('ULG6'), { version: 6 });
});

test('a log with a header and no show record is reported, not shown blank', () => {
  const header = realLog.split('\n').slice(0, 21).join('\n') + '\n';
  const { model, warning } = readRcgText(header);
  assert.equal(model.frameCount, 0);
  assert.match(warning, /no show record/);
});
