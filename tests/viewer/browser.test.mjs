// End-to-end: generated pages in a real headless Chromium (Debian's chromium, driven by
// puppeteer-core). Positions are checked by reading the canvas's pixels where the log, read here
// by the reader in node, puts each player and the ball.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';
import { buildPage, readDecisionDir } from '../../src/viewer/build_page.mjs';
import { readRcgText } from '../../src/viewer/reader.js';
import { buildDecisions, probabilityColour, rewardColour } from '../../src/viewer/decisions.js';
import { COLOURS, teamColour, offsideLines } from '../../src/viewer/renderer.js';
import { P, PLAYER_SLOTS } from '../../src/viewer/model.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const ourGame = path.join(root, 'tests', 'data', 'viewer', 'pg-eval-right');
const realLogPath = path.join(root, 'tests', 'data', 'rcssserver-19', 'agent2d-600-cycles.rcg');
const chromium = process.env.CHROMIUM ?? '/usr/bin/chromium';

const gameBytes = fs.readFileSync(path.join(ourGame, 'game.rcg.gz'));
const model = readRcgText(zlib.gunzipSync(gameBytes).toString('utf8')).model;
const decisionFiles = readDecisionDir(path.join(ourGame, 'decisions'));
const decisions = buildDecisions(model, decisionFiles);

let browser;
let dir;
const pages = {};

function writePage(name, options) {
  const file = path.join(dir, `${name}.html`);
  fs.writeFileSync(file, buildPage(options));
  return file;
}

before(async () => {
  assert.ok(fs.existsSync(chromium), `no browser at ${chromium} (scripts/setup.sh installs Debian's chromium)`);
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'viewer-e2e-'));
  pages.game = writePage('game', { rcgBytes: gameBytes, title: 'game.rcg.gz', decisionFiles });
  pages.real = writePage('real', { rcgBytes: fs.readFileSync(realLogPath), title: 'agent2d' });
  pages.cut = writePage('cut', { rcgBytes: gameBytes.subarray(0, Math.floor(gameBytes.length * 0.4)), title: 'cut.rcg.gz' });
  pages.notLog = writePage('not-log', { rcgBytes: Buffer.from('<html>this is a web page, not a game</html>\n'), title: 'page.rcg' });
  browser = await puppeteer.launch({
    executablePath: chromium, headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--force-device-scale-factor=1'],
  });
});

after(async () => {
  await browser?.close();
  if (dir) fs.rmSync(dir, { recursive: true, force: true });
});

async function open(file, hash = '') {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('request', (r) => {
    if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push(`network request ${r.url()}`);
  });
  await page.setViewport({ width: 1280, height: 800 });
  await page.goto(`file://${file}${hash}`);
  await page.waitForFunction(() => document.body.dataset.state !== 'loading', { timeout: 20000 });
  await settle(page);
  page.errors = errors;
  return page;
}

// Two animation frames: whatever was asked is drawn.
const settle = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

const text = (page, id) => page.$eval(`#${id}`, (e) => e.textContent);

async function key(page, k, modifier = null) {
  if (modifier) await page.keyboard.down(modifier);
  await page.keyboard.press(k);
  if (modifier) await page.keyboard.up(modifier);
  await settle(page);
}

// RGB of the field canvas at (x, y), field metres, plus the pixels at the given offsets.
function pixelsAt(page, points) {
  return page.evaluate((pts) => {
    const app = window.viewer.app;
    const ctx = app.canvas.getContext('2d');
    return pts.map(([x, y, dx, dy]) => {
      const s = app.fieldToScreen(x, y);
      const d = ctx.getImageData(Math.round(s.x + dx), Math.round(s.y + dy), 1, 1).data;
      return [d[0], d[1], d[2]];
    });
  }, points);
}

const rgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
const near = (a, b, tolerance = 40) => a.every((v, i) => Math.abs(v - b[i]) <= tolerance);

// Is each player's disc in its colour at its log position, and the ball white at its own? (With
// the decisions hidden: their lines are drawn over the players.)
async function assertDrawnAsLogged(page, frame) {
  await page.evaluate(() => {
    window.viewer.app.showDecisions = false;
    window.viewer.app.dirty = true;
  });
  await settle(page);
  const ring = [[3, 0], [-3, 0], [0, 3], [0, -3], [2, 2], [-2, -2], [2, -2], [-2, 2]];
  const points = [];
  const expected = [];
  for (let s = 0; s < PLAYER_SLOTS; s++) {
    const state = model.playerState(frame, s);
    if (state === 0) continue;
    const o = model.playerOffset(frame, s);
    for (const [dx, dy] of ring) points.push([model.players[o + P.x], model.players[o + P.y], dx, dy]);
    expected.push({ slot: s, colour: rgb(teamColour(s, state)) });
  }
  const colours = await pixelsAt(page, points);
  expected.forEach((e, k) => {
    const mine = colours.slice(k * ring.length, (k + 1) * ring.length);
    const hits = mine.filter((c) => near(c, e.colour)).length;
    assert.ok(hits >= 3, `slot ${e.slot} in record ${frame}: ${hits} of 8 pixels in its colour ${e.colour}: ${JSON.stringify(mine)}`);
  });
  const [ball] = await pixelsAt(page, [[model.ball[4 * frame], model.ball[4 * frame + 1], 0, 0]]);
  assert.ok(near(ball, rgb(COLOURS.ball), 30), `ball pixel ${ball}`);
}

test('a generated page loads from file:// with no network and draws every player and the ball where the log has them', async () => {
  const page = await open(pages.game);
  const result = await page.evaluate(() => window.viewer.result);
  assert.equal(result.error, null);
  assert.equal(result.warning, null);
  assert.equal(await page.evaluate(() => window.viewer.app.model.frameCount), model.frameCount);
  assert.equal(await text(page, 'cycle'), String(model.time[0]));
  await assertDrawnAsLogged(page, 0);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('#t= opens that moment, and changing it seeks; arrows step one record', async () => {
  const page = await open(pages.game, '#t=250');
  const frame = model.frameOfCycle(250);
  assert.equal(await text(page, 'cycle'), String(model.time[frame]));
  await assertDrawnAsLogged(page, frame);
  await key(page, 'ArrowRight');
  assert.equal(await text(page, 'cycle'), String(model.time[frame + 1]));
  await assertDrawnAsLogged(page, frame + 1);
  await key(page, 'ArrowLeft');
  await key(page, 'ArrowLeft');
  assert.equal(await text(page, 'cycle'), String(model.time[frame - 1]));
  await page.evaluate(() => { location.hash = '#t=480'; });
  await page.waitForFunction(() => document.getElementById('cycle').textContent === '480', { timeout: 5000 });
  await settle(page);
  await assertDrawnAsLogged(page, model.frameOfCycle(480));
  await page.close();
});

test('play, speed and goals: space plays and stops, Ctrl+arrows change speed, G jumps to the goal', async () => {
  const page = await open(pages.real);
  await key(page, 'ArrowRight', 'Control');
  assert.equal(await page.$eval('#speed', (e) => e.value), '2');
  await key(page, ' ');
  await new Promise((r) => setTimeout(r, 600));
  await key(page, ' ');
  const cycle = Number(await text(page, 'cycle'));
  assert.ok(cycle > 3, `after 0.6 s at x2 the game is at cycle ${cycle}`);
  await new Promise((r) => setTimeout(r, 300));
  assert.equal(Number(await text(page, 'cycle')), cycle, 'stopped');
  await key(page, 'g');
  assert.equal(await text(page, 'cycle'), '206');
  assert.equal(await text(page, 'playmode'), 'goal_r');
  assert.equal(await text(page, 'score'), '0 - 1');
  await key(page, 'End');
  await key(page, 'g', 'Control');
  assert.equal(await text(page, 'cycle'), '206');
  await page.close();
});

test('overlays toggle: offside lines, stamina bars, view cones', async () => {
  const page = await open(pages.game, '#t=300');
  const frame = model.frameOfCycle(300);
  const lines = offsideLines(model, frame);
  const alongLine = Array.from({ length: 60 }, (_, k) => [lines.againstRight, -30 + k, 0, 0]);
  const countLeft = async () => (await pixelsAt(page, alongLine)).filter((c) => near(c, rgb(COLOURS.left), 30)).length;
  const canvasHash = () => page.evaluate(() => {
    const c = window.viewer.app.canvas;
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let h = 0;
    for (let i = 0; i < d.length; i += 7) h = (h * 31 + d[i]) >>> 0;
    return h;
  });
  const plain = await canvasHash();
  const before = await countLeft();
  await key(page, 'o');
  const withLines = await countLeft();
  assert.ok(withLines > before + 10, `offside line pixels: ${before} without, ${withLines} with`);
  const o = model.playerOffset(frame, 5);
  const below = [[model.players[o + P.x], model.players[o + P.y], 0, 0]];
  await key(page, 's');
  const radius = await page.evaluate((k) => window.viewer.app.renderer.bodyRadius(k), model.kickableDistance(model.players[o + P.type]));
  const bar = await pixelsAt(page, [[below[0][0], below[0][1], 0, Math.round(radius + 5)]]);
  assert.ok(near(bar[0], [0x30, 0xd0, 0x30], 40) || near(bar[0], [0xf0, 0xc0, 0]) || near(bar[0], [0xff, 0x30, 0x30]), `stamina bar pixel ${bar[0]}`);
  await key(page, 's');
  await key(page, 'o');
  assert.equal(await canvasHash(), plain, 'toggled off again: the same picture');
  await key(page, 'v');
  assert.notEqual(await canvasHash(), plain, 'view cones change the picture');
  assert.equal(await page.$eval('#opt-cones', (e) => e.checked), true);
  await page.close();
});

test('decisions: n jumps to the next one, its options are drawn in the colour of pi and listed in the panel', async () => {
  const page = await open(pages.game);
  await key(page, 'n');
  const first = decisions.decisions[0];
  assert.equal(await text(page, 'cycle'), String(first.cycle));
  const rows = await page.$$eval('#decision-panel table.options tbody tr', (trs) => trs.length);
  const atCycle = decisions.decisions.filter((d) => d.cycle === first.cycle);
  assert.equal(rows, atCycle.reduce((n, d) => n + d.options.length, 0));
  const chosenText = await page.$eval('#decision-panel tr.chosen', (tr) => tr.textContent);
  const chosen = first.options.find((o) => o.chosen);
  assert.ok(chosenText.includes(chosen.probability.toFixed(3)), chosenText);
  if (!chosen.dribble) {
    // a point along the thick chosen line, away from both ends, is in the colour of its pi
    const along = [0.35, 0.45, 0.55, 0.65].map((t) => [first.passer.x + t * (chosen.target.x - first.passer.x),
      first.passer.y + t * (chosen.target.y - first.passer.y), 0, 0]);
    const colours = await pixelsAt(page, along);
    const want = probabilityColour(chosen.probability).match(/\d+/g).map(Number);
    assert.ok(colours.some((c) => near(c, want, 50)), `chosen line pixels ${JSON.stringify(colours)}, want ${want}`);
  }
  await key(page, 'n');
  assert.equal(await text(page, 'cycle'), String(decisions.next(first.cycle).cycle));
  await key(page, 'p');
  assert.equal(await text(page, 'cycle'), String(first.cycle));
  const listed = await page.$$eval('#decision-list li', (lis) => lis.length);
  assert.equal(listed, decisions.size);
  await page.click('#decision-list li:nth-child(3)');
  await settle(page);
  assert.equal(await text(page, 'cycle'), String(decisions.decisions[2].cycle), 'a click in the list jumps there');
  // the longest episode's band on the time line, in the colour of its r
  const episode = [...decisions.episodes].sort((a, b) => b.end - b.begin - (a.end - a.begin))[0];
  const band = await page.evaluate((begin, end, side) => {
    const app = window.viewer.app;
    const t = app.timeline;
    const x = Math.round((t.xOfFrame(app.model.frameOfCycle(begin)) + t.xOfFrame(app.model.frameOfCycle(end))) / 2);
    return [...t.canvas.getContext('2d').getImageData(x, side === 'l' ? 6 : 16, 1, 1).data].slice(0, 3);
  }, episode.begin, episode.end, episode.side);
  const want = rewardColour(episode.reward, decisions.rewardRange()).match(/\d+/g).map(Number);
  assert.ok(near(band, want, 12), `episode band ${band}, want ${want}`);
  await key(page, 'd');
  assert.equal(await page.$$eval('#decision-panel table', (t) => t.length), 0, 'the d key hides the decisions');
  await page.close();
});

test('click a player to follow it: the view stays centred on it', async () => {
  const page = await open(pages.game, '#t=100');
  const frame = model.frameOfCycle(100);
  const slot = 14; // right 4
  const o = model.playerOffset(frame, slot);
  const at = await page.evaluate((x, y) => window.viewer.app.fieldToScreen(x, y), model.players[o + P.x], model.players[o + P.y]);
  const box = await page.$eval('#field', (c) => { const r = c.getBoundingClientRect(); return { x: r.x, y: r.y, w: c.width, h: c.height }; });
  await page.mouse.click(box.x + at.x, box.y + at.y);
  await settle(page);
  assert.match(await text(page, 'following'), /#4$/);
  for (let k = 0; k < 20; k++) await page.keyboard.press('ArrowRight');
  await settle(page);
  const o2 = model.playerOffset(frame + 20, slot);
  const now = await page.evaluate((x, y) => window.viewer.app.fieldToScreen(x, y), model.players[o2 + P.x], model.players[o2 + P.y]);
  assert.ok(Math.abs(now.x - box.w / 2) < 1 && Math.abs(now.y - box.h / 2) < 1, `followed player at ${JSON.stringify(now)}`);
  await page.mouse.wheel({ deltaY: -300 });
  await settle(page);
  assert.ok(await page.evaluate(() => window.viewer.app.view.zoom) > 1);
  await key(page, 'f');
  assert.equal(await text(page, 'following'), '');
  await page.close();
});

test('a cut log shows what could be read and says where it stopped; a file that is no log says so', async () => {
  const page = await open(pages.cut);
  const result = await page.evaluate(() => window.viewer.result);
  assert.equal(result.error, null);
  assert.match(result.warning, /damaged or cut short: reading stopped at .*up to after cycle \d+/);
  const message = await page.$eval('#message', (e) => ({ text: e.textContent, hidden: e.hidden, kind: e.className }));
  assert.equal(message.hidden, false);
  assert.equal(message.kind, 'warning');
  const frames = await page.evaluate(() => window.viewer.app.model.frameCount);
  assert.ok(frames > 50 && frames < model.frameCount, `${frames} records of ${model.frameCount}`);
  await key(page, 'End');
  await assertDrawnAsLogged(page, frames - 1); // the records it kept are the log's
  await page.close();

  const bad = await open(pages.notLog);
  const state = await bad.evaluate(() => ({ state: document.body.dataset.state, error: window.viewer.result.error }));
  assert.equal(state.state, 'error');
  assert.match(state.error, /not an rcssserver game log/);
  const shown = await bad.$eval('#message', (e) => ({ text: e.textContent, hidden: e.hidden }));
  assert.equal(shown.hidden, false);
  assert.match(shown.text, /Cannot show page\.rcg: not an rcssserver game log/);
  await bad.close();
});
