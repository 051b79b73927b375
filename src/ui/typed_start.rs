//! "Start a trajectory at": a trajectory started at a typed state (φ(0), φ'(0)), in the
//! parameters panel — the keyboard's way to place one exactly (WCAG 2.2, 2.5.7: no click on
//! the phase plane needed). Two fields and a "start" button, reached by Tab; Enter in a
//! field starts it too. The text is read as f64 (Rust's parse rounds correctly), so the
//! trajectory starts at the typed number to the last digit; a value out of
//! [`crate::physics::fields::MAX_IC_ABS`] or not a number is refused with the reason,
//! worded as every front end words it. With a free support the state is the disc's (φ1,
//! φ1'), as a click on its (reduced) phase plane gives.

use eframe::egui;

use super::help;
use crate::physics::State;
use crate::physics::fields::{DPHI0, PHI0};
use crate::plots::phase_plane;
use crate::sim::{Intent, Sim};

/// The row's typed text and its last message.
#[derive(Clone, Debug, Default)]
pub struct StartEditor {
    phi: String,
    dphi: String,
    /// What the last start said: `Ok` where it started, `Err` with the reason where refused.
    message: Option<Result<String, String>>,
}

/// The fields' labels for the support: φ(0) [rad] and φ'(0) [rad/s], or φ1(0) and φ1'(0)
/// with a free support (the disc's angle of the reduced plane).
pub fn field_labels(sim: &Sim) -> [String; 2] {
    let (phi, dphi) = phase_plane::angle_names(sim);
    [
        format!("{phi}(0) [{}]", PHI0.unit),
        format!("{dphi}(0) [{}]", DPHI0.unit),
    ]
}

/// Reads the typed state: each number finite and within ±MAX_IC_ABS, or the reason it is
/// refused, naming the field as `labels` do ("φ(0) [rad] = 'abc': not a number; allowed range
/// is [-1000000, 1000000] rad").
pub fn parse_start(labels: &[String; 2], phi: &str, dphi: &str) -> Result<State, String> {
    let read = |label: &str, field: crate::physics::fields::Field, text: &str| {
        field
            .parse(text)
            .map_err(|e| format!("{label} = '{}': {e}", text.trim()))
    };
    let phi_rad = read(&labels[0], PHI0, phi)?;
    let dphi_rad_per_s = read(&labels[1], DPHI0, dphi)?;
    Ok(State::new(phi_rad, dphi_rad_per_s))
}

/// The row: the two fields, "start", and what the last start said.
pub fn start_row_ui(
    ui: &mut egui::Ui,
    sim: &Sim,
    editor: &mut StartEditor,
    intents: &mut Vec<Intent>,
) {
    let labels = field_labels(sim);
    ui.label("Start a trajectory at");
    let mut submitted = false;
    // A grid: each label beside its field (not wrapped apart in a narrow panel).
    egui::Grid::new("typed_start")
        .num_columns(3)
        .show(ui, |ui| {
            for (row, (label, field, text, hint)) in [
                (&labels[0], PHI0, &mut editor.phi, "0.5"),
                (&labels[1], DPHI0, &mut editor.dphi, "0"),
            ]
            .into_iter()
            .enumerate()
            {
                let name = ui.label(label.as_str());
                let edit = ui
                    .add(
                        egui::TextEdit::singleline(text)
                            .hint_text(hint)
                            .desired_width(70.0)
                            .id_salt(("start_field", row)),
                    )
                    .labelled_by(name.id)
                    .on_hover_text(format!(
                        "Type a number ({}); Enter starts the trajectory",
                        field.allowed()
                    ));
                submitted |= help::text_field_submitted(&edit);
                if row == 1 {
                    submitted |= ui
                        .button("start")
                        .on_hover_text("Start a trajectory at the typed state")
                        .clicked();
                }
                ui.end_row();
            }
        });
    if submitted {
        editor.message = Some(parse_start(&labels, &editor.phi, &editor.dphi).map(|s| {
            intents.push(Intent::AddTrajectory(s));
            format!(
                "Started at {} = {}, {} = {}.",
                labels[0], s.phi_rad, labels[1], s.dphi_rad_per_s
            )
        }));
    }
    match &editor.message {
        Some(Ok(text)) => {
            ui.weak(text);
        }
        Some(Err(reason)) => {
            ui.colored_label(ui.visuals().warn_fg_color, reason);
        }
        None => {}
    }
}

#[cfg(test)]
mod tests {
    use super::parse_start;

    fn labels() -> [String; 2] {
        ["φ(0) [rad]".to_owned(), "φ'(0) [rad/s]".to_owned()]
    }

    #[test]
    fn the_typed_text_is_the_state_to_the_last_bit() {
        for (phi, dphi) in [
            ("0.1234567890123456789", "-2.718281828459045"),
            ("1e-300", "5e-324"),
            ("-1000000", " 1000000 "),
            ("3.141592653589793", "0"),
        ] {
            let s = parse_start(&labels(), phi, dphi).unwrap();
            assert_eq!(
                s.phi_rad.to_bits(),
                phi.trim().parse::<f64>().unwrap().to_bits()
            );
            assert_eq!(
                s.dphi_rad_per_s.to_bits(),
                dphi.trim().parse::<f64>().unwrap().to_bits()
            );
            // Printed, it reads back to the same number.
            assert_eq!(format!("{}", s.phi_rad).parse::<f64>().unwrap(), s.phi_rad);
        }
    }

    #[test]
    fn text_that_is_no_state_is_refused_with_the_reason() {
        assert_eq!(
            parse_start(&labels(), "abc", "0").unwrap_err(),
            "φ(0) [rad] = 'abc': not a number; allowed range is [-1000000, 1000000] rad"
        );
        assert_eq!(
            parse_start(&labels(), "0", "2e6").unwrap_err(),
            "φ'(0) [rad/s] = '2e6': out of range; allowed range is [-1000000, 1000000] rad/s"
        );
        assert_eq!(
            parse_start(&labels(), "inf", "0").unwrap_err(),
            "φ(0) [rad] = 'inf': not finite; allowed range is [-1000000, 1000000] rad"
        );
        assert!(parse_start(&labels(), "", "0").is_err());
    }
}
