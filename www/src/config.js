// The configurations the page offers: one use case per line of the README's "Choosing a
// configuration" (backed by benches/quality/RESULTS.md), each filling in the individual
// options of the "Advanced" disclosure, which the user can then override.
//
// `options` are the package's `denoise` option names and values. `level: 'max'` stands for
// the largest level the log's length allows (floor(log2 n), the most the stationary transform
// takes). A use case with a `preset` sends it to `denoise` as well, with every option of the
// Advanced disclosure on top of it (explicit options override a preset's); the preset's fit
// scales are the only part of it the disclosure does not show (see `fitScales`).

/** The options a use case sets, in the order the Advanced disclosure shows them. */
export const ADVANCED = ['rule', 'threshold', 'transform', 'mode', 'robust', 'noiseLevel', 'level'];

const SEED = { rule: 'fractal', threshold: 'soft', transform: 'dwt', mode: 'periodization', robust: false, noiseLevel: 'finest-mad', level: 5 };

export const USE_CASES = [
  {
    id: 'zhang-deng-2004',
    label: 'Reproduce Zhang & Deng 2004 (default)',
    preset: 'zhang-deng-2004',
    explain: 'The seed method: periodized DWT, J = 5, maximum-likelihood fit of 1/f + white noise, soft thresholds t_m = σ_m√(2 ln n). Use it to reproduce or compare with the paper.',
    options: { ...SEED },
  },
  {
    id: 'robust-swt-wiener',
    label: 'Log with motion, any noise mix → robust-swt-wiener (recommended)',
    preset: 'robust-swt-wiener',
    explain: 'robust-swt-sure as a pilot, then empirical Wiener gains θ̂²/(θ̂² + σ_m²) in a second (sym6) stationary transform, σ_m from the robust 1/f + white fit: 12–42 % lower error than the best PyWavelets setting of each benchmark case with motion, white, 1/f or mixed noise. About twice the time of robust-swt-sure. Needs ≥ 4096 samples.',
    options: { rule: 'wiener', threshold: 'soft', transform: 'swt', mode: 'periodization', robust: true, noiseLevel: 'model', level: 12 },
  },
  {
    id: 'robust-swt-sure',
    label: 'Log with motion, 1/f or mixed noise, faster → robust-swt-sure',
    preset: 'robust-swt-sure',
    explain: 'Stationary transform, J = 12, SureShrink with σ_m from a robust 1/f + white fit on the 8 finest scales: 7–23 % lower error than the best PyWavelets setting on such logs (RLG, FOG, most MEMS at low rates), but up to 48 % worse when white noise dominates. Needs ≥ 4096 samples.',
    options: { rule: 'sure', threshold: 'soft', transform: 'swt', mode: 'periodization', robust: true, noiseLevel: 'model', level: 12 },
  },
  {
    id: 'fractal-steps',
    label: 'No noise model, fast → swt + universal, level 12',
    explain: 'VisuShrink (t = σ√(2 ln n), σ from the finest band’s MAD) on the stationary transform at J = 12: the best single PyWavelets setting of the benchmark, with no model fitted; robust-swt-wiener does 12–42 % better on logs with motion.',
    options: { ...SEED, rule: 'universal', transform: 'swt', level: 12 },
  },
  {
    id: 'short-log',
    label: 'Short log (< 4096 samples) → swt + universal, largest level',
    explain: 'Stationary transform and VisuShrink at the largest level the length allows (floor(log₂ n)); the robust-swt presets need 2¹² samples.',
    options: { ...SEED, rule: 'universal', transform: 'swt', level: 'max' },
  },
  {
    id: 'static-log',
    label: 'Static log for bias and noise figures → Allan deviation of the raw log',
    preset: 'robust-swt-sure',
    explain: 'Read N, B and K from the raw curve of the Allan table (denoising removes the angle random walk you want to measure). To smooth the trace, robust-swt-sure ties or wins.',
    options: { rule: 'sure', threshold: 'soft', transform: 'swt', mode: 'periodization', robust: true, noiseLevel: 'model', level: 12 },
  },
  {
    id: 'ends-differ',
    label: 'Ends that differ (a drift or a rate at the end) → symmetric mode',
    explain: 'The seed method with PyWavelets’ symmetric extension instead of periodization, so the two ends are not joined; Detrend: linear (under Method) is the other remedy.',
    options: { ...SEED, mode: 'symmetric' },
  },
];

export const DEFAULT_USE_CASE = USE_CASES[0].id;

export const useCase = (id) => USE_CASES.find((u) => u.id === id) || USE_CASES[0];

/** The largest level for a log of `rows` samples (at least 1). */
export const maxLevel = (rows) => Math.max(1, Math.floor(Math.log2(Math.max(2, rows))));

/** The use case's values for the Advanced options, its `level: 'max'` resolved for `rows`. */
export function useCaseOptions(u, rows) {
  const o = { ...u.options };
  if (o.level === 'max') o.level = rows ? maxLevel(rows) : 12;
  return o;
}

/**
 * The fit scales sent with the robust-swt presets: their own are m = 5 .. 12, the eight
 * finest of J = 12. At another level the eight finest scales of that level are sent (all of
 * them below J = 8), so that overriding the level keeps the preset's meaning instead of
 * failing on scales the level does not have. `null`: the options' default (every scale).
 */
export function fitScales(preset, level) {
  if (preset !== 'robust-swt-sure' && preset !== 'robust-swt-wiener') return null;
  const first = Math.max(1, level - 7);
  return Array.from({ length: level - first + 1 }, (_, i) => first + i);
}

/** Whether `denoise` returns a fitted model for these options (else `model: null`). */
export const ruleHasModel = (o) =>
  o.rule === 'fractal' || ((o.rule === 'sure' || o.rule === 'bayes' || o.rule === 'wiener') && o.noiseLevel === 'model');
