//! The denoising-quality benchmark (issue 8): `bash benches/quality/run.sh`.
//!
//! `cargo bench --bench quality -- prepare [--dev]` writes every case (clean rate and raw
//! logs, little-endian f64) to `target/quality[-dev]/cases/` with a manifest for
//! `benches/quality/pywt_quality.py`; `... -- score [--dev]` runs every gyrowave
//! configuration, reads the PyWavelets outputs, scores everything with the same code
//! (`score.rs`) and writes `results.json` and `results.md` there, printing the markdown.

mod scenarios;
mod score;

use gyrowave::denoise::{
    denoise, DenoiseOptions, EstimateOptions, Mode, NoiseLevel, Preset, Transform, WienerOptions,
};
use gyrowave::threshold::{Rule, ThresholdFn};
use scenarios::{cases, Case, DEV_SEEDS, FS, SEEDS};
use score::{bias_instability_tau, score, Score};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The configuration named in advance as gyrowave's recommendation, chosen on the
/// `DEV_SEEDS` draws before the reported run (it is `Preset::RobustSwtWiener`; the previous
/// one, `swt/sure/model-robust/soft/J12/fit-finest-8`, is `Preset::RobustSwtSure`).
const RECOMMENDED: &str = "swt/wiener/model-robust/soft/J12/fit-finest-8/pilot-sure/w2-sym6";
/// The previous recommendation, `Preset::RobustSwtSure`.
const PREVIOUS: &str = "swt/sure/model-robust/soft/J12/fit-finest-8";

/// The levels PyWavelets runs at (the seed's J = 5, 8, and the deepest J of a gyrowave
/// configuration, so that a deeper level is not counted as a better rule).
const PYWT_LEVELS: [usize; 3] = [5, 8, 12];

struct Config {
    name: String,
    options: DenoiseOptions,
}

fn config(
    transform: Transform,
    mode: Mode,
    rule: Rule,
    noise: Option<NoiseLevel>,
    robust: bool,
    threshold: ThresholdFn,
    level: usize,
) -> Config {
    let noise_level = noise.unwrap_or_default();
    let mut name = transform.name().to_string();
    if mode == Mode::Symmetric {
        name.push_str("-sym");
    }
    write!(name, "/{}", rule.name()).unwrap();
    if rule.uses_noise_level() {
        write!(name, "/{}", noise_level.name()).unwrap();
        if noise_level == NoiseLevel::Model && robust {
            name.push_str("-robust");
        }
    } else if rule == Rule::Fractal && robust {
        name.push_str("-robust");
    }
    write!(name, "/{}/J{level}", threshold.name()).unwrap();
    Config {
        name,
        options: DenoiseOptions {
            estimate: EstimateOptions {
                level,
                transform,
                mode,
                robust,
                noise_level,
                ..Default::default()
            },
            rule,
            threshold,
            wiener: Default::default(),
        },
    }
}

/// A `wiener` configuration on the SWT at J = 12: the name is that of [`config`], then
/// `/fit-finest-8` when the model is fitted to the 8 finest scales, `/pilot-RULE` and
/// `/w2-WAVELET` (the stage-2 wavelet, db10 when absent).
fn wiener(
    noise: NoiseLevel,
    robust: bool,
    fit8: bool,
    pilot: Rule,
    threshold: ThresholdFn,
    wavelet: Option<&str>,
) -> Config {
    let level = 12;
    let p = Mode::Periodization;
    let mut c = config(
        Transform::Swt,
        p,
        Rule::Wiener,
        Some(noise),
        robust,
        threshold,
        level,
    );
    if fit8 {
        c.name.push_str("/fit-finest-8");
        c.options.estimate.scales = Some((level - 7..=level).collect());
    }
    write!(c.name, "/pilot-{}", pilot.name()).unwrap();
    if let Some(w) = wavelet {
        write!(c.name, "/w2-{w}").unwrap();
    }
    c.options.wiener = WienerOptions {
        pilot,
        wavelet: wavelet.map(str::to_string),
    };
    c
}

fn configs() -> Vec<Config> {
    use NoiseLevel::*;
    use ThresholdFn::*;
    let p = Mode::Periodization;
    let mut v = vec![Config {
        name: "zhang-deng-2004".into(),
        options: Preset::ZhangDeng2004.options(),
    }];
    for t in [Transform::Dwt, Transform::Swt] {
        for level in [5, 8] {
            for (rule, noise, robust) in [
                (Rule::Fractal, None, false),
                (Rule::Fractal, None, true),
                (Rule::Universal, None, false),
                (Rule::LevelMad, None, false),
                (Rule::Sure, Some(FinestMad), false),
                (Rule::Sure, Some(LevelMad), false),
                (Rule::Sure, Some(Model), true),
                (Rule::Bayes, Some(FinestMad), false),
                (Rule::Bayes, Some(LevelMad), false),
                (Rule::Bayes, Some(Model), false),
                (Rule::Bayes, Some(Model), true),
            ] {
                v.push(config(t, p, rule, noise, robust, Soft, level));
            }
        }
        for f in [Hard, Garrote] {
            v.push(config(t, p, Rule::Universal, None, false, f, 5));
            v.push(config(t, p, Rule::Fractal, None, true, f, 5));
            v.push(config(t, p, Rule::Bayes, Some(Model), true, f, 5));
        }
        for (rule, noise, robust) in [
            (Rule::Universal, None, false),
            (Rule::LevelMad, None, false),
            (Rule::Fractal, None, true),
            (Rule::Sure, Some(LevelMad), false),
            (Rule::Sure, Some(Model), true),
            (Rule::Bayes, Some(Model), true),
        ] {
            v.push(config(t, p, rule, noise, robust, Soft, 12));
        }
        for level in [10, 12] {
            for (rule, noise) in [
                (Rule::Fractal, None),
                (Rule::Sure, Some(Model)),
                (Rule::Bayes, Some(Model)),
            ] {
                let mut c = config(t, p, rule, noise, true, Soft, level);
                c.name.push_str("/fit-finest-8");
                c.options.estimate.scales = Some((level - 7..=level).collect());
                v.push(c);
            }
        }
        let s = Mode::Symmetric;
        v.push(config(t, s, Rule::Fractal, None, true, Soft, 5));
        v.push(config(t, s, Rule::Bayes, Some(Model), true, Soft, 5));
        v.push(config(t, s, Rule::Universal, None, false, Soft, 5));
    }
    // The two-stage empirical Wiener rule (stage 1 the pilot rule with the same noise level
    // and threshold function; stage 2 the gains, with the same or another wavelet).
    for (noise, robust, fit8) in [
        (Model, true, true),
        (FinestMad, false, false),
        (LevelMad, false, false),
    ] {
        for (pilot, f) in [
            (Rule::Sure, Soft),
            (Rule::Sure, Hard),
            (Rule::Universal, Soft),
            (Rule::Universal, Hard),
        ] {
            for w2 in [None, Some("sym8")] {
                v.push(wiener(noise, robust, fit8, pilot, f, w2));
            }
        }
    }
    for w2 in [None, Some("sym8")] {
        v.push(wiener(Model, true, true, Rule::Bayes, Soft, w2));
    }
    // Other stage-2 wavelets, and db10 after a sym8 pilot.
    for (pilot, w2) in [
        (Rule::Sure, "sym6"),
        (Rule::Sure, "sym10"),
        (Rule::Sure, "db6"),
        (Rule::Sure, "db8"),
        (Rule::Sure, "coif3"),
        (Rule::Sure, "coif5"),
        (Rule::Universal, "sym10"),
        (Rule::Universal, "coif3"),
    ] {
        v.push(wiener(Model, true, true, pilot, Soft, Some(w2)));
    }
    let mut c = wiener(Model, true, true, Rule::Sure, Soft, Some("db10"));
    c.name = c.name.replace("/w2-db10", "/w1-sym8");
    c.options.estimate.wavelet = "sym8".into();
    v.push(c);
    v.retain(|c| c.name != "dwt/fractal/soft/J5"); // the same as zhang-deng-2004
    for (name, preset) in [
        (RECOMMENDED, Preset::RobustSwtWiener),
        (PREVIOUS, Preset::RobustSwtSure),
    ] {
        let o = preset.options();
        assert!(
            v.iter().any(|c| c.name == name && c.options == o),
            "{name} is the preset {}",
            preset.name()
        );
    }
    v
}

fn root(dev: bool) -> PathBuf {
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("target");
    base.join(if dev { "quality-dev" } else { "quality" })
}

fn id(c: &Case) -> String {
    c.name.replace('/', "_")
}

fn write_f64(path: &Path, x: &[f64]) {
    let bytes: Vec<u8> = x.iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::write(path, bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
}

fn read_f64(path: &Path) -> Option<Vec<f64>> {
    let b = std::fs::read(path).ok()?;
    Some(
        b.chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect(),
    )
}

fn prepare(dev: bool) {
    let seeds = if dev { DEV_SEEDS } else { SEEDS };
    let dir = root(dev).join("cases");
    std::fs::create_dir_all(&dir).unwrap();
    let mut manifest = String::from("{\"fs\":100.0,\"levels\":[");
    manifest.push_str(
        &PYWT_LEVELS
            .iter()
            .map(|l| l.to_string())
            .collect::<Vec<_>>()
            .join(","),
    );
    manifest.push_str("],\"seeds\":[");
    manifest.push_str(&seeds.map(|s| s.to_string()).join(","));
    manifest.push_str("],\"cases\":[");
    let cs = cases();
    for (k, c) in cs.iter().enumerate() {
        write_f64(&dir.join(format!("{}_clean.bin", id(c))), &c.clean());
        for s in seeds {
            write_f64(&dir.join(format!("{}_s{s}.bin", id(c))), &c.raw(s));
        }
        if k > 0 {
            manifest.push(',');
        }
        write!(
            manifest,
            "{{\"id\":\"{}\",\"name\":\"{}\",\"length\":{}}}",
            id(c),
            c.name,
            c.length
        )
        .unwrap();
    }
    manifest.push_str("]}");
    std::fs::write(root(dev).join("cases.json"), manifest).unwrap();
    eprintln!(
        "wrote {} cases × {} seeds to {}",
        cs.len(),
        seeds.len(),
        dir.display()
    );
}

/// Mean over seeds of each score field.
fn mean(scores: &[Score]) -> Score {
    let k = scores.len() as f64;
    let avg = |f: &dyn Fn(&Score) -> f64| scores.iter().map(f).sum::<f64>() / k;
    Score {
        rmse_ratio: avg(&|s| s.rmse_ratio),
        max_event_error: scores[0]
            .max_event_error
            .map(|_| avg(&|s| s.max_event_error.unwrap_or(0.0))),
        adev_1s_ratio: avg(&|s| s.adev_1s_ratio),
        adev_bi_ratio: avg(&|s| s.adev_bi_ratio),
    }
}

struct Row {
    case: Case,
    /// config name → mean score; PyWavelets names start with `pywt:`.
    scores: BTreeMap<String, Score>,
}

fn score_case(c: &Case, seeds: &[u64], cfgs: &[Config], pywt: &[String], dir: &Path) -> Row {
    let clean = c.clean();
    let events = c.event_samples();
    let mut per: BTreeMap<String, Vec<Score>> = BTreeMap::new();
    for &s in seeds {
        let raw = c.raw(s);
        let noise: Vec<f64> = raw.iter().zip(&clean).map(|(a, b)| a - b).collect();
        let tau_bi = bias_instability_tau(&noise, FS);
        for cfg in cfgs {
            let out = denoise(&raw, &cfg.options)
                .unwrap_or_else(|e| panic!("{} on {}: {e}", cfg.name, c.name));
            let sc = score(&out.signal, &clean, &raw, &events, FS, tau_bi);
            per.entry(cfg.name.clone()).or_default().push(sc);
        }
        for p in pywt {
            let path = dir.join("pywt").join(p).join(format!("{}_s{s}.bin", id(c)));
            let Some(out) = read_f64(&path) else {
                eprintln!("missing {}", path.display());
                continue;
            };
            let sc = score(&out, &clean, &raw, &events, FS, tau_bi);
            per.entry(format!("pywt:{p}")).or_default().push(sc);
        }
    }
    Row {
        case: c.clone(),
        scores: per.into_iter().map(|(k, v)| (k, mean(&v))).collect(),
    }
}

fn pywt_configs(dir: &Path) -> Vec<String> {
    let Ok(text) = std::fs::read_to_string(dir.join("pywt").join("configs.txt")) else {
        eprintln!("no PyWavelets outputs (run benches/quality/pywt_quality.py first)");
        return vec![];
    };
    text.lines()
        .map(str::to_string)
        .filter(|l| !l.is_empty())
        .collect()
}

fn best(row: &Row, pred: impl Fn(&str) -> bool) -> Option<(&str, &Score)> {
    row.scores
        .iter()
        .filter(|(k, _)| pred(k))
        .min_by(|a, b| a.1.rmse_ratio.total_cmp(&b.1.rmse_ratio))
        .map(|(k, v)| (k.as_str(), v))
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map(|x| format!("{x:.3}")).unwrap_or_else(|| "—".into())
}

fn markdown(rows: &[Row], seeds: &[u64]) -> String {
    let mut md = String::new();
    writeln!(
        md,
        "Mean over noise draws {seeds:?} of each score (RMSE ratio = RMSE(output − clean) / RMSE(raw − clean); lower is better). \
Recommended configuration, named before this run: `{RECOMMENDED}`. Goal: it beats the best PyWavelets-based configuration by ≥ 10 % in RMSE on every dynamic case and ties (within 2 %) or wins on static ones.\n"
    )
    .unwrap();
    md.push_str("| case | seed rule | recommended | best PyWavelets | vs best PyWavelets | goal | max err at events, rec. / PyW (deg/s) | ADEV 1 s ratio, rec. / PyW | ADEV τ_BI ratio, rec. / PyW | best gyrowave |\n");
    md.push_str("| --- | ---: | ---: | --- | ---: | :---: | ---: | ---: | ---: | --- |\n");
    let mut met = 0;
    for r in rows {
        let seed = &r.scores["zhang-deng-2004"];
        let rec = &r.scores[RECOMMENDED];
        let (pn, pb) = best(r, |k| k.starts_with("pywt:")).unwrap_or(("none", rec));
        let (gn, gb) = best(r, |k| !k.starts_with("pywt:")).unwrap();
        let gain = 1.0 - rec.rmse_ratio / pb.rmse_ratio;
        let ok = if r.case.dynamic() {
            gain >= 0.10
        } else {
            gain >= -0.02
        };
        met += ok as usize;
        writeln!(
            md,
            "| {} | {:.3} | {:.3} | {:.3} `{}` | {:+.1} % | {} | {} / {} | {:.3} / {:.3} | {:.3} / {:.3} | {:.3} `{}` |",
            r.case.name,
            seed.rmse_ratio,
            rec.rmse_ratio,
            pb.rmse_ratio,
            pn.trim_start_matches("pywt:"),
            100.0 * gain,
            if ok { "yes" } else { "**no**" },
            fmt_opt(rec.max_event_error),
            fmt_opt(pb.max_event_error),
            rec.adev_1s_ratio,
            pb.adev_1s_ratio,
            rec.adev_bi_ratio,
            pb.adev_bi_ratio,
            gb.rmse_ratio,
            gn
        )
        .unwrap();
    }
    writeln!(md, "\nGoal met on {met} of {} cases.\n", rows.len()).unwrap();
    // Every configuration: RMSE ratio per case.
    md.push_str("### RMSE ratio of every configuration\n\n| configuration |");
    for r in rows {
        write!(md, " {} |", r.case.name.replace('/', " ")).unwrap();
    }
    md.push_str(" mean |\n| --- |");
    for _ in rows {
        md.push_str(" ---: |");
    }
    md.push_str(" ---: |\n");
    let names: Vec<&String> = rows[0].scores.keys().collect();
    let mut lines: Vec<(f64, String)> = names
        .iter()
        .map(|n| {
            let mut line = format!("| `{n}` |");
            let mut sum = 0.0;
            for r in rows {
                let v = r.scores.get(*n).map(|s| s.rmse_ratio).unwrap_or(f64::NAN);
                sum += v;
                write!(line, " {v:.3} |").unwrap();
            }
            let m = sum / rows.len() as f64;
            write!(line, " {m:.3} |").unwrap();
            (m, line)
        })
        .collect();
    lines.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (_, l) in lines {
        md.push_str(&l);
        md.push('\n');
    }
    md
}

fn json(rows: &[Row]) -> String {
    let mut s = String::from("{\"recommended\":\"");
    s.push_str(RECOMMENDED);
    s.push_str("\",\"cases\":[");
    for (i, r) in rows.iter().enumerate() {
        if i > 0 {
            s.push(',');
        }
        write!(
            s,
            "{{\"case\":\"{}\",\"dynamic\":{},\"scores\":{{",
            r.case.name,
            r.case.dynamic()
        )
        .unwrap();
        for (j, (k, v)) in r.scores.iter().enumerate() {
            if j > 0 {
                s.push(',');
            }
            write!(
                s,
                "\"{k}\":{{\"rmseRatio\":{},\"maxEventError\":{},\"adev1sRatio\":{},\"adevBiRatio\":{}}}",
                v.rmse_ratio,
                v.max_event_error.map(|x| x.to_string()).unwrap_or("null".into()),
                v.adev_1s_ratio,
                v.adev_bi_ratio
            )
            .unwrap();
        }
        s.push_str("}}");
    }
    s.push_str("]}");
    s
}

fn run_score(dev: bool, only: Option<&str>) {
    let seeds: Vec<u64> = if dev {
        DEV_SEEDS.to_vec()
    } else {
        SEEDS.to_vec()
    };
    let dir = root(dev);
    let mut cfgs = configs();
    if let Some(f) = only {
        cfgs.retain(|c| {
            c.name.contains(f)
                || c.name == RECOMMENDED
                || c.name == PREVIOUS
                || c.name == "zhang-deng-2004"
        });
    }
    assert!(
        cfgs.iter().any(|c| c.name == RECOMMENDED),
        "{RECOMMENDED} is not a configuration"
    );
    let pywt = pywt_configs(&dir);
    let cs = cases();
    // Two threads (the machines have 2 cores), cases dealt alternately, table order kept.
    let chunks: Vec<Vec<(usize, Case)>> = (0..2)
        .map(|k| cs.iter().cloned().enumerate().skip(k).step_by(2).collect())
        .collect();
    let mut rows: Vec<(usize, Row)> = std::thread::scope(|sc| {
        let handles: Vec<_> = chunks
            .iter()
            .map(|chunk| {
                let (cfgs, pywt, dir, seeds) = (&cfgs, &pywt, &dir, &seeds);
                sc.spawn(move || {
                    chunk
                        .iter()
                        .map(|(i, c)| {
                            eprintln!("scoring {}", c.name);
                            (*i, score_case(c, seeds, cfgs, pywt, dir))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a scoring thread panicked"))
            .collect()
    });
    rows.sort_by_key(|(i, _)| *i);
    let rows: Vec<Row> = rows.into_iter().map(|(_, r)| r).collect();
    let md = markdown(&rows, &seeds);
    std::fs::write(dir.join("results.md"), &md).unwrap();
    std::fs::write(dir.join("results.json"), json(&rows)).unwrap();
    println!("{md}");
    eprintln!("wrote {}/results.{{md,json}}", dir.display());
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let dev = args.iter().any(|a| a == "--dev");
    let only = args
        .iter()
        .position(|a| a == "--only")
        .and_then(|i| args.get(i + 1))
        .map(String::as_str);
    match args.first().map(String::as_str) {
        Some("prepare") => prepare(dev),
        Some("score") => run_score(dev, only),
        Some("configs") => configs().iter().for_each(|c| println!("{}", c.name)),
        _ => {
            eprintln!(
                "usage: cargo bench --bench quality -- prepare|score|configs [--dev] [--only TEXT]"
            );
            std::process::exit(2);
        }
    }
}
