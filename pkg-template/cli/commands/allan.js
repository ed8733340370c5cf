// gyrowave allan LOG: the overlapping Allan deviation of each rate column and its noise terms.
import { estimateNoise } from '../../node.js';
import { parse } from '../args.js';
import { readSpec, readHelp, readOptions, sampleRate, logFileArg } from '../options.js';
import { readLogFile, fileSamplingReport, dataError, takeRateColumns } from '../logio.js';
import { num } from '../format.js';
import { note, warn } from '../common.js';
import { unitHelp, unitOption, tausOption, requireRate, allanOf, adevTable, termsTable } from '../allanfmt.js';

export const help = `Usage: gyrowave allan LOG [options]

Computes the overlapping Allan deviation of each rate column of LOG (as
allantools.oadev(x, rate=fs, data_type='freq')) and reads the IEEE Std 952 noise terms off
it: Q quantization, N angle random walk, B bias instability, K rate random walk, R rate ramp,
both as classic slope readings and as a weighted least-squares fit of the whole model
σ²(τ) = 3Q²/τ² + N²/τ + (2 ln2/π)B² + K²τ/3 + R²τ²/2. Beside N it prints the ARW implied by
the wavelet fit's white-noise variance, N = σ_w √τ0 (gyrowave estimate's σ_w²), as a cross-check.
The sample rate comes from the time column, or from --sample-rate without one.

Output:
${unitHelp}
  --taus SET               averaging times: octave (default), decade, all, or seconds
                           separated by commas (each rounded to a multiple of 1/fs)
  --json                   one JSON document on stdout instead of the tables
  -h, --help               this help

${readHelp}

Exit status: 0 ok, 1 data error (file and line of the first bad row), 2 usage error (also
when the sample rate is unknown: no time column and no --sample-rate).`;

export function run(argv) {
  const { values: v, positionals } = parse('allan', argv, {
    ...readSpec,
    unit: { type: 'string' },
    taus: { type: 'string' },
    json: { type: 'boolean' },
    help: { type: 'boolean', short: 'h' },
  });
  if (v.help) {
    process.stdout.write(help + '\n');
    return 0;
  }
  const file = logFileArg('allan', positionals);
  const ro = readOptions('allan', v);
  const unit = unitOption('allan', v.unit);
  const taus = tausOption('allan', v.taus);
  const given = sampleRate('allan', v);
  if (ro.noTimeColumn && !given) requireRate('allan', { sampleRate: null }, 'allan');
  const { log } = readLogFile(file, ro, { progress: v.progress, quiet: v.quiet });
  const report = fileSamplingReport(file, log, given);
  const fs = requireRate('allan', report, 'allan');
  const header = log.header;
  const columns = takeRateColumns(log);
  const axes = log.rateColumns.map((col, k) => {
    const x = columns[k];
    let r;
    try {
      r = allanOf(x, fs, unit, taus);
    } catch (e) {
      throw dataError(file, { message: `column '${header[col]}': ${e.message}` });
    }
    // The wavelet cross-check; a log too short for the default transform just goes without.
    let wavelet = null;
    try {
      const e = estimateNoise(x, { sampleRate: fs, unit });
      wavelet = { sigmaW2: e.sigmaW2, beta: e.beta, arw: e.arw, converged: e.converged, warnings: e.warnings };
    } catch (e) {
      wavelet = { error: e.message };
    }
    return { column: header[col], index: col, samples: log.rows, ...r, wavelet };
  });
  const warnings = [...log.warnings, ...report.warnings];
  if (v.json) {
    const doc = {
      file,
      rows: log.rows,
      timeColumn: log.timeColumn === undefined ? null : header[log.timeColumn],
      sampleRate: fs,
      sampleRateSource: report.source,
      sampling: report.sampling,
      unit,
      taus: taus ?? 'octave',
      warnings,
      axes,
    };
    process.stdout.write(JSON.stringify(doc, null, 2) + '\n');
    for (const w of warnings) warn(w);
    return 0;
  }
  for (const w of warnings) warn(w);
  const out = [];
  out.push(`${file}: ${log.rows} samples, sample rate ${num(fs)} Hz (${report.source}), rate unit ${unit}, taus ${Array.isArray(taus) ? taus.join(',') + ' s' : taus ?? 'octave'}`);
  for (const a of axes) {
    out.push('');
    out.push(`${a.column} (column ${a.index})`);
    out.push(adevTable(a.allan, a.terms, unit));
    out.push('');
    out.push(termsTable([['allan', a.terms]], a.wavelet.arw));
    if (a.wavelet.arw && a.wavelet.arw.present) {
      out.push(`  wavelet fit: σ_w² = ${num(a.wavelet.sigmaW2)} (${unit})², N = σ_w √τ0 = ${num(a.wavelet.arw.value)} ${a.wavelet.arw.unit}` +
        (a.terms.fit.N.present ? ` (Allan fit N = ${num(a.terms.fit.N.value)}, ratio ${num(a.wavelet.arw.value / a.terms.fit.N.value, 4)})` : ''));
    } else if (a.wavelet.arw) {
      const ridge = Math.abs(Math.log2(a.wavelet.beta)) < 0.1 ? ', on the β ≈ 1 ridge where white and 1/f noise look alike' : '';
      out.push(`  wavelet fit: σ_w² = 0 (β = ${num(a.wavelet.beta)}${ridge}): no ARW to compare; see gyrowave estimate`);
    } else {
      out.push(`  wavelet fit: not available (${a.wavelet.error})`);
    }
  }
  process.stdout.write(out.join('\n') + '\n');
  note(v, `${axes.length} ${axes.length === 1 ? 'axis' : 'axes'} analysed`);
  return 0;
}
