// The page builder behind scripts/view.sh: one self-contained file, exit status 2 for bad input.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { wrapModule, bundleScript, buildPage } from '../../src/viewer/build_page.mjs';
import { decodeBase64 } from '../../src/viewer/loader.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const view = path.join(root, 'scripts', 'view.sh');
const realLog = path.join(root, 'tests', 'data', 'rcssserver-19', 'agent2d-600-cycles.rcg');
const ourGame = path.join(root, 'tests', 'data', 'viewer', 'pg-eval-right');

function tempDir() {
  return fs.mkdtempSync(path.join(os.tmpdir(), 'viewer-page-'));
}

test('modules become functions of the modules before them', () => {
  const out = wrapModule('b', "import { x, y as z } from './a.js';\nexport function f() { return x + z; }\nexport const K = 1;\n");
  assert.match(out, /const \{ x, y: z \} = modules\['a'\];/);
  assert.match(out, /return \{ f, K \};/);
  assert.throws(() => wrapModule('c', "import x from './a.js';\n"), /does not know/);
  new Function(bundleScript()); // the joined script parses
});

test('base64 as the page decodes it where the browser has no Uint8Array.fromBase64', () => {
  for (const length of [0, 1, 2, 3, 4, 5, 1000, 4099]) {
    const bytes = Buffer.from(Array.from({ length }, (_, i) => (i * 37 + 11) & 255));
    const text = bytes.toString('base64').replace(/.{1,120}/g, '$&\n');
    assert.deepEqual(Buffer.from(decodeBase64(text)), bytes, `${length} bytes`);
  }
});

test('the page holds the gzipped log, the script and no reference to anything outside it', () => {
  const raw = fs.readFileSync(realLog);
  const html = buildPage({ rcgBytes: raw, title: 'agent2d' });
  const pieces = [...html.matchAll(/<script type="application\/octet-stream" class="rcg-data">([^<]*)<\/script>/g)].map((m) => m[1]);
  assert.ok(pieces.length > 1 && pieces.every((p) => p.length <= 65536));
  assert.deepEqual(zlib.gunzipSync(Buffer.from(pieces.join(''), 'base64')), raw);
  assert.doesNotMatch(html, /<script[^>]+src=|<link[^>]+href=|https?:\/\//);
  assert.equal((html.match(/<\/script>/g) || []).length, pieces.length + 2);
});

test('view.sh writes the page beside the log and prints its path; the decisions go in with --decisions', () => {
  const dir = tempDir();
  const game = path.join(dir, 'game.rcg.gz');
  fs.copyFileSync(path.join(ourGame, 'game.rcg.gz'), game);
  const run = spawnSync(view, [game, '--decisions', path.join(ourGame, 'decisions')], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  assert.equal(run.stdout.trim(), path.join(dir, 'game.html'));
  const html = fs.readFileSync(path.join(dir, 'game.html'), 'utf8');
  const decisions = JSON.parse(/<script type="application\/json" id="decisions-data">([^<]*)<\/script>/.exec(html)[1]);
  assert.deepEqual(Object.keys(decisions.decisions), fs.readdirSync(path.join(ourGame, 'decisions')).filter((n) => n.endsWith('.csv')).sort());
  assert.ok(Object.keys(decisions.options).length > 0 && Object.keys(decisions.episodes).length > 0);
});

test('bad input: exit status 2 and a message; a cut log still gets its page', () => {
  const dir = tempDir();
  const notLog = path.join(dir, 'notes.rcg');
  fs.writeFileSync(notLog, 'these are not the records you are looking for\n');
  let run = spawnSync(view, [notLog, '--out', path.join(dir, 'a.html')], { encoding: 'utf8' });
  assert.equal(run.status, 2);
  assert.match(run.stderr, /not an rcssserver game log.*no page written/);
  assert.ok(!fs.existsSync(path.join(dir, 'a.html')));

  const cut = path.join(dir, 'cut.rcg.gz');
  const gz = fs.readFileSync(path.join(ourGame, 'game.rcg.gz'));
  fs.writeFileSync(cut, gz.subarray(0, Math.floor(gz.length / 2)));
  run = spawnSync(view, [cut], { encoding: 'utf8' });
  assert.equal(run.status, 2);
  assert.match(run.stderr, /damaged or cut short: reading stopped at/);
  assert.ok(fs.existsSync(path.join(dir, 'cut.html')));

  run = spawnSync(view, [path.join(dir, 'missing.rcg')], { encoding: 'utf8' });
  assert.equal(run.status, 2);
  assert.match(run.stderr, /no such file/);
  run = spawnSync(view, [realLog, '--bogus'], { encoding: 'utf8' });
  assert.equal(run.status, 2);
  assert.match(run.stderr, /unknown option/);
});
