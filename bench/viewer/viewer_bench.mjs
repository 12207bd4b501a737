// Load time and play rate of a replay page in headless Chromium (Debian's chromium, puppeteer-core).
//   node bench/viewer/viewer_bench.mjs GAME.rcg[.gz] [--decisions DIR] [--runs N] [--play-seconds S]
// Prints, per run: the time from navigation to the first drawn record, the page's own reading time
// (base64, gunzip, parse), and at x16 the records advanced and pictures drawn per second.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';
import { buildPage, readDecisionDir } from '../../src/viewer/build_page.mjs';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args.splice(i, 2)[1] : fallback;
};
const runs = Number(option('--runs', 3));
const playSeconds = Number(option('--play-seconds', 10));
const decisionsDir = option('--decisions', null);
const game = args[0];
if (!game) {
  console.error('usage: node bench/viewer/viewer_bench.mjs GAME.rcg[.gz] [--decisions DIR] [--runs N] [--play-seconds S]');
  process.exit(2);
}
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'viewer-bench-'));
const file = path.join(dir, 'game.html');
fs.writeFileSync(file, buildPage({ rcgBytes: fs.readFileSync(game), title: path.basename(game),
  decisionFiles: decisionsDir ? readDecisionDir(decisionsDir) : null }));
console.log(`page: ${(fs.statSync(file).size / 1e6).toFixed(1)} MB`);
const browser = await puppeteer.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
// CPU seconds (user + system) of the browser and all its child processes: on a loaded machine the
// wall-clock figures grow with the load, this much less.
function cpuSeconds(rootPid) {
  const children = new Map();
  const times = new Map();
  for (const entry of fs.readdirSync('/proc')) {
    if (!/^\d+$/.test(entry)) continue;
    try {
      const stat = fs.readFileSync(`/proc/${entry}/stat`, 'utf8');
      const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      const ppid = Number(fields[1]);
      times.set(Number(entry), (Number(fields[11]) + Number(fields[12])) / 100);
      if (!children.has(ppid)) children.set(ppid, []);
      children.get(ppid).push(Number(entry));
    } catch {
      // the process ended meanwhile
    }
  }
  let total = 0;
  const stack = [rootPid];
  while (stack.length > 0) {
    const pid = stack.pop();
    total += times.get(pid) ?? 0;
    stack.push(...(children.get(pid) ?? []));
  }
  return total;
}
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const loads = [];
const reads = [];
const rates = [];
const fps = [];
const busyTimes = [];
const cpuTimes = [];
for (let r = 0; r < runs; r++) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800 });
  const client = await page.createCDPSession();
  await client.send('Performance.enable');
  const busy = async () => {
    const { metrics } = await client.send('Performance.getMetrics');
    const get = (name) => metrics.find((m) => m.name === name)?.value ?? 0;
    return { task: get('TaskDuration'), script: get('ScriptDuration') };
  };
  const busy0 = await busy();
  const cpu0 = cpuSeconds(browser.process().pid);
  const started = Date.now();
  await page.goto(`file://${file}`);
  await page.waitForFunction(() => window.viewer?.app?.stats.rendered > 0 || window.viewer?.result.error, { timeout: 60000, polling: 10 });
  const loadMs = Date.now() - started;
  const busy1 = await busy();
  const cpuMs = Math.round((cpuSeconds(browser.process().pid) - cpu0) * 1000);
  const mainThreadMs = Math.round((busy1.task - busy0.task) * 1000);
  const scriptMs = Math.round((busy1.script - busy0.script) * 1000);
  const info = await page.evaluate(() => ({ read: window.viewer.result.loadMs, start: window.viewer.result.scriptStartMs,
    decode: window.viewer.result.decodeMs, parse: window.viewer.result.readMs, frames: window.viewer.app.model.frameCount,
    last: window.viewer.app.model.time[window.viewer.app.model.frameCount - 1] }));
  const play = await page.evaluate((seconds) => new Promise((resolve) => {
    const app = window.viewer.app;
    app.playback.setSpeed(16);
    app.playback.play();
    const frame0 = app.frame;
    const drawn0 = app.stats.rendered;
    const t0 = performance.now();
    setTimeout(() => {
      const t = (performance.now() - t0) / 1000;
      app.playback.pause();
      resolve({ recordsPerSecond: (app.frame - frame0) / t, drawsPerSecond: (app.stats.rendered - drawn0) / t });
    }, seconds * 1000);
  }), playSeconds);
  console.log(`run ${r + 1}: ${info.frames} records (to cycle ${info.last}); first picture after ${loadMs} ms, ` +
    `the page's main thread busy ${mainThreadMs} ms of it (script ${scriptMs} ms), CPU time of chromium ${cpuMs} ms ` +
    `(script starts at ${Math.round(info.start)} ms, base64 ${Math.round(info.decode)} ms, gunzip + read ${Math.round(info.parse)} ms); x16: ${play.recordsPerSecond.toFixed(0)} records/s, ${play.drawsPerSecond.toFixed(0)} pictures/s`);
  loads.push(loadMs);
  busyTimes.push(mainThreadMs);
  cpuTimes.push(cpuMs);
  reads.push(info.read);
  rates.push(play.recordsPerSecond);
  fps.push(play.drawsPerSecond);
  await page.close();
}
console.log(`median of ${runs}: first picture ${median(loads)} ms, main thread busy ${median(busyTimes)} ms, CPU ${median(cpuTimes)} ms, reading ${Math.round(median(reads))} ms, ` +
  `x16 ${median(rates).toFixed(0)} records/s (160 wanted), ${median(fps).toFixed(0)} pictures/s`);
await browser.close();
fs.rmSync(dir, { recursive: true, force: true });
