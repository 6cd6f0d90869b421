//! Kaasa et al. (2012, SPE 143097)'s three-state model of the mud circuit (docs/hydraulics.md
//! has the equations H1–H9 and their sources): the pump pressure p_p, the annulus (choke)
//! pressure p_c and the bit flow q, all pressures gauge (the atmosphere is 0):
//!
//!   (V_d/β_d) ṗ_p = q_p − q                                        (H1)
//!   (V_a/β_a) ṗ_c = q − q_choke(p_c, z) + ROP·A_hole               (H2)
//!   M q̇ = p_p − p_c − F_d(q) − F_a(q) − Δp_bit(q) − Δp_motor       (H3)
//!
//! integrated with backward Euler in substeps of at most [`MAX_SUBSTEP`], each solved exactly
//! for p_p and p_c given q and by a safeguarded Newton iteration for q.

use crate::geometry::{Assumptions, Conduit, Geometry};
use drillstring::system::GRAVITY;

/// The longest internal step (s).
pub const MAX_SUBSTEP: f64 = 1e-3;

/// The nozzles' discharge coefficient C_d (Bourgoyne et al., Applied Drilling Engineering,
/// 1986, ch. 4: 0.95 recommended).
pub const NOZZLE_DISCHARGE: f64 = 0.95;

/// Laminar Fanning friction f = k/Re: k = 16 in a pipe (Hagen–Poiseuille), 24 in an annulus
/// (the narrow-slot approximation).
const LAMINAR_PIPE: f64 = 16.0;
const LAMINAR_ANNULUS: f64 = 24.0;

/// The circuit's parameters (the FMU's parameters of the same names).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parameters {
    /// ρ (kg/m³), in the string and the annulus.
    pub mud_density: f64,
    /// μ (Pa·s), Newtonian, for the laminar friction.
    pub mud_viscosity: f64,
    /// β_d (Pa).
    pub string_bulk_modulus: f64,
    /// β_a (Pa).
    pub annulus_bulk_modulus: f64,
    /// Turbulent Fanning friction factor in the string's bore (1).
    pub string_friction_factor: f64,
    /// Turbulent Fanning friction factor in the annulus (1).
    pub annulus_friction_factor: f64,
    /// A_n, the nozzles' total flow area (m²).
    pub bit_nozzle_area: f64,
    /// K_c of the choke law (m²).
    pub choke_constant: f64,
    /// The bore taken for a solid section above the bit (m; 0: refuse one).
    pub solid_section_bore: f64,
    /// The diametral clearance below which a short entry is full-gauge (m).
    pub full_gauge_clearance: f64,
}

impl Parameters {
    /// What the geometry takes of them.
    pub fn assumptions(&self) -> Assumptions {
        Assumptions {
            solid_section_bore: self.solid_section_bore,
            full_gauge_clearance: self.full_gauge_clearance,
        }
    }
}

/// The inputs, held over a communication step.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inputs {
    /// q_p (m³/s).
    pub pump_flow_rate: f64,
    /// z (1), 0 closed to 1 open.
    pub choke_opening: f64,
    /// ROP (m/s).
    pub rop: f64,
    /// Δp_motor (Pa).
    pub motor_differential_pressure: f64,
}

/// The three states.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct State {
    /// p_p (Pa).
    pub pump_pressure: f64,
    /// p_c (Pa).
    pub choke_pressure: f64,
    /// q (m³/s).
    pub bit_flow: f64,
}

/// What the FMU reports of a state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    /// p_p (Pa).
    pub standpipe_pressure: f64,
    /// p_bit (Pa), eq. H4.
    pub bottomhole_pressure: f64,
    /// ECD (kg/m³), eq. H5.
    pub ecd: f64,
    /// q (m³/s).
    pub bit_flow_rate: f64,
    /// q_choke (m³/s).
    pub flow_out: f64,
    /// Δp_bit (Pa).
    pub bit_pressure_drop: f64,
    /// p_c (Pa).
    pub choke_pressure: f64,
}

/// The friction of one conduit: Δp = sign(q)·max(a|q|, b q²), the larger of laminar and
/// turbulent Fanning friction (eq. H6); a nozzle is b alone (eq. H7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Resistance {
    /// a = 2 k μ L / (D_h² A) (Pa·s/m³).
    pub laminar: f64,
    /// b = 2 f ρ L / (D_h A²) (Pa·s²/m⁶).
    pub turbulent: f64,
}

impl Resistance {
    /// A conduit's friction (eq. H6), laminar constant `k`, turbulent friction factor `f`.
    fn of(c: &Conduit, k: f64, f: f64, p: &Parameters) -> Resistance {
        let d = c.hydraulic_diameter;
        Resistance {
            laminar: 2.0 * k * p.mud_viscosity * c.length / (d * d * c.area),
            turbulent: 2.0 * f * p.mud_density * c.length / (d * c.area * c.area),
        }
    }

    /// The bit nozzles: Δp_bit = ρ q|q| / (2 C_d² A_n²) (eq. H7).
    fn nozzles(p: &Parameters) -> Resistance {
        let cd_a = NOZZLE_DISCHARGE * p.bit_nozzle_area;
        Resistance {
            laminar: 0.0,
            turbulent: p.mud_density / (2.0 * cd_a * cd_a),
        }
    }

    /// (Δp, dΔp/dq) at flow `q`.
    pub fn drop(&self, q: f64) -> (f64, f64) {
        let (lam, turb) = (self.laminar * q.abs(), self.turbulent * q * q);
        if lam >= turb {
            (lam.copysign(q), self.laminar)
        } else {
            (turb.copysign(q), 2.0 * self.turbulent * q.abs())
        }
    }
}

/// The summed friction of conduits in series: (Δp, dΔp/dq).
pub fn path_drop(path: &[Resistance], q: f64) -> (f64, f64) {
    path.iter().fold((0.0, 0.0), |(p, d), r| {
        let (dp, dd) = r.drop(q);
        (p + dp, d + dd)
    })
}

/// The circuit's constants, from the geometry and the parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Circuit {
    /// The string's bore, top to bit.
    pub string: Vec<Resistance>,
    /// The annulus.
    pub annulus: Vec<Resistance>,
    /// The bit's nozzles.
    pub bit: Resistance,
    /// V_d/β_d (m³/Pa).
    pub string_capacitance: f64,
    /// V_a/β_a (m³/Pa).
    pub annulus_capacitance: f64,
    /// M = ρ ∫dx/A over string and annulus (kg/m⁴).
    pub inertia: f64,
    /// ρ g TVD (Pa), the annulus's hydrostatic head at the bit.
    pub hydrostatic: f64,
    /// g TVD (m²/s²), ECD's divisor.
    pub g_tvd: f64,
    /// The hole's area at the bit (m²).
    pub bit_hole_area: f64,
    /// K_c √(2/ρ) (m³/(s·√Pa)): q_choke = this · z · √p_c.
    pub choke: f64,
}

/// p_c from backward Euler's eq. H2 given `w` = C_a/dt·p_c,old + q + ROP·A: the root of
/// C_a/dt·p + k√p = w for p ≥ 0 (a quadratic in √p), or p = w dt/C_a < 0 when nothing leaves;
/// (p_c, dp_c/dw).
fn choke_pressure(w: f64, c: f64, k: f64) -> (f64, f64) {
    if w <= 0.0 {
        return (w / c, 1.0 / c);
    }
    // s = (−k + √(k² + 4cw))/(2c), in the form without cancellation.
    let s = 2.0 * w / (k + (k * k + 4.0 * c * w).sqrt());
    (s * s, 2.0 * s / (2.0 * c * s + k))
}

impl Circuit {
    /// The circuit of a geometry with parameters `p`.
    pub fn new(g: &Geometry, p: &Parameters) -> Circuit {
        let path = |cs: &[Conduit], k: f64, f: f64| -> Vec<Resistance> {
            cs.iter().map(|c| Resistance::of(c, k, f, p)).collect()
        };
        let rho = p.mud_density;
        Circuit {
            string: path(&g.string, LAMINAR_PIPE, p.string_friction_factor),
            annulus: path(&g.annulus, LAMINAR_ANNULUS, p.annulus_friction_factor),
            bit: Resistance::nozzles(p),
            string_capacitance: g.string_volume() / p.string_bulk_modulus,
            annulus_capacitance: g.annulus_volume() / p.annulus_bulk_modulus,
            inertia: rho * g.length_over_area(),
            hydrostatic: rho * GRAVITY * g.bit_tvd,
            g_tvd: GRAVITY * g.bit_tvd,
            bit_hole_area: g.bit_hole_area,
            choke: p.choke_constant * (2.0 / rho).sqrt(),
        }
    }

    /// F_d + F_a + Δp_bit at `q`, with its derivative.
    fn friction(&self, q: f64) -> (f64, f64) {
        let (s, ds) = path_drop(&self.string, q);
        let (a, da) = path_drop(&self.annulus, q);
        let (b, db) = self.bit.drop(q);
        (s + a + b, ds + da + db)
    }

    /// The steady state at inputs `u` (H1–H3 with the rates zero): q = q_p, the choke passing
    /// q + ROP·A, p_p − p_c the friction and motor drops. A closed choke with flow into the
    /// annulus has none: the annulus then starts at 0 and its pressure builds.
    pub fn steady(&self, u: &Inputs) -> State {
        let q = u.pump_flow_rate;
        let out = q + u.rop * self.bit_hole_area;
        let k = self.choke * u.choke_opening;
        let pc = if k > 0.0 { (out / k).powi(2) } else { 0.0 };
        State {
            pump_pressure: pc + self.friction(q).0 + u.motor_differential_pressure,
            choke_pressure: pc,
            bit_flow: q,
        }
    }

    /// Advances `s` by `h` with the inputs held, in equal backward-Euler substeps of at most
    /// [`MAX_SUBSTEP`]; `s` is left as it was if a substep fails.
    pub fn step(&self, s: &mut State, u: &Inputs, h: f64) -> Result<(), String> {
        let n = (h / MAX_SUBSTEP).ceil().max(1.0);
        let dt = h / n;
        let mut x = *s;
        for _ in 0..n as u64 {
            x = self.substep(&x, u, dt)?;
        }
        *s = x;
        Ok(())
    }

    /// One backward-Euler step of H1–H3: p_p and p_c are explicit in the new q, which the
    /// residual r(q) = M(q − q_old)/dt − p_p(q) + p_c(q) + F(q) + Δp_motor (strictly
    /// increasing) fixes; Newton's steps, bisected when they leave the bracket.
    fn substep(&self, old: &State, u: &Inputs, dt: f64) -> Result<State, String> {
        let (cd, ca) = (self.string_capacitance / dt, self.annulus_capacitance / dt);
        let k = self.choke * u.choke_opening;
        let drilled = u.rop * self.bit_hole_area;
        let at = |q: f64| {
            let pp = old.pump_pressure + (u.pump_flow_rate - q) / cd;
            let (pc, dpc) = choke_pressure(ca * old.choke_pressure + q + drilled, ca, k);
            let (f, df) = self.friction(q);
            let r = self.inertia / dt * (q - old.bit_flow) - pp
                + pc
                + f
                + u.motor_differential_pressure;
            let dr = self.inertia / dt + 1.0 / cd + dpc + df;
            (
                State {
                    pump_pressure: pp,
                    choke_pressure: pc,
                    bit_flow: q,
                },
                r,
                dr,
            )
        };
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        let mut q = old.bit_flow;
        for _ in 0..NEWTON_ITERATIONS {
            let (x, r, dr) = at(q);
            let step = r / dr;
            if step.abs() <= 1e-13 * (q.abs() + 1e-3) {
                return Ok(if step == 0.0 { x } else { at(q - step).0 });
            }
            if r > 0.0 {
                hi = q;
            } else {
                lo = q;
            }
            q -= step;
            // r is increasing: a Newton step out of the bracket is bisected instead.
            if !(q > lo && q < hi) && lo.is_finite() && hi.is_finite() {
                q = 0.5 * (lo + hi);
            }
        }
        Err(format!(
            "the bit flow did not converge in {NEWTON_ITERATIONS} iterations at q = {q} m³/s"
        ))
    }

    /// The outputs at state `s` (eqs. H4, H5, H8).
    pub fn outputs(&self, s: &State, u: &Inputs) -> Outputs {
        let q = s.bit_flow;
        let bhp = s.choke_pressure + path_drop(&self.annulus, q).0 + self.hydrostatic;
        Outputs {
            standpipe_pressure: s.pump_pressure,
            bottomhole_pressure: bhp,
            ecd: bhp / self.g_tvd,
            bit_flow_rate: q,
            flow_out: self.choke * u.choke_opening * s.choke_pressure.max(0.0).sqrt(),
            bit_pressure_drop: self.bit.drop(q).0,
            choke_pressure: s.choke_pressure,
        }
    }
}

/// Newton's and bisection's iterations together, at most.
const NEWTON_ITERATIONS: usize = 100;
