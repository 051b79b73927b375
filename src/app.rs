//! The eframe application. (A read-out of the physics for now; the interactive views come
//! with the next issue.)

use eframe::egui;

use crate::physics::{Coefficients, Params, PhasePortrait};

/// The app's state.
pub struct GyrorotorApp {
    params: Params,
    portrait: PhasePortrait,
}

impl GyrorotorApp {
    /// An app showing `params`.
    pub fn new(params: Params) -> Self {
        Self {
            params,
            portrait: PhasePortrait::new(Coefficients::from_params(&params)),
        }
    }
}

fn optional(v: Option<f64>) -> String {
    v.map_or_else(|| "—".to_owned(), |x| format!("{x:.6}"))
}

impl eframe::App for GyrorotorApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        egui::CentralPanel::default().show(ui, |ui| {
            ui.heading("gyrorotor");
            let p = &self.params;
            let c = &self.portrait.coefficients;
            ui.label(format!(
                "e = {} m, r = {} m, β = {:.3}°, a = {} m, ω2 = {} rad/s, g = {} m/s²",
                p.e_m(),
                p.r_m(),
                p.beta_deg(),
                p.a_m(),
                p.omega2_rad_per_s(),
                p.g_m_per_s2()
            ));
            ui.label(format!(
                "k_g = {:.6} 1/s², k_c = {:.6} 1/s², k_a = {:.6} 1/s²; Ω² = {}, λ = {}, ψ = {}",
                c.k_g,
                c.k_c,
                c.k_a,
                optional(c.omega_sq()),
                optional(c.lambda()),
                optional(c.psi())
            ));
            for e in self.portrait.equilibria.iter() {
                ui.label(format!(
                    "φ* = {:+.6} rad: {} (V'' = {:.6} 1/s², E = {:.6} 1/s²)",
                    e.phi_rad,
                    e.kind.name(),
                    e.v2,
                    e.energy
                ));
            }
        });
    }
}

/// Opens the app in a native window.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_native(params: Params) -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("gyrorotor")
            .with_inner_size([1280.0, 800.0]),
        ..Default::default()
    };
    eframe::run_native(
        "gyrorotor",
        options,
        Box::new(move |_cc| Ok(Box::new(GyrorotorApp::new(params)))),
    )
}
