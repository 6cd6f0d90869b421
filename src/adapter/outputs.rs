//! What the FMU reads out of a run: the output table by value reference, the four sensors at
//! their measured depths, and the contact profile written at fmi2Terminate.

use super::vr;
use crate::contact::WallContact;
use crate::simulation::{Outputs, Probe, Simulation};

/// The sensor-depth parameters, in sensor order.
const SENSOR_DEPTHS: [u32; 4] = [
    vr::SENSOR_DEPTH_1,
    vr::SENSOR_DEPTH_2,
    vr::SENSOR_DEPTH_3,
    vr::SENSOR_DEPTH_4,
];

/// Sensors at sensor_depth_1..4 and their last velocities (axial, N1, N2, spin).
#[derive(Default)]
pub struct Sensors {
    probes: [Option<Probe>; 4],
    values: [[f64; 4]; 4],
}

impl Sensors {
    /// The sensors of a new run, at the depths `depth(vr)` gives for the four parameters.
    pub fn at(sim: &Simulation, depth: impl Fn(u32) -> f64) -> Sensors {
        Sensors {
            probes: SENSOR_DEPTHS.map(|r| sim.probe(depth(r))),
            values: [[f64::NAN; 4]; 4],
        }
    }

    /// Reads the sensors from the run's committed state (NaN for a depth off the string).
    pub fn read(&mut self, sim: &Simulation) {
        for (value, probe) in self.values.iter_mut().zip(&self.probes) {
            *value = probe
                .as_ref()
                .map_or([f64::NAN; 4], |p| sim.probe_velocities(p));
        }
    }
}

/// The output with value reference `r`.
pub fn value(o: &Outputs, sensors: &Sensors, r: u32) -> f64 {
    if (vr::SENSOR1_AXIAL_VELOCITY..=vr::SENSOR4_ANGULAR_VELOCITY).contains(&r) {
        let k = (r - vr::SENSOR1_AXIAL_VELOCITY) as usize;
        return sensors.values[k / 4][k % 4];
    }
    match r {
        vr::BIT_DEPTH => o.bit_depth,
        vr::BIT_AXIAL_VELOCITY => o.bit_axial_velocity,
        vr::BIT_ROTATION_ANGLE => o.bit_rotation_angle,
        vr::BIT_ANGULAR_VELOCITY => o.bit_angular_velocity,
        vr::BIT_NORTH => o.bit_north,
        vr::BIT_EAST => o.bit_east,
        vr::BIT_TVD => o.bit_tvd,
        vr::WEIGHT_ON_BIT => o.weight_on_bit,
        vr::TORQUE_ON_BIT => o.torque_on_bit,
        vr::SURFACE_TORQUE => o.surface_torque,
        vr::HOOK_LOAD => o.hook_load,
        vr::MAX_CONTACT_FORCE => o.max_contact_force,
        vr::MAX_FRICTION_FORCE => o.max_friction_force,
        vr::MAX_PENETRATION => o.max_penetration,
        vr::ROP => o.drilling.rop,
        vr::HOLE_DEPTH => o.hole_depth,
        vr::DEPTH_OF_CUT => o.drilling.depth_of_cut,
        vr::MSE => o.drilling.mse,
        vr::STICK_SLIP_INDEX => o.drilling.stick_slip_index,
        vr::FEED_VELOCITY => o.feed_velocity,
        vr::BLOCK_POSITION => o.block_position,
        vr::STEPS_TAKEN => o.steps_taken,
        vr::BIT_ON_BOTTOM => f64::from(u8::from(o.drilling.on_bottom)),
        vr::MOTOR_SPEED => o.motor.speed,
        vr::MOTOR_DIFFERENTIAL_PRESSURE => o.motor.differential_pressure,
        vr::MUD_MOTOR_TORQUE => o.motor.torque,
        _ => f64::NAN,
    }
}

/// The contact profile along the string as CSV: per contact point, its md and maxima over the
/// run (only the header without contact).
pub fn write_profile(path: &str, contact: Option<&WallContact>) -> std::io::Result<()> {
    use std::io::Write;
    let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(
        out,
        "md,max_contact_force,max_friction_force,max_penetration"
    )?;
    for (md, m) in contact.into_iter().flat_map(WallContact::maxima) {
        writeln!(out, "{md},{},{},{}", m[0], m[1], m[2])?;
    }
    out.flush()
}
