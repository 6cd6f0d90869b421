//! The string's top boundary (docs/physics.md, "Equations of motion and the driven top";
//! docs/drilling.md, "The feed"): the top node turned at the top-drive speed and fed along the
//! hole axis there, and where the feed comes from: the block velocity input, or the
//! autodriller's command when it feeds.

use crate::feed::Autodriller;

/// How far the travelling block may rise above where the run started (m): one stand of three
/// 9.1 m joints pulled out of the hole; a step that would pull the block higher is refused
/// (docs/drilling.md, "Off bottom and back").
pub const MAX_PULL_UP: f64 = 30.0;

/// The top of the string: its drive and its feed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Top {
    /// Top-drive angular speed (rad/s).
    pub speed: f64,
    /// The block velocity input (m/s): the feed unless the autodriller feeds.
    pub block_velocity: f64,
    /// The autodriller input: whether the autodriller feeds, if there is one.
    pub autodriller: bool,
    /// The feed in effect along the top tangent, positive down the hole (m/s).
    feed: f64,
    /// Hole axis at the top (unit vector).
    axis: [f64; 3],
}

impl Top {
    /// At rest, on the hole axis `axis` at the top.
    pub fn new(axis: [f64; 3]) -> Self {
        Top {
            speed: 0.0,
            block_velocity: 0.0,
            autodriller: false,
            feed: 0.0,
            axis,
        }
    }

    /// The feed in effect along the top tangent (m/s).
    pub fn feed(&self) -> f64 {
        self.feed
    }

    /// Hole axis at the top.
    pub fn axis(&self) -> [f64; 3] {
        self.axis
    }

    /// The feed from its source: the autodriller's command if it is engaged, else the block
    /// velocity.
    pub fn follow(&mut self, autodriller: Option<&Autodriller>) {
        self.feed = match autodriller {
            Some(a) if self.autodriller => a.velocity,
            _ => self.block_velocity,
        };
    }

    /// Feeds at `feed` (m/s) whatever the source: the steady ROP of the start, or a restored
    /// state's feed.
    pub fn set_feed(&mut self, feed: f64) {
        self.feed = feed;
    }

    /// The top node's prescribed coordinates (position, rotation) at t + h from those at t,
    /// its velocities and zero accelerations; the slope's coordinates stay clamped.
    pub fn drive(&self, h: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64], clamped: usize) {
        for i in 0..3 {
            q[i] += self.feed * h * self.axis[i];
            v[i] = self.feed * self.axis[i];
        }
        q[3] += self.speed * h;
        v[3] = self.speed;
        v[4..clamped].fill(0.0);
        a[..clamped].fill(0.0);
    }

    /// The block's travel from `start` (the top node's start position) along the axis, positive
    /// down (m): the time integral of the feed.
    pub fn position(&self, top: [f64; 3], start: [f64; 3]) -> f64 {
        (0..3).map(|i| (top[i] - start[i]) * self.axis[i]).sum()
    }

    /// The axial force the hook carries: minus the top's reaction (rows 0–2) along the axis.
    pub fn hook_load(&self, reaction: impl Fn(usize) -> f64) -> f64 {
        -(0..3).map(|i| reaction(i) * self.axis[i]).sum::<f64>()
    }
}
