// End-to-end tests of the page's configuration control: the use cases of the README's
// "Choosing a configuration", the Advanced options they fill in, overrides, what is remembered,
// and the error path. The page's numbers are compared with the Node API's, exactly.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { serve, launch, openPage, shot, waitStatus, waitLoaded, nodeApi, parseCsv, fixtures } from './helpers.mjs';

let srv;
let browser;
let gw;
const FIXTURE = 'static-3axis-100hz.csv';
let columns;

before(async () => {
  srv = await serve();
  browser = await launch();
  gw = await nodeApi();
  ({ columns } = parseCsv(readFileSync(join(fixtures, FIXTURE), 'utf8')));
});

after(async () => {
  if (browser) await browser.close();
  if (srv) await srv.close();
});

async function newPage(query = '') {
  const p = await openPage(browser, srv.url + query);
  await p.page.waitForFunction(() => document.body.dataset.engine === 'ready');
  return p;
}

const value = (page, id) => page.getAttribute(`[data-testid=${id}]`, 'data-value');

async function load(page, name) {
  await page.setInputFiles('[data-testid=file-input]', join(fixtures, name));
  await waitLoaded(page);
}

async function run(page) {
  await page.click('[data-testid=run]');
  return waitStatus(page);
}

/** The values of the Advanced controls, as the page holds them. */
const advanced = (page) => page.evaluate(() => Object.fromEntries(
  ['rule', 'threshold', 'transform', 'mode', 'robust', 'noiseLevel', 'level'].map((k) => [k, document.getElementById(k).value])));

/** The downloaded CSV's rate columns must equal `den` (one Float64Array per column 1..3). */
async function checkCsv(page, den) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid=download-csv]')]);
  const got = readFileSync(await download.path(), 'utf8').split('\n');
  const orig = readFileSync(join(fixtures, FIXTURE), 'utf8').split('\n');
  assert.equal(got.length, orig.length, 'same number of lines');
  assert.equal(got[0], orig[0], 'same header');
  for (let i = 1; i < orig.length - 1; i++) {
    const g = got[i].split(',');
    if (g[0] !== orig[i].split(',')[0]) assert.fail(`time cell of line ${i + 1} changed`);
    for (let c = 1; c <= 3; c++) {
      if (Number(g[c]) !== den[c - 1][i - 1]) assert.fail(`line ${i + 1}, column ${c + 1}: ${g[c]} != ${den[c - 1][i - 1]}`);
    }
  }
}

async function report(page) {
  const [dj] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid=download-json]')]);
  return JSON.parse(readFileSync(await dj.path(), 'utf8'));
}

test('robust-swt-sure on the fixture: the numbers and the CSV equal denoise(signal, { preset: "robust-swt-sure" })', async () => {
  const { page, log, context } = await newPage();
  await load(page, FIXTURE);
  await page.selectOption('[data-testid=use-case]', 'robust-swt-sure');
  assert.match(await page.textContent('[data-testid=use-case-explain]'), /SureShrink.*robust.*8 finest scales/);
  assert.equal(await page.isVisible('[data-testid=use-case-changes]'), false, 'nothing changed from the use case');
  assert.deepEqual(await advanced(page), {
    rule: 'sure', threshold: 'soft', transform: 'swt', mode: 'periodization', robust: 'true', noiseLevel: 'model', level: '12',
  });
  assert.equal(await run(page), 'done');
  const ref = [1, 2, 3].map((c) => gw.denoise(columns[c], { preset: 'robust-swt-sure' }));
  const m = ref[0].model;
  assert.ok(m, 'the preset fits a model');
  assert.equal(await value(page, 'result-beta'), String(m.beta));
  assert.equal(await value(page, 'result-gamma'), String(m.gamma));
  assert.equal(await value(page, 'result-sigma2'), String(m.sigma2));
  assert.equal(await value(page, 'result-sigmaw2'), String(m.sigmaW2));
  assert.match(await page.textContent('#results-for'), /db10, J = 12, soft, sure, swt, periodization, robust, noise level model · use case: Log with motion/);
  assert.equal(await page.getAttribute('[data-testid=plot-wvar]', 'data-model'), 'fitted');
  assert.equal(await page.isVisible('[data-testid=model-note]'), false);
  await shot(page, '20-robust-swt-sure');
  await checkCsv(page, ref.map((r) => r.signal));
  const rep = await report(page);
  assert.equal(rep.configuration.useCase, 'robust-swt-sure');
  assert.equal(rep.configuration.preset, 'robust-swt-sure');
  assert.deepEqual(rep.configuration.changedFromUseCase, []);
  assert.equal(rep.configuration.denoiseOptions.preset, 'robust-swt-sure');
  assert.deepEqual(rep.configuration.denoiseOptions.scales, [5, 6, 7, 8, 9, 10, 11, 12]);
  assert.equal(rep.options.transform, 'swt');
  assert.equal(rep.options.robust, true);
  assert.equal(rep.axes[0].modelFittedByRule, true);
  assert.equal(rep.axes[0].parameters.gamma, m.gamma);
  assert.deepEqual(rep.axes[0].thresholds, Array.from(ref[0].thresholds));
  // The report's options, given back to the Node API, make the same signal.
  const again = gw.denoise(columns[1], rep.configuration.denoiseOptions).signal;
  assert.ok(again.every((v, i) => v === ref[0].signal[i]));
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('robust-swt-wiener, the recommendation: the CSV equals denoise(signal, { preset: "robust-swt-wiener" })', async () => {
  const { page, log, context } = await newPage();
  await load(page, FIXTURE);
  await page.selectOption('[data-testid=use-case]', 'robust-swt-wiener');
  assert.match(await page.textContent('[data-testid=use-case-explain]'), /Wiener gains/);
  assert.deepEqual(await advanced(page), {
    rule: 'wiener', threshold: 'soft', transform: 'swt', mode: 'periodization', robust: 'true', noiseLevel: 'model', level: '12',
  });
  assert.equal(await run(page), 'done');
  const ref = [1, 2, 3].map((c) => gw.denoise(columns[c], { preset: 'robust-swt-wiener' }));
  assert.ok(ref[0].model, 'the stage-2 fit is reported');
  assert.equal(await value(page, 'result-gamma'), String(ref[0].model.gamma));
  await checkCsv(page, ref.map((r) => r.signal));
  const rep = await report(page);
  assert.equal(rep.configuration.preset, 'robust-swt-wiener');
  assert.deepEqual(rep.configuration.denoiseOptions.scales, [5, 6, 7, 8, 9, 10, 11, 12]);
  const again = gw.denoise(columns[1], rep.configuration.denoiseOptions).signal;
  assert.ok(again.every((v, i) => v === ref[0].signal[i]));
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('an Advanced override on a use case: garrote on "fractal noise with steps", a rule without a model', async () => {
  const { page, log, context } = await newPage();
  await load(page, FIXTURE);
  await page.selectOption('[data-testid=use-case]', 'fractal-steps');
  await page.click('#advanced summary');
  assert.equal(await page.isDisabled('#noiseLevel'), true, 'noise level is for sure and bayes only');
  await page.selectOption('#threshold', 'garrote');
  assert.match(await page.textContent('[data-testid=use-case-changes]'), /Changed from the use case: threshold garrote/);
  assert.equal(await run(page), 'done');
  const opts = { transform: 'swt', rule: 'universal', level: 12, threshold: 'garrote' };
  const ref = [1, 2, 3].map((c) => gw.denoise(columns[c], opts));
  assert.equal(ref[0].model, null, 'universal fits no model');
  assert.match(await page.textContent('#results-for'), /J = 12, garrote, universal, swt.*\(changed: threshold\)/);
  // The variance plot shows the measured variances only, and says why.
  assert.equal(await page.getAttribute('[data-testid=plot-wvar]', 'data-model'), 'none');
  assert.match(await page.textContent('#wvar-caption'), /no model fitted by this rule/);
  assert.ok(await page.$('[data-testid=plot-wvar] canvas'));
  assert.match(await page.textContent('[data-testid=model-note]'), /fits no noise model.*for reference/);
  // The parameters shown are the reference fit, with the same transform.
  const est = gw.estimateNoise(columns[1], { transform: 'swt', level: 12 });
  assert.equal(await value(page, 'result-gamma'), String(est.gamma));
  await shot(page, '21-override-garrote-universal');
  await checkCsv(page, ref.map((r) => r.signal));
  const rep = await report(page);
  assert.deepEqual(rep.configuration.changedFromUseCase, ['threshold']);
  assert.equal(rep.configuration.denoiseOptions.threshold, 'garrote');
  assert.equal(rep.axes[0].modelFittedByRule, false);
  assert.equal(rep.axes[0].parameters.reference, true);
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('the use case and the overrides are remembered across a reload; "use the use case’s values" and the defaults', async () => {
  const { page, log, context } = await newPage();
  await page.selectOption('[data-testid=use-case]', 'robust-swt-sure');
  await page.click('#advanced summary');
  await page.selectOption('#threshold', 'hard');
  await page.fill('#level', '10');
  await page.dispatchEvent('#level', 'change');
  await page.reload();
  await page.waitForFunction(() => document.body.dataset.engine === 'ready');
  assert.equal(await page.inputValue('[data-testid=use-case]'), 'robust-swt-sure');
  const a = await advanced(page);
  assert.equal(a.threshold, 'hard');
  assert.equal(a.level, '10');
  assert.equal(a.transform, 'swt');
  assert.match(await page.textContent('[data-testid=use-case-explain]'), /SureShrink/);
  assert.match(await page.textContent('[data-testid=use-case-changes]'), /threshold hard, J = 10/);
  // With the level overridden, robust-swt-sure fits the 8 finest scales of that level.
  await load(page, FIXTURE);
  assert.equal(await run(page), 'done');
  const m = gw.denoise(columns[1], { preset: 'robust-swt-sure', threshold: 'hard', level: 10, scales: [3, 4, 5, 6, 7, 8, 9, 10] }).model;
  assert.equal(await value(page, 'result-gamma'), String(m.gamma));
  await page.click('[data-testid=use-case-changes] button');
  assert.equal((await advanced(page)).threshold, 'soft');
  assert.equal((await advanced(page)).level, '12');
  assert.equal(await page.isVisible('[data-testid=use-case-changes]'), false);
  await page.click('#reset-options');
  await page.reload();
  await page.waitForFunction(() => document.body.dataset.engine === 'ready');
  assert.equal(await page.inputValue('[data-testid=use-case]'), 'zhang-deng-2004');
  assert.deepEqual(await advanced(page), {
    rule: 'fractal', threshold: 'soft', transform: 'dwt', mode: 'periodization', robust: 'false', noiseLevel: 'finest-mad', level: '5',
  });
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('invalid combinations show the library’s error and keep the previous results; the short-log use case fits the length', async () => {
  const { page, log, context } = await newPage();
  await load(page, FIXTURE);
  assert.equal(await run(page), 'done');
  const beta = await value(page, 'result-beta');
  // J = 30 on 8192 samples.
  await page.click('#advanced summary');
  await page.fill('#level', '30');
  await page.dispatchEvent('#level', 'change');
  assert.equal(await run(page), 'error');
  const msg = await page.textContent('[data-testid=error]');
  assert.match(msg, /column 'gyro_x_dps': level 30 is too high for a signal of 8192 samples: the maximum is 13/);
  assert.match(msg, /previous run/);
  assert.equal(await value(page, 'result-beta'), beta, 'previous results kept');
  assert.ok(await page.$('[data-testid=plot-signal] canvas'), 'previous plots kept');
  await shot(page, '22-level-too-high');
  // robust-swt-sure on a 20-row log: J = 12 is too high.
  await page.selectOption('[data-testid=use-case]', 'robust-swt-sure');
  await load(page, 'too-short.csv');
  assert.equal(await run(page), 'error');
  assert.match(await page.textContent('[data-testid=error]'), /level 12 is too high for a signal of 20 samples/);
  assert.equal(await value(page, 'result-beta'), beta);
  // The short-log use case takes the largest level the length allows, and runs.
  await page.selectOption('[data-testid=use-case]', 'short-log');
  assert.equal((await advanced(page)).level, '4');
  assert.equal(await run(page), 'done');
  const rate = Float64Array.from(readFileSync(join(fixtures, 'too-short.csv'), 'utf8').trim().split('\n').slice(1).map((l) => Number(l.split(',')[1])));
  const est = gw.estimateNoise(rate, { transform: 'swt', level: 4 });
  assert.equal(await value(page, 'result-gamma'), String(est.gamma));
  assert.equal(await page.getAttribute('[data-testid=plot-wvar]', 'data-model'), 'none');
  await shot(page, '23-short-log');
  assert.deepEqual(log.errors, [], 'no console errors');
  await context.close();
});
