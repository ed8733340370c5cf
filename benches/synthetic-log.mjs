// The synthetic 3-axis 100 Hz gyro log the benchmarks read (not a test): a time column and
// three rate columns from the package's synthesizer, `12345.67,0.123456,-0.012345,0.054321`.
import { createWriteStream } from 'node:fs';
import { once } from 'node:events';

/** About this many bytes per row, for sizing a log by bytes. */
export const BYTES_PER_ROW = 36;

/**
 * Writes `rows` rows to `path` with `gw` (the package's Node API), stopping early once
 * `maxBytes` have been written.
 */
export async function writeSyntheticLog(gw, path, rows, maxBytes = Infinity) {
  const axes = [
    gw.synthesize({ length: rows, gamma: 1.0, q: 1e-4, sigmaW2: 2.5e-3, bias: 0.1, seed: 1 }),
    gw.synthesize({ length: rows, gamma: 0.6, q: 5e-4, sigmaW2: 1.0e-3, bias: -0.2, seed: 2 }),
    gw.synthesize({ length: rows, gamma: 1.4, q: 5e-5, sigmaW2: 4.0e-3, bias: 0.05, seed: 3 }),
  ];
  const out = createWriteStream(path);
  out.write('time_s,gyro_x_dps,gyro_y_dps,gyro_z_dps\n');
  let written = 0;
  const CH = 20000;
  for (let i0 = 0; i0 < rows && written < maxBytes; i0 += CH) {
    let s = '';
    for (let i = i0; i < Math.min(rows, i0 + CH); i++) {
      s += `${(i / 100).toFixed(2)},${axes[0][i].toFixed(6)},${axes[1][i].toFixed(6)},${axes[2][i].toFixed(6)}\n`;
    }
    written += s.length;
    if (!out.write(s)) await once(out, 'drain');
  }
  out.end();
  await once(out, 'finish');
}
