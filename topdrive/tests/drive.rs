//! TopDrive against analytic results: the stiff PI's speed step response (closed form of
//! J ë + kp ė + ki e = 0), the torque limit (constant deceleration (T_max − T_s)/J), and the
//! drive's reflection of a torsional wave arriving from a uniform semi-infinite string (exact by
//! d'Alembert: T_s = ζ (ω − 2g)), against r = (ζ − Z)/(ζ + Z), ZTorque's near 0 at the design
//! frequency. Also the FMU through the layer: steps, Reset, serialized state.

use fmi2::{Call, Instance, Kind, Model, Status};
use topdrive::drive::{Controller, TopDrive, Tuning, impedance};
use topdrive::{TopDriveModel, default_tuning, vr};

fn tuning(controller: Controller) -> Tuning {
    Tuning {
        controller,
        ..default_tuning()
    }
}

fn instance() -> Instance<TopDriveModel> {
    let log = Box::new(|_: Status, _: &str, m: &str| eprintln!("{m}"));
    Instance::new("td", TopDriveModel::GUID, None, false, log).expect("instantiate")
}

fn set(inst: &mut Instance<TopDriveModel>, vrs: &[u32], xs: &[f64]) {
    assert_eq!(
        inst.set_numbers(Call::SetReal, Kind::Real, vrs, xs),
        Status::Ok
    );
}

fn get(inst: &mut Instance<TopDriveModel>, r: u32) -> f64 {
    let mut out = [0.0];
    assert_eq!(
        inst.get_numbers(Call::GetReal, Kind::Real, &[r], &mut out),
        Status::Ok
    );
    out[0]
}

#[test]
fn stiff_pi_step_response_is_the_closed_form() {
    let (j, kp, ki) = (2000.0, 6000.0, 20000.0);
    let (w0, load, dw) = (3.0, 5000.0, 0.5);
    let mut inst = instance();
    inst.enter_initialization();
    set(&mut inst, &[vr::INERTIA, vr::KP, vr::KI], &[j, kp, ki]);
    set(
        &mut inst,
        &[vr::SPEED_SETPOINT, vr::SURFACE_TORQUE],
        &[w0, load],
    );
    assert_eq!(inst.exit_initialization(), Status::Ok);
    assert_eq!(get(&mut inst, vr::MOTOR_TORQUE), load, "starts steady");
    set(&mut inst, &[vr::SPEED_SETPOINT], &[w0 + dw]);
    // e = ω_set − ω solves J ë + kp ė + ki e = 0, e(0) = Δ, ė(0) = −kp Δ / J (underdamped).
    let a = kp / (2.0 * j);
    let b = (ki / j - a * a).sqrt();
    let e = |t: f64| dw * (-a * t).exp() * ((b * t).cos() - a / b * (b * t).sin());
    let de = |t: f64| {
        dw * (-a * t).exp() * (-2.0 * a * (b * t).cos() + (a * a - b * b) / b * (b * t).sin())
    };
    let h = 0.01;
    let mut worst: f64 = 0.0;
    for k in 0..500 {
        assert_eq!(inst.do_step(k as f64 * h, h), Status::Ok);
        let t = (k + 1) as f64 * h;
        let speed = get(&mut inst, vr::TOP_DRIVE_SPEED);
        worst = worst.max((speed - (w0 + dw - e(t))).abs());
        // T_m = T_s + J ω̇ = T_s − J ė.
        let torque = get(&mut inst, vr::MOTOR_TORQUE);
        assert!(
            (torque - (load - j * de(t))).abs() < 1e-6 * load,
            "t {t}: {torque}"
        );
    }
    assert!(worst < 1e-9 * dw, "largest speed error {worst:e} rad/s");
}

#[test]
fn torque_limit_gives_the_constant_deceleration() {
    let t_max = 10e3;
    let mut d = TopDrive::steady(
        Tuning {
            max_torque: t_max,
            ..tuning(Controller::StiffPi)
        },
        3.0,
        t_max,
    );
    let j = d.tuning().inertia;
    // The load rises above the limit: the motor stays at T_max, the drive slows at
    // (T_max − T_s)/J, and the integral does not wind up.
    let load = 15e3;
    for k in 1..=100 {
        d.step(3.0, load, 0.01);
        let t = k as f64 * 0.01;
        let expected = 3.0 + (t_max - load) / j * t;
        assert!((d.state.speed - expected).abs() < 1e-12, "t {t}");
        assert_eq!(d.motor_torque(3.0, load), t_max);
        assert_eq!(d.state.integral, t_max, "wound up at t {t}");
    }
    // And in the other direction.
    d.step(3.0, -2.0 * t_max, 0.5);
    assert_eq!(d.motor_torque(3.0, -2.0 * t_max), -t_max);
}

/// |f|/|g| of a drive hit by g = A sin Ωt from a uniform string of impedance ζ: the string's
/// torque is T_s = T0 + ζ (ω − ω_set − 2g), the reflected wave f = ω − ω_set − g, its
/// amplitude fitted (sin, cos, offset, drift) over the last 100 s of 400 s.
fn simulated_reflection(tuning: Tuning, zeta: f64, omega: f64) -> f64 {
    let (w_set, t0, amp, h) = (3.0, 5000.0, 0.2, 1e-3);
    let mut d = TopDrive::steady(tuning, w_set, t0);
    let n = (400.0 / h) as usize;
    let mut normal = [[0.0; 4]; 4];
    let mut rhs = [0.0; 4];
    for k in 0..n {
        let t = k as f64 * h;
        let g = amp * (omega * t).sin();
        let dev = d.state.speed - w_set;
        d.step(w_set, t0 + zeta * (dev - 2.0 * g), h);
        let t = t + h;
        if t > 300.0 {
            let f = d.state.speed - w_set - amp * (omega * t).sin();
            let basis = [(omega * t).sin(), (omega * t).cos(), 1.0, t - 350.0];
            for r in 0..4 {
                rhs[r] += basis[r] * f;
                for c in 0..4 {
                    normal[r][c] += basis[r] * basis[c];
                }
            }
        }
    }
    let x = solve4(normal, rhs);
    x[0].hypot(x[1]) / amp
}

/// Gaussian elimination with partial pivoting for the 4 × 4 normal equations.
fn solve4(mut a: [[f64; 4]; 4], mut b: [f64; 4]) -> [f64; 4] {
    for col in 0..4 {
        let p = (col..4)
            .max_by(|&i, &k| a[i][col].abs().total_cmp(&a[k][col].abs()))
            .unwrap();
        a.swap(col, p);
        b.swap(col, p);
        let pivot = a[col];
        for row in col + 1..4 {
            let m = a[row][col] / pivot[col];
            for (x, p) in a[row].iter_mut().zip(pivot).skip(col) {
                *x -= m * p;
            }
            b[row] -= m * b[col];
        }
    }
    let mut x = [0.0; 4];
    for row in (0..4).rev() {
        let s: f64 = (row + 1..4).map(|c| a[row][c] * x[c]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    x
}

#[test]
fn reflection_of_a_torsional_wave_from_a_uniform_string() {
    let base = default_tuning();
    let zeta = base.impedance;
    let ws = base.stick_slip_frequency;
    for (c, _) in Controller::ALL {
        let t = tuning(c);
        for f in [0.5, 1.0, 2.0, 4.0] {
            let (re, im) = t.law().reflection(zeta, f * ws);
            let sim = simulated_reflection(t, zeta, f * ws);
            println!(
                "{:12} {f:3} ω_s: |r| simulated {sim:.4}, analytic {:.4}",
                c.name(),
                re.hypot(im)
            );
            assert!(
                (sim - re.hypot(im)).abs() < 0.01,
                "{c:?} at {f} ω_s: {sim} vs {re}, {im}"
            );
        }
    }
    // ZTorque absorbs the wave at its design frequency; the stiff loop reflects it.
    let z = simulated_reflection(tuning(Controller::ZTorque), zeta, ws);
    assert!(z < 0.01, "ztorque reflects {z} at the design frequency");
    let s = simulated_reflection(tuning(Controller::StiffPi), zeta, ws);
    assert!(s > 0.95, "stiff_pi reflects only {s}");
}

#[test]
fn default_impedance_is_the_papers_drill_pipe() {
    // 149.2 × 129.9 mm drill pipe (the longest section of the paper's string), steel:
    // E = 210 GPa, ν = 0.3, ρ = 7850 kg/m³.
    let g = 210e9 / (2.0 * 1.3);
    let zeta = impedance(0.1492, 0.1299, g, 7850.0);
    let given = default_tuning().impedance;
    assert!((given - zeta).abs() < 1e-3 * zeta, "{given} vs {zeta}");
    // ζ = J_p √(Gρ) with J_p = π(D⁴ − d⁴)/32, here by hand: 2.0696e-5 m⁴ × 2.5180e7.
    assert!((zeta - 2.0696e-5 * 2.5180e7).abs() < 0.05, "{zeta}");
}

#[test]
fn the_fmu_steps_resets_and_round_trips_its_state() {
    let mut inst = instance();
    assert_eq!(
        inst.set_strings(&[vr::CONTROLLER], &[Some("ztorque".into())]),
        Status::Ok
    );
    assert_eq!(
        inst.set_strings(&[vr::CONTROLLER], &[Some("pid".into())]),
        Status::Error
    );
    inst.enter_initialization();
    set(
        &mut inst,
        &[vr::SPEED_SETPOINT, vr::SURFACE_TORQUE],
        &[3.0, 6000.0],
    );
    inst.exit_initialization();
    set(&mut inst, &[vr::SURFACE_TORQUE], &[7000.0]);
    assert_eq!(inst.do_step(0.0, 0.5), Status::Ok);
    let state = inst.get_state().unwrap();
    let bytes = Instance::<TopDriveModel>::serialize(&state);
    let speed = get(&mut inst, vr::TOP_DRIVE_SPEED);
    assert!(speed < 3.0, "a rising load slows the drive: {speed}");
    assert_eq!(inst.do_step(0.5, 0.5), Status::Ok);
    let after = get(&mut inst, vr::TOP_DRIVE_SPEED);
    let restored = inst.deserialize(bytes).unwrap();
    assert_eq!(inst.set_state(&restored), Status::Ok);
    assert_eq!(get(&mut inst, vr::TOP_DRIVE_SPEED), speed);
    assert_eq!(inst.do_step(0.5, 0.5), Status::Ok);
    assert_eq!(
        get(&mut inst, vr::TOP_DRIVE_SPEED).to_bits(),
        after.to_bits()
    );
    assert_eq!(inst.reset(), Status::Ok);
    assert_eq!(inst.get_strings(&[vr::CONTROLLER]).map(|p| p.len()), Ok(1));
    assert_eq!(inst.model.save(), {
        let fresh = instance();
        fresh.model.save()
    });
}
