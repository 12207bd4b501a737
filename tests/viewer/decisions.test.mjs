// The decision overlay's data: the midfielders' logs of a game of our team (a right-side subject,
// so the own-frame coordinates must be turned to the field's), matched to the game's records.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import zlib from 'node:zlib';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { readRcgText } from '../../src/viewer/reader.js';
import { buildDecisions, parseCsv, inferSide, toField, CsvError, probabilityColour } from '../../src/viewer/decisions.js';
import { decisionPanelHtml } from '../../src/viewer/overlay.js';
import { readDecisionDir } from '../../src/viewer/build_page.mjs';
import { P, slotOf } from '../../src/viewer/model.js';

const data = path.join(path.dirname(fileURLToPath(import.meta.url)), '..', 'data');
const gameDir = path.join(data, 'viewer', 'pg-eval-right');
const model = readRcgText(zlib.gunzipSync(fs.readFileSync(path.join(gameDir, 'game.rcg.gz'))).toString('utf8')).model;
const files = readDecisionDir(path.join(gameDir, 'decisions'));
const rowsOf = (name) => parseCsv(files.decisions[name], ['cycle'], name);

test('every decision of the logs, with all its options, one chosen, pi summing to 1', () => {
  const set = buildDecisions(model, files);
  const total = Object.keys(files.decisions).reduce((n, name) => n + rowsOf(name).length, 0);
  assert.ok(total > 10, `the fixture has decisions (${total})`);
  assert.equal(set.size, total);
  assert.deepEqual(set.notes, []);
  for (const name of Object.keys(files.decisions)) {
    const unum = Number(/\d+/.exec(name)[0]);
    const mine = set.decisions.filter((d) => d.unum === unum);
    const rows = rowsOf(name);
    assert.equal(mine.length, rows.length);
    rows.forEach((row, k) => {
      const d = mine[k];
      assert.equal(d.cycle, row.cycle);
      assert.equal(d.options.length, row.options);
      assert.ok(d.complete);
      const chosen = d.options.filter((o) => o.chosen);
      assert.equal(chosen.length, 1);
      assert.equal(chosen[0].probability, row.probability);
      assert.deepEqual(chosen[0].u, [row.u1, row.u2, row.u3, row.u4, row.u5]);
      assert.equal(chosen[0].dribble, row.action === 'dribble');
      const sum = d.options.reduce((s, o) => s + o.probability, 0);
      assert.ok(Math.abs(sum - 1) < 1e-3, `pi sums to ${sum} at cycle ${d.cycle}`);
    });
  }
});

test('the right-side midfielders are found on the right and drawn where they stood', () => {
  const set = buildDecisions(model, files);
  const distances = [];
  for (const d of set.decisions) {
    assert.equal(d.side, 'r');
    const f = model.frameOfCycle(d.cycle);
    if (model.time[f] !== d.cycle) continue;
    const o = model.playerOffset(f, slotOf('r', d.unum));
    distances.push(Math.hypot(model.players[o + P.x] - d.passer.x, model.players[o + P.y] - d.passer.y));
  }
  distances.sort((a, b) => a - b);
  const median = distances[Math.floor(distances.length / 2)];
  assert.ok(median < 1.5, `median distance between the logged passer and the record: ${median} m`);
  // unturned, the same points would be far off (the passer's own frame is the field turned by 180 degrees)
  assert.equal(inferSide(model, set.decisions[0].unum, rowsOf(`mf_${set.decisions[0].unum}.csv`)), 'r');
  assert.deepEqual(toField('r', 10, -3), { x: -10, y: 3 });
  assert.deepEqual(toField('l', 10, -3), { x: 10, y: -3 });
});

test('the episodes of the game, and lookups by cycle for the n / p keys', () => {
  const set = buildDecisions(model, files);
  const rows = Object.values(files.episodes).reduce((n, t) => n + t.trim().split('\n').length - 1, 0);
  assert.ok(rows > 0);
  assert.equal(set.episodes.length, rows);
  for (const e of set.episodes) assert.ok(e.begin <= e.end && Number.isFinite(e.reward));
  const range = set.rewardRange();
  assert.ok(range.lo <= range.hi);
  const first = set.decisions[0];
  assert.equal(set.next(first.cycle - 1), first);
  assert.equal(set.previous(first.cycle), null);
  assert.equal(set.previous(first.cycle + 1).cycle, first.cycle);
  assert.deepEqual(set.activeAt(first.cycle, 0).map((d) => d.cycle), set.decisions.filter((d) => d.cycle === first.cycle).map((d) => d.cycle));
  assert.ok(set.activeAt(first.cycle + 5, 8).includes(first));
  assert.ok(!set.activeAt(first.cycle + 9, 8).includes(first));
});

test('without the options logs only the chosen option is drawn, and the panel says so', () => {
  const set = buildDecisions(model, { decisions: files.decisions });
  assert.ok(set.notes.length > 0);
  for (const d of set.decisions) {
    assert.equal(d.options.length, 1);
    assert.ok(d.options[0].chosen && !d.complete);
  }
  assert.match(decisionPanelHtml([set.decisions[0]], model.teamNames), /chosen option only/);
  const full = buildDecisions(model, files);
  const html = decisionPanelHtml([full.decisions[0]], model.teamNames);
  assert.equal((html.match(/<tr class="/g) || []).length, full.decisions[0].options.length);
  assert.match(html, /class="chosen"/);
});

test('CSV: a torn last line is dropped; a missing column or a bad line elsewhere is an error', () => {
  assert.deepEqual(parseCsv('a,b\n1,2\n3', ['a'], 't'), [{ a: 1, b: 2 }]);
  assert.deepEqual(parseCsv('a,b\n1,2\n3,4', ['a'], 't'), [{ a: 1, b: 2 }, { a: 3, b: 4 }]);
  assert.throws(() => parseCsv('a,b\n1\n3,4\n', ['a'], 't'), CsvError);
  assert.throws(() => parseCsv('a,b\n1,2\n', ['c'], 't'), /no column 'c'/);
});

test('colours of pi go from blue (0) to red (1)', () => {
  assert.equal(probabilityColour(0), 'rgb(40,90,255)');
  assert.equal(probabilityColour(1), 'rgb(255,40,40)');
  assert.equal(probabilityColour(7), probabilityColour(1));
});
