//! The views described in words (`plots::describe`) and when the page announces them
//! (`app::describe`): counts, kinds and places of the equilibria where the analytic
//! conditions put them (physics.md §4), each trajectory's kind, energy and period as the
//! physics computes them, the support's motion, and a pitchfork crossed while ω2 is dragged
//! announced once.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use std::f64::consts::PI;

use gyrorotor::app::describe::{Announcer, DESCRIBE_EVERY_S, NUMBERS_EVERY_S};
use gyrorotor::physics::free_support::Support;
use gyrorotor::physics::{Coefficients, Drive, ParamField, Params, PhasePortrait, Preset, State};
use gyrorotor::plots::describe::{Description, SectionKind, angles, number, number_against};
use gyrorotor::sim::{Intent, Sim};

fn portrait_text(params: Params) -> String {
    let sim = Sim::new(params, &[]);
    Description::of(&sim)
        .section(SectionKind::Portrait)
        .text
        .clone()
}

fn contains(text: &str, part: &str) {
    assert!(text.contains(part), "expected {part:?} in {text:?}");
}

#[test]
fn numbers_and_angles_are_written_for_the_ear() {
    assert_eq!(number(0.784_129), "0.7841");
    assert_eq!(number(-29.43), "−29.43");
    assert_eq!(number(40.0), "40");
    assert_eq!(number(0.0005), "0.0005");
    assert_eq!(number(-0.0), "0");
    assert_eq!(number(123_456.0), "1.235e5");
    assert_eq!(number(f64::NAN), "undefined");
    assert_eq!(number_against(7.1e-15, 109.3), "0");
    assert_eq!(number_against(7.1e-15, 1e-14), "7.100e−15");
    assert_eq!(angles(&[0.784_1, -0.784_1]), "±0.784 rad");
    assert_eq!(angles(&[0.0, -PI]), "0 and π");
    assert_eq!(angles(&[-2.486]), "−2.486 rad");
    assert_eq!(angles(&[0.0, 1.0, 2.0]), "0, 1.000 and 2.000 rad");
}

#[test]
fn the_figure_eight_has_its_centres_where_cos_phi_is_lambda() {
    let params = Preset::FigureEight.params();
    let c = Coefficients::from_params(&params);
    let lambda = c.lambda().unwrap();
    assert!(lambda < 1.0, "past the pitchfork: λ = {lambda}");
    // cos φ* = λ (physics.md §4): ±0.784 for the preset.
    let centre = format!("{:.3}", lambda.acos());
    assert_eq!(centre, "0.784");
    let text = portrait_text(params);
    contains(
        &text,
        &format!(
            "Portrait: four equilibria (figure eight): centres at ±{centre} rad, saddles at 0 \
             and π; inside the astroid"
        ),
    );
    // The two separatrices: through 0 at E = V(0) = −k_g, through π at E = V(π) = k_g.
    contains(
        &text,
        &format!(
            "separatrix energies E = {} and {} 1/s²",
            number(-c.k_g),
            number(c.k_g)
        ),
    );
}

#[test]
fn each_preset_has_the_equilibria_of_its_reference_row() {
    let cases = [
        (
            Preset::HeavyPendulum,
            "two equilibria (pendulum): centre at 0, saddle at π; outside the astroid",
        ),
        (
            Preset::OneSidedSeparatrix,
            "two equilibria (one-sided separatrix): centre at 1.246 rad, saddle at −2.486 rad; \
             outside the astroid",
        ),
        (
            Preset::DoubleFigureEight,
            "four equilibria (double figure eight): centres at 0 and π, saddles at ±2.368 rad; \
             inside the astroid",
        ),
        (
            Preset::TiltedPendulum,
            "two equilibria (tilted pendulum): centre at",
        ),
    ];
    for (preset, expected) in cases {
        contains(&portrait_text(preset.params()), expected);
    }
    // k_c = 0: λ and ψ are undefined, and said so (never ∞ or NaN).
    let tilted = Sim::new(Preset::TiltedPendulum.params(), &[]);
    let d = Description::of(&tilted);
    contains(
        &d.section(SectionKind::Portrait).text,
        "λ and ψ undefined (k_c = 0)",
    );
    contains(
        &d.section(SectionKind::Parameters).text,
        "λ = undefined, ψ = undefined",
    );
    let text = d.text();
    assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
}

#[test]
fn the_parameters_carry_their_units() {
    let sim = Sim::new(Preset::FigureEight.params(), &[]);
    let text = Description::of(&sim)
        .section(SectionKind::Parameters)
        .text
        .clone();
    for part in [
        "e = 0.04 m",
        "r = 0.12 m",
        "β = 60°",
        "a = 0 m",
        "ω2 = 40 rad/s",
        "g = 9.81 m/s²",
        "m = 1 kg",
    ] {
        contains(&text, part);
    }
}

#[test]
fn each_trajectory_has_its_kind_energy_and_period() {
    let params = Preset::FigureEight.params();
    let p = PhasePortrait::new(Coefficients::from_params(&params));
    let centre = p.equilibria.centers().last().unwrap().phi_rad;
    let ics = [
        State::new(centre + 0.1, 0.0),
        State::new(0.0, 1.0),
        State::new(0.0, 20.0),
        State::new(-PI, 0.0),
    ];
    let sim = Sim::new(params, &ics);
    let text = Description::of(&sim)
        .section(SectionKind::Trajectories)
        .text
        .clone();
    contains(&text, "4 trajectories.");
    let e = |ic: State| number_against(p.coefficients.energy(ic), p.coefficients.scale());
    let t = |ic: State| number(p.period_s(ic).unwrap());
    contains(
        &text,
        &format!(
            "Trajectory 1 (selected): libration about the centre at {centre:.3} rad, E = {} \
             1/s², period T = {} s.",
            e(ics[0]),
            t(ics[0])
        ),
    );
    contains(
        &text,
        &format!(
            "Trajectory 2: libration around two centres (outside the figure eight), E = {}",
            e(ics[1])
        ),
    );
    contains(
        &text,
        &format!(
            "Trajectory 3: rotation, φ increasing, E = {} 1/s², period T = {} s.",
            e(ics[2]),
            t(ics[2])
        ),
    );
    contains(&text, "Trajectory 4: at rest at the saddle at π, E = ");
}

#[test]
fn the_support_motion_is_described_for_each_motion() {
    let mut sim = Sim::new(Preset::FigureEight.params(), &[State::new(0.3, 0.0)]);
    let support = |sim: &Sim| Description::of(sim).section(SectionKind::Support).clone();
    contains(
        &support(&sim).text,
        "Support: driven at a constant ω2 = 40 rad/s.",
    );
    sim.apply(Intent::SetDrive(Drive::Ramp {
        omega2_end_rad_per_s: 50.0,
        duration_s: 10.0,
    }));
    let ramp = support(&sim);
    contains(
        &ramp.text,
        "Support: programmed ω2(t), a ramp from 40 to 50 rad/s over 10 s; now t = 0 s",
    );
    assert_eq!(ramp.key, "ramp");
    let d = Description::of(&sim);
    contains(
        &d.section(SectionKind::Portrait).text,
        "Portrait of the instantaneous potential at ω2(t) = 40 rad/s",
    );
    contains(
        &d.section(SectionKind::Trajectories).text,
        "in the instantaneous potential",
    );
    sim.apply(Intent::SetDrive(Drive::Constant));
    sim.apply(Intent::SetSupport(Support::Free { j2_kg_m2: 1e-3 }));
    let free = support(&sim);
    assert_eq!(free.key, "free");
    contains(&free.text, "Support: free (no motor), J2 = 0.001 kg m²");
    let d = Description::of(&sim);
    contains(
        &d.section(SectionKind::Portrait).text,
        "Portrait of the reduced system at p2 = ",
    );
    contains(&d.section(SectionKind::Trajectories).text, " J, p2 = ");
}

/// ω2 [rad/s] at the pitchfork λ = 1 of the preset's geometry (physics.md §4):
/// ω2² = g e sin β / (e² sin²β − r² cos²β / 4).
fn pitchfork_omega2(p: &Params) -> f64 {
    let (e, r, g) = (p.e_m(), p.r_m(), p.g_m_per_s2());
    let (s, c) = p.beta_deg().to_radians().sin_cos();
    (g * e * s / (e * e * s * s - r * r * c * c / 4.0)).sqrt()
}

#[test]
fn a_pitchfork_crossed_while_dragging_is_announced_once() {
    let base = Preset::FigureEight.params();
    let critical = pitchfork_omega2(&base);
    assert!((critical - 33.66).abs() < 0.01, "ω2 = {critical}");
    let mut sim = Sim::new(base.with(ParamField::Omega2, 30.0).unwrap(), &[]);
    let mut announcer = Announcer::default();
    let frame_s = 1.0 / 60.0;
    // 30 → 38 → 30 rad/s at 0.05 rad/s a frame: across the pitchfork and back.
    let up = (0..=160).map(|k| 30.0 + 0.05 * f64::from(k));
    let down = (0..=160).map(|k| 38.0 - 0.05 * f64::from(k));
    let mut announcements = Vec::new();
    let mut writes = 0;
    for (frame, omega2) in up.chain(down).enumerate() {
        sim.apply(Intent::SetParams(
            base.with(ParamField::Omega2, omega2).unwrap(),
        ));
        let update = announcer.update(&sim, frame as f64 * frame_s);
        writes += usize::from(update.description.is_some());
        if let Some(text) = update.announcement {
            announcements.push((omega2, text));
        }
    }
    // The page's summary on opening, then each crossing once.
    assert_eq!(announcements.len(), 3, "{announcements:#?}");
    contains(&announcements[0].1, "Parameters: ");
    contains(&announcements[0].1, "Portrait: two equilibria (pendulum)");
    let (up_at, up_text) = &announcements[1];
    assert!(up_text.starts_with("Portrait: four equilibria (figure eight): centres at ±"));
    assert!(!up_text.contains("Parameters"), "{up_text}");
    // Within one description's time (DESCRIBE_EVERY_S, 6 frames) past the crossing.
    let late = 0.05 * (DESCRIBE_EVERY_S / frame_s).ceil() + 1e-9;
    assert!(
        *up_at > critical && *up_at <= critical + late,
        "announced at ω2 = {up_at}, the pitchfork is at {critical}"
    );
    let (down_at, down_text) = &announcements[2];
    assert!(down_text.starts_with("Portrait: two equilibria (pendulum): centre at 0"));
    assert!(
        *down_at < critical && *down_at >= critical - late,
        "{down_at}"
    );
    // The numbers (ω2, the coefficients) moved every frame: written at most twice a second,
    // plus at each crossing and the first time.
    let duration_s = 321.0 * frame_s;
    let most = 3 + (duration_s / NUMBERS_EVERY_S).ceil() as usize;
    assert!(
        writes >= 3 && writes <= most,
        "{writes} writes, at most {most}"
    );
}

#[test]
fn a_trajectory_added_is_announced_and_a_still_state_is_not() {
    let mut sim = Sim::new(Preset::FigureEight.params(), &[]);
    let mut announcer = Announcer::default();
    assert!(announcer.update(&sim, 0.0).announcement.is_some());
    // Running, nothing changes what is described: nothing to write.
    for k in 1..30 {
        sim.advance(1.0 / 60.0);
        let update = announcer.update(&sim, f64::from(k) / 60.0 * 10.0);
        assert_eq!(update.announcement, None);
        assert_eq!(update.description, None);
    }
    sim.apply(Intent::AddTrajectory(State::new(0.0, 20.0)));
    let update = announcer.update(&sim, 10.0);
    let text = update.announcement.unwrap();
    assert!(
        text.starts_with("One trajectory. Trajectory 1 (selected): rotation"),
        "{text}"
    );
}
