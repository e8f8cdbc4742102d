// Opens a papilio report in headless Chromium (Debian's /usr/bin/chromium via playwright-core) and
// checks: no console errors and no network request, both 3D canvases draw non-blank pixels, the
// animation advances when played, every plot has data. Saves screenshots as test artefacts.
// Usage: node check_report.mjs REPORT.html OUT_DIR [MIN_PLOTS]
import { mkdtempSync, rmSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { createRequire } from 'node:module';

const require = createRequire(new URL('../../web/package.json', import.meta.url));
const { chromium } = require('playwright-core');

const [htmlPath, outDir, minPlotsArg] = process.argv.slice(2);
const minPlots = Number(minPlotsArg || 1);
const failures = [];
const check = (ok, what) => { console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); if (!ok) failures.push(what); };

// Share of pixels that differ from the corner (background) colour, for a canvas in the page.
const inkFraction = (selector) => (sel) => {
  const c = document.querySelector(sel);
  if (!c || !c.width) return 0;
  const probe = document.createElement('canvas');
  probe.width = c.width; probe.height = c.height;
  const g = probe.getContext('2d');
  g.drawImage(c, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  let ink = 0;
  for (let i = 0; i < d.length; i += 4)
    if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 30) ++ink;
  return ink / (d.length / 4);
};

const userData = mkdtempSync(join(tmpdir(), 'papilio-chromium-'));
mkdirSync(outDir, { recursive: true });
const context = await chromium.launchPersistentContext(userData, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1100, height: 900 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
});
try {
  const page = context.pages()[0] || (await context.newPage());
  const errors = [], requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const url = pathToFileURL(resolve(htmlPath)).href;
  page.on('request', (r) => { if (r.url() !== url) requests.push(r.url()); });
  await page.goto(url);
  await page.waitForFunction(() => window.papilio && window.papilio.ready, null, { timeout: 20000 });
  await page.waitForTimeout(800);
  for (const id of ['trajectories', 'butterfly']) {
    const ink = await page.evaluate(inkFraction(), `#${id} canvas`);
    check(ink > 0.005, `${id} canvas draws non-blank pixels (${(100 * ink).toFixed(2)} % ink)`);
  }
  const before = await page.evaluate(() => window.papilio.frame());
  await page.click('#play');
  await page.waitForTimeout(1000);
  const after = await page.evaluate(() => window.papilio.frame());
  check(after > before + 5, `animation advances when played (frame ${before} -> ${after.toFixed(1)})`);
  const plots = await page.evaluate(() => window.papilio.plots);
  check(plots.length >= minPlots, `${plots.length} plots (at least ${minPlots})`);
  for (const p of plots) check(p.points > 0, `plot "${p.figure}: ${p.title}" has ${p.points} finite values`);
  const confidence = await page.evaluate(() => [...document.querySelectorAll('td.confidence')].map((td) => td.textContent));
  check(confidence.some((t) => /^\d+\.\d\d \/ \d+\.\d\d \/ \d+\.\d\d$/.test(t)),
    `fill summary shows the estimated error of filled samples (${confidence.join(', ')})`);
  const plotCanvases = await page.evaluate(() => document.querySelectorAll('.plot canvas').length);
  check(plotCanvases === plots.length, `${plotCanvases} plot canvases drawn`);
  await page.click('#play');
  await page.screenshot({ path: join(outDir, 'report.png'), fullPage: true });
  await page.locator('#butterfly').screenshot({ path: join(outDir, 'butterfly.png') });
  await page.locator('#trajectories').screenshot({ path: join(outDir, 'trajectories.png') });
  check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
  check(requests.length === 0, `nothing fetched at view time${requests.length ? ': ' + requests.join(' ') : ''}`);
} finally {
  await context.close();
  rmSync(userData, { recursive: true, force: true });
}
console.log(failures.length ? `${failures.length} check(s) failed` : 'all checks passed');
process.exit(failures.length ? 1 : 0);
