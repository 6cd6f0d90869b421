//! The start state (docs/physics.md, "The steady start" and "The start at rest"): steady
//! drilling at the inputs, found by statics from the soft-string guess, or the string released
//! at rest; and the [`Origin`] the bit's rotation, position and the hole's depth are measured
//! from.

use super::Model;
use crate::Error;
use crate::beam::NODE_DOFS;
use crate::config::StartKind;
use crate::feed::Measured;
use crate::solver::{self, Dynamics, Refresh};
use crate::well::{EllipseSearch, Vec3};

/// Where the run started: the bit law and the outputs measure the bit's rotation and axial
/// position, and the hole's depth, from there.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Origin {
    /// The bit's rotation angle at the start (rad).
    pub bit_angle: f64,
    /// The top and the bit node's positions at the start.
    pub positions: [Vec3; 2],
    /// Measured depth of the bit at the start (m).
    pub md: f64,
}

impl Model {
    /// Moves `q` (the stress-free reference coordinates) to the start configuration as `how`
    /// says and returns the start velocities. Steady: the string spinning at the top-drive
    /// speed and fed at the steady ROP, in equilibrium with gravity, wall contact and the bit's
    /// steady load; damping is frozen there. Rest: the string on the well's centre line,
    /// stretched by the soft-string tension of steady drilling so that the bit rests on bottom
    /// with the steady WOB, untwisted, every velocity zero; from t = 0 the top drive turns at
    /// its speed and the feed runs at the steady ROP.
    /// The statics' progress goes to `report`.
    pub fn initial_state(
        &mut self,
        how: StartKind,
        q: &mut [f64],
        report: &mut dyn FnMut(&str),
    ) -> Result<Vec<f64>, Error> {
        self.initial_state_with(how, q, Refresh::Loads, report)
    }

    /// [`Model::initial_state`] with the statics' iteration matrix refreshed as `refresh` says.
    pub fn initial_state_with(
        &mut self,
        how: StartKind,
        q: &mut [f64],
        refresh: Refresh,
        report: &mut dyn FnMut(&str),
    ) -> Result<Vec<f64>, Error> {
        self.steady_drilling()?;
        let untwisted: Vec<f64> = q.iter().skip(3).step_by(NODE_DOFS).copied().collect();
        self.soft_string_guess(q);
        Ok(match how {
            StartKind::Steady => {
                let v = self.steady_velocity();
                self.freeze_damping(q);
                self.steady_bit_load = true;
                // The paper's ellipse search jumps between walls, which Newton cannot follow
                // through the load steps: the equilibrium is found with the nearest wall, the
                // run goes on with the search asked for.
                let search = self.contact.as_mut().map(|c| {
                    std::mem::replace(&mut c.params.ellipse_search, EllipseSearch::Nearest)
                });
                let statics = solver::solve_statics_with(self, 0.0, q, &v, 1.0, refresh, report);
                if let (Some(c), Some(search)) = (self.contact.as_mut(), search) {
                    c.params.ellipse_search = search;
                }
                self.steady_bit_load = false;
                statics?;
                v
            }
            StartKind::Rest => {
                for (theta, &t0) in q.iter_mut().skip(3).step_by(NODE_DOFS).zip(&untwisted) {
                    *theta = t0;
                }
                vec![0.0; self.dofs()]
            }
        })
    }

    /// Makes (q0, q̇0) the start: damping frozen at q0, the [`Origin`] there, the geometry
    /// tracked from q0 and the drilling process started.
    pub fn start_at(&mut self, q0: &[f64], v0: &[f64]) {
        self.freeze_damping(q0);
        let b = self.bit_node();
        let bit = Vec3::new(q0[b], q0[b + 1], q0[b + 2]);
        let md_hint = *self.string.node_md.last().unwrap_or(&0.0);
        self.origin = Origin {
            bit_angle: q0[b + 3],
            positions: [Vec3::new(q0[0], q0[1], q0[2]), bit],
            md: self.path.project_near(&bit, md_hint),
        };
        self.begin_step(q0);
        if let Some(c) = self.contact.as_mut() {
            c.start_stick(&self.string, q0, v0);
        }
        let state = self.bit_state(q0, v0);
        if let Some(d) = self.drilling.as_mut() {
            d.start(0.0, &state);
        }
    }

    /// Starts the autodriller from the surface measurements at the start and checkpoints the
    /// drilling process: as if drilling had gone on forever at the steady state. The torque's
    /// sensitivity to the WOB is the steady TOB/WOB (the bit's radius without a WOB), the
    /// pressure's to the torque 2π/(η_t V) by \[M2\].
    pub fn start_feed(&mut self, at: &Measured) {
        let per_torque = self.string.motor().map_or(0.0, |(_, m)| {
            std::f64::consts::TAU / (m.torque_efficiency * m.displacement)
        });
        let radius = self.bit_radius();
        if let Some(d) = self.drilling.as_mut() {
            let steady = d.steady.unwrap_or_default();
            let per_wob = match steady.tob / steady.wob {
                r if r.is_finite() && r > 0.0 => r,
                _ => radius,
            };
            if let Some(a) = d.state.autodriller.as_mut() {
                a.start(at, steady.wob, steady.rop, [per_wob, per_torque]);
            }
        }
        self.checkpoint();
    }

    /// Where the run started.
    pub fn origin(&self) -> Origin {
        self.origin
    }

    /// Steady drilling at the inputs (the autodriller's setpoint, or the block velocity; the
    /// ROP mode's setpoint, the torque and pressure modes starting at the WOB setpoint): the
    /// string is fed at its ROP and statics balances its load. Below a mud motor the bit turns
    /// at the top-drive speed plus the rotor's, and the rotor at the speed at which the motor
    /// carries the bit's torque (\[M1\]–\[M2\]): found by fixed-point iteration, which contracts as
    /// the motor's speed drop is steeper than the torque's change with the speed.
    fn steady_drilling(&mut self) -> Result<(), Error> {
        let (spin, w0, mut vb) = (self.top.speed, self.wob_setpoint, self.top.block_velocity);
        let mut engaged = self.top.autodriller;
        // The ROP mode starts fed at its setpoint; the torque and pressure modes at the WOB's.
        if engaged && self.setpoints.mode == crate::feed::Mode::Rop {
            (vb, engaged) = (self.setpoints.rop, false);
        }
        let (flow, motor) = (self.flow_rate, self.string.motor().map(|(_, m)| m));
        let Some(d) = self.drilling.as_mut() else {
            return Ok(());
        };
        let rotor = |tob: f64| motor.map_or(0.0, |m| m.speed_at(flow, tob));
        let mut speed = rotor(0.0);
        let mut steady = d.steady_at(spin + speed, w0, vb, engaged)?;
        for _ in 0..100 {
            let next = rotor(steady.tob);
            if next < 0.0 {
                return Err(Error::Start(format!(
                    "the mud motor stalls: the steady torque on bit {:.0} N·m is more than it \
                     gives at flow_rate {flow} m³/s",
                    steady.tob
                )));
            }
            if (next - speed).abs() <= 1e-12 * (1.0 + next.abs()) {
                break;
            }
            speed = next;
            steady = d.steady_at(spin + speed, w0, vb, engaged)?;
        }
        self.top.set_feed(steady.rop);
        Ok(())
    }

    /// The soft-string guess for statics at the velocities v: the string stretched along its
    /// path by the tension N(s) = (buoyed weight below s along the hole axis) − WOB, and twisted
    /// by the bit torque. From the stress-free state a 6 km string has almost no lateral
    /// stiffness, and the first Newton step would throw the bit kilometres sideways.
    fn soft_string_guess(&self, q: &mut [f64]) {
        let s = &self.string;
        let n = s.nodes();
        let mean = self.drilling.as_ref().and_then(|d| d.steady);
        let wob = mean.map_or(0.0, |m| m.wob);
        // Axial force at each node from the bottom up.
        let mut tension = vec![0.0; n];
        tension[n - 1] = -wob;
        for e in (0..n - 1).rev() {
            let el = &s.elements[e];
            let t = self.path.at(s.node_md[e] + el.le / 2.0).tangent;
            let w = super::loads::buoyed_weight(s, e, &self.params);
            tension[e] = tension[e + 1] + w * el.le * t.z;
        }
        let strain = |i: usize| {
            let e = i.min(n - 2);
            tension[i] / s.elements[e].props.ea
        };
        // Stretched length of each element, and how far the stretch moves the bit.
        let stretched: Vec<f64> = (0..n - 1)
            .map(|e| s.elements[e].le * (1.0 + 0.5 * (strain(e) + strain(e + 1))))
            .collect();
        let total: f64 = stretched.iter().sum();
        let (length, _) = s.length_and_mass();
        // With the bit on bottom the top drive holds the string so that the stretched string
        // ends at the bit depth; hanging free, the top stays where it is.
        let mut md = if self.drilling.is_some() {
            s.node_md[0] - (total - length)
        } else {
            s.node_md[0]
        };
        for i in 0..n {
            if i > 0 {
                md += stretched[i - 1];
            }
            let p = self.path.at(md);
            for k in 0..3 {
                q[NODE_DOFS * i + k] = p.position[k];
                if i > 0 {
                    q[NODE_DOFS * i + 4 + k] = p.tangent[k] * (1.0 + strain(i));
                }
            }
        }
        q[6] = 1.0 + strain(0);
        if let Some(m) = mean {
            let torque = m.tob;
            for i in 1..n {
                let el = &s.elements[i - 1];
                q[NODE_DOFS * i + 3] = q[NODE_DOFS * (i - 1) + 3] - torque * el.le / el.props.gj;
            }
        }
    }

    /// The velocity field of steady drilling: every node spinning at the top-drive speed and
    /// moving down its path tangent at the feed velocity, a motor's rotor carrying the bit's
    /// steady torque.
    fn steady_velocity(&self) -> Vec<f64> {
        let mut v = vec![0.0; self.dofs()];
        for (i, &md) in self.string.node_md.iter().enumerate() {
            let t = self.path.at(md).tangent;
            for k in 0..3 {
                v[NODE_DOFS * i + k] = self.top.feed() * t[k];
            }
            v[NODE_DOFS * i + 3] = self.top.speed;
        }
        if let Some((r, motor)) = self.string.motor() {
            let tob = self
                .drilling
                .as_ref()
                .and_then(|d| d.steady)
                .map_or(0.0, |s| s.tob);
            v[r] = motor.speed_at(self.flow_rate, tob);
        }
        v
    }
}
