// The options shared by `estimate` and `denoise`: how to read the log, and the model.
// Each entry: the parseArgs spec and one help line stating the default and the unit.
import { number, choice, scales as parseScales } from './args.js';
import { UsageError } from './errors.js';

export const readSpec = {
  column: { type: 'string', short: 'c', multiple: true },
  'time-column': { type: 'string' },
  'no-time-column': { type: 'boolean' },
  'sample-rate': { type: 'string' },
  delimiter: { type: 'string' },
  header: { type: 'boolean' },
  'no-header': { type: 'boolean' },
  'decimal-comma': { type: 'boolean' },
  progress: { type: 'boolean' },
  quiet: { type: 'boolean', short: 'q' },
};

export const readHelp = `Reading the log (CSV, TSV, semicolon or whitespace separated; # comments; CRLF):
  -c, --column NAME|INDEX  a rate column to process, by header name or 0-based index;
                           repeat for several (default: every numeric column but time)
  --time-column NAME|INDEX the time column (default: detected by name, e.g. time, t, time_s,
                           timestamp_ms; the unit in the name gives the scale)
  --no-time-column         the log has no time column (then give --sample-rate)
  --sample-rate HZ         samples per second when there is no time column (Hz); with a time
                           column it is checked against the measured rate
  --delimiter NAME         comma, semicolon, tab or whitespace (default: detected)
  --header, --no-header    the first row is (not) a header (default: detected)
  --decimal-comma          numbers are written 1,5 (default: detected)
  --progress               report reading (and writing) progress on stderr (default: when
                           stderr is a terminal and the file is over 8 MB)
  -q, --quiet              no notes on stderr (warnings about sampling are still shown)`;

export const modelSpec = {
  wavelet: { type: 'string', short: 'w' },
  level: { type: 'string', short: 'J' },
  scales: { type: 'string' },
  method: { type: 'string' },
  'max-iterations': { type: 'string' },
  tolerance: { type: 'string' },
  detrend: { type: 'string' },
};

export const modelHelp = `The model (method.md §2–4):
  -w, --wavelet NAME       wavelet, PyWavelets' names (default db10: Daubechies-10, 20 taps)
  -J, --level J            number of levels J (default 5)
  --scales LIST            scales m fitted, 1 = coarsest .. J = finest, e.g. 2-5 or 2,3,4,5
                           (default all): leave out coarse scales of a log with real motion
  --method ml|em           ml: true maximiser of the likelihood (default); em: the seed's EM
  --max-iterations N       iteration limit, ≥ 1 (default 1000)
  --tolerance T            relative change of the log-likelihood to stop at, > 0 (default 1e-12)
  --detrend none|mean|linear  trend removed before the transform (default none)`;

/** The read options object for the wasm log reader (see index.d.ts, ReadOptions). */
export function readOptions(cmd, v) {
  if (v.header && v['no-header']) throw new UsageError('--header and --no-header exclude each other', cmd);
  if (v['time-column'] !== undefined && v['no-time-column']) {
    throw new UsageError('--time-column and --no-time-column exclude each other', cmd);
  }
  const o = {};
  if (v.column) o.columns = v.column;
  if (v['time-column'] !== undefined) o.timeColumn = v['time-column'];
  if (v['no-time-column']) o.noTimeColumn = true;
  if (v.delimiter !== undefined) {
    o.delimiter = choice(cmd, 'delimiter', v.delimiter, ['comma', 'semicolon', 'tab', 'whitespace']);
  }
  if (v.header) o.hasHeader = true;
  if (v['no-header']) o.hasHeader = false;
  if (v['decimal-comma']) o.decimalComma = true;
  return o;
}

/** The sample rate given on the command line (Hz), or undefined. */
export function sampleRate(cmd, v) {
  return number(cmd, 'sample-rate', v['sample-rate'], { min: 0, minExclusive: true });
}

/** The estimateNoise options (camelCase, as the JS API takes them). */
export function modelOptions(cmd, v) {
  const o = {};
  if (v.wavelet !== undefined) o.wavelet = v.wavelet;
  if (v.level !== undefined) o.level = number(cmd, 'level', v.level, { min: 1, integer: true });
  if (v.scales !== undefined) {
    o.scales = parseScales(cmd, v.scales);
    const J = o.level ?? 5;
    const bad = o.scales.find((m) => m < 1 || m > J);
    if (bad !== undefined) throw new UsageError(`--scales: ${bad} is not a scale of a ${J}-level transform (1 = coarsest .. ${J} = finest)`, cmd);
    if (new Set(o.scales).size !== o.scales.length) throw new UsageError(`--scales repeats a scale: ${v.scales}`, cmd);
    if (o.scales.length < 2) throw new UsageError('--scales needs at least 2 scales to fit the model', cmd);
  }
  if (v.method !== undefined) o.method = choice(cmd, 'method', v.method, ['ml', 'em']);
  if (v['max-iterations'] !== undefined) {
    o.maxIterations = number(cmd, 'max-iterations', v['max-iterations'], { min: 1, integer: true });
  }
  if (v.tolerance !== undefined) {
    o.tolerance = number(cmd, 'tolerance', v.tolerance, { min: 0, minExclusive: true });
  }
  if (v.detrend !== undefined) o.detrend = choice(cmd, 'detrend', v.detrend, ['none', 'mean', 'linear']);
  return o;
}

/** The one LOG file argument of `cmd`; a usage error when there is none or more than one. */
export function logFileArg(cmd, positionals) {
  if (positionals.length !== 1) {
    throw new UsageError(positionals.length ? `one LOG file is expected, got ${positionals.length}` : 'the LOG file is missing', cmd);
  }
  return positionals[0];
}
