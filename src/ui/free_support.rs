//! The free support in the views (physics.md §7): the controls' invariants, the 3D view's support angle, and the line the views about
//! the driven support show instead of their picture. (The parameter panel's support row is
//! [`super::support_editor`].)

use eframe::egui;

use crate::physics::motion::MotionState;
use crate::physics::reactions::{driven_bearing_reactions, free_bearing_reactions};
use crate::physics::{Params, Reactions, State, bearing_reactions};
use crate::sim::Sim;

/// The controls' read-out with a free support: the integrator and the selected trajectory's
/// two invariants with their relative drifts (`None` with a driven support).
pub fn controls_readout(sim: &Sim, step: &str) -> Option<String> {
    let free = sim.free_mode()?;
    let f = sim.selected_free();
    let or_dash = |v: Option<String>| v.unwrap_or_else(|| "—".to_owned());
    Some(format!(
        "Integrator: Gauss–Legendre symplectic, 4th order (free support, J2 = {} kg m²), step {step} · selected trajectory: E = {} J, |ΔE|/scale {} · p2 = {} kg m²/s, |Δp2|/scale {} · t = {:.2} s · {} trajectories",
        free.j2_kg_m2(),
        or_dash(f.map(|f| format!("{:.6}", f.energy0_j()))),
        or_dash(f.map(|f| format!("{:.1e}", f.energy_drift()))),
        or_dash(f.map(|f| format!("{:.6}", f.p2()))),
        or_dash(f.map(|f| format!("{:.1e}", f.p2_drift()))),
        f.map_or(0.0, |f| f.t_s()),
        sim.trajectories().len()
    ))
}

/// What a view about the driven support shows with a free support.
pub fn driven_only_ui(ui: &mut egui::Ui, what: &str) {
    ui.centered_and_justified(|ui| {
        ui.weak(format!(
            "{what}: driven support only. It is about the driven support's one degree of \
             freedom (ω2 constant); switch the support to driven to see it."
        ));
    });
}

/// What the 3D view draws: the parameters and the motion's state (the disc's (φ, φ') or
/// (φ1, φ1'), the support's φ2 and φ2', `Sim::motion_state_now`), with φ2 = 0 in the rotating
/// frame. The bearing reaction is [`scene_reactions`]'s.
pub fn scene_inputs(sim: &Sim, rotating_frame: bool) -> (Params, MotionState) {
    let state = sim.motion_state_now();
    let state = if rotating_frame {
        state.in_rotating_frame()
    } else {
        state
    };
    (*sim.params(), state)
}

/// The bearing reactions (support-frame components) at the state the 3D view draws: with a
/// free support at its φ2' and φ2'' (§7's accelerations), under a programmed speed at ω2(t)
/// and ω2'(t) on the selected trajectory's clock, else at the constant ω2.
pub fn scene_reactions(sim: &Sim) -> Reactions {
    if let Some(f) = sim.selected_free() {
        return free_bearing_reactions(f.support(), &f.state());
    }
    let p = sim.params();
    match sim.selected_trajectory() {
        Some(t) => match t.drive() {
            Some(driven) => driven_bearing_reactions(p, driven, t.programme_t_s(), t.state()),
            None => bearing_reactions(p, t.state()),
        },
        None => bearing_reactions(p, State::default()),
    }
}
