// gyrowave estimate LOG: fit the 1/f + white noise model to each rate column.
import { estimateNoise } from '../../node.js';
import { parse } from '../args.js';
import { UsageError } from '../errors.js';
import { readSpec, readHelp, modelSpec, modelHelp, readOptions, modelOptions, sampleRate, logFileArg } from '../options.js';
import { readLogFile, fileSamplingReport, dataError, takeRateColumns } from '../logio.js';
import { num, table } from '../format.js';
import { checkWavelet, note, warn } from '../common.js';
import { unitHelp, unitOption, requireRate, allanOf, termsTable } from '../allanfmt.js';

export const help = `Usage: gyrowave estimate LOG [options]

Fits σ_m² = σ² β^(−m) + σ_w² to the wavelet detail bands of each rate column of LOG by
maximum likelihood and prints, per axis, β, γ = log2 β, σ², σ_w², whether the fit converged,
and the per-scale mean squares beside the model (scale m = 1 is the coarsest).
Variances are in the log's unit squared (e.g. (deg/s)²).

Output:
  --json                   one JSON document on stdout instead of the tables
  --allan                  also the Allan deviation's noise terms (Q, N, B, K, R; see
                           gyrowave allan) and the ARW N = σ_w √τ0 the fitted σ_w² implies;
                           needs the sample rate (time column or --sample-rate)
${unitHelp}
  -h, --help               this help

${readHelp}

${modelHelp}

Exit status: 0 ok, 1 data error (file and line of the first bad row), 2 usage error.`;

export function run(argv) {
  const { values: v, positionals } = parse('estimate', argv, {
    ...readSpec,
    ...modelSpec,
    json: { type: 'boolean' },
    allan: { type: 'boolean' },
    unit: { type: 'string' },
    help: { type: 'boolean', short: 'h' },
  });
  if (v.help) {
    process.stdout.write(help + '\n');
    return 0;
  }
  const file = logFileArg('estimate', positionals);
  const ro = readOptions('estimate', v);
  const mo = modelOptions('estimate', v);
  checkWavelet('estimate', mo.wavelet);
  const rate = sampleRate('estimate', v);
  const unit = unitOption('estimate', v.unit);
  if (v.unit !== undefined && !v.allan) throw new UsageError('--unit is used with --allan only', 'estimate');
  const { log } = readLogFile(file, ro, { progress: v.progress, quiet: v.quiet });
  const report = fileSamplingReport(file, log, rate);
  const fs = v.allan ? requireRate('estimate', report, '--allan') : undefined;
  const header = log.header;
  const columns = takeRateColumns(log);
  const axes = log.rateColumns.map((col, k) => {
    let estimate;
    let extra = {};
    try {
      const x = columns[k];
      estimate = estimateNoise(x, v.allan ? { ...mo, sampleRate: fs, unit } : mo);
      if (v.allan) extra = allanOf(x, fs, unit);
    } catch (e) {
      throw dataError(file, { message: `column '${header[col]}': ${e.message}` });
    }
    return { column: header[col], index: col, samples: log.rows, estimate, ...extra };
  });
  const warnings = [...log.warnings, ...report.warnings];
  if (v.json) {
    const doc = {
      file,
      rows: log.rows,
      timeColumn: log.timeColumn === undefined ? null : header[log.timeColumn],
      sampleRate: report.sampleRate,
      sampling: report.sampling,
      options: mo,
      warnings,
      axes,
    };
    process.stdout.write(JSON.stringify(doc, null, 2) + '\n');
    for (const w of warnings) warn(w);
    return 0;
  }
  for (const w of warnings) warn(w);
  const out = [];
  const rateText = report.sampleRate ? `${num(report.sampleRate)} Hz (${report.source})` : 'unknown';
  out.push(`${file}: ${log.rows} samples, sample rate ${rateText}, wavelet ${mo.wavelet ?? 'db10'}, J = ${mo.level ?? 5}`);
  for (const a of axes) {
    const e = a.estimate;
    const on = (p) => (e.boundary.includes(p) ? ' (on the boundary)' : '');
    out.push('');
    out.push(`${a.column} (column ${a.index})`);
    out.push(`  β    = ${num(e.beta)}${on('beta')}    γ = log2 β = ${num(e.gamma)}`);
    out.push(`  σ²   = ${num(e.sigma2)}${on('sigma2')}`);
    out.push(`  σ_w² = ${num(e.sigmaW2)}${on('sigmaW2')}`);
    out.push(`  converged: ${e.converged ? 'yes' : 'NO'} after ${e.iterations} iterations (${e.method}), log-likelihood ${num(e.logLikelihood, 10)}`);
    out.push(
      table(
        ['m', 'N(m)', 'mean square', 'model σ_m²', 'ratio', 'threshold', 'fitted'],
        e.scales.map((s) => [s.m, s.count, num(s.variance), num(s.modelVariance), num(s.variance / s.modelVariance, 4), num(s.threshold), s.used ? 'yes' : 'no']),
      ),
    );
    for (const w of e.warnings) out.push(`  note: ${w}`);
    if (v.allan) {
      out.push(`  Allan noise terms (rate unit ${unit}); wavelet ARW N = σ_w √τ0 = ${num(e.arw.value)} ${e.arw.unit}`);
      out.push(termsTable([['allan', a.terms]], e.arw));
    }
  }
  process.stdout.write(out.join('\n') + '\n');
  note(v, `${axes.length} ${axes.length === 1 ? 'axis' : 'axes'} fitted`);
  return 0;
}
