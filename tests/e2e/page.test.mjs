// End-to-end tests of the page served over http://127.0.0.1 (www/dist/index.html), driven
// by playwright-core in Debian's Chromium. Screenshots go to tests/e2e/artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import {
  serve, launch, openPage, shot, waitStatus, waitLoaded, nodeApi, parseCsv, fixtures,
  foreignRequests, artifacts,
} from './helpers.mjs';

let srv;
let browser;
let gw;

/** The Allan plot is drawn when the package has allan(); otherwise it says so. */
async function checkAllanPlot(page) {
  if (typeof gw.allan === 'function') {
    assert.ok(await page.$('[data-testid=plot-allan] canvas'), 'plot-allan has a chart');
  } else {
    assert.match(await page.textContent('[data-testid=plot-allan]'), /not in this build/);
  }
}
const allRequests = [];
const DEFAULT_OPTS = { wavelet: 'db10', level: 5, threshold: 'soft', rule: 'fractal', detrend: 'none' };

before(async () => {
  srv = await serve();
  browser = await launch();
  gw = await nodeApi();
});

after(async () => {
  if (browser) await browser.close();
  if (srv) await srv.close();
});

async function newPage(query = '') {
  const p = await openPage(browser, srv.url + query);
  p.log.requests = allRequests; // every test adds to one list, checked at the end
  p.context.on('request', (r) => allRequests.push(r.url()));
  await p.page.waitForFunction(() => document.body.dataset.engine === 'ready');
  return p;
}

const value = (page, id) => page.getAttribute(`[data-testid=${id}]`, 'data-value');
const visible = (page, id) => page.isVisible(`[data-testid=${id}]`);

async function loadFixture(page, name) {
  await page.setInputFiles('[data-testid=file-input]', join(fixtures, name));
}

async function runAndWait(page) {
  await page.click('[data-testid=run]');
  return waitStatus(page);
}

test('the demo log: loading does not run; Run shows parameters, three plots and downloads', async () => {
  const { page, log, context } = await newPage();
  assert.equal(await page.textContent('[data-testid=status]'), 'idle');
  assert.equal(await page.isDisabled('[data-testid=run]'), true, 'Run is disabled before a log is open');
  await shot(page, '01-initial');
  await page.click('[data-testid=demo]');
  await waitLoaded(page);
  assert.equal(await page.textContent('[data-testid=status]'), 'idle', 'pressing demo does not start a run');
  assert.match(await page.textContent('#log-info'), /262,144 rows/);
  await shot(page, '02-demo-loaded');
  const status = await runAndWait(page);
  assert.equal(status, 'done');
  for (const id of ['result-beta', 'result-gamma', 'result-sigma2', 'result-sigmaw2']) {
    const v = Number(await value(page, id));
    assert.ok(Number.isFinite(v), `${id} has a numeric data-value`);
  }
  const beta = Number(await value(page, 'result-beta'));
  const gamma = Number(await value(page, 'result-gamma'));
  assert.ok(Math.abs(2 ** gamma - beta) < 1e-9 * beta, 'β = 2^γ');
  for (const id of ['plot-signal', 'plot-wvar']) {
    assert.ok(await page.$(`[data-testid=${id}] canvas`), `${id} has a chart`);
  }
  await checkAllanPlot(page);
  assert.equal(await page.getAttribute('[data-testid=progress]', 'value'), '1');
  assert.ok(await visible(page, 'download-csv'));
  assert.ok(await visible(page, 'download-json'));
  await shot(page, '03-demo-done');
  // The residual on demand, then a zoom by dragging over the signal plot.
  await page.check('#show-residual');
  await page.waitForTimeout(200);
  const box = await page.locator('[data-testid=plot-signal] .u-over').boundingBox();
  const before = await page.textContent('#signal-info');
  await page.mouse.move(box.x + box.width * 0.40, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.41, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  await page.waitForFunction((b) => document.getElementById('signal-info').textContent !== b, before);
  const zoomed = await page.textContent('#signal-info');
  const count = Number(zoomed.replace(/[^\d].*$/, '').replace(/,/g, '')) || Number(zoomed.split(' ')[0].replace(/,/g, ''));
  assert.ok(count < 10000, `zoomed view shows fewer samples (${zoomed})`);
  await page.locator('[data-testid=plot-signal]').screenshot({ path: join(artifacts, '04-signal-zoomed-residual.png') });
  await page.dblclick('[data-testid=plot-signal] .u-over');
  await page.waitForFunction(() => /262,144 samples/.test(document.getElementById('signal-info').textContent));
  // Another axis.
  await page.click('#axis-tabs button:nth-child(2)');
  await page.waitForFunction(() => /gyro_y_dps/.test(document.getElementById('terms-axis').textContent));
  await shot(page, '05-demo-axis-y-residual');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('a fixture CSV through file-input: the parameters shown equal the Node API', async () => {
  const { page, log, context } = await newPage();
  await loadFixture(page, 'static-3axis-100hz.csv');
  await waitLoaded(page);
  assert.match(await page.textContent('#sampling-info'), /100 Hz/);
  assert.equal(await runAndWait(page), 'done');
  const { columns } = parseCsv(readFileSync(join(fixtures, 'static-3axis-100hz.csv'), 'utf8'));
  const m = gw.denoise(columns[1], DEFAULT_OPTS).model;
  assert.equal(await value(page, 'result-beta'), String(m.beta));
  assert.equal(await value(page, 'result-gamma'), String(m.gamma));
  assert.equal(await value(page, 'result-sigma2'), String(m.sigma2));
  assert.equal(await value(page, 'result-sigmaw2'), String(m.sigmaW2));
  await shot(page, '06-fixture-done');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('the CSV download has the same header and time column and the Node API denoised values', async () => {
  const { page, log, context } = await newPage();
  await loadFixture(page, 'static-3axis-100hz.csv');
  await waitLoaded(page);
  assert.equal(await runAndWait(page), 'done');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid=download-csv]')]);
  assert.equal(download.suggestedFilename(), 'static-3axis-100hz-denoised.csv');
  const got = readFileSync(await download.path(), 'utf8');
  const orig = readFileSync(join(fixtures, 'static-3axis-100hz.csv'), 'utf8');
  const gl = got.split('\n');
  const ol = orig.split('\n');
  assert.equal(gl.length, ol.length, 'same number of lines');
  assert.equal(gl[0], ol[0], 'same header');
  const { columns } = parseCsv(orig);
  const den = [1, 2, 3].map((c) => gw.denoise(columns[c], DEFAULT_OPTS).signal);
  for (let i = 1; i < ol.length - 1; i++) {
    const g = gl[i].split(',');
    const o = ol[i].split(',');
    assert.equal(g[0], o[0], `time cell of line ${i + 1} unchanged`);
    for (let c = 1; c <= 3; c++) {
      if (Number(g[c]) !== den[c - 1][i - 1]) assert.fail(`line ${i + 1}, column ${c + 1}: ${g[c]} != ${den[c - 1][i - 1]}`);
    }
  }
  // The JSON report: options, parameters, per-scale table, Allan terms.
  const [dj] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid=download-json]')]);
  const rep = JSON.parse(readFileSync(await dj.path(), 'utf8'));
  assert.equal(rep.options.wavelet, 'db10');
  assert.equal(rep.options.level, 5);
  assert.deepEqual(rep.options.columns, ['gyro_x_dps', 'gyro_y_dps', 'gyro_z_dps']);
  assert.equal(rep.axes.length, 3);
  const m = gw.denoise(columns[1], DEFAULT_OPTS).model;
  assert.equal(rep.axes[0].parameters.beta, m.beta);
  assert.equal(rep.axes[0].parameters.sigmaW2, m.sigmaW2);
  assert.equal(rep.axes[0].scales.length, 5);
  assert.deepEqual(rep.axes[0].scales.map((s) => s.m), [1, 2, 3, 4, 5]);
  if (typeof gw.allan === 'function') {
    assert.ok(rep.axes[0].allan.raw.tau.length > 3);
    assert.ok('N' in rep.axes[0].noiseTerms.raw.slope && 'B' in rep.axes[0].noiseTerms.raw.slope);
  }
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('other options: rule universal, hard threshold, J = 4, no time column and a typed sample rate', async () => {
  const { page, log, context } = await newPage();
  await loadFixture(page, 'static-3axis-100hz.csv');
  await waitLoaded(page);
  await page.selectOption('#time-col', '');
  await page.fill('#sample-rate', '50');
  await page.uncheck('#rate-col-list input[value="1"]');
  await page.check('#rate-col-list input[value="0"]'); // the old time column is now a rate column
  await page.click('#advanced summary'); // rule, threshold and J are under Advanced
  await page.selectOption('#rule', 'universal');
  await page.selectOption('#threshold', 'hard');
  await page.fill('#level', '4');
  assert.equal(await runAndWait(page), 'done');
  assert.match(await page.textContent('#results-for'), /at 50 Hz.*db10, J = 4, hard, universal/);
  const names = await page.$$eval('#params thead th', (l) => l.map((t) => t.textContent));
  assert.deepEqual(names, ['parameter', 'time_s', 'gyro_y_dps', 'gyro_z_dps']);
  const { columns } = parseCsv(readFileSync(join(fixtures, 'static-3axis-100hz.csv'), 'utf8'));
  const opts = { wavelet: 'db10', level: 4, threshold: 'hard', rule: 'universal', detrend: 'none' };
  // The model shown for a rule without one is the package's estimateNoise.
  const m = gw.estimateNoise(columns[0], { wavelet: 'db10', level: 4, detrend: 'none' });
  assert.equal(await value(page, 'result-gamma'), String(m.gamma));
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid=download-csv]')]);
  const lines = readFileSync(await download.path(), 'utf8').trim().split('\n').slice(1).map((l) => l.split(','));
  const den = gw.denoise(columns[2], opts).signal;
  lines.forEach((f, i) => { if (Number(f[2]) !== den[i]) assert.fail(`row ${i + 1}: ${f[2]} != ${den[i]}`); });
  const orig = readFileSync(join(fixtures, 'static-3axis-100hz.csv'), 'utf8').trim().split('\n').slice(1).map((l) => l.split(','));
  lines.forEach((f, i) => { if (f[1] !== orig[i][1]) assert.fail(`gyro_x_dps (not run) changed on row ${i + 1}`); });
  await shot(page, '06b-options-universal-hard');
  assert.deepEqual(log.errors, []);
  await context.close();
});

const BAD = [
  ['empty.csv', /empty/i],
  ['non-numeric.csv', /line 4.*column 2|not a (finite )?number/i],
  ['ragged.csv', /line 3/i],
  ['binary.dat', /binary|not UTF-8|text/i],
];

test('malformed files show an error, keep the previous results and log no console errors', async () => {
  const { page, log, context } = await newPage();
  await page.click('[data-testid=demo]');
  await waitLoaded(page);
  assert.equal(await runAndWait(page), 'done');
  const beta = await value(page, 'result-beta');
  for (const [name, re] of BAD) {
    await loadFixture(page, name);
    await page.waitForSelector('[data-testid=error]:visible');
    const msg = await page.textContent('[data-testid=error]');
    assert.match(msg, re, `${name}: ${msg}`);
    assert.match(msg, new RegExp(name.replace('.', '\\.')));
    assert.equal(await page.textContent('[data-testid=status]'), 'error');
    assert.equal(await value(page, 'result-beta'), beta, 'previous results kept');
    assert.ok(await page.$('[data-testid=plot-signal] canvas'), 'previous plots kept');
    await shot(page, `07-bad-${name.replace('.', '-')}`);
  }
  // A log too short for the chosen level: the run fails with a message, results are kept.
  await loadFixture(page, 'too-short.csv');
  await waitLoaded(page);
  assert.equal(await page.isVisible('[data-testid=error]'), false, 'a good file clears the error');
  assert.equal(await runAndWait(page), 'error');
  assert.match(await page.textContent('[data-testid=error]'), /level/i);
  assert.equal(await value(page, 'result-beta'), beta);
  await shot(page, '08-too-short');
  assert.deepEqual(log.errors, [], 'no console errors');
  await context.close();
});

test('a file over the size limit is refused with a message', async () => {
  const { page, log, context } = await newPage('?maxFileBytes=100000');
  await loadFixture(page, 'static-3axis-100hz.csv');
  await page.waitForSelector('[data-testid=error]:visible');
  assert.match(await page.textContent('[data-testid=error]'), /reads logs up to/);
  assert.equal(await page.textContent('[data-testid=status]'), 'error');
  assert.equal(await page.isDisabled('[data-testid=run]'), true);
  await shot(page, '09-too-large');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('a whitespace log with comments, a text column and time in ms is read as the CLI reads it', async () => {
  const { page, log, context } = await newPage();
  await loadFixture(page, 'whitespace-ms.txt');
  await waitLoaded(page);
  assert.match(await page.textContent('#log-info'), /2,048 rows.*whitespace-separated/);
  assert.match(await page.textContent('#sampling-info'), /200 Hz/);
  assert.equal(await page.$eval('#time-col', (s) => s.selectedOptions[0].textContent), 't_ms');
  const checked = await page.$$eval('#rate-col-list input:checked', (l) => l.map((i) => i.parentElement.textContent));
  assert.deepEqual(checked, ['rate']);
  assert.equal(await runAndWait(page), 'done');
  const text = readFileSync(join(fixtures, 'whitespace-ms.txt'), 'utf8');
  const rate = Float64Array.from(text.split('\n').filter((l) => /^\d/.test(l)).map((l) => Number(l.trim().split(/\s+/)[1])));
  assert.equal(await value(page, 'result-sigmaw2'), String(gw.denoise(rate, DEFAULT_OPTS).model.sigmaW2));
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid=download-csv]')]);
  const got = readFileSync(await download.path(), 'utf8').split('\n');
  const orig = text.split('\n');
  assert.equal(got.length, orig.length);
  for (let i = 0; i < orig.length; i++) {
    if (!/^\d/.test(orig[i])) assert.equal(got[i], orig[i], `line ${i + 1} (comment, header) kept`);
    else assert.equal(got[i].split(/\s+/)[2], orig[i].split(/\s+/)[2], `status column of line ${i + 1} kept`);
  }
  await shot(page, '10-whitespace-done');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('a file dropped on the page opens like a chosen one', async () => {
  const { page, log, context } = await newPage();
  const text = readFileSync(join(fixtures, 'static-3axis-100hz.csv'), 'utf8');
  await page.evaluate((t) => {
    const dt = new DataTransfer();
    dt.items.add(new File([t], 'dropped.csv', { type: 'text/csv' }));
    const drop = document.getElementById('drop');
    drop.dispatchEvent(new DragEvent('dragenter', { bubbles: true, dataTransfer: dt }));
    drop.dispatchEvent(new DragEvent('drop', { bubbles: true, cancelable: true, dataTransfer: dt }));
  }, text);
  await waitLoaded(page);
  assert.match(await page.textContent('#log-info'), /dropped\.csv.*8,192 rows/);
  assert.equal(await page.textContent('[data-testid=status]'), 'idle');
  assert.equal(await page.$eval('#drop', (d) => d.classList.contains('over')), false);
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('options are remembered between visits', async () => {
  const { page, context } = await newPage();
  await page.selectOption('#wavelet', 'sym8');
  await page.click('#advanced summary');
  await page.fill('#level', '4');
  await page.dispatchEvent('#level', 'change');
  await page.selectOption('#threshold', 'hard');
  await page.selectOption('#rule', 'level-mad');
  await page.reload();
  await page.waitForFunction(() => document.body.dataset.engine === 'ready');
  assert.equal(await page.inputValue('#wavelet'), 'sym8');
  assert.equal(await page.inputValue('#level'), '4');
  assert.equal(await page.inputValue('#threshold'), 'hard');
  assert.equal(await page.inputValue('#rule'), 'level-mad');
  await page.click('#reset-options');
  await page.reload();
  await page.waitForFunction(() => document.body.dataset.engine === 'ready');
  assert.equal(await page.inputValue('#wavelet'), 'db10');
  assert.equal(await page.inputValue('#level'), '5');
  await context.close();
});

/** A 1M-row 3-axis log in the temp folder, so that a run lasts long enough to cancel. */
function bigLog() {
  const path = join(tmpdir(), 'gyrowave-e2e-1M.csv');
  if (existsSync(path)) return path;
  const n = 1 << 20;
  const ax = [1, 2, 3].map((seed) => gw.synthesize({ length: n, gamma: 1, q: 1e-4, sigmaW2: 2.5e-3, seed }));
  const parts = ['time_s,gx,gy,gz\n'];
  for (let i = 0; i < n; i++) parts.push(`${i / 100},${ax[0][i]},${ax[1][i]},${ax[2][i]}\n`);
  writeFileSync(path, parts.join(''));
  return path;
}

test('cancel stops a run; the page stays responsive while it runs', async () => {
  const { page, log, context } = await newPage();
  await page.setInputFiles('[data-testid=file-input]', bigLog());
  await waitLoaded(page);
  await page.click('[data-testid=run]');
  assert.equal(await page.textContent('[data-testid=status]'), 'running');
  assert.equal(await page.isEnabled('[data-testid=cancel]'), true);
  // The main thread answers at once while the worker computes.
  const t0 = Date.now();
  await page.evaluate(() => 1);
  assert.ok(Date.now() - t0 < 500, 'page.evaluate answered during the run');
  await page.screenshot({ path: join(artifacts, '11-running.png') });
  await page.click('[data-testid=cancel]');
  assert.equal(await waitStatus(page, ['cancelled', 'done']), 'cancelled');
  await shot(page, '12-cancelled');
  // A new run after a cancel works.
  await waitLoaded(page);
  assert.equal(await runAndWait(page), 'done');
  assert.match(await page.textContent('#results-for'), /1,048,576 samples/);
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('cancel that cannot wait replaces the worker, reads the log again, and the next run works', async () => {
  const { page, log, context } = await newPage('?cancelWaitMs=0');
  await page.setInputFiles('[data-testid=file-input]', bigLog());
  await waitLoaded(page);
  await page.click('[data-testid=run]');
  await page.click('[data-testid=cancel]');
  assert.equal(await waitStatus(page, ['cancelled', 'done']), 'cancelled');
  await waitLoaded(page);
  assert.match(await page.textContent('#log-info'), /gyrowave-e2e-1M\.csv.*1,048,576 rows/);
  assert.equal(await page.isVisible('#results-box'), false, 'no stale results after the worker was replaced');
  assert.equal(await runAndWait(page), 'done');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('no request leaves the page origin', async () => {
  assert.ok(allRequests.length > 0);
  const origin = new URL(srv.url).origin;
  assert.deepEqual(foreignRequests(allRequests, origin), []);
  const paths = new Set(srv.requests.map((u) => u.split('?')[0]));
  for (const p of ['/', '/app.js', '/worker.js', '/gyrowave_bg.wasm', '/app.css']) assert.ok(paths.has(p), `served ${p}`);
});
