//! A naive oracle for the periodized DWT: the literal PyWavelets formula, O(n·L) with a
//! modulo on every tap. Written independently of src/dwt.
#![allow(dead_code)]

/// One forward level: cA[k] = Σ_j dec_lo[j] xe[(2k + F/2 − j) mod Ne] (and cD with dec_hi),
/// where xe repeats the last sample when the length is odd.
pub fn forward(x: &[f64], dec_lo: &[f64], dec_hi: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    let ne = n + n % 2;
    let xe = |t: usize| if t < n { x[t] } else { x[n - 1] };
    let f = dec_lo.len() as i64;
    let mut ca = vec![0.0; ne / 2];
    let mut cd = vec![0.0; ne / 2];
    for k in 0..ne / 2 {
        for j in 0..f {
            let t = (2 * k as i64 + f / 2 - j).rem_euclid(ne as i64) as usize;
            ca[k] += dec_lo[j as usize] * xe(t);
            cd[k] += dec_hi[j as usize] * xe(t);
        }
    }
    (ca, cd)
}

/// Multilevel forward, coarsest first: (approx, details[m − 1]).
pub fn wavedec(
    x: &[f64],
    dec_lo: &[f64],
    dec_hi: &[f64],
    level: usize,
) -> (Vec<f64>, Vec<Vec<f64>>) {
    let mut a = x.to_vec();
    let mut details = Vec::new();
    for _ in 0..level {
        let (ca, cd) = forward(&a, dec_lo, dec_hi);
        details.push(cd);
        a = ca;
    }
    details.reverse();
    (a, details)
}

/// One inverse level, the adjoint of [`forward`] (the transform is orthogonal on the
/// extended signal): out[(2k + F/2 − j) mod Ne] += dec_lo[j] cA[k] + dec_hi[j] cD[k], then the
/// extension dropped (`len` = Ne or Ne − 1 values).
pub fn inverse(ca: &[f64], cd: &[f64], dec_lo: &[f64], dec_hi: &[f64], len: usize) -> Vec<f64> {
    let ne = 2 * ca.len();
    let f = dec_lo.len() as i64;
    let mut out = vec![0.0; ne];
    for k in 0..ca.len() {
        for j in 0..f {
            let t = (2 * k as i64 + f / 2 - j).rem_euclid(ne as i64) as usize;
            out[t] += dec_lo[j as usize] * ca[k] + dec_hi[j as usize] * cd[k];
        }
    }
    out.truncate(len);
    out
}

/// Multilevel inverse of [`wavedec`]'s output for a signal of `n` samples.
pub fn waverec(
    approx: &[f64],
    details: &[Vec<f64>],
    dec_lo: &[f64],
    dec_hi: &[f64],
    n: usize,
) -> Vec<f64> {
    // lengths[j] = approximation length after j levels.
    let mut lengths = vec![n];
    for _ in 0..details.len() {
        let last = *lengths.last().unwrap();
        lengths.push(last.div_ceil(2));
    }
    let mut a = approx.to_vec();
    for (i, cd) in details.iter().enumerate() {
        let j = details.len() - i; // level of this band
        a = inverse(&a, cd, dec_lo, dec_hi, lengths[j - 1]);
    }
    a
}
