//! Figures and data of the plot views (issue 11, first part): the SVG figures parse as XML and
//! carry their text (axis names with units, the equation, the parameter values), the phase
//! plane draws every trajectory and marks the equilibria where the physics puts them, the
//! CSV holds every kept sample with its exact energy, and `gyrorotor figure` writes files
//! atomically and refuses bad input with one line naming the flag.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use std::f64::consts::PI;
use std::path::Path;

use common::cli::{dir_entries, json, keys, num, refused, run, scratch_dir};
use gyrorotor::figure::{
    self, EQUILIBRIA_HEADER, FigureOptions, FigureView, TRAJECTORIES_HEADER, Theme, caption_lines,
};
use gyrorotor::physics::free_support::Support;
use gyrorotor::physics::{
    Coefficients, Drive, EquilibriumKind, ParamField, ParamValues, Params, PhasePortrait, Preset,
    State,
};
use gyrorotor::plots::phase_plane::{SELECTED_WIDTH_PT, TRAJECTORY_WIDTH_PT};
use gyrorotor::sim::{Intent, Sim, showcase_initial_conditions};

/// The colour of equilibrium markers and transitions in the SVG.
const EQUILIBRIUM_COLOR: &str = "#141414";

/// The simulation `gyrorotor figure` makes by default: the showcase trajectories after `t_s`.
fn sim_at(params: Params, t_s: f64) -> Sim {
    let ics = showcase_initial_conditions(&PhasePortrait::new(Coefficients::from_params(&params)));
    let mut sim = Sim::new(params, &ics);
    gyrorotor::cli::run_for(&mut sim, t_s);
    sim
}

fn hex((r, g, b): (u8, u8, u8)) -> String {
    format!("#{r:02X}{g:02X}{b:02X}")
}

/// The text of every `<text>` element, trimmed.
fn texts(doc: &roxmltree::Document<'_>) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_owned())
        .collect()
}

/// The drawing's scale: the root's user units (px) per unit of the scaled group it draws in.
fn drawing_scale(doc: &roxmltree::Document<'_>) -> f64 {
    let g = doc
        .root_element()
        .children()
        .find(|n| n.has_tag_name("g"))
        .expect("a group under the root");
    let t = g.attribute("transform").unwrap();
    t.trim_start_matches("scale(")
        .trim_end_matches(')')
        .parse()
        .unwrap()
}

fn attr(n: &roxmltree::Node<'_, '_>, name: &str) -> f64 {
    n.attribute(name).unwrap().parse().unwrap()
}

/// Every view's SVG parses, has the asked size in px, and carries the title, the axis names
/// with units, the equation, the parameters and the coefficients as text.
#[test]
fn every_view_is_xml_with_its_text() {
    let params = Preset::TiltedEight.params();
    let sim = sim_at(params, 2.0);
    let caption = caption_lines(&params);
    assert_eq!(caption[0], "φ'' = −k_g sin φ + k_a cos φ + k_c sin φ cos φ");
    for (flag, value, unit) in [
        ("e", params.e_m(), "m"),
        ("r", params.r_m(), "m"),
        ("β", params.beta_deg(), "°"),
        ("a", params.a_m(), "m"),
        ("ω2", params.omega2_rad_per_s(), "rad/s"),
        ("g", params.g_m_per_s2(), "m/s²"),
    ] {
        let sep = if unit == "°" { "" } else { " " };
        let shown = format!("{flag} = {value}{sep}{unit}");
        assert!(caption[1].contains(&shown), "{shown} in {}", caption[1]);
    }
    for k in ["k_g = ", "k_c = ", "k_a = "] {
        assert!(caption[2].contains(k), "{}", caption[2]);
    }
    let c = Coefficients::from_params(&params);
    assert!(
        caption[2].contains(&format!("k_g = {:.4}", c.k_g)),
        "{}",
        caption[2]
    );
    let axes: [(FigureView, &[&str]); 5] = [
        (FigureView::PhasePlane, &["φ [rad]", "φ' [rad/s]"]),
        (FigureView::Potential, &["φ [rad]", "V(φ) [1/s²]"]),
        (FigureView::TimeSeries, &["t [s]", "φ [rad]"]),
        (FigureView::Bifurcation, &["ω2 [rad/s]", "φ* [rad]"]),
        (FigureView::PeriodEnergy, &["E [1/s²]", "T [s]"]),
    ];
    let options = FigureOptions {
        width_px: 640,
        height_px: 480,
        ..FigureOptions::default()
    };
    for (view, names) in axes {
        let fig = figure::svg(view, &sim, &options).unwrap();
        let doc = roxmltree::Document::parse(&fig.svg).unwrap_or_else(|e| panic!("{view:?}: {e}"));
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "svg");
        assert_eq!(root.attribute("width"), Some("640"), "{view:?}");
        assert_eq!(root.attribute("height"), Some("480"), "{view:?}");
        assert_eq!(root.attribute("viewBox"), Some("0 0 640 480"), "{view:?}");
        let t = texts(&doc);
        for name in names {
            assert!(
                t.iter().any(|s| s == name),
                "{view:?}: axis {name} in {t:?}"
            );
        }
        for line in &caption {
            assert!(t.contains(line), "{view:?}: caption line {line} in {t:?}");
        }
        // Text is text, in a generic family, never paths.
        for n in doc.descendants().filter(|n| n.has_tag_name("text")) {
            assert_eq!(n.attribute("font-family"), Some("sans-serif"));
        }
        assert!(
            !doc.descendants().any(|n| n.has_tag_name("path")),
            "{view:?}"
        );
        assert!(
            !fig.svg.contains("NaN") && !fig.svg.contains("inf"),
            "{view:?}"
        );
    }
}

/// The phase plane draws each trajectory (at least one polyline in its colour, over its kept
/// history) and marks each equilibrium at (φ*, 0) through the plot's mapping: centres ○,
/// saddles × (one at −π also at +π).
#[test]
fn the_phase_plane_draws_the_trajectories_and_marks_the_equilibria() {
    for preset in [
        Preset::FigureEight,
        Preset::TiltedEight,
        Preset::DoubleFigureEight,
    ] {
        let sim = sim_at(preset.params(), 10.0);
        let fig = figure::svg(FigureView::PhasePlane, &sim, &FigureOptions::default()).unwrap();
        let doc = roxmltree::Document::parse(&fig.svg).unwrap();
        let k = drawing_scale(&doc);
        let m = fig.mapping;
        assert_eq!(m.x_range, (-PI, PI));
        let polylines: Vec<_> = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline"))
            .collect();
        let trajectories = sim.trajectories();
        assert!(trajectories.len() >= 3, "{preset:?}");
        let mut drawn = 0;
        for t in trajectories {
            let color = hex(trajectory_color_rgb(t.color_index));
            // Its history's polylines: 1.5 px wide (2.7 px selected, the app's widths) in its
            // colour; its start's □ is one of 1.2 px.
            let mine: Vec<_> = polylines
                .iter()
                .filter(|n| n.attribute("stroke") == Some(color.as_str()))
                .filter(|n| {
                    // Written to 0.1 px.
                    let w = attr(n, "stroke-width") * k;
                    (w - TRAJECTORY_WIDTH_PT).abs() < 1e-9
                        || (w - (SELECTED_WIDTH_PT * 10.0).round() / 10.0).abs() < 1e-9
                })
                .collect();
            let squares = polylines
                .iter()
                .filter(|n| n.attribute("stroke") == Some(color.as_str()))
                .filter(|n| (attr(n, "stroke-width") * k - 1.2).abs() < 1e-9)
                .count();
            assert_eq!(
                squares, 1,
                "{preset:?}: the start of the trajectory in {color}"
            );
            assert!(!mine.is_empty(), "{preset:?}: trajectory in {color}");
            drawn += mine.len();
            // Every kept sample is a vertex (polylines of one point aside).
            let vertices: usize = mine
                .iter()
                .map(|n| n.attribute("points").unwrap().split_whitespace().count())
                .sum();
            assert!(
                vertices + mine.len() >= t.history().len() && vertices <= t.history().len(),
                "{preset:?}: {vertices} vertices for {} samples",
                t.history().len()
            );
        }
        assert!(drawn >= trajectories.len());
        // Centres: unfilled circles in the markers' colour, one per centre, at (φ*, 0).
        let eq = &sim.portrait().equilibria;
        let circles: Vec<(f64, f64)> = doc
            .descendants()
            .filter(|n| {
                n.has_tag_name("circle")
                    && n.attribute("fill") == Some("none")
                    && n.attribute("stroke") == Some(EQUILIBRIUM_COLOR)
            })
            .map(|n| (attr(&n, "cx") * k, attr(&n, "cy") * k))
            .collect();
        // An equilibrium at −π is drawn at +π too (as the app does).
        let with_copy = |mut at: Vec<f64>| {
            if at.iter().any(|&p| (p + PI).abs() < 1e-9) {
                at.push(PI);
            }
            at
        };
        let centres = with_copy(eq.centers().map(|e| e.phi_rad).collect());
        assert_eq!(circles.len(), centres.len(), "{preset:?}");
        for phi in &centres {
            let (x, y) = m.to_px(*phi, 0.0);
            assert!(
                circles
                    .iter()
                    .any(|&(cx, cy)| (cx - x).abs() <= 0.2 && (cy - y).abs() <= 0.2),
                "{preset:?}: centre at φ = {phi} ({x}, {y}) not in {circles:?}"
            );
        }
        // Saddles: crosses (two lines each) centred at (φ*, 0).
        let lines: Vec<[f64; 4]> = doc
            .descendants()
            .filter(|n| n.has_tag_name("line") && n.attribute("stroke") == Some(EQUILIBRIUM_COLOR))
            .map(|n| {
                [
                    attr(&n, "x1") * k,
                    attr(&n, "y1") * k,
                    attr(&n, "x2") * k,
                    attr(&n, "y2") * k,
                ]
            })
            .collect();
        let saddles = with_copy(eq.saddles().map(|e| e.phi_rad).collect());
        assert_eq!(lines.len(), 2 * saddles.len(), "{preset:?}");
        for phi in &saddles {
            let (x, y) = m.to_px(*phi, 0.0);
            let crossing = lines
                .iter()
                .filter(|l| {
                    let (mx, my) = (0.5 * (l[0] + l[2]), 0.5 * (l[1] + l[3]));
                    (mx - x).abs() <= 0.2 && (my - y).abs() <= 0.2
                })
                .count();
            assert_eq!(crossing, 2, "{preset:?}: saddle at φ = {phi}");
        }
        // The mapping is the plot's: the whole turn spans the plot area's width.
        let (x0, _) = m.to_px(-PI, 0.0);
        let (x1, _) = m.to_px(PI, 0.0);
        assert!(x0 > 40.0 && x1 < 800.0 && x1 - x0 > 600.0, "{x0}..{x1}");
    }
}

/// Without contours the phase plane keeps its separatrices; file names name preset and view.
#[test]
fn contours_can_be_left_out_and_files_have_default_names() {
    let sim = sim_at(Preset::FigureEight.params(), 1.0);
    let count = |options: &FigureOptions, stroke: &str| {
        let fig = figure::svg(FigureView::PhasePlane, &sim, options).unwrap();
        let doc = roxmltree::Document::parse(&fig.svg).unwrap();
        doc.descendants()
            .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(stroke))
            .count()
    };
    let light = Theme::Light.colors();
    let (contour, separatrix) = (&*hex(light.contour), &*hex(light.separatrix));
    let with = FigureOptions::default();
    let without = FigureOptions {
        show_contours: false,
        ..FigureOptions::default()
    };
    assert_eq!(count(&with, contour), sim.curves().contours.len());
    assert!(count(&with, contour) > 10);
    assert_eq!(count(&without, contour), 0);
    assert_eq!(count(&without, separatrix), sim.curves().separatrices.len());
    assert_eq!(
        figure::default_file_name(sim.params(), FigureView::PhasePlane.file_stem(), "svg"),
        "gyrorotor-figure-eight-phase.svg"
    );
    let custom = sim.params().with(ParamField::A, 0.001).unwrap();
    assert_eq!(
        figure::default_file_name(&custom, figure::DataKind::Trajectories.name(), "csv"),
        "gyrorotor-custom-trajectories.csv"
    );
}

/// The app and the figure draw trajectories in the same colours, theme by theme.
#[test]
fn trajectory_colours_are_the_app_s() {
    for theme in Theme::ALL {
        for presentation in [false, true] {
            let palette = gyrorotor::ui::theme::Palette::new(theme, presentation);
            for i in 0..25 {
                let c = palette.trajectory(i);
                assert_eq!(theme.trajectory_rgb(i), (c.r(), c.g(), c.b()), "slot {i}");
            }
        }
    }
}

/// The colour of trajectory slot `i` in the figures' default theme (light: print).
fn trajectory_color_rgb(i: usize) -> (u8, u8, u8) {
    Theme::Light.trajectory_rgb(i)
}

/// The trajectories' CSV: one row per kept sample of each trajectory, numbers that read back
/// to the very doubles of the history, each energy E of that state.
#[test]
fn the_trajectories_csv_has_every_kept_sample_with_its_energy() {
    let params = Preset::FigureEight.params();
    let mut sim = Sim::new(
        params,
        &[
            State::new(0.5, 0.0),
            State::new(2.5, 1.25),
            State::new(-1e-7, 1e-300),
            State::new(0.0, 18.0),
        ],
    );
    gyrorotor::cli::run_for(&mut sim, 70.0);
    let c = sim.portrait().coefficients;
    let text = figure::trajectories_csv(&sim, None);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(TRAJECTORIES_HEADER));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let total: usize = sim.trajectories().iter().map(|t| t.history().len()).sum();
    assert_eq!(rows.len(), total);
    let mut rows = rows.into_iter();
    for (i, t) in sim.trajectories().iter().enumerate() {
        // 70 s run, 60 s kept: the bounded history, every 10 ms.
        assert_eq!(t.history().len(), 6000, "trajectory {i}");
        for h in t.history() {
            let row = rows.next().unwrap();
            assert_eq!(row.len(), 5);
            assert_eq!(row[0].parse::<usize>().unwrap(), i);
            let t_s: f64 = row[1].parse().unwrap();
            let phi: f64 = row[2].parse().unwrap();
            let dphi: f64 = row[3].parse().unwrap();
            let energy: f64 = row[4].parse().unwrap();
            assert_eq!(t_s.to_bits(), h.t_s.to_bits());
            assert_eq!(phi.to_bits(), h.phi_rad.to_bits());
            assert_eq!(dphi.to_bits(), h.dphi_rad_per_s.to_bits());
            let exact = c.energy(State::new(phi, dphi));
            assert!(
                (energy - exact).abs() <= 1e-12 * exact.abs().max(f64::MIN_POSITIVE),
                "{energy} vs {exact}"
            );
        }
    }
    // One trajectory alone (the selected one, in the app).
    let one = figure::trajectories_csv(&sim, Some(1));
    assert_eq!(
        one.lines().count(),
        1 + sim.trajectories()[1].history().len()
    );
    assert!(one.lines().skip(1).all(|l| l.starts_with("1,")));
}

/// The equilibria's CSV is the portrait's equilibria, exactly.
#[test]
fn the_equilibria_csv_is_the_portrait_s() {
    for preset in Preset::ALL {
        let portrait = PhasePortrait::new(Coefficients::from_params(&preset.params()));
        let text = figure::equilibria_csv(&portrait);
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some(EQUILIBRIA_HEADER));
        let rows: Vec<&str> = lines.collect();
        assert_eq!(rows.len(), portrait.equilibria.len(), "{preset:?}");
        for (row, e) in rows.iter().zip(portrait.equilibria.iter()) {
            let f: Vec<&str> = row.split(',').collect();
            assert_eq!(f[0].parse::<f64>().unwrap().to_bits(), e.phi_rad.to_bits());
            assert_eq!(f[1], e.kind.name());
            assert_eq!(f[2].parse::<f64>().unwrap().to_bits(), e.v2.to_bits());
            assert_eq!(f[3].parse::<f64>().unwrap().to_bits(), e.energy.to_bits());
        }
    }
}

/// The bifurcation diagram labels every transition over the slider range with its exact
/// value, and marks it ◆; the overlay family of V is labelled; T(E) marks each centre's
/// small-oscillation period.
#[test]
fn the_other_views_show_their_transitions_overlays_and_limits() {
    let params = Preset::FigureEight.params();
    let sim = sim_at(params, 0.0);
    let fig = figure::svg(FigureView::Bifurcation, &sim, &FigureOptions::default()).unwrap();
    let doc = roxmltree::Document::parse(&fig.svg).unwrap();
    let sweep = gyrorotor::physics::ParamSweep::new(params, ParamField::Omega2).unwrap();
    let transitions = sweep.transitions(0.0, 80.0).unwrap();
    assert_eq!(transitions.len(), 1, "the pitchfork");
    let t = texts(&doc);
    for tr in &transitions {
        // "pitchfork 33.65652": the kind and the value to 7 significant digits.
        let prefix = format!("{} ", tr.kind.name());
        let labelled: Vec<f64> = t
            .iter()
            .filter_map(|s| s.strip_prefix(&prefix)?.parse().ok())
            .collect();
        assert!(
            labelled
                .iter()
                .any(|v| (v - tr.value).abs() <= 5e-7 * tr.value.abs()),
            "{tr:?} in {t:?}"
        );
    }
    let diamonds = doc
        .descendants()
        .filter(|n| n.has_tag_name("polygon") && n.attribute("fill") == Some(EQUILIBRIUM_COLOR))
        .count();
    assert_eq!(diamonds, transitions.len());
    // Another parameter, as --param asks.
    let by_e = FigureOptions {
        bifurcation_field: ParamField::E,
        ..FigureOptions::default()
    };
    let fig = figure::svg(FigureView::Bifurcation, &sim, &by_e).unwrap();
    let doc = roxmltree::Document::parse(&fig.svg).unwrap();
    assert!(texts(&doc).iter().any(|s| s == "e [m]"));
    assert_eq!(fig.mapping.x_range, (0.0, 0.2));

    let overlay = FigureOptions {
        overlay: Some(ParamField::E),
        ..FigureOptions::default()
    };
    let fig = figure::svg(FigureView::Potential, &sim, &overlay).unwrap();
    let doc = roxmltree::Document::parse(&fig.svg).unwrap();
    let t = texts(&doc);
    for value in gyrorotor::ui::potential::overlay_values(ParamField::E) {
        let label = format!("e [m] = {value:.4}");
        assert!(t.contains(&label), "{label} in {t:?}");
    }

    let fig = figure::svg(FigureView::PeriodEnergy, &sim, &FigureOptions::default()).unwrap();
    let doc = roxmltree::Document::parse(&fig.svg).unwrap();
    let k = drawing_scale(&doc);
    let limits: Vec<(f64, f64)> = doc
        .descendants()
        .filter(|n| {
            n.has_tag_name("circle")
                && n.attribute("fill") == Some("none")
                && n.attribute("stroke") == Some(EQUILIBRIUM_COLOR)
        })
        .map(|n| (attr(&n, "cx") * k, attr(&n, "cy") * k))
        .collect();
    let portrait = sim.portrait();
    let centres: Vec<_> = portrait.equilibria.centers().collect();
    // One per centre, and one more as the legend's sample.
    assert_eq!(limits.len(), centres.len() + 1);
    for c in centres {
        let t0 = PhasePortrait::small_oscillation_period_s(c.v2).unwrap();
        let (x, y) = fig.mapping.to_px(c.energy, t0);
        assert!(
            limits
                .iter()
                .any(|&(cx, cy)| (cx - x).abs() <= 0.2 && (cy - y).abs() <= 0.2),
            "2π/√V'' of the centre at {} ({x}, {y}) not in {limits:?}",
            c.phi_rad
        );
    }
}

/// Every view draws for every preset and at the edges: V constant, stiff, a tiny disc; bad
/// sizes and φ(t) without a trajectory are refused.
#[test]
fn every_view_draws_at_the_edges_and_refuses_what_it_cannot() {
    let base = Preset::FigureEight.params().values();
    let mut all: Vec<Params> = Preset::ALL.iter().map(|p| p.params()).collect();
    for v in [
        ParamValues {
            e_m: 0.0,
            beta_deg: 90.0,
            ..base
        },
        ParamValues {
            omega2_rad_per_s: 1e4,
            beta_deg: 90.0,
            ..base
        },
        ParamValues {
            r_m: 1e-6,
            e_m: 1e-6,
            ..base
        },
    ] {
        all.push(Params::new(v).unwrap());
    }
    for params in all {
        let sim = sim_at(params, 0.5);
        for view in FigureView::ALL {
            let fig = figure::svg(view, &sim, &FigureOptions::default())
                .unwrap_or_else(|e| panic!("{view:?} at {params:?}: {e}"));
            roxmltree::Document::parse(&fig.svg).unwrap();
            assert!(!fig.svg.contains("NaN"), "{view:?} at {params:?}");
        }
    }
    let sim = Sim::new(Preset::FigureEight.params(), &[]);
    assert_eq!(
        figure::svg(FigureView::TimeSeries, &sim, &FigureOptions::default()),
        Err(figure::FigureError::NoTrajectory)
    );
    figure::svg(FigureView::PhasePlane, &sim, &FigureOptions::default()).unwrap();
    let tiny = FigureOptions {
        width_px: 100,
        ..FigureOptions::default()
    };
    assert!(matches!(
        figure::svg(FigureView::PhasePlane, &sim, &tiny),
        Err(figure::FigureError::Size { .. })
    ));
}

// --- the command line ---

#[test]
fn the_cli_writes_each_view_and_says_so() {
    let dir = scratch_dir("figure-views");
    for view in FigureView::ALL {
        let out = dir.join(format!("{}.svg", view.name()));
        let out_s = out.to_str().unwrap();
        let v = json(&["figure", view.name(), "--out", out_s, "--t", "1"]);
        assert_eq!(keys(&v), ["bytes", "format", "out", "view"]);
        assert_eq!(v["out"], out_s);
        assert_eq!(v["view"], view.name());
        assert_eq!(v["format"], "svg");
        let text = std::fs::read_to_string(&out).unwrap();
        assert_eq!(num(&v["bytes"]) as usize, text.len());
        let doc = roxmltree::Document::parse(&text).unwrap();
        assert_eq!(doc.root_element().attribute("width"), Some("800"));
        assert_eq!(doc.root_element().attribute("height"), Some("600"));
    }
    // --width/--height, --param, --overlay, --dphi, and the parameter flags.
    let out = dir.join("b.svg");
    let out_s = out.to_str().unwrap();
    json(&[
        "figure",
        "bifurcation",
        "--param",
        "a",
        "--preset",
        "tilted-eight",
        "--width",
        "1200",
        "--height",
        "500",
        "--out",
        out_s,
    ]);
    let text = std::fs::read_to_string(&out).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    assert_eq!(
        doc.root_element().attribute("viewBox"),
        Some("0 0 1200 500")
    );
    let t = texts(&doc);
    assert!(t.iter().any(|s| s == "a [m]"), "{t:?}");
    let caption = caption_lines(&Preset::TiltedEight.params());
    assert!(t.contains(&caption[1]), "{t:?}");
    json(&["figure", "potential", "--overlay", "omega2", "--out", out_s]);
    json(&[
        "figure",
        "time-series",
        "--dphi",
        "--trajectory",
        "1",
        "--out",
        out_s,
    ]);
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains("Elongation φ(t) of trajectory 1"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_cli_csv_is_the_live_simulation_s() {
    let dir = scratch_dir("figure-csv");
    let out = dir.join("t.csv");
    let out_s = out.to_str().unwrap();
    let v = json(&[
        "figure",
        "phase-plane",
        "--ic",
        "0.5,0;2.5,1.25",
        "--t",
        "1",
        "--out",
        out_s,
    ]);
    assert_eq!(keys(&v), ["bytes", "data", "format", "out", "view"]);
    assert_eq!(v["data"], "trajectories");
    let text = std::fs::read_to_string(&out).unwrap();
    // 1 s: the start and a sample every 10 ms, for each of the two.
    assert_eq!(text.lines().count(), 1 + 2 * 101);
    let mut sim = Sim::new(
        Preset::FigureEight.params(),
        &[State::new(0.5, 0.0), State::new(2.5, 1.25)],
    );
    gyrorotor::cli::run_for(&mut sim, 1.0);
    assert_eq!(text, figure::trajectories_csv(&sim, None));
    // The selected trajectory alone; the equilibria by default for the potential and by --data.
    json(&[
        "figure",
        "time-series",
        "--ic",
        "0.5,0;2.5,1.25",
        "--t",
        "1",
        "--trajectory",
        "1",
        "--out",
        out_s,
    ]);
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        figure::trajectories_csv(&sim, Some(1))
    );
    let portrait = PhasePortrait::new(Coefficients::from_params(&Preset::FigureEight.params()));
    for args in [
        &["figure", "potential", "--out", out_s][..],
        &[
            "figure",
            "phase-plane",
            "--data",
            "equilibria",
            "--out",
            out_s,
        ][..],
    ] {
        let v = json(args);
        assert_eq!(v["data"], "equilibria");
        assert_eq!(
            std::fs::read_to_string(&out).unwrap(),
            figure::equilibria_csv(&portrait)
        );
    }
    // No trajectory: a header alone.
    json(&["figure", "phase-plane", "--ic", "", "--out", out_s]);
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        format!("{TRAJECTORIES_HEADER}\n")
    );
    let kinds: Vec<EquilibriumKind> = portrait.equilibria.iter().map(|e| e.kind).collect();
    assert_eq!(kinds.len(), 4);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_cli_refuses_bad_input_naming_the_flag() {
    let dir = scratch_dir("figure-refused");
    let svg = dir.join("f.svg");
    let svg_s = svg.to_str().unwrap();
    let cases: Vec<(Vec<String>, &[&str])> = vec![
        (
            vec!["phase-plain".into(), "--out".into(), svg_s.into()],
            &["<VIEW>", "phase-plane, potential"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--width".into(),
                "10".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--width", "[240, 8192]"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--height".into(),
                "600.5".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--height", "whole"],
        ),
        (
            vec![
                "scene".into(),
                "--out".into(),
                dir.join("f.svg").to_str().unwrap().into(),
            ],
            &["--out", "PNG only"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--scale".into(),
                "2".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--scale", ".png"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--scale".into(),
                "1.5".into(),
                "--out".into(),
                dir.join("f.png").to_str().unwrap().into(),
            ],
            &["--scale", "whole"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--width".into(),
                "4000".into(),
                "--scale".into(),
                "4".into(),
                "--out".into(),
                dir.join("f.png").to_str().unwrap().into(),
            ],
            &["--scale", "8192"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--out".into(),
                dir.join("f.txt").to_str().unwrap().into(),
            ],
            &["--out", ".svg", ".png", ".csv"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--out".into(),
                dir.join("no-such-dir/f.svg").to_str().unwrap().into(),
            ],
            &["--out", "cannot write"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--ic".into(),
                "1,x".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--ic", "allowed range"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--ic".into(),
                "1".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--ic", "PHI0,DPHI0"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--t".into(),
                "-1".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--t", "allowed range"],
        ),
        (
            vec![
                "time-series".into(),
                "--ic".into(),
                "".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--ic", "trajectory"],
        ),
        (
            vec![
                "time-series".into(),
                "--trajectory".into(),
                "9".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--trajectory", "allowed range"],
        ),
        (
            vec![
                "bifurcation".into(),
                "--param".into(),
                "m".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--param", "omega2"],
        ),
        (
            vec![
                "potential".into(),
                "--param".into(),
                "e".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--param", "bifurcation"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--data".into(),
                "equilibria".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--data", ".csv"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--data".into(),
                "x".into(),
                "--out".into(),
                dir.join("f.csv").to_str().unwrap().into(),
            ],
            &["--data", "trajectories, equilibria"],
        ),
        (
            vec![
                "phase-plane".into(),
                "--e".into(),
                "-1".into(),
                "--out".into(),
                svg_s.into(),
            ],
            &["--e", "allowed range"],
        ),
    ];
    for (args, words) in cases {
        let mut argv = vec!["figure"];
        argv.extend(args.iter().map(String::as_str));
        let err = refused(&argv);
        for w in words {
            assert!(err.contains(w), "{argv:?}: {w} in {err}");
        }
    }
    assert!(dir_entries(&dir).is_empty(), "{:?}", dir_entries(&dir));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// An existing file survives a refused command and a failed write, and no temporary file is
/// left beside it.
#[test]
fn a_failed_figure_leaves_the_existing_file_untouched() {
    let dir = scratch_dir("figure-atomic");
    let target = dir.join("kept.svg");
    std::fs::write(&target, b"old figure").unwrap();
    let target_s = target.to_str().unwrap();
    refused(&["figure", "phase-plane", "--width", "1", "--out", target_s]);
    refused(&["figure", "time-series", "--ic", "", "--out", target_s]);
    assert_eq!(std::fs::read(&target).unwrap(), b"old figure");
    // A directory where the file should go: everything is written, the rename fails.
    let blocked = dir.join("blocked.svg");
    std::fs::create_dir(&blocked).unwrap();
    std::fs::write(blocked.join("inside"), b"kept").unwrap();
    let err = refused(&["figure", "phase-plane", "--out", blocked.to_str().unwrap()]);
    assert!(err.contains("--out"), "{err}");
    assert_eq!(std::fs::read(blocked.join("inside")).unwrap(), b"kept");
    assert_eq!(dir_entries(&dir), ["blocked.svg", "kept.svg"]);
    // And a good run replaces the file whole.
    let out = run(&["figure", "phase-plane", "--out", target_s]);
    assert!(out.status.success());
    let text = std::fs::read_to_string(&target).unwrap();
    roxmltree::Document::parse(&text).unwrap();
    assert_eq!(dir_entries(&dir), ["blocked.svg", "kept.svg"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The PNG's size and how many of its pixels differ from the most common colour.
fn png_stats(path: &Path) -> ((u32, u32), usize) {
    let bytes = std::fs::read(path).unwrap();
    let (w, h, pixels) = png_rgba(&bytes);
    let mut counts = std::collections::HashMap::new();
    for p in pixels.chunks(4) {
        *counts.entry([p[0], p[1], p[2]]).or_insert(0usize) += 1;
    }
    let most = counts.values().copied().max().unwrap_or(0);
    ((w, h), (w * h) as usize - most)
}

/// A PNG's size and RGBA pixels.
fn png_rgba(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    use image::ImageDecoder as _;
    let d = image::codecs::png::PngDecoder::new(std::io::Cursor::new(bytes)).unwrap();
    let (w, h) = d.dimensions();
    let mut buf = vec![0u8; d.total_bytes() as usize];
    let color = d.color_type();
    d.read_image(&mut buf).unwrap();
    let rgba = match color {
        image::ColorType::Rgba8 => buf,
        image::ColorType::Rgb8 => buf
            .chunks(3)
            .flat_map(|p| [p[0], p[1], p[2], 255])
            .collect(),
        other => panic!("unexpected PNG colour type {other:?}"),
    };
    (w, h, rgba)
}

#[test]
fn a_png_at_scale_2_has_twice_the_pixels_each_way_and_shows_the_view() {
    let dir = scratch_dir("figure-png");
    for view in ["phase-plane", "bifurcation", "scene"] {
        let one = dir.join(format!("{view}-1.png"));
        let two = dir.join(format!("{view}-2.png"));
        for (path, scale) in [(&one, "1"), (&two, "2")] {
            let out = json(&[
                "figure",
                view,
                "--width",
                "400",
                "--height",
                "300",
                "--scale",
                scale,
                "--out",
                path.to_str().unwrap(),
            ]);
            assert_eq!(out["format"], "png");
            assert_eq!(
                num(&out["bytes"]) as u64,
                std::fs::metadata(path).unwrap().len()
            );
        }
        let ((w1, h1), busy1) = png_stats(&one);
        let ((w2, h2), busy2) = png_stats(&two);
        assert_eq!((w1, h1), (400, 300), "{view}");
        assert_eq!((w2, h2), (800, 600), "{view}: (width·K) × (height·K)");
        // Not blank: a good part of the picture is not the background.
        assert!(busy1 > 400 * 300 / 20, "{view}: {busy1} busy pixels");
        // The same layout drawn finer: about four times the busy pixels.
        let ratio = busy2 as f64 / busy1 as f64;
        assert!((2.5..6.0).contains(&ratio), "{view}: ratio {ratio}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn figure_and_snapshot_draw_the_app_under_a_programme() {
    let dir = scratch_dir("figure-drive");
    let path = |name: &str| dir.join(name).to_str().unwrap().to_owned();
    let modulated = [
        "--drive",
        "modulated",
        "--mod-depth",
        "0.01",
        "--mod-omega",
        "10",
        "--width",
        "400",
        "--height",
        "300",
    ];
    // The Poincaré section: its points fill the picture in as they are asked for.
    let mut busy = Vec::new();
    for (name, starts, periods) in [("few.png", "2", "10"), ("many.png", "12", "200")] {
        let out_path = path(name);
        let mut args = vec![
            "figure",
            "poincare",
            "--starts",
            starts,
            "--periods",
            periods,
        ];
        args.extend(modulated);
        args.extend(["--out", out_path.as_str()]);
        let out = json(&args);
        assert_eq!(out["view"], "poincare");
        assert_eq!(
            (num(&out["width_px"]), num(&out["height_px"])),
            (400.0, 300.0)
        );
        busy.push(png_stats(Path::new(&out_path)).1);
    }
    assert!(busy[1] > busy[0] + 2000, "busy pixels {busy:?}");
    // snapshot --drive: the app after 2 s of a ramp is not the app at constant speed.
    let (constant, ramp) = (path("constant.png"), path("ramp.png"));
    let size = ["--width", "480", "--height", "320", "--t", "2"];
    let mut args = vec!["snapshot", "--out", constant.as_str()];
    args.extend(size);
    assert!(run(&args).status.success());
    let mut args = vec![
        "snapshot",
        "--drive",
        "ramp",
        "--omega2-end",
        "60",
        "--ramp-s",
        "1",
        "--out",
        ramp.as_str(),
    ];
    args.extend(size);
    assert!(run(&args).status.success());
    let (_, _, a) = png_rgba(&std::fs::read(&constant).unwrap());
    let (_, _, b) = png_rgba(&std::fs::read(&ramp).unwrap());
    let differ = a.chunks(4).zip(b.chunks(4)).filter(|(p, q)| p != q).count();
    assert!(differ > 480 * 320 / 100, "{differ} pixels differ");
    // The vector figure under a programme is made too (the instantaneous portrait).
    let svg = path("p.svg");
    let out = json(&[
        "figure",
        "phase-plane",
        "--drive",
        "ramp",
        "--omega2-end",
        "50",
        "--ramp-s",
        "10",
        "--out",
        svg.as_str(),
    ]);
    assert_eq!(out["format"], "svg");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("programmed support speed ω2(t): ramp from"),
        "{text}"
    );
    // Bad input: one line naming the flag.
    let png = path("p.png");
    let err = refused(&["figure", "poincare", "--out", png.as_str()]);
    assert!(err.contains("'--drive modulated'"), "{err}");
    let err = refused(&[
        "figure",
        "phase-plane",
        "--starts",
        "4",
        "--out",
        png.as_str(),
    ]);
    assert!(
        err.contains("'--starts'") && err.contains("poincare"),
        "{err}"
    );
    let err = refused(&["figure", "poincare", "--starts", "1", "--out", png.as_str()]);
    assert!(err.contains("[2, 200]"), "{err}");
    let mut args = vec!["figure", "poincare", "--starts", "200", "--periods", "5000"];
    args.extend(modulated);
    args.extend(["--out", png.as_str()]);
    let err = refused(&args);
    assert!(err.contains("at most 200000"), "{err}");
    let mut args = vec!["figure", "poincare", "--support", "free"];
    args.extend(modulated);
    args.extend(["--out", png.as_str()]);
    let err = refused(&args);
    assert!(
        err.contains("--drive") && err.contains("--support free"),
        "{err}"
    );
    let err = refused(&[
        "snapshot",
        "--view",
        "scene",
        "--drive",
        "ramp",
        "--omega2-end",
        "50",
        "--ramp-s",
        "10",
        "--out",
        png.as_str(),
    ]);
    assert!(err.contains("--view app"), "{err}");
    // Nothing written by the refused runs.
    let mut names = dir_entries(&dir);
    names.sort();
    assert_eq!(
        names,
        ["constant.png", "few.png", "many.png", "p.svg", "ramp.png"]
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn figure_poincare_csv_is_the_section_gyrorotor_poincare_prints() {
    let dir = scratch_dir("figure-section");
    let out_path = dir.join("section.csv");
    let drive = ["--mod-depth", "0.1", "--mod-omega", "10"];
    // `figure poincare` of 6 starts × 12 periods into `out`: its JSON line.
    let section = |out: &Path| {
        let mut args = vec!["figure", "poincare", "--drive", "modulated"];
        args.extend(drive);
        args.extend(["--starts", "6", "--periods", "12", "--out"]);
        args.push(out.to_str().unwrap());
        json(&args)
    };
    let out = section(&out_path);
    assert_eq!(
        (out["view"].as_str(), out["data"].as_str()),
        (Some("poincare"), Some("section"))
    );
    let text = std::fs::read_to_string(&out_path).unwrap();
    assert_eq!(num(&out["bytes"]) as usize, text.len());
    let mut args = vec!["poincare", "--starts", "6", "--periods", "12"];
    args.extend(drive);
    let points = json(&args)["points"].as_array().unwrap().clone();
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(text.lines().next(), Some(figure::SECTION_HEADER));
    assert_eq!(rows.len(), points.len());
    assert_eq!(rows.len(), 6 * 12);
    for (r, p) in rows.iter().zip(&points) {
        assert_eq!(r[0].parse::<f64>().unwrap(), num(&p["start"]));
        assert_eq!(r[3].parse::<f64>().unwrap(), num(&p["phi"]), "bit for bit");
        assert_eq!(r[4].parse::<f64>().unwrap(), num(&p["dphi"]));
    }
    let bad = |extra: &[&str]| {
        let mut args = vec!["figure", "poincare", "--drive", "modulated"];
        args.extend(drive);
        args.extend(extra);
        refused(&args)
    };
    let csv = out_path.to_str().unwrap();
    assert!(bad(&["--data", "equilibria", "--out", csv]).contains("allowed: section"));
    assert!(bad(&["--scale", "2", "--out", csv]).contains("--scale"));
    assert!(bad(&["--support", "free", "--out", csv]).contains("--support free"));
    // The section as a figure: one filled circle per point of the CSV's, in its start's
    // colour, in the CSV's order.
    let svg = dir.join("s.svg");
    let out = section(&svg);
    assert_eq!(out["format"].as_str(), Some("svg"));
    let svg_text = std::fs::read_to_string(&svg).unwrap();
    let doc = roxmltree::Document::parse(&svg_text).unwrap();
    let fills: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .map(|n| n.attribute("fill").unwrap_or("").to_ascii_uppercase())
        .collect();
    assert_eq!(fills.len(), rows.len());
    for (r, fill) in rows.iter().zip(&fills) {
        let start: usize = r[0].parse().unwrap();
        assert_eq!(*fill, hex(trajectory_color_rgb(start)).to_ascii_uppercase());
    }
    assert!(bad(&["--data", "section", "--out", svg.to_str().unwrap()]).contains("--data"));
    let err = refused(&["figure", "poincare", "--out", csv]);
    assert!(err.contains("'--drive modulated'"), "{err}");
    let err = refused(&["figure", "phase-plane", "--data", "section", "--out", csv]);
    assert!(err.contains("poincare"), "{err}");
    // The refused runs left the first file as it was.
    assert_eq!(std::fs::read_to_string(&out_path).unwrap(), text);
    std::fs::remove_dir_all(&dir).unwrap();
}

// --- every motion of the support (issue 19) ---

/// The showcase trajectories with a free support of `j2` (as `gyrorotor figure --support
/// free --j2 J2` makes them) after `t_s`.
fn free_sim_at(params: Params, j2_kg_m2: f64, t_s: f64) -> Sim {
    let ics = showcase_initial_conditions(&PhasePortrait::new(Coefficients::from_params(&params)));
    let mut sim = Sim::new(params, &ics);
    sim.apply(Intent::SetSupport(Support::Free { j2_kg_m2 }));
    gyrorotor::cli::run_for(&mut sim, t_s);
    sim
}

/// The showcase trajectories under `drive` after `t_s`, the portrait at that time.
fn programme_sim_at(params: Params, drive: Drive, t_s: f64) -> Sim {
    let ics = showcase_initial_conditions(&PhasePortrait::new(Coefficients::from_params(&params)));
    let mut sim = Sim::new(params, &ics);
    sim.apply(Intent::SetDrive(drive));
    gyrorotor::cli::run_for(&mut sim, t_s);
    sim.refresh_instantaneous();
    sim
}

/// SVG px → plot coordinates, the inverse of the figure's mapping.
fn to_plot(m: &figure::PlotMapping, (px, py): (f64, f64)) -> (f64, f64) {
    let inv = |p: f64, (a, b): (f64, f64), (pa, pb): (f64, f64)| a + (p - pa) / (pb - pa) * (b - a);
    (inv(px, m.x_range, m.x_px), inv(py, m.y_range, m.y_px))
}

/// The vertices (px) of a polyline.
fn vertices(n: &roxmltree::Node<'_, '_>, k: f64) -> Vec<(f64, f64)> {
    n.attribute("points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse::<f64>().unwrap() * k, y.parse::<f64>().unwrap() * k)
        })
        .collect()
}

/// The unfilled circles (the centres' markers) of a figure, in px.
fn centre_marks(doc: &roxmltree::Document<'_>, k: f64) -> Vec<(f64, f64)> {
    doc.descendants()
        .filter(|n| {
            n.has_tag_name("circle")
                && n.attribute("fill") == Some("none")
                && n.attribute("stroke") == Some(EQUILIBRIUM_COLOR)
        })
        .map(|n| (attr(&n, "cx") * k, attr(&n, "cy") * k))
        .collect()
}

/// Every centre at φ* (one at −π also at +π) has a mark at (φ*, y) and there are no others.
fn marks_the_centres(
    doc: &roxmltree::Document<'_>,
    m: &figure::PlotMapping,
    centres: &[(f64, f64)],
) {
    let k = drawing_scale(doc);
    let marks = centre_marks(doc, k);
    let mut want: Vec<(f64, f64)> = centres.to_vec();
    for &(phi, y) in centres {
        if (phi + PI).abs() < 1e-9 {
            want.push((PI, y));
        }
    }
    assert_eq!(marks.len(), want.len(), "{marks:?} for {want:?}");
    for (phi, y) in want {
        let (x, py) = m.to_px(phi, y);
        assert!(
            marks
                .iter()
                .any(|&(cx, cy)| (cx - x).abs() <= 0.2 && (cy - py).abs() <= 0.2),
            "centre at φ = {phi} ({x}, {py}) not in {marks:?}"
        );
    }
}

#[test]
fn a_free_support_s_phase_plane_is_the_reduced_system_s_at_p2() {
    let sim = free_sim_at(Preset::FigureEight.params(), 0.02, 3.0);
    let free = sim.free_mode().unwrap();
    let reduced = free.reduced();
    let fig = figure::svg(FigureView::PhasePlane, &sim, &FigureOptions::default()).unwrap();
    let doc = roxmltree::Document::parse(&fig.svg).unwrap();
    let t = texts(&doc);
    assert!(t.iter().any(|s| s == "Phase plane (φ1, φ1')"), "{t:?}");
    assert!(t.iter().any(|s| s == "φ1 [rad]") && t.iter().any(|s| s == "φ1' [rad/s]"));
    assert!(
        t.iter()
            .any(|s| s.starts_with("free support (no motor): J2 = 0.02 kg m²")),
        "{t:?}"
    );
    // The reduced system's relative centres on the φ1 axis, not the driven ones.
    let centres: Vec<(f64, f64)> = reduced
        .equilibria()
        .centers()
        .map(|e| (e.phi_rad, 0.0))
        .collect();
    assert!(!centres.is_empty());
    marks_the_centres(&doc, &fig.mapping, &centres);
    // Its separatrices are level curves of the reduced energy at a saddle's.
    let k = drawing_scale(&doc);
    let separatrix = doc
        .descendants()
        .filter(|n| {
            n.has_tag_name("polyline")
                && n.attribute("stroke") == Some(&*hex(Theme::Light.colors().separatrix))
        })
        .collect::<Vec<_>>();
    assert!(!separatrix.is_empty());
    let levels: Vec<f64> = reduced.equilibria().saddles().map(|e| e.energy_j).collect();
    let scale = reduced.scale_j();
    for n in &separatrix {
        for &(px, py) in vertices(n, k).iter().step_by(7) {
            let (phi, dphi) = to_plot(&fig.mapping, (px, py));
            let e = reduced.energy_j(phi, dphi);
            // Within what 0.1 px of rounding moves the energy.
            let near = levels.iter().any(|&l| (e - l).abs() <= 0.02 * scale);
            assert!(near, "E({phi}, {dphi}) = {e} not at a saddle's {levels:?}");
        }
    }
}

#[test]
fn a_free_support_s_potential_is_u_eff_and_its_time_series_has_the_support_s_rate() {
    let sim = free_sim_at(Preset::TiltedEight.params(), 0.05, 2.0);
    let reduced = *sim.free_mode().unwrap().reduced();
    let fig = figure::svg(FigureView::Potential, &sim, &FigureOptions::default()).unwrap();
    let doc = roxmltree::Document::parse(&fig.svg).unwrap();
    let k = drawing_scale(&doc);
    let t = texts(&doc);
    assert!(
        t.iter().any(|s| s == "Effective potential U_eff(φ1)"),
        "{t:?}"
    );
    assert!(t.iter().any(|s| s == "U_eff [J]"));
    // The curve (2 px, the potential's blue) is U_eff at every vertex.
    let curve = doc
        .descendants()
        .find(|n| {
            n.has_tag_name("polyline")
                && n.attribute("stroke") == Some(&*hex(Theme::Light.colors().potential))
                && (attr(n, "stroke-width") * k - 2.0).abs() < 1e-9
        })
        .unwrap();
    let points = vertices(&curve, k);
    assert_eq!(points.len(), 600);
    let (y0, y1) = fig.mapping.y_range;
    let px_height = (fig.mapping.y_px.0 - fig.mapping.y_px.1).abs();
    let px_width = (fig.mapping.x_px.1 - fig.mapping.x_px.0).abs();
    for &(px, py) in &points {
        let (phi, u) = to_plot(&fig.mapping, (px, py));
        // Each coordinate is written to 0.1 px: U_eff within what that moves it.
        let tol =
            0.1 * (y1 - y0) / px_height + reduced.u_eff_d1(phi).abs() * 0.1 * 2.0 * PI / px_width;
        let want = reduced.u_eff(phi);
        assert!(
            (u - want).abs() <= tol,
            "U_eff({phi}) = {want}, drawn {u} (± {tol})"
        );
    }
    let centres: Vec<(f64, f64)> = reduced
        .equilibria()
        .centers()
        .map(|e| (e.phi_rad, e.energy_j))
        .collect();
    marks_the_centres(&doc, &fig.mapping, &centres);
    // φ1(t) over φ2'(t), whose line has a vertex per kept sample.
    let fig = figure::svg(FigureView::TimeSeries, &sim, &FigureOptions::default()).unwrap();
    let doc = roxmltree::Document::parse(&fig.svg).unwrap();
    let t = texts(&doc);
    assert!(
        t.iter()
            .any(|s| s.starts_with("Elongation φ1(t) of trajectory")),
        "{t:?}"
    );
    assert!(t.iter().any(|s| s == "The support's rate φ2'(t)"), "{t:?}");
    let f = sim.selected_free().unwrap();
    let color = hex(trajectory_color_rgb(
        sim.selected_trajectory().unwrap().color_index,
    ));
    let lines: Vec<usize> = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(color.as_str()))
        .map(|n| vertices(&n, k).len())
        .collect();
    // φ1(t) and φ2'(t) (a free trajectory's samples are its disc's too).
    let whole = lines.iter().filter(|&&n| n == f.history().len()).count();
    assert!(whole >= 2, "{lines:?} for {} samples", f.history().len());
}

#[test]
fn under_a_programme_the_figures_show_the_instantaneous_portrait_and_the_programme() {
    let params = Preset::FigureEight.params();
    let drive = Drive::Ramp {
        omega2_end_rad_per_s: 2.0 * params.omega2_rad_per_s(),
        duration_s: 1.0,
    };
    let sim = programme_sim_at(params, drive, 2.0);
    let now = sim.portrait_now();
    let w = sim.portrait_omega2_rad_per_s();
    assert_eq!(w, 2.0 * params.omega2_rad_per_s(), "past the ramp");
    let fig = figure::svg(FigureView::PhasePlane, &sim, &FigureOptions::default()).unwrap();
    let doc = roxmltree::Document::parse(&fig.svg).unwrap();
    let t = texts(&doc);
    assert!(
        t.iter()
            .any(|s| s.starts_with("programmed support speed ω2(t): ramp from")),
        "{t:?}"
    );
    assert!(
        t.iter()
            .any(|s| s.starts_with("Contours of the instantaneous potential"))
    );
    // The centres where V'(φ; ω2(t)) = 0 (an independent portrait at that speed), which
    // are not the constant speed's.
    let at_w = Coefficients::from_params(&params.with(ParamField::Omega2, w).unwrap());
    let independent = PhasePortrait::new(at_w);
    let centres: Vec<(f64, f64)> = independent
        .equilibria
        .centers()
        .map(|e| (e.phi_rad, 0.0))
        .collect();
    assert_eq!(centres.len(), now.equilibria.centers().count());
    for &(phi, _) in &centres {
        assert!(at_w.potential_d1(phi).abs() <= 1e-9 * at_w.scale());
    }
    marks_the_centres(&doc, &fig.mapping, &centres);
    let constant: Vec<f64> = sim
        .portrait()
        .equilibria
        .centers()
        .map(|e| e.phi_rad)
        .collect();
    assert!(
        centres
            .iter()
            .zip(&constant)
            .any(|(a, b)| (a.0 - b).abs() > 1e-3),
        "{centres:?} vs {constant:?}"
    );
    // φ(t) over ω2(t) and E(t).
    let fig = figure::svg(FigureView::TimeSeries, &sim, &FigureOptions::default()).unwrap();
    let t = texts(&roxmltree::Document::parse(&fig.svg).unwrap());
    for title in [
        "The programme ω2(t): ramp",
        "Energy E(t) of the instantaneous potential",
    ] {
        assert!(t.iter().any(|s| s == title), "{title} in {t:?}");
    }
    // The small size still draws three panels without a NaN.
    let small = FigureOptions {
        width_px: figure::MIN_SIZE_PX,
        height_px: figure::MIN_SIZE_PX,
        ..FigureOptions::default()
    };
    for view in [
        FigureView::PhasePlane,
        FigureView::Potential,
        FigureView::TimeSeries,
    ] {
        let fig = figure::svg(view, &sim, &small).unwrap();
        assert!(!fig.svg.contains("NaN"), "{view:?}");
    }
}

#[test]
fn the_csv_of_each_motion_has_its_columns_and_its_invariants() {
    use gyrorotor::figure::{
        FREE_EQUILIBRIA_HEADER, FREE_TRAJECTORIES_HEADER, PROGRAMME_EQUILIBRIA_HEADER,
        PROGRAMME_TRAJECTORIES_HEADER,
    };
    let rows = |text: &str| -> Vec<Vec<String>> {
        text.lines()
            .skip(1)
            .map(|l| l.split(',').map(str::to_owned).collect())
            .collect()
    };
    let f = |s: &str| s.parse::<f64>().unwrap();
    // Free support: p2 and the energy are conserved along each trajectory.
    let sim = free_sim_at(Preset::FigureEight.params(), 0.02, 3.0);
    let text = figure::trajectories_csv(&sim, None);
    assert_eq!(text.lines().next(), Some(FREE_TRAJECTORIES_HEADER));
    let free = sim.free_mode().unwrap();
    let frees: Vec<_> = sim.trajectories().iter().filter_map(|t| t.free()).collect();
    assert_eq!(frees.len(), sim.trajectories().len());
    let kept: usize = frees.iter().map(|t| t.history().len()).sum();
    let all = rows(&text);
    assert_eq!(all.len(), kept);
    for (i, t) in frees.iter().enumerate() {
        let mine: Vec<_> = all.iter().filter(|r| r[0] == i.to_string()).collect();
        assert_eq!(mine.len(), t.history().len());
        let (p2, e) = (f(&mine[0][7]), f(&mine[0][4]));
        let scale = t.support().p2_scale(&t.initial);
        for (r, h) in mine.iter().zip(t.history()) {
            assert_eq!(r.len(), 8);
            assert_eq!(f(&r[5]).to_bits(), h.state.phi2_rad.to_bits());
            assert_eq!(f(&r[6]).to_bits(), h.state.dphi2_rad_per_s.to_bits());
            assert!((f(&r[7]) - p2).abs() <= 1e-9 * scale, "p2 of {i}");
            assert!((f(&r[4]) - e).abs() <= 1e-6 * e.abs().max(1e-9), "E of {i}");
        }
    }
    let eq = figure::shown_equilibria_csv(&sim);
    assert_eq!(eq.lines().next(), Some(FREE_EQUILIBRIA_HEADER));
    let reduced = free.reduced();
    for r in rows(&eq) {
        let phi = f(&r[0]);
        assert!(
            reduced.u_eff_d1(phi).abs() <= 1e-9 * reduced.scale_j(),
            "U_eff'({phi})"
        );
        assert_eq!(f(&r[5]).to_bits(), reduced.p2().to_bits());
    }
    // A programme: ω2(t) at each sample, E that of the instantaneous potential.
    let params = Preset::TiltedEight.params();
    let (w0, w1) = (params.omega2_rad_per_s(), 1.5 * params.omega2_rad_per_s());
    let drive = Drive::Ramp {
        omega2_end_rad_per_s: w1,
        duration_s: 1.0,
    };
    let sim = programme_sim_at(params, drive, 2.0);
    let text = figure::trajectories_csv(&sim, None);
    assert_eq!(text.lines().next(), Some(PROGRAMME_TRAJECTORIES_HEADER));
    let all = rows(&text);
    assert!(
        all.iter().any(|r| f(&r[1]) == 0.0 && f(&r[5]) == w0),
        "ω2(0) = ω2"
    );
    let late: Vec<_> = all.iter().filter(|r| f(&r[1]) >= 1.0).collect();
    assert!(!late.is_empty());
    for r in late {
        assert_eq!(f(&r[5]), w1, "past the ramp");
        let c = Coefficients::from_params(&params.with(ParamField::Omega2, w1).unwrap());
        let e = c.energy(State::new(f(&r[2]), f(&r[3])));
        assert!(
            (f(&r[4]) - e).abs() <= 1e-12 * c.scale().max(e.abs()),
            "E {r:?}"
        );
    }
    let eq = figure::shown_equilibria_csv(&sim);
    assert_eq!(eq.lines().next(), Some(PROGRAMME_EQUILIBRIA_HEADER));
    let c = Coefficients::from_params(&params.with(ParamField::Omega2, w1).unwrap());
    let eq_rows = rows(&eq);
    assert_eq!(eq_rows.len(), PhasePortrait::new(c).equilibria.len());
    for r in eq_rows {
        assert!(c.potential_d1(f(&r[0])).abs() <= 1e-9 * c.scale());
        assert_eq!(f(&r[4]), w1);
    }
}

#[test]
fn the_cli_makes_every_motion_s_figures_and_data_as_the_library_does() {
    let dir = scratch_dir("figure-motions");
    let out = |name: &str| dir.join(name).to_str().unwrap().to_owned();
    let free = ["--support", "free", "--j2", "0.02", "--t", "3"];
    let params = Preset::FigureEight.params();
    let free_sim = free_sim_at(params, 0.02, 3.0);
    for view in [
        FigureView::PhasePlane,
        FigureView::Potential,
        FigureView::TimeSeries,
    ] {
        let svg = out(&format!("{}.svg", view.name()));
        let mut args = vec!["figure", view.name()];
        args.extend(free);
        args.extend(["--out", svg.as_str()]);
        json(&args);
        let lib = figure::svg(view, &free_sim, &FigureOptions::default())
            .unwrap()
            .svg;
        assert_eq!(std::fs::read_to_string(&svg).unwrap(), lib, "{view:?}");
    }
    let csv = out("free.csv");
    let mut args = vec!["figure", "phase-plane"];
    args.extend(free);
    args.extend(["--out", csv.as_str()]);
    json(&args);
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap(),
        figure::trajectories_csv(&free_sim, None)
    );
    // A ramp of ω2: the instantaneous portrait at the export's time.
    let ramp = [
        "--drive",
        "ramp",
        "--omega2-end",
        "50",
        "--ramp-s",
        "1",
        "--t",
        "2",
    ];
    let sim = programme_sim_at(
        params,
        Drive::Ramp {
            omega2_end_rad_per_s: 50.0,
            duration_s: 1.0,
        },
        2.0,
    );
    let svg = out("ramp.svg");
    let mut args = vec!["figure", "potential"];
    args.extend(ramp);
    args.extend(["--out", svg.as_str()]);
    json(&args);
    let lib = figure::svg(FigureView::Potential, &sim, &FigureOptions::default())
        .unwrap()
        .svg;
    assert_eq!(std::fs::read_to_string(&svg).unwrap(), lib);
    let csv = out("ramp.csv");
    let mut args = vec!["figure", "potential"];
    args.extend(ramp);
    args.extend(["--out", csv.as_str()]);
    json(&args);
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap(),
        figure::shown_equilibria_csv(&sim)
    );
    // The driven support's own views say why a free one has none.
    for view in ["bifurcation", "period-energy"] {
        let svg = out("no.svg");
        let mut args = vec!["figure", view];
        args.extend(free);
        args.extend(["--out", svg.as_str()]);
        let err = refused(&args);
        assert!(
            err.contains("'--support free'") && err.contains("driven support"),
            "{err}"
        );
        assert!(!Path::new(&svg).exists());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_section_figure_puts_each_point_where_the_section_has_it() {
    use gyrorotor::physics::DrivenCoefficients;
    use gyrorotor::physics::integrators::AdaptiveOptions;
    use gyrorotor::physics::poincare::section_starts;
    use gyrorotor::sim::PoincareJob;
    let params = Preset::FigureEight.params();
    let drive = Drive::Modulated {
        depth: 0.1,
        omega_rad_per_s: 10.0,
    };
    let mut sim = Sim::new(params, &[]);
    sim.apply(Intent::SetDrive(drive));
    let mut starts = section_starts(5);
    starts.push(State::new(0.3, 1.0));
    let d = DrivenCoefficients::new(&params, drive).unwrap();
    let mut job = PoincareJob::new(d, starts, 15, AdaptiveOptions::with_tolerance(1e-12)).unwrap();
    while !job.is_complete() {
        job.work(usize::MAX);
    }
    let fig = figure::section_svg(&sim, &job, 1, &FigureOptions::default()).unwrap();
    let doc = roxmltree::Document::parse(&fig.svg).unwrap();
    let k = drawing_scale(&doc);
    let m = fig.mapping;
    assert_eq!(m.x_range, (-PI, PI));
    let extent = sim.constant_speed_curves().dphi_extent_rad_per_s;
    assert_eq!(m.y_range, (-extent, extent));
    // A pixel of the plot area in plot units (coordinates are written in whole pixels).
    let px_x = (m.x_range.1 - m.x_range.0) / (m.x_px.1 - m.x_px.0).abs();
    let px_y = (m.y_range.1 - m.y_range.0) / (m.y_px.1 - m.y_px.0).abs();
    for i in 0..job.starts().len() {
        let color = hex(trajectory_color_rgb(i));
        let drawn: Vec<(f64, f64)> = doc
            .descendants()
            .filter(|n| n.has_tag_name("circle") && n.attribute("fill") == Some(color.as_str()))
            .map(|n| to_plot(&m, (attr(&n, "cx") * k, attr(&n, "cy") * k)))
            .collect();
        assert_eq!(drawn.len(), job.points(i).len(), "start {i}");
        for (&(x, y), p) in drawn.iter().zip(job.points(i)) {
            assert!(
                (x - p.phi_rad).abs() <= 1.5 * px_x && (y - p.dphi_rad_per_s).abs() <= 1.5 * px_y,
                "start {i}: drawn at ({x}, {y}), the section has ({}, {})",
                p.phi_rad,
                p.dphi_rad_per_s
            );
        }
    }
    // The added start: one □ (a closed polyline) around (0.3, 1.0); the separatrices drawn.
    let squares: Vec<Vec<(f64, f64)>> = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .map(|n| vertices(&n, k))
        .filter(|v| v.len() == 5 && v[0] == v[4])
        .collect();
    let near = |v: &Vec<(f64, f64)>| {
        let cx = v.iter().take(4).map(|p| p.0).sum::<f64>() / 4.0;
        let cy = v.iter().take(4).map(|p| p.1).sum::<f64>() / 4.0;
        let (x, y) = to_plot(&m, (cx, cy));
        (x - 0.3).abs() <= 1.5 * px_x && (y - 1.0).abs() <= 1.5 * px_y
    };
    assert_eq!(squares.iter().filter(|v| near(v)).count(), 1);
    let text = texts(&doc).join(" ");
    assert!(text.contains("6 starts × 15 periods"), "{text}");
    assert!(text.contains("ω2 (1 + 0.1 sin 10 t)"), "{text}");
}
