//! What the views show, in words: the text a screen reader reads (the web page's live region
//! and description, `app::describe`; natively each view's AccessKit description, `ui::a11y`),
//! in the spirit of PhET's interactive description.
//!
//! A [`Description`] has four [`Section`]s: the parameters, the portrait (the equilibria,
//! their kinds and places, the astroid), the trajectories (each one's kind, energy and
//! period) and the support's motion. Each section carries a `key`: the part of its text that
//! changes only at a transition (how many equilibria of which kind, which side of the
//! astroid, each trajectory's kind, the kind of motion), so that a reader can announce a
//! pitchfork once when it is crossed and leave the numbers that change every frame to be read
//! when asked.
//!
//! Numbers are written for the ear: 4 significant digits, "−" for minus, angles in rad with
//! 0 and π by name and a symmetric pair as "±0.784 rad".

use std::f64::consts::PI;
use std::fmt::Write as _;

use crate::physics::reduced::{ReducedOrbit, ReducedSystem};
use crate::physics::{Drive, EquilibriumKind, Orbit, ParamField, PhasePortrait, Regime, State};
use crate::sim::{FreeMode, Sim, Trajectory};

use super::ranges::field_label;

/// Most trajectories listed one by one (the rest are counted).
pub const MAX_LISTED: usize = 8;
/// Angles within this of 0 or ±π [rad] are written "0" and "π", and two within this of
/// ±φ as "±φ" (half the last digit written).
const ANGLE_TOL_RAD: f64 = 5e-4;

/// Which part of the description a section is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SectionKind {
    /// The parameters with their units, the coefficients, λ and ψ.
    Parameters,
    /// The equilibria, their kinds and places, the astroid.
    Portrait,
    /// Each trajectory's kind, energy and period.
    Trajectories,
    /// How the support moves: constant ω2, a programme ω2(t), a free support.
    Support,
}

impl SectionKind {
    /// Every section, in reading order.
    pub const ALL: [Self; 4] = [
        Self::Parameters,
        Self::Portrait,
        Self::Trajectories,
        Self::Support,
    ];

    /// Its machine name (`parameters`, `portrait`, `trajectories`, `support`): the page's
    /// paragraph ids end in it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Parameters => "parameters",
            Self::Portrait => "portrait",
            Self::Trajectories => "trajectories",
            Self::Support => "support",
        }
    }
}

/// One part of the description.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Section {
    /// Which part it is.
    pub kind: SectionKind,
    /// What changes only at a transition (counts and kinds, no numbers that move with a
    /// slider): a reader announces the section when this changes.
    pub key: String,
    /// The text, with its numbers.
    pub text: String,
}

/// The description of what the views show, section by section.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Description {
    /// The sections, in [`SectionKind::ALL`]'s order.
    pub sections: [Section; 4],
}

impl Description {
    /// The description of the simulation as it is now.
    pub fn of(sim: &Sim) -> Self {
        Self {
            sections: [
                parameters(sim),
                portrait(sim),
                trajectories(sim),
                support(sim),
            ],
        }
    }

    /// One section.
    pub fn section(&self, kind: SectionKind) -> &Section {
        // The array is in `SectionKind::ALL`'s order.
        let i = SectionKind::ALL
            .iter()
            .position(|&k| k == kind)
            .unwrap_or_default();
        &self.sections[i]
    }

    /// The sections' texts joined, in `kinds`' order.
    pub fn text_of(&self, kinds: &[SectionKind]) -> String {
        kinds
            .iter()
            .map(|&k| self.section(k).text.as_str())
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The whole text.
    pub fn text(&self) -> String {
        self.text_of(&SectionKind::ALL)
    }
}

/// A number for the ear: 4 significant digits (trailing zeros dropped), "−" for minus,
/// exponent notation below 10⁻⁴ and from 10⁵; "0" for zero.
pub fn number(x: f64) -> String {
    if !x.is_finite() {
        return "undefined".to_owned();
    }
    // + 0.0: no "−0".
    let x = x + 0.0;
    if x == 0.0 {
        return "0".to_owned();
    }
    let magnitude = x.abs();
    let text = if (1e-4..1e5).contains(&magnitude) {
        let digits = magnitude.log10().floor() as i32;
        let decimals = (3 - digits).max(0) as usize;
        let fixed = format!("{x:.decimals$}");
        if fixed.contains('.') {
            fixed.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            fixed
        }
    } else {
        format!("{x:.3e}")
    };
    text.replace('-', "−")
}

/// [`number`], with a value within rounding of zero against `scale` (below 10⁻⁹ of it, as
/// an energy at the level of V(0) = 0 often is) written "0".
pub fn number_against(x: f64, scale: f64) -> String {
    if x.abs() <= 1e-9 * scale.abs() {
        "0".to_owned()
    } else {
        number(x)
    }
}

/// An angle [rad] for the ear, without its unit: "0", "π", or the number (3 decimals).
fn angle_token(phi_rad: f64) -> String {
    let phi = crate::physics::wrap_angle(phi_rad);
    if phi.abs() < ANGLE_TOL_RAD {
        "0".to_owned()
    } else if PI - phi.abs() < ANGLE_TOL_RAD {
        "π".to_owned()
    } else {
        format!("{:.3}", phi + 0.0).replace('-', "−")
    }
}

/// Angles [rad] listed for the ear, nearest to 0 first: a symmetric pair as "±0.784 rad",
/// 0 and π by name, the others joined with "and", the unit once at the end where a number is
/// written.
pub fn angles(phis_rad: &[f64]) -> String {
    let mut sorted: Vec<f64> = phis_rad
        .iter()
        .map(|&p| crate::physics::wrap_angle(p))
        .collect();
    sorted.sort_by(|a, b| a.abs().total_cmp(&b.abs()).then(a.total_cmp(b)));
    let tokens: Vec<String> = match sorted.as_slice() {
        [a, b]
            if (a + b).abs() < ANGLE_TOL_RAD && !matches!(angle_token(*a).as_str(), "0" | "π") =>
        {
            vec![format!("±{}", angle_token(a.abs()))]
        }
        _ => sorted.iter().map(|&p| angle_token(p)).collect(),
    };
    let numeric = tokens.iter().any(|t| t != "0" && t != "π");
    let joined = match tokens.as_slice() {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    };
    if numeric {
        format!("{joined} rad")
    } else {
        joined
    }
}

/// "one", "two", … for the counts of equilibria (at most ten), else the digits.
fn count_word(n: usize) -> String {
    const WORDS: [&str; 11] = [
        "no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
    ];
    WORDS
        .get(n)
        .map_or_else(|| n.to_string(), |w| (*w).to_owned())
}

/// "centre at 0", "centres at ±0.784 rad", … for the equilibria of one kind (empty: none).
fn kind_part(kind: EquilibriumKind, phis_rad: &[f64]) -> Option<String> {
    let (one, many) = match kind {
        EquilibriumKind::Center => ("centre", "centres"),
        EquilibriumKind::Saddle => ("saddle", "saddles"),
        EquilibriumKind::Degenerate => ("degenerate equilibrium", "degenerate equilibria"),
    };
    match phis_rad.len() {
        0 => None,
        1 => Some(format!("{one} at {}", angles(phis_rad))),
        _ => Some(format!("{many} at {}", angles(phis_rad))),
    }
}

/// "four equilibria (figure eight): centres at ±0.784 rad, saddles at 0 and π" from (φ, kind)
/// pairs, with the noun in the singular and the plural, and the portrait's name where given.
fn equilibria_phrase(
    noun: (&str, &str),
    name: Option<&str>,
    items: &[(f64, EquilibriumKind)],
) -> String {
    let parts: Vec<String> = [
        EquilibriumKind::Center,
        EquilibriumKind::Saddle,
        EquilibriumKind::Degenerate,
    ]
    .into_iter()
    .filter_map(|kind| {
        let phis: Vec<f64> = items
            .iter()
            .filter(|(_, k)| *k == kind)
            .map(|(p, _)| *p)
            .collect();
        kind_part(kind, &phis)
    })
    .collect();
    let n = items.len();
    let noun = if n == 1 { noun.0 } else { noun.1 };
    let name = name.map(|name| format!(" ({name})")).unwrap_or_default();
    format!("{} {noun}{name}: {}", count_word(n), parts.join(", "))
}

fn parameters(sim: &Sim) -> Section {
    let p = sim.params();
    let values: Vec<String> = ParamField::ALL
        .iter()
        .map(|&f| {
            let symbol = field_label(f).split(" [").next().unwrap_or_default();
            match f {
                ParamField::Beta => format!("{symbol} = {}°", number(p.get(f))),
                _ => format!("{symbol} = {} {}", number(p.get(f)), f.unit()),
            }
        })
        .collect();
    let c = &sim.portrait().coefficients;
    let or_undefined = |v: Option<f64>| v.map_or_else(|| "undefined".to_owned(), number);
    let text = format!(
        "Parameters: {}. Coefficients: k_g = {}, k_c = {}, k_a = {} 1/s²; λ = {}, ψ = {}.",
        values.join(", "),
        number_against(c.k_g, c.scale()),
        number_against(c.k_c, c.scale()),
        number_against(c.k_a, c.scale()),
        or_undefined(c.lambda()),
        or_undefined(c.psi()),
    );
    Section {
        kind: SectionKind::Parameters,
        key: String::new(),
        text,
    }
}

fn portrait(sim: &Sim) -> Section {
    if let Some(free) = sim.free_mode() {
        return free_portrait(free);
    }
    let p = sim.portrait_now();
    let c = &p.coefficients;
    let regime = Regime::of(c);
    let astroid = match c.inside_astroid() {
        Some(true) => "inside the astroid",
        Some(false) => "outside the astroid",
        None => "λ and ψ undefined (k_c = 0)",
    };
    let lead = if sim.drive().is_constant() {
        "Portrait".to_owned()
    } else {
        format!(
            "Portrait of the instantaneous potential at ω2(t) = {} rad/s",
            number(sim.portrait_omega2_rad_per_s())
        )
    };
    let body = if regime.potential_constant {
        "V is constant: every φ is an equilibrium, every motion a uniform rotation".to_owned()
    } else {
        let items: Vec<(f64, EquilibriumKind)> =
            p.equilibria.iter().map(|e| (e.phi_rad, e.kind)).collect();
        let mut body = format!(
            "{}; {astroid}",
            equilibria_phrase(("equilibrium", "equilibria"), Some(regime.name()), &items)
        );
        let energies: Vec<String> = p
            .separatrix_energies
            .as_slice()
            .iter()
            .map(|&e| number_against(e, c.scale()))
            .collect();
        if !energies.is_empty() {
            let noun = if energies.len() == 1 {
                "energy"
            } else {
                "energies"
            };
            let _ = write!(
                body,
                "; separatrix {noun} E = {} 1/s²",
                energies.join(" and ")
            );
        }
        body
    };
    Section {
        kind: SectionKind::Portrait,
        key: format!("{regime:?} {astroid}"),
        text: format!("{lead}: {body}."),
    }
}

fn free_portrait(free: &FreeMode) -> Section {
    let r = free.reduced();
    let items: Vec<(f64, EquilibriumKind)> =
        r.equilibria().iter().map(|e| (e.phi_rad, e.kind)).collect();
    let count = |k| items.iter().filter(|(_, kind)| *kind == k).count();
    Section {
        kind: SectionKind::Portrait,
        key: format!(
            "free {} {} {}",
            count(EquilibriumKind::Center),
            count(EquilibriumKind::Saddle),
            count(EquilibriumKind::Degenerate)
        ),
        text: format!(
            "Portrait of the reduced system at p2 = {} kg m²/s (the selected trajectory's): {}.",
            number(r.p2()),
            equilibria_phrase(
                ("relative equilibrium", "relative equilibria"),
                None,
                &items
            )
        ),
    }
}

/// One trajectory's kind (for the key) and its sentence, at a constant speed.
fn constant_speed_trajectory(p: &PhasePortrait, t: &Trajectory) -> (String, String) {
    let ic = t.initial;
    let orbit = p.classify(ic);
    let kind = match orbit {
        Orbit::Equilibrium { phi_rad, kind } => {
            format!("at rest at the {} at {}", kind.name(), angles(&[phi_rad]))
        }
        Orbit::Libration {
            center_phi_rad: Some(c),
            ..
        } => format!("libration about the centre at {}", angles(&[c])),
        Orbit::Libration {
            centers_enclosed, ..
        } => format!(
            "libration around {} centres (outside the figure eight)",
            count_word(usize::from(centers_enclosed))
        ),
        Orbit::Rotation { direction } => format!(
            "rotation, φ {}",
            if direction > 0 {
                "increasing"
            } else {
                "decreasing"
            }
        ),
        Orbit::Separatrix { saddle_phi_rad } => format!(
            "on the separatrix through the saddle at {} (infinite period)",
            angles(&[saddle_phi_rad])
        ),
    };
    let c = &p.coefficients;
    let mut text = format!(
        "{kind}, E = {} 1/s²",
        number_against(c.energy(ic), c.scale())
    );
    if let Some(period_s) = p.period_s(ic) {
        let _ = write!(text, ", period T = {} s", number(period_s));
    }
    let key = match orbit {
        Orbit::Libration {
            centers_enclosed, ..
        } => format!("libration{centers_enclosed}"),
        other => other.name().to_owned(),
    };
    (key, text)
}

/// Under a programme: the kind of the state now in the instantaneous potential, and E(t).
fn programmed_trajectory(p: &PhasePortrait, t: &Trajectory) -> String {
    let now = t.wrapped_state();
    let kind = match p.classify(now) {
        Orbit::Libration { .. } => "librating",
        Orbit::Rotation { .. } => "rotating",
        Orbit::Separatrix { .. } => "on a separatrix",
        Orbit::Equilibrium { .. } => "at rest",
    };
    format!(
        "now {kind} in the instantaneous potential at φ = {}, E(t) = {} 1/s² (not conserved \
         under a programme)",
        angles(&[now.phi_rad]),
        number_against(p.coefficients.energy(now), p.coefficients.scale())
    )
}

/// With a free support: the kind in the trajectory's own reduced system, E [J], p2, period.
fn free_trajectory(reduced: &ReducedSystem, y: State, energy_j: f64) -> (String, String) {
    let (phi, dphi) = (y.phi_rad, y.dphi_rad_per_s);
    let orbit = reduced.classify(phi, dphi);
    let kind = match orbit {
        ReducedOrbit::Equilibrium { phi_rad } => {
            format!(
                "at rest at the relative equilibrium at {}",
                angles(&[phi_rad])
            )
        }
        ReducedOrbit::Libration { .. } => "libration".to_owned(),
        ReducedOrbit::Rotation => "rotation".to_owned(),
        ReducedOrbit::Separatrix => "on a separatrix (infinite period)".to_owned(),
    };
    let mut text = format!(
        "{kind}, E = {} J, p2 = {} kg m²/s",
        number_against(energy_j, reduced.scale_j()),
        number(reduced.p2())
    );
    if let Some(period_s) = reduced.period_s(phi, dphi) {
        let _ = write!(text, ", period T = {} s", number(period_s));
    }
    let key = match orbit {
        ReducedOrbit::Equilibrium { .. } => "equilibrium",
        ReducedOrbit::Libration { .. } => "libration",
        ReducedOrbit::Rotation => "rotation",
        ReducedOrbit::Separatrix => "separatrix",
    };
    (key.to_owned(), text)
}

fn trajectories(sim: &Sim) -> Section {
    let all = sim.trajectories();
    let n = all.len();
    let mut key = format!("{n} sel {:?}", sim.selected());
    let mut text = match n {
        0 => "No trajectories.".to_owned(),
        1 => "One trajectory.".to_owned(),
        _ => format!("{n} trajectories."),
    };
    let programmed = !sim.drive().is_constant();
    for (i, t) in all.iter().enumerate().take(MAX_LISTED) {
        let (kind_key, sentence) = match t.free() {
            Some(f) => {
                let s = f.state();
                let y = State::new(s.phi1_rad, s.dphi1_rad_per_s);
                free_trajectory(&f.reduced(), y, f.energy0_j())
            }
            // Under a programme the kinds change as ω2(t) does: not part of the key.
            None if programmed => (String::new(), programmed_trajectory(sim.portrait_now(), t)),
            None => constant_speed_trajectory(sim.portrait(), t),
        };
        let selected = if sim.selected() == Some(i) {
            " (selected)"
        } else {
            ""
        };
        let _ = write!(key, " {kind_key}");
        let _ = write!(text, " Trajectory {}{selected}: {sentence}.", i + 1);
    }
    if n > MAX_LISTED {
        let _ = write!(text, " And {} more.", n - MAX_LISTED);
    }
    Section {
        kind: SectionKind::Trajectories,
        key,
        text,
    }
}

fn support(sim: &Sim) -> Section {
    let omega2 = number(sim.params().omega2_rad_per_s());
    let (key, text) = if let Some(free) = sim.free_mode() {
        let now = sim
            .selected_free()
            .map(|f| {
                format!(
                    "; the selected trajectory's support turns at φ2' = {} rad/s now",
                    number(f.state().dphi2_rad_per_s)
                )
            })
            .unwrap_or_default();
        (
            "free",
            format!(
                "Support: free (no motor), J2 = {} kg m², started at φ2' = ω2 = {omega2} rad/s{now}.",
                number(free.j2_kg_m2())
            ),
        )
    } else {
        let now = format!(
            "now t = {} s, ω2(t) = {} rad/s",
            number(sim.programme_now_s()),
            number(sim.omega2_now_rad_per_s())
        );
        match sim.drive() {
            Drive::Constant => (
                "constant",
                format!("Support: driven at a constant ω2 = {omega2} rad/s."),
            ),
            Drive::Ramp {
                omega2_end_rad_per_s,
                duration_s,
            } => (
                "ramp",
                format!(
                    "Support: programmed ω2(t), a ramp from {omega2} to {} rad/s over {} s; {now}.",
                    number(omega2_end_rad_per_s),
                    number(duration_s)
                ),
            ),
            Drive::Modulated {
                depth,
                omega_rad_per_s,
            } => (
                "modulated",
                format!(
                    "Support: programmed ω2(t) = ω2 (1 + ε sin Ω t) with ω2 = {omega2} rad/s, \
                     ε = {}, Ω = {} rad/s; {now}.",
                    number(depth),
                    number(omega_rad_per_s)
                ),
            ),
        }
    };
    Section {
        kind: SectionKind::Support,
        key: key.to_owned(),
        text,
    }
}
