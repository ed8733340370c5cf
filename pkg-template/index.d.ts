// Types of gyrowave, shared by every entry: 'gyrowave' (Node: node.js, browsers and bundlers:
// browser.js) and 'gyrowave/core' (core.js, no automatic initialisation).
//
// Conventions, as in the Rust crate:
// - Scale index m = 1 .. J: m = 1 is the coarsest detail band of a J-level decomposition,
//   m = J the finest (Wornell's convention). Arrays by scale have index m − 1.
// - Coefficients come coarsest first: PyWavelets' [cA_J, cD_J, ..., cD_1], with cA_J split off
//   as `approx`.
// - Signals are rate samples in the log's own unit (for example deg/s); variances are in that
//   unit squared. Sampling is assumed uniform: the transform works on sample index.
// - Errors: every function throws a JS `Error` whose message is the Rust message (never a
//   `WebAssembly.RuntimeError` for documented input). Unknown option keys are errors.

/** A signal: a `Float64Array` (the fast path), another numeric typed array, or numbers. */
export type Signal = Float64Array | ArrayLike<number> | Float32Array | Int32Array | Int16Array;

/** Wavelet name as PyWavelets spells it: `haar`, `db1`..`db20`, `sym2`..`sym20`, `coif1`..`coif5`. */
export type WaveletName = string;

/** The crate and package version, for example `"0.1.0"`. */
export function version(): string;

/** The names of every wavelet, family then order (`haar`, `db1`, ..., `coif5`). */
export function wavelets(): string[];

/** Options of {@link wavedec}. */
export interface WavedecOptions {
  /** Wavelet name. Default `'db10'` (Daubechies-10, 20 taps: the seed paper's). */
  wavelet?: WaveletName;
  /** Number of levels J, 1 ≤ J ≤ floor(log2 n). Default `5`. */
  level?: number;
}

/** Wavelet coefficients, coarsest first. */
export interface Coefficients {
  /** Approximation band cA_J. */
  approx: Float64Array;
  /** Detail bands: `details[m − 1]` is scale m; `details[0]` = cD_J (coarsest), `details[J − 1]` = cD_1. */
  details: Float64Array[];
  /** Notes on the plan, for example a level above PyWavelets' `dwt_max_level` (allowed). */
  warnings?: string[];
}

/**
 * Multilevel periodized DWT, equal to `pywt.wavedec(signal, wavelet, mode='periodization', level)`.
 * Odd lengths are extended by repeating the last sample at each level, as PyWavelets does.
 * @throws Error for an empty signal, a NaN or infinite sample, an unknown wavelet, a level
 *   out of range, or a signal that is not an array of numbers.
 */
export function wavedec(signal: Signal, options?: WavedecOptions): Coefficients;

/** Options of {@link waverec}. */
export interface WaverecOptions {
  /** Wavelet name. Default `'db10'`. */
  wavelet?: WaveletName;
  /** Length n of the signal to rebuild. Default: twice the finest band (give it for odd n). */
  length?: number;
}

/**
 * Inverse of {@link wavedec}: `pywt.waverec(coeffs, wavelet, mode='periodization')[:length]`.
 * @throws Error when a band does not have the length that `length` and the level imply.
 */
export function waverec(
  coeffs: { approx: Signal; details: Signal[] },
  options?: WaverecOptions,
): Float64Array;

/** Estimator method. `'ml'`: direct maximisation of the likelihood (grid over ln β, then a
 * damped Newton polish); `'em'`: Wornell–Oppenheim EM iterations (the seed's algorithm,
 * very slow to converge on real logs). */
export type Method = 'ml' | 'em';

/** What is removed before the transform: nothing, the mean, or a least-squares line. */
export type Detrend = 'none' | 'mean' | 'linear';

/** Options of {@link estimateNoise}. */
export interface EstimateOptions {
  /** Wavelet name. Default `'db10'`. */
  wavelet?: WaveletName;
  /** Number of levels J. Default `5`. */
  level?: number;
  /** Scales m (1 = coarsest .. J = finest) used by the fit. Default: all, 1..J. Leave out
   * the coarsest scales of a log with real motion in it. */
  scales?: number[];
  /** Estimator. Default `'ml'`. */
  method?: Method;
  /** Iteration limit, ≥ 1. Default `1000`. For `'ml'` it bounds the EM warm-up + Newton
   * steps (about 5 + 10 are typical); for `'em'` the EM steps, and plain EM often needs
   * 10⁴–10⁵. */
  maxIterations?: number;
  /** Stop when the relative change of L between iterations is below this, > 0. Default
   * `1e-12`. Relative to |L| of the internally normalised data, so it has no unit. */
  tolerance?: number;
  /** Detrending before the transform. Default `'none'` (the approximation band is not used
   * by the fit, so a constant bias does not matter). */
  detrend?: Detrend;
  /** Fit the model to robust per-scale variances (MAD_m / 0.6745)² instead of mean squares,
   * so motion in the log does not inflate the coarse scales; the classic fit is reported
   * beside it in `classic`. Default `false`. */
  robust?: boolean;
  /** `'dwt'` (the seed's decimated transform) or `'swt'` (stationary, translation-invariant,
   * any length ≥ 2^level, equal to `pywt.swt(norm=True)` where PyWavelets applies). Default
   * `'dwt'`. */
  transform?: Transform;
  /** Boundary handling: `'periodization'` (the seed's, default) or `'symmetric'`
   * (PyWavelets' symmetric extension, for logs whose ends differ). */
  mode?: Mode;
  /** Where the `'sure'`, `'bayes'` and `'wiener'` rules take σ_m from: `'finest-mad'` (default, one σ
   * from the finest band's MAD), `'level-mad'` (each band's MAD) or `'model'` (the fitted
   * 1/f + white model). */
  noiseLevel?: NoiseLevel;
  /** Samples per second (Hz), finite and > 0. When given, the result also has `arw`: the
   * angle random walk N = σ_w √τ0 implied by the fitted σ_w² (see
   * {@link arwFromWhiteVariance}), to set beside the Allan reading. Default: none, no `arw`. */
  sampleRate?: number;
  /** The unit of the rate samples, for `arw`. Default `'deg/s'`. Needs `sampleRate`. */
  unit?: RateUnit;
}

/** The fit at one scale. */
export interface ScaleFit {
  /** Scale index m (1 = coarsest). */
  m: number;
  /** N(m), the number of detail coefficients at this scale. */
  count: number;
  /** s_m = R_m / N(m), the mean square of the detail coefficients (unit²). */
  variance: number;
  /** σ_m² = σ² β^(−m) + σ_w², the model's variance at this scale (unit²). */
  modelVariance: number;
  /** The seed's threshold t_m = σ_m √(2 ln n) (unit). */
  threshold: number;
  /** Whether this scale took part in the fit (see `scales` in {@link EstimateOptions}). */
  used: boolean;
  /** (MAD_m / 0.6745)², the robust variance of this scale (unit²), MAD = median(|d|). */
  robustVariance: number;
}

/** The classic (mean-square) fit, reported beside a robust one. */
export interface FitSummary {
  beta: number;
  gamma: number;
  /** (unit²) */
  sigma2: number;
  /** (unit²) */
  sigmaW2: number;
  logLikelihood: number;
  converged: boolean;
  /** σ_m² of the classic fit, index m − 1 (unit²). */
  modelVariances: number[];
}

/** The fitted 1/f + white noise model (method.md §3–4). */
export interface NoiseEstimate {
  /** β = 2^γ, in [0.5, 8]. */
  beta: number;
  /** γ = log2 β, the spectral exponent of the 1/f^γ part, in [−1, 3]. */
  gamma: number;
  /** σ², the fractal part's wavelet-domain variance scale (unit²), ≥ 0. */
  sigma2: number;
  /** σ_w², the white noise variance (unit²), ≥ 0. */
  sigmaW2: number;
  /** The maximised log-likelihood L(θ). */
  logLikelihood: number;
  /** Iterations used by the maximiser. */
  iterations: number;
  /** Whether the stopping rule was met within `maxIterations`. */
  converged: boolean;
  /** Parameters that ended on an edge of their domain: a subset of 'beta', 'sigma2', 'sigmaW2'. */
  boundary: Array<'beta' | 'sigma2' | 'sigmaW2'>;
  /** Things to know (a ridge β ≈ 1, a level above dwt_max_level, ...). */
  warnings: string[];
  /** Per-scale table for every scale m = 1 .. J, index m − 1 (`used` tells which were fitted). */
  scales: ScaleFit[];
  /** The method used, `'ml'` or `'em'`. */
  method: Method;
  /** The ARW implied by `sigmaW2`, present only when `sampleRate` was given. */
  arw?: NoiseTerm;
  /** Whether the fit used robust per-scale variances (option `robust`). */
  robust: boolean;
  /** With `robust: true`, the classic fit for comparison; otherwise `null`. */
  classic: FitSummary | null;
}

/**
 * Fits σ_m² = σ² β^(−m) + σ_w² to the detail coefficients by maximum likelihood.
 * @throws Error for invalid signals or options (see {@link wavedec}).
 */
export function estimateNoise(signal: Signal, options?: EstimateOptions): NoiseEstimate;

/** Threshold rule: `'fractal'` (the seed's t_m = σ̂_m √(2 ln n) from the fitted model),
 * `'universal'` (VisuShrink: σ from the finest scale's MAD / 0.6745), `'level-mad'` (one MAD
 * σ per scale), `'sure'` (SureShrink per level), `'bayes'` (BayesShrink per level), or
 * `'wiener'`: the two-stage empirical Wiener filter (Ghael, Sayeed & Baraniuk 1997) — a
 * pilot denoising with `wienerPilot`, then every detail coefficient w of the signal times
 * θ̂² / (θ̂² + σ_m²), θ̂ the pilot's coefficient (transform `wienerWavelet`) and σ_m from
 * `noiseLevel`. MAD here is median(|d|), not centred, as PyWavelets users expect. */
export type Rule = 'fractal' | 'universal' | 'level-mad' | 'sure' | 'bayes' | 'wiener';

/** Threshold function: soft η_t(W) = sgn(W) max(|W| − t, 0), hard (keep |W| ≥ t), or
 * garrote W − t²/W for |W| > t (as `pywt.threshold`). */
export type ThresholdFunction = 'soft' | 'hard' | 'garrote';

/** Transform: decimated (`'dwt'`) or stationary (`'swt'`). */
export type Transform = 'dwt' | 'swt';

/** Boundary mode of the transform. */
export type Mode = 'periodization' | 'symmetric';

/** Noise level of the `'sure'` and `'bayes'` rules. */
export type NoiseLevel = 'finest-mad' | 'level-mad' | 'model';

/** Named configurations: `'zhang-deng-2004'` (the seed: db10, J = 5, periodization, classic
 * fit, soft fractal thresholds — the default), `'robust-swt-sure'` (db10, J = 12, SWT,
 * SURE with σ_m from a robust model fit on the finest 8 scales; needs ≥ 4096 samples; see the
 * README's quality table) and `'robust-swt-wiener'` (`rule: 'wiener'` with `robust-swt-sure`
 * as the pilot and `wienerWavelet: 'sym6'`; same needs, about twice the time). Options
 * given explicitly override the preset's. */
export type Preset = 'zhang-deng-2004' | 'robust-swt-sure' | 'robust-swt-wiener';

/** Options of {@link denoise}: those of {@link estimateNoise} (used by `rule: 'fractal'`) and: */
export interface DenoiseOptions extends EstimateOptions {
  /** Threshold function. Default `'soft'`. */
  threshold?: ThresholdFunction;
  /** Threshold rule. Default `'fractal'`. */
  rule?: Rule;
  /** `rule: 'wiener'` only: the rule of the pilot estimate (stage 1, with the same
   * `threshold`, `noiseLevel` and other options); any rule but `'wiener'`. Default `'sure'`. */
  wienerPilot?: Exclude<Rule, 'wiener'>;
  /** `rule: 'wiener'` only: the wavelet of stage 2 (the gains), e.g. `'sym8'`. Default: the
   * same as `wavelet`. */
  wienerWavelet?: string;
  /** Start from a named configuration. Default: the seed's (`'zhang-deng-2004'`). */
  preset?: Preset;
  /** Write the denoised signal into this array (a `Float64Array` of the signal's length) and
   * return it as `signal`, instead of a new array (numpy's `out=`). It may be the input itself:
   * the input is copied into the module before anything is written. On an error it is left
   * as it was. A new array of millions of samples costs the system's first touch of its
   * memory pages; reusing one saves that: 7.2M samples, 223 → 181 ms on the README's
   * machine. */
  out?: Float64Array;
}

/** The result of {@link denoise}. */
export interface Denoised {
  /** The denoised signal, same length and unit as the input. */
  signal: Float64Array;
  /** The fitted noise model (`rule: 'fractal'`), `null` for rules without a model. */
  model: NoiseEstimate | null;
  /** Threshold per scale (unit), length J, index m − 1. */
  thresholds: number[];
  /** Things to know. */
  warnings: string[];
  /** The ARW implied by the model's `sigmaW2` (of the unfiltered signal), present only when
   * `sampleRate` was given; `null` for rules without a model. */
  arw?: NoiseTerm | null;
}

/**
 * Denoises a rate log: DWT, thresholds per scale, approximation kept, inverse DWT.
 * @throws Error for invalid signals or options.
 */
export function denoise(signal: Signal, options?: DenoiseOptions): Denoised;

/** The third argument of {@link denoiseParallel}. */
export interface ParallelOptions {
  /** Worker threads, one segment each: 1 to 64. Default: the machine's available
   * parallelism, at most 8. `1` runs {@link denoise} on the calling thread. */
  threads?: number;
}

/**
 * {@link denoise} on worker threads (Node): the signal is cut into one segment per thread, each
 * transformed with a margin on both sides, the model and thresholds are decided once on the
 * assembled bands, and each thread reconstructs its own samples. The result is `denoise`'s,
 * value for value; its `signal` is a `Float64Array` over a `SharedArrayBuffer`, which the
 * threads fill directly (a few APIs refuse shared views, e.g. `TextDecoder.decode`;
 * `Float64Array.from(result.signal)` is a plain copy).
 *
 * Each thread takes at least 65 536 samples (fewer threads run on shorter signals). What the
 * segments do not cover runs `denoise` itself (and resolves to a plain array): signals shorter
 * than 131 072 samples or that are not `Float64Array`s, lengths that are not a multiple of
 * 2^J, the SWT, the symmetric mode, detrending, the `wiener` rule, and data that `denoise`
 * rescales. Calls
 * run one at a time. In browsers and from `gyrowave/core` this runs `denoise` on the calling
 * thread (in a page, run one worker per axis).
 *
 * Memory: the module keeps two shared buffers of the signal's size between calls (the
 * signal's copy for the threads and the assembled bands) until {@link closeWorkers}; each
 * thread's WebAssembly memory holds its segment (16 bytes per sample).
 * @throws (rejects with) Error for invalid signals, options or `parallel`, as `denoise`.
 */
export function denoiseParallel(
  signal: Signal,
  options?: DenoiseOptions,
  parallel?: ParallelOptions,
): Promise<Denoised>;

/** Stops {@link denoiseParallel}'s worker threads and frees its shared buffers; a later call
 * starts new ones. (Idle workers never keep a process alive, so this is optional.) */
export function closeWorkers(): Promise<void>;

/** Parameters of {@link synthesize}: rate = bias + 1/f^γ (Kasdin) + white. */
export interface SynthParams {
  /** Number of samples, 1 ≤ length ≤ 2^24. */
  length: number;
  /** Spectral exponent γ of the 1/f^γ part, in [−1, 3]. */
  gamma: number;
  /** Driving white-noise variance q of the Kasdin filter (unit²), ≥ 0. Not the model's σ²,
   * which depends on the wavelet and the level (method.md §7). */
  q: number;
  /** Variance σ_w² of the added white noise (unit²), ≥ 0. */
  sigmaW2: number;
  /** Constant added to every sample (unit). Default `0`. */
  bias?: number;
  /** Seed of the ChaCha8 generator: an integer 0 ≤ seed < 2^53, or a bigint < 2^64. The stream
   * is the same natively and in WebAssembly. */
  seed: number | bigint;
}

/** A seeded synthetic log with known parameters (Kasdin 1995). */
export function synthesize(params: SynthParams): Float64Array;

/**
 * Initialises the WebAssembly module once; later calls return at once. Needed only with
 * 'gyrowave/core'; the 'gyrowave' entry has already done it when the import resolves.
 * @param input the .wasm bytes, a compiled module, a URL or a Response; by default the
 *   `gyrowave_bg.wasm` next to the module.
 */
export function init(
  input?: BufferSource | WebAssembly.Module | URL | string | Response | Promise<Response>,
): Promise<void>;

/** Initialises synchronously from the .wasm bytes or a compiled `WebAssembly.Module`. */
export function initSync(bytes: BufferSource | WebAssembly.Module): void;

/** True once the module is initialised. */
export function isInitialised(): boolean;

/**
 * The size of the module's WebAssembly memory in bytes (0 before initialisation). It grows to
 * what the largest call so far needed and never shrinks; freed memory is reused by later calls.
 * A wasm32 module addresses at most 4 GiB: a call that would need more throws an `Error`
 * before allocating ("... need about N MiB of WebAssembly memory ...").
 */
export function memoryBytes(): number;

/** A column by 0-based index (a number) or by header name (a string; a string of digits that
 * is no header name is an index, as on the command line). */
export type ColumnRef = number | string;

/** How to read a text log. Everything is detected by default. */
export interface ReadOptions {
  /** Field separator. Default: detected from the first 64 records. */
  delimiter?: 'comma' | 'semicolon' | 'tab' | 'whitespace';
  /** Whether the first record is a header. Default: detected. */
  hasHeader?: boolean;
  /** The time column. Default: detected by name (`time`, `t`, `time_s`, `timestamp_ms`, ...;
   * the unit in the name gives `timeScale`), or column 0 of a headerless file when it
   * strictly increases. */
  timeColumn?: ColumnRef;
  /** No time column at all, not even a detected one. Default `false`. */
  noTimeColumn?: boolean;
  /** The rate columns, in this order. Default: every numeric column but the time column. */
  columns?: ColumnRef[];
  /** Numbers use a decimal comma (`1,5`). Default: detected. */
  decimalComma?: boolean;
}

/** Sampling of a time column; every count is over the n − 1 intervals. */
export interface Sampling {
  /** 1 / interval (Hz). */
  sampleRate: number;
  /** The median interval (s). */
  interval: number;
  /** Number of samples. */
  samples: number;
  /** Last time − first time (s). */
  duration: number;
  /** Intervals more than 1 % away from the median. */
  irregular: number;
  /** Intervals longer than 1.5 × the median (also counted as irregular). */
  gaps: number;
  /** The longest gap (s), 0 without gaps. */
  largestGap: number;
  /** Intervals ≤ 0: repeated or backward time stamps. */
  nonMonotonic: number;
}

/** How a log was read. */
export interface Dialect {
  delimiter: 'comma' | 'semicolon' | 'tab' | 'whitespace';
  hasHeader: boolean;
  /** The header is a `# ...` comment line (NumPy savetxt style). */
  headerInComment: boolean;
  /** 1-based line of the header, null without one. */
  headerLine: number | null;
  decimalComma: boolean;
  lineEnding: 'lf' | 'crlf' | 'cr';
  bom: boolean;
  /** Fields per row. */
  fields: number;
}

/**
 * A parsed log, held in WebAssembly memory (call `free()` when done with a large one; it is
 * also freed when garbage-collected). Array accessors copy on every call.
 * Reading errors thrown by {@link readLog} and {@link LogReader} carry `line` and `column`
 * (1-based; column 0 = the whole line).
 */
export interface ParsedLog {
  /** Column names: the header's, or `col0`, `col1`, ... without one. */
  readonly header: string[];
  /** Index in `header` of the time column, `undefined` without one. */
  readonly timeColumn: number | undefined;
  /** Seconds per unit of the time column (`time_ms` → 0.001), else 1. */
  readonly timeScale: number;
  /** Indices in `header` of the rate columns. */
  readonly rateColumns: number[];
  /** Number of data rows. */
  readonly rows: number;
  /** 1-based line of the first data row. */
  readonly dataStartLine: number;
  /** What the reader noticed (columns not read, a dropped incomplete last line, ...). */
  readonly warnings: string[];
  /** How the file was read. */
  readonly dialect: Dialect;
  /**
   * Frees the time and rate values in WebAssembly memory, keeping what `rewrite`,
   * `rewriter` and the other getters need: for long logs, once the values are copied out.
   * `timeValues`, `rateValues` and `sampling` throw afterwards.
   */
  dropValues(): void;
  /** The time column as written (× `timeScale` for seconds), `undefined` without one. */
  timeValues(): Float64Array | undefined;
  /** The values of rate column k, k = 0 .. rateColumns.length − 1. */
  rateValues(k: number): Float64Array;
  /** Sampling of the time column in seconds, `null` without a time column. */
  sampling(): Sampling | null;
  /**
   * The original file with some columns' numbers replaced (shortest round-trip text, the
   * log's decimal mark), every other byte unchanged: header, comments, line endings, other
   * columns. `column` indexes `header`; `values` has `rows` finite numbers.
   */
  rewrite(original: Uint8Array, replacements: Array<{ column: number; values: Signal }>): Uint8Array;
  /**
   * {@link ParsedLog.rewrite} in pieces, for files too large to hold twice: push the
   * original's chunks (any boundaries) and write out what each returns. Throws for the same
   * replacements `rewrite` refuses.
   */
  rewriter(replacements: Array<{ column: number; values: Signal }>): LogRewriter;
  /**
   * Options that make {@link readLog} read a file of this layout as this log was read:
   * delimiter, decimal mark, header, time and rate columns (by index), nothing detected. Use
   * them to read a rewritten file back exactly, whatever its new numbers would make detection
   * decide on odd text.
   */
  pinnedOptions(): ReadOptions;
  /** Frees the WebAssembly memory now. */
  free(): void;
}

/** The incremental form of {@link ParsedLog.rewrite}, from {@link ParsedLog.rewriter}. */
export interface LogRewriter {
  /**
   * Feeds the next chunk of the original; returns the rewritten lines it completed (possibly
   * none). Throws, with `line` and `column`, when the original does not match the log; the
   * rewriter cannot be used after an error.
   */
  push(chunk: Uint8Array | ArrayBuffer): Uint8Array;
  /** Ends the original; returns the rest. Throws when it had fewer data rows than the log. */
  finish(): Uint8Array;
  /** Frees the WebAssembly memory now (the replacement values it holds). */
  free(): void;
}

/** Reads a whole text log (CSV, TSV, semicolon or whitespace separated) from its bytes. */
export function readLog(bytes: Uint8Array | ArrayBuffer, options?: ReadOptions): ParsedLog;

/** Reads a log in chunks of any size: `push` each, then `finish`. */
export class LogReader {
  constructor(options?: ReadOptions);
  /** The file's total size in bytes, so that the columns are reserved once (optional). */
  sizeHint(totalBytes: number): void;
  /** Feeds the next chunk. Throws at the first bad line, with `line` and `column`. */
  push(chunk: Uint8Array | ArrayBuffer): void;
  /** Bytes pushed so far. */
  readonly bytesRead: number;
  /** Data rows parsed so far. */
  readonly rowsRead: number;
  /** Ends the file; the reader cannot be used afterwards. */
  finish(): ParsedLog;
  free(): void;
}

/** A plain CSV: a header row, one row per sample, shortest round-trip numbers, `\n`. */
export function writeCsv(header: string[], columns: Signal[]): Uint8Array;

/** Sampling of a time column in seconds. Throws for fewer than 2 samples. */
export function analyseTime(time: Signal): Sampling;

/** The shortest text that reads back as the same number, as the writers write it. */
export function formatNumber(x: number): string;

/** The unit of the rate samples. The noise terms are reported in data-sheet units:
 *
 * | term | `'deg/s'` or `'deg/h'` input | `'rad/s'` input |
 * |------|------------------------------|-----------------|
 * | Q quantization        | deg       | rad      |
 * | N angle random walk   | deg/√h    | rad/√s   |
 * | B bias instability    | deg/h     | rad/s    |
 * | K rate random walk    | deg/h/√h  | rad/s/√s |
 * | R rate ramp           | deg/h²    | rad/s²   |
 */
export type RateUnit = 'deg/s' | 'deg/h' | 'rad/s';

/** Averaging times: `'octave'` (m = 1, 2, 4, 8, ...), `'decade'` (m = 1, 2, 4, 10, 20, 40,
 * 100, ...), `'all'` (every m; O(n²) in total, short records only), or explicit τ in seconds,
 * each rounded to m = round(τ·fs) (ties to even, as allantools), those giving m < 1 or fewer
 * than 2 terms dropped, duplicates merged, sorted. */
export type TauSpec = 'octave' | 'decade' | 'all' | number[] | Float64Array;

/** Options of {@link allan}. */
export interface AllanOptions {
  /** Samples per second fs (Hz), finite and > 0; τ0 = 1/fs. Required. */
  sampleRate: number;
  /** Averaging times. Default `'octave'`. */
  taus?: TauSpec;
}

/** An overlapping Allan deviation curve, one entry per averaging time, τ increasing. */
export interface AllanResult {
  /** Averaging times τ = m/fs (s). */
  tau: Float64Array;
  /** Allan deviation σ(τ), in the unit of the input rate (e.g. deg/s). */
  adev: Float64Array;
  /** allantools' error bar σ(τ)/√count (unit of the rate); optimistic at large τ, as it
   * treats the overlapping terms as independent. */
  error: Float64Array;
  /** Number of terms n = N + 1 − 2m in each sum (allantools' `ns`), ≥ 2; integers stored
   * in a Float64Array. */
  count: Float64Array;
}

/**
 * The overlapping Allan deviation of rate samples, equal to
 * `allantools.oadev(signal, rate=sampleRate, data_type='freq', taus=...)`: the mean is
 * removed, θ_k = τ0 Σ Ω_i, σ²(τ) = Σ (θ_(k+2m) − 2θ_(k+m) + θ_k)² / (2τ²(N + 1 − 2m)).
 * @throws Error for a missing or invalid `sampleRate`, an unknown `taus` name, an empty or
 *   non-finite explicit list, no usable τ, fewer than 3 samples, a NaN sample, an unknown key.
 */
export function allan(signal: Signal, options: AllanOptions): AllanResult;

/** One IEEE Std 952 noise term. */
export interface NoiseTerm {
  /** The coefficient in `unit`; 0 when not `present`. */
  value: number;
  /** Its unit, e.g. `'deg/√h'` (see {@link RateUnit}). */
  unit: string;
  /** Slope readings: the τ (s) the standard reads the line at (1 s for N, 3 s for K, √3 s
   * for Q, √2 s for R) or, for B, where the minimum sits. `null` for fit terms, absent terms
   * and {@link arwFromWhiteVariance}. */
  tau: number | null;
  /** Whether the curve shows this term. */
  present: boolean;
}

/** The five terms by their usual letters. */
export interface NoiseTermSet {
  /** Angle random walk (slope −1/2: σ = N/√τ). */
  N: NoiseTerm;
  /** Bias instability (flat minimum: σ = B √(2 ln 2/π)). */
  B: NoiseTerm;
  /** Rate random walk (slope +1/2: σ = K √(τ/3)). */
  K: NoiseTerm;
  /** Quantization (slope −1: σ = √3 Q/τ). */
  Q: NoiseTerm;
  /** Rate ramp (slope +1: σ = R τ/√2). */
  R: NoiseTerm;
}

/** Options of {@link noiseTerms}. */
export interface NoiseTermsOptions {
  /** The unit of the rate the deviation was computed from. Default `'deg/s'`. */
  unit?: RateUnit;
  /** Samples per second (Hz); required when `x` is a signal, ignored otherwise. */
  sampleRate?: number;
  /** Averaging times when `x` is a signal. Default `'octave'`. An error with an Allan result. */
  taus?: TauSpec;
}

/** The noise terms read off an Allan deviation. */
export interface NoiseReport {
  /** The unit of the input rate. */
  unit: RateUnit;
  /** Classic slope readings: a line of slope −1, −1/2, 0, +1/2, +1 fitted over the run of
   * points (spanning ≥ 4× in τ) whose local log-log slope is within ±0.2 of it. */
  slope: NoiseTermSet;
  /** A weighted non-negative least-squares fit of
   * σ²(τ) = 3Q²/τ² + N²/τ + (2 ln2/π)B² + K²τ/3 + R²τ²/2 to the whole curve. */
  fit: NoiseTermSet;
  /** The fitted model's σ(τ) at each τ of the curve (unit of the rate). */
  fitCurve: Float64Array;
}

/**
 * The IEEE Std 952 / 647 noise terms: from an {@link allan} result, or from a signal (then
 * the octave Allan deviation is computed first, which needs `sampleRate`).
 * @throws Error for an unknown unit, an inconsistent Allan result, or as {@link allan}.
 */
export function noiseTerms(x: AllanResult | Signal, options?: NoiseTermsOptions): NoiseReport;

/** Options of {@link arwFromWhiteVariance}. */
export interface ArwOptions {
  /** Samples per second fs (Hz), finite and > 0. Required. */
  sampleRate: number;
  /** The unit of the rate. Default `'deg/s'`. */
  unit?: RateUnit;
}

/**
 * The angle random walk N = σ_w √τ0 = √(σ_w²/fs) of white rate noise of variance σ_w²
 * (unit², per sample), in deg/√h (deg/s, deg/h input) or rad/√s (rad/s input): the N an Allan
 * plot of that noise shows. Pass the `sigmaW2` of {@link estimateNoise} to cross-check the
 * wavelet fit against the Allan reading. `tau` is `null`; σ_w² = 0 gives an absent term.
 * @throws Error for a sigmaW2 that is not a finite number ≥ 0, or a bad `sampleRate`/`unit`.
 */
export function arwFromWhiteVariance(sigmaW2: number, options: ArwOptions): NoiseTerm;
