//! The programme of the support speed beside ω2 (physics.md §9): constant | ramp (ω2_end, T)
//! | modulated (ε, Ω), typed boxes with the [`DriveField`] ranges (clamped with a note, as the
//! parameters are), "restart" (= Reset), and while a programme runs the read-out of ω2(t),
//! E(t) of the instantaneous potential, dE/dt and the two tilts.

use eframe::egui;

use crate::physics::drive::{MAX_MOD_OMEGA_RAD_PER_S, MAX_RAMP_S};
use crate::physics::{Drive, DriveField, DrivePreset};
use crate::sim::{Intent, Sim};

/// The smallest ramp duration [s] and modulation frequency [rad/s] a clamp gives (their
/// ranges are open at 0), and the largest depth (open at 1).
const MIN_OPEN_S: f64 = 1.0e-3;
const MAX_DEPTH: f64 = 0.999;

/// The numbers of the programmes the user chose (kept while another programme is shown),
/// typed text and the last note.
#[derive(Clone, Debug)]
pub struct DriveEditor {
    values: [f64; 4],
    text: [Option<String>; 4],
    message: Option<String>,
}

impl Default for DriveEditor {
    fn default() -> Self {
        Self {
            values: [50.0, 10.0, 0.1, 5.0],
            text: Default::default(),
            message: None,
        }
    }
}

const FIELDS: [DriveField; 4] = [
    DriveField::Omega2End,
    DriveField::RampDuration,
    DriveField::ModDepth,
    DriveField::ModOmega,
];

fn slot(field: DriveField) -> usize {
    FIELDS.iter().position(|&f| f == field).unwrap_or_default()
}

/// The label of a programme's number, with its unit.
pub fn drive_field_label(field: DriveField) -> &'static str {
    match field {
        DriveField::Omega2End => "ω2_end [rad/s]",
        DriveField::RampDuration => "T [s]",
        DriveField::ModDepth => "ε",
        DriveField::ModOmega => "Ω [rad/s]",
    }
}

/// Typed text for a programme's number: its value in range, a clamped value with a note
/// when out of range, or the reason it is refused.
pub fn parse_drive_typed(field: DriveField, text: &str) -> Result<(f64, Option<String>), String> {
    let label = drive_field_label(field);
    let value = crate::physics::parse_finite(text, &field.allowed())
        .map_err(|why| format!("{label} = '{}': {why}", text.trim()))?;
    if field.contains(value) {
        return Ok((value, None));
    }
    let clamped = match field {
        DriveField::Omega2End => {
            let r = crate::physics::ParamField::Omega2.range();
            value.clamp(r.min, r.max)
        }
        DriveField::RampDuration => value.clamp(MIN_OPEN_S, MAX_RAMP_S),
        DriveField::ModDepth => value.clamp(0.0, MAX_DEPTH),
        DriveField::ModOmega => value.clamp(MIN_OPEN_S, MAX_MOD_OMEGA_RAD_PER_S),
    };
    Ok((
        clamped,
        Some(format!(
            "{label} = {value}: out of range, clamped to {clamped}; {}",
            field.allowed()
        )),
    ))
}

impl DriveEditor {
    fn drive_of(&self, kind: &str) -> Drive {
        let [end, ramp_s, depth, omega] = self.values;
        match kind {
            "ramp" => Drive::Ramp {
                omega2_end_rad_per_s: end,
                duration_s: ramp_s,
            },
            "modulated" => Drive::Modulated {
                depth,
                omega_rad_per_s: omega,
            },
            _ => Drive::Constant,
        }
    }

    /// Takes the running programme's numbers (from a link, a script or a bookmark).
    fn sync(&mut self, drive: Drive) {
        match drive {
            Drive::Constant => {}
            Drive::Ramp {
                omega2_end_rad_per_s,
                duration_s,
            } => {
                self.values[0] = omega2_end_rad_per_s;
                self.values[1] = duration_s;
            }
            Drive::Modulated {
                depth,
                omega_rad_per_s,
            } => {
                self.values[2] = depth;
                self.values[3] = omega_rad_per_s;
            }
        }
    }
}

/// The programme's row (below ω2): its kind, its numbers and "restart".
pub fn drive_row(
    ui: &mut egui::Ui,
    sim: &Sim,
    editor: &mut DriveEditor,
    intents: &mut Vec<Intent>,
) {
    let current = sim.drive();
    editor.sync(current);
    let free = sim.free_mode().is_some();
    ui.horizontal(|ui| {
        ui.label("ω2(t)");
        ui.add_enabled_ui(!free, |ui| {
            for (kind, hover) in [
                ("constant", "ω2 constant: the energy E is conserved"),
                (
                    "ramp",
                    "ω2 to ω2_end over T seconds, smoothly (σ(u) = u²(3 − 2u))",
                ),
                ("modulated", "ω2 (1 + ε sin Ω t)"),
            ] {
                if ui
                    .selectable_label(current.name() == kind, kind)
                    .on_hover_text(hover)
                    .clicked()
                    && current.name() != kind
                {
                    intents.push(Intent::SetDrive(editor.drive_of(kind)));
                }
            }
            if !current.is_constant()
                && ui
                    .button("restart")
                    .on_hover_text("Start the programme again (= Reset: every trajectory restarts)")
                    .clicked()
            {
                intents.push(Intent::Reset);
            }
        });
    });
    if free {
        ui.weak("free support: no programme (the disc sets the support's rate)");
        return;
    }
    let fields: &[DriveField] = match current {
        Drive::Constant => &[],
        Drive::Ramp { .. } => &[DriveField::Omega2End, DriveField::RampDuration],
        Drive::Modulated { .. } => &[DriveField::ModDepth, DriveField::ModOmega],
    };
    if !fields.is_empty() {
        ui.horizontal(|ui| {
            for &field in fields {
                let label = ui.label(drive_field_label(field));
                let i = slot(field);
                let mut text = editor.text[i]
                    .clone()
                    .unwrap_or_else(|| format!("{}", editor.values[i]));
                let response = ui
                    .add(
                        egui::TextEdit::singleline(&mut text)
                            .desired_width(60.0)
                            .id_salt(("drive_text", field.name())),
                    )
                    .on_hover_text(format!("Type a value: {}", field.allowed()))
                    .labelled_by(label.id);
                if response.changed() {
                    editor.text[i] = Some(text.clone());
                }
                if response.lost_focus() && editor.text[i].is_some() {
                    match parse_drive_typed(field, &text) {
                        Ok((value, note)) => {
                            editor.values[i] = value;
                            editor.message = note;
                            editor.text[i] = None;
                            intents.push(Intent::SetDrive(editor.drive_of(current.name())));
                        }
                        Err(reason) => editor.message = Some(reason),
                    }
                }
            }
        });
    }
    if let Some(message) = &editor.message {
        ui.colored_label(ui.visuals().warn_fg_color, message);
    }
    readout_ui(ui, sim);
}

/// ω2(t), E(t), dE/dt and the tilts of the selected trajectory, while a programme runs.
fn readout_ui(ui: &mut egui::Ui, sim: &Sim) {
    if sim.drive().is_constant() {
        return;
    }
    let t = sim.programme_now_s();
    ui.label(format!(
        "ω2(t) = {:.3} rad/s at t = {t:.2} s (parameter ω2 = {} rad/s)",
        sim.omega2_now_rad_per_s(),
        sim.params().omega2_rad_per_s()
    ));
    if let Some((e, rate)) = sim.energy_and_rate_now() {
        ui.label(format!(
            "E(t) = {e:.4} 1/s² (instantaneous potential), dE/dt = {rate:+.4} 1/s³"
        ));
    }
    if let Some(tilts) = sim.tilts_now() {
        let way = |x: f64| {
            if x > 0.0 {
                "pushes to φ > 0"
            } else if x < 0.0 {
                "pushes to φ < 0"
            } else {
                "no push"
            }
        };
        ui.label(format!(
            "tilts: k_a(t) = {:+.4} 1/s² ({}), −k_s ω2'(t) = {:+.4} 1/s² ({})",
            tilts.k_a,
            way(tilts.k_a),
            tilts.euler,
            way(tilts.euler)
        ));
    }
}

/// The intents of a drive preset: its parameters, its start(s), then its programme (which
/// restarts them at t = 0).
pub fn apply_drive_preset(preset: DrivePreset, intents: &mut Vec<Intent>) {
    intents.push(Intent::SetParams(preset.params()));
    intents.push(Intent::SetSupport(
        crate::physics::free_support::Support::Driven,
    ));
    intents.push(Intent::Clear);
    for ic in preset.initial_conditions() {
        intents.push(Intent::AddTrajectory(ic));
    }
    intents.push(Intent::Select(0));
    intents.push(Intent::SetDrive(preset.drive()));
    intents.push(Intent::Reset);
}
