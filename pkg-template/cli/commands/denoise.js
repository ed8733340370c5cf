// gyrowave denoise LOG -o OUT: threshold the wavelet detail bands of each rate column and
// write the log back with those columns replaced, every other byte unchanged.
import { denoise } from '../../node.js';
import { parse, choice } from '../args.js';
import { UsageError } from '../errors.js';
import { readSpec, readHelp, modelSpec, modelHelp, readOptions, modelOptions, sampleRate, logFileArg } from '../options.js';
import { readLogFile, fileSamplingReport, dataError, checkOutput, rewriteLogFile, takeRateColumns } from '../logio.js';
import { num } from '../format.js';
import { checkWavelet, note, warn } from '../common.js';
import { unitHelp, unitOption, requireRate, allanOf, termsTable } from '../allanfmt.js';

export const help = `Usage: gyrowave denoise LOG -o OUT [options]

Denoises each rate column of LOG: periodized DWT, a threshold per detail scale, the
approximation band kept, inverse DWT (Zhang & Deng 2004). OUT is LOG with the rate columns
replaced by the denoised values (shortest round-trip numbers); the header, the time column,
comments, line endings and unselected columns are passed through unchanged.

Output:
  -o, --output OUT         the file to write (required); never the input; written
                           atomically (a temporary file, then rename)
  -f, --force              replace OUT if it exists
  --threshold soft|hard    threshold function (default soft)
  --rule NAME              fractal: t_m = σ_m √(2 ln n) from the fitted model, the seed's
                           (default); universal: VisuShrink, σ from the finest scale's MAD;
                           level-mad: one MAD σ per scale
  --allan                  print on stdout the Allan deviation's noise terms (Q, N, B, K, R;
                           see gyrowave allan) of each column before and after filtering, and
                           the ARW N = σ_w √τ0 of the fitted σ_w²; needs the sample rate
  --json                   with --allan: that report as one JSON document
${unitHelp}
  -h, --help               this help

${readHelp}

${modelHelp}
  (the model options are used by --rule fractal)

Exit status: 0 ok, 1 data error (file and line of the first bad row), 2 usage error.`;

export function run(argv) {
  const { values: v, positionals } = parse('denoise', argv, {
    ...readSpec,
    ...modelSpec,
    output: { type: 'string', short: 'o' },
    force: { type: 'boolean', short: 'f' },
    threshold: { type: 'string' },
    rule: { type: 'string' },
    allan: { type: 'boolean' },
    json: { type: 'boolean' },
    unit: { type: 'string' },
    help: { type: 'boolean', short: 'h' },
  });
  if (v.help) {
    process.stdout.write(help + '\n');
    return 0;
  }
  const file = logFileArg('denoise', positionals);
  if (v.output === undefined) throw new UsageError('-o OUT is required (the input is never overwritten)', 'denoise');
  const ro = readOptions('denoise', v);
  const opts = modelOptions('denoise', v);
  checkWavelet('denoise', opts.wavelet);
  if (v.threshold !== undefined) opts.threshold = choice('denoise', 'threshold', v.threshold, ['soft', 'hard']);
  if (v.rule !== undefined) opts.rule = choice('denoise', 'rule', v.rule, ['fractal', 'universal', 'level-mad']);
  const rate = sampleRate('denoise', v);
  const unit = unitOption('denoise', v.unit);
  if (v.unit !== undefined && !v.allan) throw new UsageError('--unit is used with --allan only', 'denoise');
  if (v.json && !v.allan) throw new UsageError('--json is used with --allan only (denoise writes OUT)', 'denoise');
  checkOutput('denoise', v.output, { input: file, force: v.force });

  const { log, identity } = readLogFile(file, ro, { progress: v.progress, quiet: v.quiet });
  const report = fileSamplingReport(file, log, rate);
  for (const w of [...log.warnings, ...report.warnings]) warn(w);
  const fs = v.allan ? requireRate('denoise', report, '--allan') : undefined;
  const header = log.header;
  const axes = [];
  const columns = takeRateColumns(log);
  const replacements = log.rateColumns.map((col, k) => {
    let d;
    const x = columns[k];
    columns[k] = null;
    try {
      const before = v.allan ? allanOf(x, fs, unit) : undefined;
      // In place: the column is not needed afterwards, and no second array of its size is made.
      d = denoise(x, { ...opts, ...(v.allan ? { sampleRate: fs, unit } : {}), out: x });
      if (v.allan) {
        const after = allanOf(d.signal, fs, unit);
        axes.push({ column: header[col], index: col, before, after, waveletArw: d.arw ?? null });
      }
    } catch (e) {
      throw dataError(file, { message: `column '${header[col]}': ${e.message}` });
    }
    const m = d.model;
    const t = d.thresholds.map((x) => num(x, 3)).join(', ');
    note(v, `${header[col]}: ${opts.rule ?? 'fractal'} ${opts.threshold ?? 'soft'} thresholds [${t}] (m = 1..${d.thresholds.length})` +
      (m ? `, γ = ${num(m.gamma)}, σ² = ${num(m.sigma2)}, σ_w² = ${num(m.sigmaW2)}${m.converged ? '' : ' (NOT converged)'}` : ''));
    for (const w of d.warnings) warn(`${header[col]}: ${w}`);
    return { column: col, values: d.signal };
  });
  // The original is read again in chunks and rewritten as it goes. OUT may have appeared
  // while we worked: it is checked again just before the rename.
  rewriteLogFile(file, identity, log, replacements, v.output, {
    progress: v.progress,
    quiet: v.quiet,
    beforeRename: () => checkOutput('denoise', v.output, { input: file, force: v.force }),
  });
  if (v.allan) {
    if (v.json) {
      process.stdout.write(JSON.stringify({ file, output: v.output, rows: log.rows, sampleRate: fs, unit, axes }, null, 2) + '\n');
    } else {
      const lines = [`${file} → ${v.output}: Allan noise terms before and after filtering (sample rate ${num(fs)} Hz, rate unit ${unit})`];
      for (const a of axes) {
        lines.push('', `${a.column} (column ${a.index})`);
        lines.push(termsTable([['before', a.before.terms], ['after', a.after.terms]], a.waveletArw));
      }
      process.stdout.write(lines.join('\n') + '\n');
    }
  }
  note(v, `wrote ${v.output}: ${log.rows} rows, ${replacements.length} column${replacements.length === 1 ? '' : 's'} denoised`);
  return 0;
}
