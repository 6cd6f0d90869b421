//! Dynamic validation: fixed–free natural frequencies from free-vibration spectra, and energy
//! conservation of the undamped trapezoidal rule (docs/architecture.md, "Where the tests live").

mod common;
use common::*;
use drillstring::simulation::Simulation;
use drillstring::solver::HhtParams;
use drillstring::system::StringParams;
use drillstring::well::WellPath;

/// |Σ x_n w_n e^{−2πi f t_n}| with a Hann window w.
fn amplitude(x: &[f64], dt: f64, f: f64) -> f64 {
    let n = x.len();
    let (mut re, mut im) = (0.0, 0.0);
    for (k, v) in x.iter().enumerate() {
        let w = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / (n - 1) as f64).cos();
        let ph = 2.0 * std::f64::consts::PI * f * k as f64 * dt;
        re += v * w * ph.cos();
        im -= v * w * ph.sin();
    }
    (re * re + im * im).sqrt()
}

/// The two strongest spectral peaks in [f_lo, f_hi] (ascending frequency), by a dense search
/// with parabolic refinement.
fn two_peaks(signal: &[f64], dt: f64, f_lo: f64, f_hi: f64) -> [f64; 2] {
    let mean = signal.iter().sum::<f64>() / signal.len() as f64;
    let x: Vec<f64> = signal.iter().map(|v| v - mean).collect();
    let df = 0.02;
    let freqs: Vec<f64> = (0..)
        .map(|k| f_lo + k as f64 * df)
        .take_while(|f| *f <= f_hi)
        .collect();
    let amp: Vec<f64> = freqs.iter().map(|&f| amplitude(&x, dt, f)).collect();
    let mut peaks: Vec<(f64, f64)> = (1..amp.len() - 1)
        .filter(|&k| amp[k] > amp[k - 1] && amp[k] >= amp[k + 1])
        .map(|k| {
            let (a, b, c) = (amp[k - 1], amp[k], amp[k + 1]);
            let shift = 0.5 * (a - c) / (a - 2.0 * b + c);
            (freqs[k] + shift * df, b)
        })
        .collect();
    peaks.sort_by(|a, b| b.1.total_cmp(&a.1));
    let mut two = [peaks[0].0, peaks[1].0];
    two.sort_by(f64::total_cmp);
    two
}

/// Free vibration of a 100 m fixed–free pipe released from a uniform axial strain and a uniform
/// twist rate: the first two axial and torsional frequencies within 1 % of (2n − 1) c / (4 L).
fn natural_frequencies(path: &WellPath) {
    let (od, id, l) = (0.1492, 0.1274, 100.0);
    let (mut model, mut q) = uniform_model(path, tube(od, id, l, None), 5.0, weightless());
    let top = path.at(0.0);
    let (eps, twist) = (1e-4, 1e-3);
    for (i, &md) in model.string().node_md.iter().enumerate() {
        for k in 0..3 {
            q[7 * i + k] = top.position[k] + top.tangent[k] * md * (1.0 + eps);
            if i > 0 {
                q[7 * i + 4 + k] = top.tangent[k] * (1.0 + eps);
            }
        }
        q[7 * i + 3] = twist * md;
    }
    q[6] = 1.0 + eps;
    model.set_top_speed(0.0);
    let v = vec![0.0; q.len()];
    let tip = model.string().nodes() - 1;
    let (h, record_every, steps) = (2e-4, 5, 15_000);
    let mut sim = Simulation::new(model, &q, &v, HhtParams::with_alpha(0.0), h).unwrap();
    let (mut axial, mut torsion) = (Vec::new(), Vec::new());
    for k in 0..steps {
        sim.step(h).unwrap();
        if k % record_every == 0 {
            let q = sim.hht().q();
            axial.push((node_position(q, tip) - top.position).dot(&top.tangent));
            torsion.push(q[7 * tip + 3]);
        }
    }
    let dt = h * record_every as f64;
    let e: f64 = 210e9;
    let rho = 7850.0;
    let c_axial = (e / rho).sqrt();
    let c_torsion = (e / (2.0 * 1.3) / rho).sqrt();
    for (name, signal, c) in [
        ("axial", &axial, c_axial),
        ("torsional", &torsion, c_torsion),
    ] {
        let exact = [c / (4.0 * l), 3.0 * c / (4.0 * l)];
        let found = two_peaks(signal, dt, 2.0, 60.0);
        for n in 0..2 {
            let err = (found[n] - exact[n]).abs() / exact[n];
            eprintln!(
                "{name} mode {}: {:.3} Hz vs {:.3} Hz ({err:.1e})",
                n + 1,
                found[n],
                exact[n]
            );
            assert!(
                err < 0.01,
                "{name} mode {}: {} vs {}",
                n + 1,
                found[n],
                exact[n]
            );
        }
    }
}

#[test]
fn natural_frequencies_vertical() {
    natural_frequencies(&straight_path(0.0, 0.0));
}

#[test]
fn natural_frequencies_inclined_45() {
    natural_frequencies(&straight_path(45.0, 30.0));
}

#[test]
fn natural_frequencies_horizontal() {
    natural_frequencies(&straight_path(90.0, 60.0));
}

/// α = 0, no damping: a hanging 100 m pipe set swinging, spinning and stretching under gravity
/// keeps T + U + V constant to 0.1 % of its kinetic energy over 3000 steps.
#[test]
fn undamped_trapezoidal_rule_conserves_energy() {
    let path = straight_path(0.0, 0.0);
    let params = StringParams {
        rayleigh_alpha: 0.0,
        rayleigh_beta: 0.0,
        ..Default::default()
    };
    let (model, q) = uniform_model(&path, tube(0.1492, 0.1274, 100.0, Some(36.9)), 10.0, params);
    let l = 100.0;
    let mut v = vec![0.0; q.len()];
    for (i, &md) in model.string().node_md.iter().enumerate().skip(1) {
        let s = md / l;
        v[7 * i] = 0.5 * s * s; // lateral, north
        v[7 * i + 1] = -0.2 * s; // lateral, east
        v[7 * i + 2] = 0.05 * s; // axial
        v[7 * i + 3] = 20.0 * s; // twist rate
        v[7 * i + 4] = 0.5 * 2.0 * s / l; // slope rate consistent with the lateral profile
        v[7 * i + 5] = -0.2 / l;
    }
    let mut sim = Simulation::new(model, &q, &v, HhtParams::with_alpha(0.0), 5e-4).unwrap();
    let energy = |sim: &Simulation| {
        let (t, u, w) = sim.model().energies(sim.hht().q(), sim.hht().v());
        (t + u + w, t)
    };
    let (e0, t0) = energy(&sim);
    let (mut worst, mut t_max) = (0.0_f64, t0);
    for _ in 0..3000 {
        sim.step(5e-4).unwrap();
        let (e, t) = energy(&sim);
        worst = worst.max((e - e0).abs());
        t_max = t_max.max(t);
    }
    eprintln!("energy drift {worst:.3e} J of kinetic {t_max:.3e} J");
    assert!(
        worst <= 1e-3 * t_max,
        "energy drift {worst} J vs kinetic {t_max} J"
    );
}
