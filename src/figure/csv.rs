//! CSV of the trajectories' kept histories, of the equilibria and of a Poincaré section: a
//! header line, then one row per sample; numbers in Rust's shortest round-trip form (`{}` of f64), so that reading
//! them back gives the same doubles.

use std::fmt::Write as _;

use crate::physics::{PhasePortrait, State};
use crate::sim::{PoincareJob, Sim};

/// Header of the trajectories' CSV: the trajectory's index (its place in the sim, from 0),
/// time since its start [s], φ (continuous, turns counted) [rad], φ' [rad/s] and the energy
/// E = φ'²/2 + V(φ) of that state [1/s²].
pub const TRAJECTORIES_HEADER: &str = "index,t_s,phi_rad,dphi_rad_per_s,energy";

/// Header of the equilibria's CSV: φ* in [−π, π) [rad], its kind (`center`, `saddle`,
/// `degenerate`), V''(φ*) [1/s²] and E = V(φ*) [1/s²].
pub const EQUILIBRIA_HEADER: &str = "phi_rad,kind,v2,energy";

/// Header of a stroboscopic Poincaré section's CSV: the start's index, the period k (from 1),
/// the time t_k = k · 2π/Ω [s], φ wrapped into [−π, π) [rad], φ' [rad/s] and the energy of
/// the instantaneous potential there, E = φ'²/2 + V(φ; ω2(t_k)) [1/s²] (ω2(t_k) = ω2).
pub const SECTION_HEADER: &str = "start,k,t_s,phi_rad,dphi_rad_per_s,energy";

/// Which data a CSV holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DataKind {
    /// The trajectories' kept histories ([`trajectories_csv`]).
    Trajectories,
    /// The equilibria at the parameters ([`equilibria_csv`]).
    Equilibria,
    /// The Poincaré section's points ([`section_csv`]).
    Section,
}

impl DataKind {
    /// Every kind.
    pub const ALL: [Self; 3] = [Self::Trajectories, Self::Equilibria, Self::Section];

    /// The name on the command line (`trajectories`, `equilibria`, `section`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Trajectories => "trajectories",
            Self::Equilibria => "equilibria",
            Self::Section => "section",
        }
    }

    /// The kind named `name`.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }
}

/// The trajectories' kept histories, one row per kept sample, oldest first, trajectory by
/// trajectory (`only`: that trajectory alone, e.g. the selected one; nothing where there is
/// no such trajectory). The energy is `Coefficients::energy` of the sample's state.
pub fn trajectories_csv(sim: &Sim, only: Option<usize>) -> String {
    let c = sim.portrait().coefficients;
    let mut out = String::from(TRAJECTORIES_HEADER);
    out.push('\n');
    for (i, t) in sim.trajectories().iter().enumerate() {
        if only.is_some_and(|k| k != i) {
            continue;
        }
        for h in t.history() {
            let energy = c.energy(State::new(h.phi_rad, h.dphi_rad_per_s));
            // Writing to a String cannot fail.
            let _ = writeln!(
                out,
                "{i},{},{},{},{energy}",
                h.t_s, h.phi_rad, h.dphi_rad_per_s
            );
        }
    }
    out
}

/// The equilibria of the portrait, in its order (as `gyrorotor equilibria` lists them), one
/// row each.
pub fn equilibria_csv(portrait: &PhasePortrait) -> String {
    let mut out = String::from(EQUILIBRIA_HEADER);
    out.push('\n');
    for e in portrait.equilibria.iter() {
        let _ = writeln!(out, "{},{},{},{}", e.phi_rad, e.kind.name(), e.v2, e.energy);
    }
    out
}

/// The points of a Poincaré section computed so far, start by start, period by period (as
/// `gyrorotor poincare` lists them).
pub fn section_csv(job: &PoincareJob) -> String {
    let d = job.equation();
    let period_s = d.drive().period_s().unwrap_or(f64::NAN);
    let mut out = String::from(SECTION_HEADER);
    out.push('\n');
    for i in 0..job.starts().len() {
        for (k, y) in job.points(i).iter().enumerate() {
            let k = k as u64 + 1;
            let t_s = k as f64 * period_s;
            let _ = writeln!(
                out,
                "{i},{k},{t_s},{},{},{}",
                y.phi_rad,
                y.dphi_rad_per_s,
                d.energy_at(t_s, *y)
            );
        }
    }
    out
}
