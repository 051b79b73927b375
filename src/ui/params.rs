//! The parameter panel on the left: a slider per parameter with its unit (each also typed,
//! out-of-range values clamped and unreadable ones refused with the reason), the support's
//! row and the speed programme's row under ω2 ([`super::support_editor`], [`super::drive`]),
//! the presets of both, a trajectory started at a typed state ([`super::typed_start`]),
//! and the read-out under them: k_g, k_c, k_a, Ω², λ, ψ, the astroid
//! and the equilibria (with a free support, the reduced system's). Also the sliders' ranges
//! ([`slider_range`], [`MOTION_FIELDS`]) that the other views sweep.

use eframe::egui;

use super::{field_label, optional};
use crate::physics::{
    EquilibriumKind, ParamField, Params, PhasePortrait, Preset, parse_finite, wrap_angle,
};
use crate::sim::{Intent, Sim, showcase_initial_conditions};

pub use crate::plots::ranges::{MOTION_FIELDS, slider_range};

/// The parameter panel's three editors: the typed text per field (and why it was refused or
/// clamped, and where each slider was drawn), the support's row, the speed programme's row.
#[derive(Clone, Debug, Default)]
pub struct ParamEditors {
    text: [Option<String>; 8],
    message: Option<(ParamField, String)>,
    slider_rects: [Option<egui::Rect>; 8],
    /// The support row's J2.
    support: super::support_editor::SupportEditor,
    /// The speed programme's row.
    drive: super::drive::DriveEditor,
    /// "Start a trajectory at" (a typed state).
    start: super::typed_start::StartEditor,
}

impl ParamEditors {
    /// Where the field's slider rail was drawn in the last frame (for the layout query and tests).
    pub fn slider_rect(&self, field: ParamField) -> Option<egui::Rect> {
        self.slider_rects[index(field)]
    }
}

fn index(field: ParamField) -> usize {
    ParamField::ALL
        .iter()
        .position(|&f| f == field)
        .unwrap_or_default()
}

/// Parses typed text for a field: `Ok(value)` in range, a clamped value with a notice when
/// out of range, or the reason it is refused (the wording every front end uses:
/// "e [m] = 'abc': not a number; allowed range is [0, 1000] m").
pub fn parse_typed(field: ParamField, text: &str) -> Result<(f64, Option<String>), String> {
    let label = field_label(field);
    let value = parse_finite(text, &field.allowed())
        .map_err(|why| format!("{label} = '{}': {why}", text.trim()))?;
    let range = field.range();
    if value < range.min || value > range.max {
        let clamped = value.clamp(range.min, range.max);
        return Ok((
            clamped,
            Some(format!(
                "{label} = {value}: out of range, clamped to {clamped}; {}",
                field.allowed()
            )),
        ));
    }
    Ok((value, None))
}

/// The parameter panel.
pub fn params_ui(
    ui: &mut egui::Ui,
    sim: &Sim,
    editor: &mut ParamEditors,
    intents: &mut Vec<Intent>,
) {
    ui.heading("Parameters");
    let params = *sim.params();
    let mut new_params = params;
    for field in MOTION_FIELDS {
        // Under a programme the ω2 slider follows ω2(t) of the selected trajectory's time
        // (the parameter, ω2 at t = 0, stays as it is unless the slider is moved).
        let shown = (field == ParamField::Omega2 && !sim.drive().is_constant())
            .then(|| sim.omega2_now_rad_per_s());
        field_row(ui, field, &params, shown, &mut new_params, editor);
        if field == ParamField::Omega2 {
            super::support_editor::support_row(ui, sim, &mut editor.support, intents);
            super::drive::drive_row(ui, sim, &mut editor.drive, intents);
        }
    }
    egui::CollapsingHeader::new("Reactions and picture only")
        .default_open(false)
        .show(ui, |ui| {
            for field in [ParamField::M, ParamField::X0] {
                field_row(ui, field, &params, None, &mut new_params, editor);
            }
        });
    if let Some((_, message)) = &editor.message {
        ui.colored_label(ui.visuals().warn_fg_color, message);
    }
    if new_params != params {
        intents.push(Intent::SetParams(new_params));
    }

    ui.add_space(4.0);
    ui.label("Presets");
    ui.horizontal_wrapped(|ui| {
        for preset in Preset::ALL {
            if ui
                .button(preset.name())
                .on_hover_text(preset.description())
                .clicked()
            {
                apply_preset(preset, intents);
            }
        }
        for preset in crate::physics::DrivePreset::ALL {
            if ui
                .button(preset.label())
                .on_hover_text(preset.description())
                .clicked()
            {
                super::drive::apply_drive_preset(preset, intents);
            }
        }
    });
    ui.add_space(4.0);
    super::typed_start::start_row_ui(ui, sim, &mut editor.start, intents);
    ui.separator();
    match sim.free_mode() {
        Some(free) => super::support_editor::reduced_readout_ui(ui, free),
        None => readout_ui(ui, sim.portrait()),
    }
}

/// The intents of choosing a preset: its parameters and its showcase trajectories.
pub fn apply_preset(preset: Preset, intents: &mut Vec<Intent>) {
    let params = preset.params();
    intents.push(Intent::SetParams(params));
    intents.push(Intent::Clear);
    let portrait = PhasePortrait::new(crate::physics::Coefficients::from_params(&params));
    for ic in showcase_initial_conditions(&portrait) {
        intents.push(Intent::AddTrajectory(ic));
    }
    intents.push(Intent::Select(0));
    // The six presets are of the constant speed.
    intents.push(Intent::SetDrive(crate::physics::Drive::Constant));
}

fn field_row(
    ui: &mut egui::Ui,
    field: ParamField,
    params: &Params,
    shown: Option<f64>,
    new_params: &mut Params,
    editor: &mut ParamEditors,
) {
    let current = params.get(field);
    let (lo, hi) = slider_range(field);
    ui.horizontal(|ui| {
        let mut value = shown.unwrap_or(current);
        let slider = egui::Slider::new(&mut value, lo..=hi)
            .text(field_label(field))
            .clamping(egui::SliderClamping::Never)
            .max_decimals(5);
        let slider_response = ui.add(slider);
        super::a11y::set_value_text(
            &slider_response,
            super::a11y::value_text(value, field.unit()),
        );
        // The rail is the first `slider_width` points (then the value box and the label).
        let rail = egui::Rect::from_min_size(
            slider_response.rect.min,
            egui::vec2(ui.spacing().slider_width, slider_response.rect.height()),
        );
        editor.slider_rects[index(field)] = Some(rail);
        if slider_response.changed()
            && let Ok(p) = new_params.with(field, value.clamp(field.range().min, field.range().max))
        {
            *new_params = p;
            editor.text[index(field)] = None;
        }
        let slot = &mut editor.text[index(field)];
        let mut text = slot.clone().unwrap_or_else(|| format!("{current}"));
        let response = ui.add(
            egui::TextEdit::singleline(&mut text)
                .desired_width(70.0)
                .id_salt(("param_text", field.name())),
        );
        // Named apart from the slider: a screen reader (and a query) tells the two apart.
        let response = response.accessible_name(super::a11y::typed_label(field_label(field)));
        let response = response.on_hover_text(format!(
            "Type a value: {} to {} {}",
            field.range().min,
            field.range().max,
            field.unit()
        ));
        if response.changed() {
            *slot = Some(text.clone());
        }
        let commit = response.lost_focus() && slot.is_some();
        if commit {
            match parse_typed(field, &text) {
                Ok((value, note)) => {
                    if let Ok(p) = new_params.with(field, value) {
                        *new_params = p;
                    }
                    editor.message = note.map(|n| (field, n));
                    *slot = None;
                }
                Err(reason) => {
                    editor.message = Some((field, reason));
                }
            }
        }
    });
}

fn readout_ui(ui: &mut egui::Ui, p: &PhasePortrait) {
    let c = &p.coefficients;
    egui::Grid::new("readout").num_columns(2).show(ui, |ui| {
        ui.label("k_g, k_c, k_a [1/s²]");
        ui.label(format!("{:.4}, {:.4}, {:.4}", c.k_g, c.k_c, c.k_a));
        ui.end_row();
        ui.label("Ω² [1/s²]");
        ui.label(optional(c.omega_sq(), 4));
        ui.end_row();
        ui.label("λ");
        ui.label(optional(c.lambda(), 5));
        ui.end_row();
        ui.label("ψ");
        ui.label(optional(c.psi(), 5));
        ui.end_row();
        ui.label("astroid");
        ui.label(match c.inside_astroid() {
            Some(true) => "inside: 4 equilibria",
            Some(false) => "outside: 2 equilibria",
            None => "— (k_c = 0)",
        });
        ui.end_row();
        ui.label("equilibria");
        if c.potential_is_constant() {
            ui.label("V is constant: every φ is an equilibrium, every motion a uniform rotation");
            ui.end_row();
            return;
        }
        ui.label(format!(
            "{}: {} centre(s), {} saddle(s){}",
            p.equilibria.len(),
            p.equilibria.count(EquilibriumKind::Center),
            p.equilibria.count(EquilibriumKind::Saddle),
            match p.equilibria.count(EquilibriumKind::Degenerate) {
                0 => String::new(),
                n => format!(", {n} degenerate"),
            }
        ));
        ui.end_row();
    });
    for e in p.equilibria.iter() {
        ui.label(format!(
            "φ* = {:+.4} rad ({:+.1}°), {}, E = {:.3}",
            e.phi_rad,
            wrap_angle(e.phi_rad).to_degrees(),
            e.kind.name(),
            e.energy
        ));
    }
    // Always four lines: what follows (the (λ, ψ) map) must not move while a slider or a
    // drag changes the number of equilibria.
    for _ in p.equilibria.len()..4 {
        ui.label(" ");
    }
}
