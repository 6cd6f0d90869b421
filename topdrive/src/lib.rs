//! TopDrive.fmu: the rig's top drive for co-simulation with Drillstring.fmu. A motor inertia
//! with a torque-limited speed controller ([`drive`]): speed setpoint and the string's surface
//! torque in, the drive's speed and motor torque out. The FMI layer is the workspace's `fmi2`
//! crate; this crate holds the drive and the [`fmi2::Model`] over it, and no beam code.
//! docs/rig.md has the equations, the controllers' sources and the rig they run in.

pub mod drive;

use drive::{Controller, DriveState, TopDrive, Tuning};
use fmi2::{Error, Phase, Variable};
use std::path::Path;

// Generated from modelDescription.xml: start values are the XML's literals (one is 2π).
#[allow(clippy::approx_constant)]
mod generated {
    include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
}
pub use generated::{GUID, MODEL_IDENTIFIER, VARIABLES, vr};

fmi2::export_fmi2!(TopDriveModel);

fn start(r: u32) -> f64 {
    fmi2::start_value(VARIABLES, r)
}

/// The tuning of modelDescription.xml's start values.
pub fn default_tuning() -> Tuning {
    Tuning {
        controller: Controller::StiffPi,
        inertia: start(vr::INERTIA),
        max_torque: start(vr::MAX_TORQUE),
        kp: start(vr::KP),
        ki: start(vr::KI),
        impedance: start(vr::IMPEDANCE),
        stick_slip_frequency: start(vr::STICK_SLIP_FREQUENCY),
        apparent_inertia: start(vr::APPARENT_INERTIA),
    }
}

/// The top drive of one FMU instance: its parameters and inputs, and the drive once
/// initialized.
pub struct TopDriveModel {
    tuning: Tuning,
    setpoint: f64,
    surface_torque: f64,
    drive: Option<TopDrive>,
}

/// TopDrive's FMU state.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TopDriveState {
    tuning: Tuning,
    setpoint: f64,
    surface_torque: f64,
    drive: Option<DriveState>,
}

impl TopDriveModel {
    /// The model at modelDescription.xml's start values.
    fn fresh() -> TopDriveModel {
        TopDriveModel {
            tuning: default_tuning(),
            setpoint: start(vr::SPEED_SETPOINT),
            surface_torque: start(vr::SURFACE_TORQUE),
            drive: None,
        }
    }

    fn tuning_slot(&mut self, r: u32) -> Option<&mut f64> {
        let t = &mut self.tuning;
        Some(match r {
            vr::INERTIA => &mut t.inertia,
            vr::MAX_TORQUE => &mut t.max_torque,
            vr::KP => &mut t.kp,
            vr::KI => &mut t.ki,
            vr::IMPEDANCE => &mut t.impedance,
            vr::STICK_SLIP_FREQUENCY => &mut t.stick_slip_frequency,
            vr::APPARENT_INERTIA => &mut t.apparent_inertia,
            _ => return None,
        })
    }
}

impl fmi2::Model for TopDriveModel {
    const NAME: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;
    const VARIABLES: &'static [Variable] = VARIABLES;
    type State = TopDriveState;

    fn instantiate(_resources: Option<&Path>) -> Result<TopDriveModel, Error> {
        Ok(TopDriveModel::fresh())
    }

    fn number(&mut self, v: &Variable) -> Result<f64, Error> {
        let (w, t) = (self.setpoint, self.surface_torque);
        Ok(match v.vr {
            vr::SPEED_SETPOINT => w,
            vr::SURFACE_TORQUE => t,
            // Before initialization the drive would start steady: at the setpoint, the
            // motor carrying the load.
            vr::TOP_DRIVE_SPEED => self.drive.as_ref().map_or(w, |d| d.state.speed),
            vr::MOTOR_TORQUE => self.drive.as_ref().map_or(t, |d| d.motor_torque(w, t)),
            r => self.tuning_slot(r).map_or(f64::NAN, |x| *x),
        })
    }

    fn set_number(&mut self, v: &Variable, x: f64, _: Phase) -> Result<(), Error> {
        match v.vr {
            vr::SPEED_SETPOINT => self.setpoint = x,
            vr::SURFACE_TORQUE => self.surface_torque = x,
            r => {
                let slot = self
                    .tuning_slot(r)
                    .ok_or_else(|| Error::new(format!("{} cannot be set", v.name)))?;
                *slot = x;
            }
        }
        Ok(())
    }

    fn string(&mut self, _: &Variable) -> Result<String, Error> {
        Ok(self.tuning.controller.name().to_string())
    }

    fn set_string(&mut self, _: &Variable, text: &str) -> Result<(), Error> {
        self.tuning.controller = Controller::parse(text)?;
        Ok(())
    }

    fn initialize(&mut self, _progress: &mut dyn FnMut(&str)) -> Result<(), Error> {
        self.drive = Some(TopDrive::steady(
            self.tuning,
            self.setpoint,
            self.surface_torque,
        ));
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), Error> {
        let drive = self
            .drive
            .as_mut()
            .ok_or_else(|| Error::new("not initialized"))?;
        drive.step(self.setpoint, self.surface_torque, h);
        Ok(())
    }

    fn reset(&mut self) {
        *self = TopDriveModel::fresh();
    }

    fn save(&self) -> TopDriveState {
        TopDriveState {
            tuning: self.tuning,
            setpoint: self.setpoint,
            surface_torque: self.surface_torque,
            drive: self.drive.as_ref().map(|d| d.state),
        }
    }

    fn restore(&mut self, s: &TopDriveState) -> Result<(), Error> {
        self.tuning = s.tuning;
        self.setpoint = s.setpoint;
        self.surface_torque = s.surface_torque;
        self.drive = s
            .drive
            .map(|state| TopDrive::steady(s.tuning, state.speed, state.integral));
        Ok(())
    }
}
