// Browser benchmark of the page (not a test): time from "file chosen" to "plots drawn" for
// synthetic 3-axis 100 Hz logs of 1M and 7.2M rows (and the real ADIS16405 log when it is
// there), in headless Chromium on www/dist/ served over 127.0.0.1.
//
//   node benches/browser-bench.mjs [ROWS ...]      (default: 1000000 7200000)
//   node benches/browser-bench.mjs --load-only [ROWS ...]
//                                                  only file chosen → log read and parsed
//                                                  (2780000 rows ≈ 100 MB), with MB/s
//   GYROWAVE_REAL_LOG=path/to/log.csv              also time this file (default: the ADIS log
//                                                  in ../shared/data when it exists)
//   GYROWAVE_DIST=dir                              time another build of the page (default
//                                                  www/dist)
//
// The synthetic logs are written once to $TMPDIR/gyrowave-bench/ with the package's Node
// build (pkg/). Reported per log: reading + parsing in the worker, the run (denoise, noise fit
// and two Allan deviations per axis), drawing the three plots, their total (the click on Run
// is made at once and its latency is not counted), and the longest main-thread frame gap
// seen from file chosen to plots drawn (a frozen page would show a long gap).
import { existsSync, mkdirSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { serve, launch, nodeApi, root } from '../tests/e2e/helpers.mjs';
import { writeSyntheticLog } from './synthetic-log.mjs';

const loadOnly = process.argv.includes('--load-only');
const sizes = process.argv.slice(2).map(Number).filter((n) => n > 0);
if (!sizes.length) sizes.push(1_000_000, 7_200_000);
const dir = join(tmpdir(), 'gyrowave-bench');
mkdirSync(dir, { recursive: true });

async function synthLog(rows) {
  const path = join(dir, `synthetic-3axis-100hz-${rows}.csv`);
  if (existsSync(path)) return path;
  await writeSyntheticLog(await nodeApi(), path, rows);
  return path;
}

async function timeOne(browser, url, path) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.engine === 'ready');
  // Longest gap between animation frames: a frozen main thread shows up here.
  await page.evaluate(() => {
    window.__gap = 0;
    let last = performance.now();
    const tick = (t) => { window.__gap = Math.max(window.__gap, t - last); last = t; requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
  });
  await page.setInputFiles('[data-testid=file-input]', path);
  await page.waitForFunction(() => !document.querySelector('[data-testid=run]').disabled || document.querySelector('[data-testid=status]').textContent === 'error', null, { timeout: 600_000 });
  if ((await page.textContent('[data-testid=status]')) === 'error') throw new Error(await page.textContent('[data-testid=error]'));
  if (loadOnly) {
    const t = await page.evaluate(() => {
      const at = (n) => performance.getEntriesByName(n).at(-1).startTime;
      const g = window.gyrowave;
      return { load: at('gw:loaded') - at('gw:file-chosen'), timing: g.loaded.timing, rows: g.loaded.rows, gap: window.__gap, version: g.engine.version };
    });
    await context.close();
    return { ...t, errors };
  }
  await page.click('[data-testid=run]');
  await page.waitForFunction(() => ['done', 'error'].includes(document.querySelector('[data-testid=status]').textContent), null, { timeout: 900_000 });
  if ((await page.textContent('[data-testid=status]')) === 'error') throw new Error(await page.textContent('[data-testid=error]'));
  const t = await page.evaluate(() => {
    const at = (n) => performance.getEntriesByName(n).at(-1).startTime;
    const g = window.gyrowave;
    return {
      chosen: at('gw:file-chosen'), loaded: at('gw:loaded'), runStart: at('gw:run-start'), drawn: at('gw:plots-drawn'),
      gap: window.__gap, rows: g.result.rows, axes: g.result.axes.length, timing: g.result.timing, version: g.engine.version,
    };
  });
  await context.close();
  const load = t.loaded - t.chosen;
  const run = t.drawn - t.runStart;
  const compute = t.timing.denoiseMs + t.timing.allanMs;
  return { rows: t.rows, axes: t.axes, load, compute, draw: run - compute, total: load + run, gap: t.gap, version: t.version, errors };
}

const logs = [];
for (const n of sizes) logs.push({ name: `synthetic ${(n / 1e6).toFixed(1)}M rows × 3 axes`, path: await synthLog(n) });
const real = process.env.GYROWAVE_REAL_LOG || resolve(root, '../shared/data/adis16405-static-100hz.csv');
if (existsSync(real)) logs.push({ name: `real ADIS16405 log (${real.split('/').pop()})`, path: real });

// GYROWAVE_DIST=dir: time another build of the page (default www/dist).
const srv = await serve(process.env.GYROWAVE_DIST ? resolve(process.env.GYROWAVE_DIST) : undefined);
const browser = await launch();
const s = (ms) => `${(ms / 1000).toFixed(2)} s`;
if (loadOnly) {
  // Best of 3 page loads per file: the cores are shared, so single times vary.
  console.log('| log | file | rows | waiting for file data | LogReader (push + finish) | file chosen → parsed | MB/s (chosen → parsed) | longest frame gap |');
  console.log('| --- | --- | --- | --- | --- | --- | --- | --- |');
  let version = '';
  for (const l of logs) {
    let b = null;
    for (let k = 0; k < 3; k++) {
      const r = await timeOne(browser, srv.url, l.path);
      if (!b || r.load < b.load) b = r;
    }
    version = b.version;
    const bytes = statSync(l.path).size;
    console.log(`| ${l.name} | ${(bytes / 1e6).toFixed(0)} MB | ${b.rows.toLocaleString('en')} | ${s(b.timing.readMs)} | ${s(b.timing.parseMs)} | **${s(b.load)}** | ${(bytes / 1e6 / (b.load / 1000)).toFixed(0)} | ${Math.round(b.gap)} ms |`);
    if (b.errors.length) console.log(`  console errors: ${b.errors.join(' | ')}`);
    if (process.env.GYROWAVE_BENCH_PARTS) console.log(`  worker timing (ms): ${JSON.stringify(b.timing)}`);
  }
  console.log(`\ngyrowave ${version}; Chromium ${browser.version()}`);
  await browser.close();
  await srv.close();
  process.exit(0);
}
console.log(`| log | file | rows × axes | read + parse | run (denoise + Allan) | draw | file chosen → plots drawn | longest frame gap |`);
console.log('| --- | --- | --- | --- | --- | --- | --- | --- |');
let version = '';
for (const l of logs) {
  const r = await timeOne(browser, srv.url, l.path);
  version = r.version;
  const mb = (statSync(l.path).size / 1e6).toFixed(0);
  console.log(`| ${l.name} | ${mb} MB | ${r.rows.toLocaleString('en')} × ${r.axes} | ${s(r.load)} | ${s(r.compute)} | ${s(r.draw)} | **${s(r.total)}** | ${Math.round(r.gap)} ms |`);
  if (r.errors.length) console.log(`  console errors: ${r.errors.join(' | ')}`);
}
console.log(`\ngyrowave ${version}; Chromium ${browser.version()}`);
await browser.close();
await srv.close();
