// The README's screenshots of a replay page: kick-off, a pass decision with the overlay, a goal.
//   node bench/viewer/screenshots.mjs PAGE.html OUT_DIR
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const [pagePath, outDir] = process.argv.slice(2);
if (!pagePath || !outDir) {
  console.error('usage: node bench/viewer/screenshots.mjs PAGE.html OUT_DIR');
  process.exit(2);
}
const browser = await puppeteer.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--force-device-scale-factor=1'] });
const page = await browser.newPage();
await page.setViewport({ width: 1400, height: 860 });
await page.goto(`file://${path.resolve(pagePath)}`);
await page.waitForFunction(() => document.body.dataset.state !== 'loading', { timeout: 60000 });
const settle = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
const shoot = async (name) => {
  await settle();
  await page.screenshot({ path: path.join(outDir, name) });
  console.log(path.join(outDir, name));
};
await page.evaluate(() => window.viewer.app.seek(0));
await shoot('viewer-kickoff.png');
// the pass whose options' pi differ most (at least 5 options), so the colours say something
const cycle = await page.evaluate(() => {
  const spread = (d) => Math.max(...d.options.map((o) => o.probability)) - Math.min(...d.options.map((o) => o.probability));
  const all = window.viewer.app.decisions.decisions.filter((d) => d.action === 'pass' && d.options.length >= 5);
  all.sort((a, b) => spread(b) - spread(a) || a.cycle - b.cycle);
  return all[0].cycle;
});
await page.evaluate((c) => window.viewer.app.seekCycle(c), cycle);
await shoot('viewer-decision.png');
await page.evaluate(() => {
  const app = window.viewer.app;
  const goal = app.model.goalFrames()[0];
  app.seek(goal.frame);
});
await shoot('viewer-goal.png');
await browser.close();
