//! The drilling process at the string's boundary (docs/drilling.md): the bit law, the hole bottom
//! it cuts, the autodriller's feed and the drilling indicators. The model evaluates the law
//! inside Newton and advances the rest once per committed step.

use crate::Error;
use crate::bit::{BitLaw, BitLoad, BitState, BitStick, Cut, Feed, Steady};
use crate::feed::{Autodriller, Measured, Setpoints};
use crate::friction::Stick;
use crate::indicators::{SpeedWindow, mechanical_specific_energy};

/// Default length of the stick-slip window (s), as Simulator4nDOF (the FMI parameter
/// `ssi_window`'s default).
pub const DEFAULT_SSI_WINDOW: f64 = crate::constants::SSI_WINDOW.start;

/// The bit on bottom with what it has cut, and the feed.
#[derive(Debug)]
pub struct Drilling {
    /// The bit–rock law.
    pub law: Box<dyn BitLaw>,
    /// Bit radius (m): the bit's area for the MSE.
    pub radius: f64,
    /// What a step changes: the cut, the bit's load, the autodriller and the speed window.
    pub state: DrillingState,
    /// Steady drilling at the start (what statics balances as a constant load).
    pub steady: Option<Steady>,
    /// Length of the stick-slip window (s).
    pub ssi_window: f64,
    /// The stick law's constants at the bit, its stick distance an angle (rad); None: the bit
    /// law's own tanh of the spin.
    pub stick: Option<Stick>,
}

/// What the drilling process carries from step to step (part of the FMU state).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DrillingState {
    /// The hole bottom cut so far.
    pub cut: Cut,
    /// The rock's load on the bit at the last committed state.
    pub load: BitLoad,
    /// The autodriller's state, if it feeds (None: the block velocity input is the feed).
    pub autodriller: Option<Autodriller>,
    /// The bit speed over the stick-slip window.
    pub speed: SpeedWindow,
    /// Under the stick law, the bit's memory.
    pub stick: Option<BitStick>,
}

impl DrillingState {
    /// Becomes a copy of `o` without allocating (the model's checkpoint and rollback).
    pub fn copy_from(&mut self, o: &DrillingState) {
        self.cut.copy_from(&o.cut);
        self.load = o.load;
        self.autodriller = o.autodriller;
        self.speed.copy_from(&o.speed);
        self.stick = o.stick;
    }

    /// Checks a saved state's layout and numbers against this one's.
    pub fn check(&self, saved: &DrillingState) -> Result<(), Error> {
        saved.cut.validate()?;
        saved.speed.validate()?;
        if saved.autodriller.is_some() != self.autodriller.is_some() {
            return Err(Error::State(
                "saved state: the autodriller setting differs".into(),
            ));
        }
        if saved.stick.is_some() != self.stick.is_some() {
            return Err(Error::State(
                "saved state: the friction law differs (friction.law)".into(),
            ));
        }
        Ok(())
    }
}

/// The drilling outputs (docs/drilling.md, "Outputs").
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DrillingOutputs {
    /// The bottom's position along the hole from the bit's start position (m).
    pub bottom: f64,
    /// Rate of penetration over the last revolution (m/s).
    pub rop: f64,
    /// Depth of cut per revolution (m).
    pub depth_of_cut: f64,
    /// Teale's mechanical specific energy (Pa).
    pub mse: f64,
    /// (ω_max − ω_min)/(2 ω_mean) of the bit speed over the window.
    pub stick_slip_index: f64,
    /// False while the bit carries no load (off bottom).
    pub on_bottom: bool,
}

impl Drilling {
    /// A bit of radius `radius` (m) drilling with `law`, fed by the block velocity; the cut and
    /// the speed window are filled by [`Drilling::start`].
    pub fn new(law: Box<dyn BitLaw>, radius: f64) -> Self {
        Drilling {
            law,
            radius,
            state: DrillingState {
                cut: Cut::steady(0.0, 0.0, 0.0, 0.0, 0.0),
                load: BitLoad::default(),
                autodriller: None,
                speed: SpeedWindow::steady(DEFAULT_SSI_WINDOW, 0.0),
                stick: None,
            },
            steady: None,
            ssi_window: DEFAULT_SSI_WINDOW,
            stick: None,
        }
    }

    /// Steady drilling at the inputs: at the WOB setpoint under the autodriller if `engaged`,
    /// else at the block velocity (or, for a law that cannot drill at a rate, a force law, at
    /// the other).
    pub fn steady_at(
        &mut self,
        spin: f64,
        wob_setpoint: f64,
        block_velocity: f64,
        engaged: bool,
    ) -> Result<Steady, Error> {
        let engaged = engaged && self.state.autodriller.is_some();
        if !engaged && block_velocity < 0.0 {
            return Err(Error::Start(format!(
                "no steady drilling at block_velocity {block_velocity} m/s: the steady start \
                 drills, so the block must feed down (block_velocity >= 0); pick up after the \
                 start"
            )));
        }
        let law = &self.law;
        let wanted = if engaged {
            Feed::Wob(wob_setpoint)
        } else {
            Feed::Rop(block_velocity)
        };
        let steady = law
            .steady(wanted, spin, wob_setpoint)
            .or_else(|| law.steady(Feed::Rop(block_velocity), spin, wob_setpoint))
            .or_else(|| law.steady(Feed::Wob(wob_setpoint), spin, wob_setpoint))
            .ok_or_else(|| {
                Error::Start(format!(
                    "no steady drilling at block_velocity {block_velocity} m/s with the bit turning at {spin} rad/s"
                ))
            })?;
        self.steady = Some(steady);
        Ok(steady)
    }

    /// Fills the memory for steady drilling from the start state s at time t0 (the bottom where
    /// the law puts it, the history a helix at the steady ROP, the speed window constant).
    pub fn start(&mut self, t0: f64, s: &BitState) {
        let steady = self.steady.unwrap_or_default();
        let bottom = s.position + self.law.start_bottom(&steady);
        let st = &mut self.state;
        st.cut = Cut::steady(t0, s.angle, bottom, steady.depth, s.spin);
        st.speed = SpeedWindow::steady(self.ssi_window, s.spin);
        // Under the stick law a turning bit starts sliding, a bit at rest stuck.
        st.stick = self.stick.map(|_| BitStick {
            angle: s.angle,
            slip: if s.spin == 0.0 { 0.0 } else { s.spin.signum() },
            stuck: s.spin == 0.0,
        });
        let s = BitState {
            stick: self.stick.zip(st.stick),
            ..*s
        };
        st.load = self.law.load(&st.cut, &s);
    }

    /// After a committed step of length h ending at t in state s: the bottom advances, the
    /// speed window and the autodriller take their samples (`released`: the feed in effect
    /// while the autodriller is released).
    pub fn end_step(
        &mut self,
        t: f64,
        h: f64,
        s: &BitState,
        measured: &Measured,
        target: (f64, &Setpoints),
        released: Option<f64>,
    ) {
        let st = &mut self.state;
        st.load = self.law.load(&st.cut, s);
        let bottom = self.law.bottom_after(&st.cut, h, s, &st.load);
        st.cut.commit(t, s.angle, bottom);
        st.speed.push(h, s.spin);
        if let Some((slip, stuck)) = s.stick_slip() {
            st.stick = Some(BitStick {
                angle: s.angle,
                slip,
                stuck,
            });
        }
        let off_bottom = st.load.wob <= 0.0;
        if let Some(a) = st.autodriller.as_mut() {
            a.update(h, measured, target, off_bottom, released);
        }
    }

    /// The outputs at state s.
    pub fn outputs(&self, s: &BitState) -> DrillingOutputs {
        let st = &self.state;
        let rop = st.cut.rop();
        DrillingOutputs {
            bottom: st.cut.bottom(),
            rop,
            depth_of_cut: self.law.depth_of_cut(&st.cut, s),
            mse: mechanical_specific_energy(st.load.wob, st.load.tob, s.spin, rop, self.radius),
            stick_slip_index: st.speed.stick_slip_index(),
            on_bottom: st.load.wob > 0.0,
        }
    }
}
