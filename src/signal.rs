//! Signal tools for sampled outputs (docs/convergence.md): amplitude spectra, the rms above a
//! frequency, spectral peaks and the stick-slip index of a record. The studies, the benchmark
//! and the tests read the model's outputs through these.

#![deny(missing_docs)]

/// The amplitude spectrum 2|X_k|/N of x (mean removed, rectangular window) at the bins
/// f_k = k/(N dt) in [lo, hi]: (f_k, amplitude).
pub fn spectrum(x: &[f64], dt: f64, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let df = 1.0 / (n as f64 * dt);
    let (k0, k1) = (
        (lo / df).ceil() as usize,
        ((hi / df).floor() as usize).min(n / 2),
    );
    (k0.max(1)..=k1)
        .map(|k| {
            // The bin by a rotating phasor: one complex multiply per sample.
            let w = -2.0 * std::f64::consts::PI * k as f64 / n as f64;
            let (step_re, step_im) = (w.cos(), w.sin());
            let (mut c, mut s) = (1.0_f64, 0.0_f64);
            let (mut re, mut im) = (0.0, 0.0);
            for (i, &xi) in x.iter().enumerate() {
                if i % 1024 == 0 {
                    // Renormalize the phasor from the exact angle against drift.
                    let a = w * i as f64;
                    (c, s) = (a.cos(), a.sin());
                }
                re += (xi - mean) * c;
                im += (xi - mean) * s;
                (c, s) = (c * step_re - s * step_im, c * step_im + s * step_re);
            }
            (k as f64 * df, 2.0 * (re * re + im * im).sqrt() / n as f64)
        })
        .collect()
}

/// The rms of x's content above `f` (Parseval: the variance less the bins up to f).
pub fn rms_above(x: &[f64], dt: f64, f: f64) -> f64 {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let low: f64 = spectrum(x, dt, 0.0, f)
        .iter()
        .map(|(_, a)| a * a / 2.0)
        .sum();
    (var - low).max(0.0).sqrt()
}

/// The largest bin of a spectrum: (frequency, amplitude).
pub fn peak(s: &[(f64, f64)]) -> (f64, f64) {
    s.iter()
        .copied()
        .fold((0.0, f64::MIN), |m, p| if p.1 > m.1 { p } else { m })
}

/// (max − min)/(2 mean) of a bit-speed record (Simulator4nDOF's stick-slip index; the FMU's
/// own output is [`crate::indicators::SpeedWindow`]'s over a sliding window).
pub fn stick_slip_index(speed: &[f64]) -> f64 {
    let (lo, hi, sum) = speed
        .iter()
        .fold((f64::MAX, f64::MIN, 0.0), |(lo, hi, s), &w| {
            (lo.min(w), hi.max(w), s + w)
        });
    (hi - lo) / (2.0 * sum / speed.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sampled sine of amplitude A at a bin frequency shows A at that bin, and its rms A/√2
    /// above any lower frequency, none below it (Parseval).
    #[test]
    fn sine_amplitude_and_rms() {
        let (dt, n, f, a) = (1e-3, 4000, 50.0, 2.5);
        let x: Vec<f64> = (0..n)
            .map(|i| 1.0 + a * (std::f64::consts::TAU * f * i as f64 * dt).sin())
            .collect();
        let (fp, ap) = peak(&spectrum(&x, dt, 20.0, 200.0));
        assert!((fp - f).abs() < 1e-9 && (ap - a).abs() < 1e-9, "{fp} {ap}");
        assert!((rms_above(&x, dt, 20.0) - a / 2f64.sqrt()).abs() < 1e-9);
        assert!(rms_above(&x, dt, 60.0) < 1e-6);
        assert!((stick_slip_index(&x) - a).abs() < 1e-3);
    }
}
