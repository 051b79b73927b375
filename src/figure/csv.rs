//! CSV of the trajectories' kept histories, of the equilibria and of a Poincaré section: a
//! header line, then one row per sample; numbers in Rust's shortest round-trip form (`{}` of f64), so that reading
//! them back gives the same doubles.

use std::fmt::Write as _;

use crate::physics::{PhasePortrait, State};
use crate::sim::{DT_S, PoincareJob, Sim};

/// Header of the trajectories' CSV: the trajectory's index (its place in the sim, from 0),
/// time since its start [s], φ (continuous, turns counted) [rad], φ' [rad/s] and the energy
/// E = φ'²/2 + V(φ) of that state [1/s²].
pub const TRAJECTORIES_HEADER: &str = "index,t_s,phi_rad,dphi_rad_per_s,energy";

/// Header of the trajectories' CSV under a programme ω2(t): [`TRAJECTORIES_HEADER`]'s columns,
/// the energy that of the instantaneous potential, E = φ'²/2 + V(φ; ω2(t)) [1/s²], then the
/// support speed ω2(t) [rad/s] at the sample (t the programme's time: the trajectory's own
/// plus the tick it started at).
pub const PROGRAMME_TRAJECTORIES_HEADER: &str =
    "index,t_s,phi_rad,dphi_rad_per_s,energy,omega2_rad_per_s";

/// Header of the trajectories' CSV with a free support (physics.md §7): the index, t [s], the
/// disc's φ1 (continuous) [rad] and φ1' [rad/s], the total energy [J] (conserved), the
/// support's φ2 [rad] and φ2' [rad/s], and the conserved momentum p2 [kg m²/s].
pub const FREE_TRAJECTORIES_HEADER: &str =
    "index,t_s,phi_rad,dphi_rad_per_s,energy_j,phi2_rad,dphi2_rad_per_s,p2";

/// Header of the equilibria's CSV: φ* in [−π, π) [rad], its kind (`center`, `saddle`,
/// `degenerate`), V''(φ*) [1/s²] and E = V(φ*) [1/s²].
pub const EQUILIBRIA_HEADER: &str = "phi_rad,kind,v2,energy";

/// Header of the equilibria's CSV under a programme: those of the instantaneous potential at
/// ω2(t) (the portrait the views show), [`EQUILIBRIA_HEADER`]'s columns and that ω2(t)
/// [rad/s].
pub const PROGRAMME_EQUILIBRIA_HEADER: &str = "phi_rad,kind,v2,energy,omega2_rad_per_s";

/// Header of the equilibria's CSV with a free support: the relative equilibria of the reduced
/// system at p2 (physics.md §7) — φ1* [rad], the kind, U_eff''(φ1*) [J], U_eff(φ1*) [J], the
/// support's rate there φ2' [rad/s], and p2 [kg m²/s].
pub const FREE_EQUILIBRIA_HEADER: &str = "phi_rad,kind,u_eff_d2,energy_j,dphi2_rad_per_s,p2";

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
/// no such trajectory), with the columns of the support's motion: [`TRAJECTORIES_HEADER`]
/// at constant speed (the energy `Coefficients::energy` of the sample's state),
/// [`PROGRAMME_TRAJECTORIES_HEADER`] under a programme, [`FREE_TRAJECTORIES_HEADER`] with a
/// free support.
pub fn trajectories_csv(sim: &Sim, only: Option<usize>) -> String {
    let shown = |i: usize| only.is_none_or(|k| k == i);
    if sim.free_mode().is_some() {
        let mut out = format!("{FREE_TRAJECTORIES_HEADER}\n");
        let free = sim.trajectories().iter().filter_map(|t| t.free());
        for (i, t) in free.enumerate().filter(|(i, _)| shown(*i)) {
            let support = t.support();
            for h in t.history() {
                let y = h.state;
                // Writing to a String cannot fail.
                let _ = writeln!(
                    out,
                    "{i},{},{},{},{},{},{},{}",
                    h.t_s,
                    y.phi1_rad,
                    y.dphi1_rad_per_s,
                    support.energy_j(&y),
                    y.phi2_rad,
                    y.dphi2_rad_per_s,
                    support.p2(&y)
                );
            }
        }
        return out;
    }
    if let Some(d) = sim.driven() {
        let mut out = format!("{PROGRAMME_TRAJECTORIES_HEADER}\n");
        for (i, t) in sim
            .trajectories()
            .iter()
            .enumerate()
            .filter(|(i, _)| shown(*i))
        {
            let start_s = t.start_tick() as f64 * DT_S;
            for h in t.history() {
                let at_s = start_s + h.t_s;
                let y = State::new(h.phi_rad, h.dphi_rad_per_s);
                let _ = writeln!(
                    out,
                    "{i},{},{},{},{},{}",
                    h.t_s,
                    h.phi_rad,
                    h.dphi_rad_per_s,
                    d.energy_at(at_s, y),
                    d.omega2_at(at_s)
                );
            }
        }
        return out;
    }
    let c = sim.portrait().coefficients;
    let mut out = format!("{TRAJECTORIES_HEADER}\n");
    for (i, t) in sim
        .trajectories()
        .iter()
        .enumerate()
        .filter(|(i, _)| shown(*i))
    {
        for h in t.history() {
            let energy = c.energy(State::new(h.phi_rad, h.dphi_rad_per_s));
            let _ = writeln!(
                out,
                "{i},{},{},{},{energy}",
                h.t_s, h.phi_rad, h.dphi_rad_per_s
            );
        }
    }
    out
}

/// The equilibria of the phase plane the views show, in its order (as `gyrorotor
/// equilibria` lists them at constant speed), one row each: [`equilibria_csv`] of the
/// parameters' portrait at constant speed, of the instantaneous one under a programme
/// ([`PROGRAMME_EQUILIBRIA_HEADER`]), the reduced system's relative equilibria with a free
/// support ([`FREE_EQUILIBRIA_HEADER`]).
pub fn shown_equilibria_csv(sim: &Sim) -> String {
    if let Some(free) = sim.free_mode() {
        let r = free.reduced();
        let mut out = format!("{FREE_EQUILIBRIA_HEADER}\n");
        for e in r.equilibria().iter() {
            let _ = writeln!(
                out,
                "{},{},{},{},{},{}",
                e.phi_rad,
                e.kind.name(),
                e.u_eff_d2,
                e.energy_j,
                e.omega2_rad_per_s,
                r.p2()
            );
        }
        return out;
    }
    if sim.driven().is_some() {
        let mut out = format!("{PROGRAMME_EQUILIBRIA_HEADER}\n");
        let w = sim.portrait_omega2_rad_per_s();
        for e in sim.portrait_now().equilibria.iter() {
            let _ = writeln!(
                out,
                "{},{},{},{},{w}",
                e.phi_rad,
                e.kind.name(),
                e.v2,
                e.energy
            );
        }
        return out;
    }
    equilibria_csv(sim.portrait())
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
