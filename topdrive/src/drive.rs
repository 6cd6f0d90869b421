//! The top drive: a rotating inertia J driven by a torque-limited speed controller, loaded by
//! the string's surface torque T_s (docs/rig.md has the equations and their sources).
//!
//! Every controller here makes the drive, seen from the string, an impedance
//! Z(s) = J_a s + P + I/s: an apparent inertia J_a, a damper P and a torsional spring I about
//! the speed setpoint. The motor torque that realises it (eq. R3 of docs/rig.md) is
//!
//!   T_m = T_s + (J / J_a) (P e + q − T_s),  q̇ = I e,  e = ω_set − ω,
//!
//! limited to ±T_max, so that J ω̇ = T_m − T_s reads J_a ω̇ = P e + q − T_s. With J_a = J the
//! torque feedback cancels and T_m = P e + q is a plain PI loop (`stiff_pi`, `soft_torque`);
//! `ztorque` feeds the measured torque back to make J_a small.

/// The string's torsional characteristic impedance ζ = J_p √(G ρ) of a pipe with outer and
/// inner diameters `od`, `id` (eq. R1 of docs/rig.md), J_p = π (od⁴ − id⁴)/32.
pub fn impedance(od: f64, id: f64, shear_modulus: f64, density: f64) -> f64 {
    let polar = std::f64::consts::PI * (od.powi(4) - id.powi(4)) / 32.0;
    polar * (shear_modulus * density).sqrt()
}

/// The speed controllers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Controller {
    /// A stiff PI speed loop (gains kp, ki): the drive reflects torsional waves.
    StiffPi,
    /// Kyllingstad & Nessjøen's tuned PI: P = ζ, I = ω_s² J.
    SoftTorque,
    /// Impedance matching with torque feedback: J_a, P = ζ, I = ω_s² J_a.
    ZTorque,
}

impl Controller {
    /// Every controller, by its parameter value.
    pub const ALL: [(Controller, &'static str); 3] = [
        (Controller::StiffPi, "stiff_pi"),
        (Controller::SoftTorque, "soft_torque"),
        (Controller::ZTorque, "ztorque"),
    ];

    /// The controller named `name`; the error lists the names.
    pub fn parse(name: &str) -> Result<Controller, String> {
        Controller::ALL
            .iter()
            .find(|(_, n)| *n == name)
            .map(|(c, _)| *c)
            .ok_or_else(|| {
                format!("controller {name:?} is not one of stiff_pi, soft_torque, ztorque")
            })
    }

    /// The parameter value naming the controller.
    pub fn name(self) -> &'static str {
        Controller::ALL
            .iter()
            .find(|(c, _)| *c == self)
            .map_or("", |(_, n)| n)
    }
}

/// The drive's parameters (the FMU's parameters of the same names).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tuning {
    /// The controller.
    pub controller: Controller,
    /// J (kg·m²): the drive's inertia at the quill.
    pub inertia: f64,
    /// T_max (N·m): the motor's torque limit.
    pub max_torque: f64,
    /// stiff_pi's proportional gain (N·m·s/rad).
    pub kp: f64,
    /// stiff_pi's integral gain (N·m/rad).
    pub ki: f64,
    /// ζ (N·m·s/rad): the string's impedance the soft controllers match.
    pub impedance: f64,
    /// ω_s (rad/s): the soft controllers' design frequency.
    pub stick_slip_frequency: f64,
    /// ztorque's apparent inertia J_a (kg·m²).
    pub apparent_inertia: f64,
}

/// The impedance Z(s) = J_a s + P + I/s a controller gives the drive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Law {
    /// J_a (kg·m²).
    pub apparent_inertia: f64,
    /// P (N·m·s/rad).
    pub p: f64,
    /// I (N·m/rad).
    pub i: f64,
}

impl Tuning {
    /// The controller's impedance (eq. R2 of docs/rig.md for each controller).
    pub fn law(&self) -> Law {
        let w2 = self.stick_slip_frequency.powi(2);
        match self.controller {
            Controller::StiffPi => Law {
                apparent_inertia: self.inertia,
                p: self.kp,
                i: self.ki,
            },
            Controller::SoftTorque => Law {
                apparent_inertia: self.inertia,
                p: self.impedance,
                i: w2 * self.inertia,
            },
            Controller::ZTorque => Law {
                apparent_inertia: self.apparent_inertia,
                p: self.impedance,
                i: w2 * self.apparent_inertia,
            },
        }
    }
}

impl Law {
    /// The reflection coefficient r = (ζ − Z)/(ζ + Z) at Z = Z(iω), as (re, im), of a
    /// torsional velocity wave arriving from a uniform string of impedance ζ (eq. R4).
    pub fn reflection(&self, zeta: f64, omega: f64) -> (f64, f64) {
        let (a, x) = (self.p, omega * self.apparent_inertia - self.i / omega);
        // (ζ − a − ix)/(ζ + a + ix)
        let (nr, ni, dr, di) = (zeta - a, -x, zeta + a, x);
        let d = dr * dr + di * di;
        ((nr * dr + ni * di) / d, (ni * dr - nr * di) / d)
    }
}

/// The drive's state: speed and the integral term's torque.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriveState {
    /// ω (rad/s).
    pub speed: f64,
    /// q = ∫ I e dt (N·m).
    pub integral: f64,
}

/// The longest internal step (s); shorter when the law is fast (see [`TopDrive::step`]).
const MAX_SUBSTEP: f64 = 1e-3;

/// A top drive with its controller.
#[derive(Clone, Debug, PartialEq)]
pub struct TopDrive {
    tuning: Tuning,
    law: Law,
    /// The current state.
    pub state: DriveState,
}

impl TopDrive {
    /// A drive turning steadily at `speed` against `surface_torque`: the integral carries the
    /// torque, so the motor torque equals the load and nothing accelerates.
    pub fn steady(tuning: Tuning, speed: f64, surface_torque: f64) -> TopDrive {
        TopDrive {
            law: tuning.law(),
            tuning,
            state: DriveState {
                speed,
                integral: surface_torque,
            },
        }
    }

    /// The drive's tuning.
    pub fn tuning(&self) -> &Tuning {
        &self.tuning
    }

    /// The motor torque (eq. R3, limited to ±T_max) at state `s`, setpoint and surface torque.
    pub fn motor_torque_at(&self, s: &DriveState, setpoint: f64, surface_torque: f64) -> f64 {
        let Law {
            apparent_inertia,
            p,
            ..
        } = self.law;
        let e = setpoint - s.speed;
        let wanted = surface_torque
            + self.tuning.inertia / apparent_inertia * (p * e + s.integral - surface_torque);
        wanted.clamp(-self.tuning.max_torque, self.tuning.max_torque)
    }

    /// The motor torque now.
    pub fn motor_torque(&self, setpoint: f64, surface_torque: f64) -> f64 {
        self.motor_torque_at(&self.state, setpoint, surface_torque)
    }

    /// (ω̇, q̇): J ω̇ = T_m − T_s; q̇ = I e, held while the torque is at its limit in the
    /// error's direction (anti-windup).
    fn rates(&self, s: &DriveState, setpoint: f64, surface_torque: f64) -> (f64, f64) {
        let t = self.motor_torque_at(s, setpoint, surface_torque);
        let e = setpoint - s.speed;
        let saturated = t.abs() >= self.tuning.max_torque && t.signum() == e.signum();
        let dq = if saturated { 0.0 } else { self.law.i * e };
        ((t - surface_torque) / self.tuning.inertia, dq)
    }

    /// Advances by `h` with the inputs held, in equal classical Runge–Kutta substeps no
    /// longer than 1 ms nor 1/50 of the law's fastest time constant J_a/P.
    pub fn step(&mut self, setpoint: f64, surface_torque: f64, h: f64) {
        let fastest = self.law.apparent_inertia / self.law.p.max(f64::MIN_POSITIVE);
        let n = (h / MAX_SUBSTEP.min(fastest / 50.0)).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        let f = |s: &DriveState| self.rates(s, setpoint, surface_torque);
        let at = |s: &DriveState, k: (f64, f64), c: f64| DriveState {
            speed: s.speed + c * k.0,
            integral: s.integral + c * k.1,
        };
        let mut s = self.state;
        for _ in 0..n {
            let k1 = f(&s);
            let k2 = f(&at(&s, k1, dt / 2.0));
            let k3 = f(&at(&s, k2, dt / 2.0));
            let k4 = f(&at(&s, k3, dt));
            s.speed += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            s.integral += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
        self.state = s;
    }
}
