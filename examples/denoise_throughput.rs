//! Native figures for `benches/node-bench.mjs` (`make bench`), one JSON line each:
//!
//! - `N...`: the seed pipeline (db10, J = 5, fractal soft `denoise`), the same on the
//!   machine's threads (`denoise_parallel`, one segment per thread, at most 8) and the
//!   transform alone (packed decompose + reconstruct) on N samples, best of `repeat`
//!   wall-clock runs, timed exactly as the Node bench times the package;
//! - `--memory N`: one denoise of N samples in this fresh process, with the bytes the process
//!   touched beyond the signal (peak resident set minus the resident set just before the call,
//!   from /proc/self/status; Linux only);
//! - `--peak`: the machine's multiply-add rate on a register-only loop (AVX2 + FMA when the
//!   processor has them), the ceiling the kernels are compared with.
//!
//! `cargo run --release --example denoise_throughput -- 1048576 7200000 --peak --memory 1048576`

use gyrowave::denoise::threads::denoise_parallel;
use gyrowave::denoise::{denoise, DenoiseOptions};
use gyrowave::dwt::Dwt;
use gyrowave::synth::{synthesize, SynthParams};
use gyrowave::wavelet::Wavelet;
use std::time::Instant;

fn best<F: FnMut()>(repeat: usize, mut f: F) -> f64 {
    let mut b = f64::INFINITY;
    for _ in 0..repeat {
        let t0 = Instant::now();
        f();
        b = b.min(t0.elapsed().as_secs_f64());
    }
    b
}

/// A rate-like test signal without the synthesizer's FFT buffers (for the memory probe).
fn lcg_signal(n: usize) -> Vec<f64> {
    let mut s = 12345u64;
    (0..n)
        .map(|i| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (i as f64 * 1e-5).sin() + ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
        })
        .collect()
}

/// A field of /proc/self/status in bytes (VmRSS, VmHWM); 0 where unavailable.
fn status_bytes(field: &str) -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with(field))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok())
        })
        .map_or(0, |kb| kb * 1024)
}

fn throughput(n: usize) {
    let p = SynthParams {
        length: n,
        gamma: 1.0,
        q: 1.0,
        sigma_w2: 1.0,
        bias: 0.0,
        seed: 1,
    };
    let x = synthesize(&p).expect("valid parameters");
    let repeat = if n <= 2_000_000 { 7 } else { 3 };
    let o = DenoiseOptions::default();
    let t_denoise = best(repeat, || {
        std::hint::black_box(denoise(&x, &o).expect("denoise works on synthetic data"));
    });
    let threads = std::thread::available_parallelism().map_or(1, |p| p.get().min(8));
    let t_threads = best(repeat, || {
        std::hint::black_box(denoise_parallel(&x, &o, threads).expect("denoise works"));
    });
    let plan = Dwt::new(&Wavelet::new("db10").expect("db10"), n, 5).expect("plan");
    let t_transform = best(repeat, || {
        let mut buf = vec![0.0; plan.packed_len()];
        let mut scratch = vec![0.0; plan.packed_scratch_len()];
        plan.decompose_packed(&x, &mut buf, &mut scratch)
            .expect("decompose");
        plan.reconstruct_packed_in_place(&mut buf, &mut scratch)
            .expect("reconstruct");
        std::hint::black_box(buf);
    });
    println!(
        "{{\"n\":{n},\"seconds\":{t_denoise},\"threadSeconds\":{t_threads},\"threads\":{threads},\"transformSeconds\":{t_transform},\"repeat\":{repeat}}}"
    );
}

fn memory(n: usize) {
    let x = lcg_signal(n);
    let rss = status_bytes("VmRSS:");
    let out = denoise(&x, &DenoiseOptions::default()).expect("denoise");
    let hwm = status_bytes("VmHWM:");
    std::hint::black_box(out);
    println!(
        "{{\"memoryN\":{n},\"extraBytes\":{},\"inputBytes\":{}}}",
        hwm.saturating_sub(rss),
        8 * n
    );
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn peak_fma(iterations: usize) -> f64 {
    use std::arch::x86_64::*;
    // 10 independent accumulators of 4 lanes hide the FMA latency on two ports.
    let (a, b) = (_mm256_set1_pd(0.999_999), _mm256_set1_pd(1e-9));
    let mut acc = [_mm256_set1_pd(1.0); 10];
    for _ in 0..iterations {
        for v in acc.iter_mut() {
            *v = _mm256_fmadd_pd(*v, a, b);
        }
    }
    let mut out = [0.0f64; 4];
    let mut s = _mm256_setzero_pd();
    for v in acc {
        s = _mm256_add_pd(s, v);
    }
    _mm256_storeu_pd(out.as_mut_ptr(), s);
    out.iter().sum()
}

/// Multiply-adds per second on a register-only loop, best of 5.
fn peak() {
    let iterations = 20_000_000;
    #[cfg(target_arch = "x86_64")]
    if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
        let t = best(5, || {
            // SAFETY: the processor has AVX2 and FMA (checked just above).
            std::hint::black_box(unsafe { peak_fma(std::hint::black_box(iterations)) });
        });
        let rate = (iterations * 40) as f64 / t;
        println!("{{\"peakMaddsPerSecond\":{rate},\"peakKind\":\"AVX2+FMA, 4 lanes\"}}");
        return;
    }
    let t = best(5, || {
        let mut acc = [1.0f64; 16];
        for _ in 0..std::hint::black_box(iterations) {
            for v in acc.iter_mut() {
                *v = *v * 0.999_999 + 1e-9;
            }
        }
        std::hint::black_box(acc);
    });
    let rate = (iterations * 16) as f64 / t;
    println!("{{\"peakMaddsPerSecond\":{rate},\"peakKind\":\"portable\"}}");
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut i = 0;
    let mut any = false;
    while i < args.len() {
        match args[i].as_str() {
            "--peak" => peak(),
            "--memory" => {
                i += 1;
                memory(
                    args.get(i)
                        .and_then(|a| a.parse().ok())
                        .expect("--memory N"),
                );
            }
            a => throughput(a.parse().expect("a sample count, --peak or --memory N")),
        }
        any = true;
        i += 1;
    }
    if !any {
        throughput(1 << 20);
        throughput(7_200_000);
    }
}
