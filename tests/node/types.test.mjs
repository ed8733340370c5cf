// The package's TypeScript types, checked by tsc as a user's project would: `import from
// 'gyrowave'` resolved through package.json "exports" (node16 and bundler resolution), the
// documented shapes accepted, misspelled options and wrong types rejected.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { writeFileSync, mkdirSync, existsSync } from 'node:fs';
import { join } from 'node:path';

const tools = process.env.GYROWAVE_TOOLS;
const app = process.cwd(); // the temporary install made by scripts/test-node.sh

const consumer = `
import { wavedec, waverec, estimateNoise, denoise, synthesize, wavelets, readLog, writeCsv,
  analyseTime, init, denoiseParallel, closeWorkers, type NoiseEstimate, type Denoised, type ParsedLog } from 'gyrowave';
import { init as coreInit } from 'gyrowave/core';

const x: Float64Array = synthesize({ length: 1024, gamma: 1, q: 1, sigmaW2: 1, seed: 1 });
const names: string[] = wavelets();
const c = wavedec(x, { wavelet: 'db10', level: 5 });
const first: Float64Array = c.details[0];
const y: Float64Array = waverec(c, { length: 1024 });
const e: NoiseEstimate = estimateNoise([1, 2, 3], { scales: [2, 3, 4, 5], method: 'em', detrend: 'linear' });
const g: number = e.gamma + e.scales[0].modelVariance;
const d: Denoised = denoise(x, { rule: 'level-mad', threshold: 'hard' });
const m: number | undefined = d.model?.sigmaW2;
const log: ParsedLog = readLog(new Uint8Array(0), { columns: ['gx', 2], delimiter: 'tab' });
const csv: Uint8Array = writeCsv(log.header, [log.rateValues(0)]);
const again: ParsedLog = readLog(log.rewrite(new Uint8Array(0), [{ column: 1, values: [1] }]), log.pinnedOptions());
const rate: number = analyseTime(x).sampleRate;
const par: Promise<Denoised> = denoiseParallel(x, { level: 4 }, { threads: 2 });
const closed: Promise<void> = closeWorkers();
// @ts-expect-error threads is a number
denoiseParallel(x, undefined, { threads: '2' });
const p: Promise<void> = init(new Uint8Array(0));
const q: Promise<void> = coreInit();
// @ts-expect-error misspelled option
wavedec(x, { levle: 3 });
// @ts-expect-error unknown rule
denoise(x, { rule: 'minimax' });
const w: Denoised = denoise(x, { preset: 'robust-swt-wiener', wienerPilot: 'universal', wienerWavelet: 'sym8' });
const into: Float64Array = denoise(x, { out: new Float64Array(x.length) }).signal;
// @ts-expect-error out is a Float64Array
denoise(x, { out: [0, 0] });
// @ts-expect-error the pilot cannot be the wiener rule itself
denoise(x, { rule: 'wiener', wienerPilot: 'wiener' });
// @ts-expect-error a string is not a signal
estimateNoise('1,2,3');
// @ts-expect-error seed is required
synthesize({ length: 1, gamma: 1, q: 1, sigmaW2: 1 });
export { names, first, y, g, m, csv, again, rate, par, closed, p, q, into };
`;

for (const resolution of ['node16', 'bundler']) {
  test(`index.d.ts type-checks a consumer (moduleResolution ${resolution})`, () => {
    assert.ok(tools && existsSync(join(tools, '.bin', 'tsc')), 'typescript is installed by scripts/setup.sh into .tools');
    const dir = join(app, `ts-${resolution}`);
    mkdirSync(dir, { recursive: true });
    writeFileSync(join(dir, 'consumer.ts'), consumer);
    writeFileSync(
      join(dir, 'tsconfig.json'),
      JSON.stringify({
        compilerOptions: {
          strict: true,
          noEmit: true,
          target: 'es2022',
          lib: ['es2022', 'dom'],
          module: resolution === 'node16' ? 'node16' : 'esnext',
          moduleResolution: resolution,
          types: [],
        },
        files: ['consumer.ts'],
      }),
    );
    const r = spawnSync(join(tools, '.bin', 'tsc'), ['-p', dir], { encoding: 'utf8', cwd: app });
    assert.equal(r.status, 0, r.stdout + r.stderr);
  });
}
