//! What can be exported, and the menus that ask for it: the "Export" menu of the controls row
//! and the "export" button in each view's tab bar. The views only say what the user asked
//! for ([`ExportRequest`]); the app makes the file and saves it.

use eframe::egui;

use super::layout::ViewKind;
use crate::figure::{DataKind, FigureView};

/// The scales a PNG is offered at in the menus (the script API takes 1 to [`MAX_PNG_SCALE`]).
pub const PNG_SCALES: [u32; 3] = [1, 2, 4];
/// The largest PNG scale (pixels per point).
pub const MAX_PNG_SCALE: u32 = 8;

/// What is exported: the whole window, one view, or the lecture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportTarget {
    /// The whole window, with its controls and parameters.
    Window,
    /// One view, alone, at its size on screen.
    View(ViewKind),
    /// The lecture's bookmarks (a lecture file).
    Lecture,
}

impl ExportTarget {
    /// Its name in the script API: `app`, a view's name (`phase_plane`, …), or `lecture`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Window => "app",
            Self::View(kind) => kind.name(),
            Self::Lecture => "lecture",
        }
    }

    /// The target named `name` (see [`Self::name`]; `window` is `app` too).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "app" | "window" => Some(Self::Window),
            "lecture" => Some(Self::Lecture),
            other => ViewKind::from_name(other).map(Self::View),
        }
    }

    /// Whether it is made as an SVG: the plot views' figures and the Poincaré section's.
    pub fn has_svg(self) -> bool {
        self.figure_view().is_some() || self == Self::View(ViewKind::Poincare)
    }

    /// The vector figure of this target drawn from the simulation alone, where it has one
    /// (the Poincaré section's is drawn from its section, `figure::section_svg`).
    pub fn figure_view(self) -> Option<FigureView> {
        match self {
            Self::View(ViewKind::PhasePlane) => Some(FigureView::PhasePlane),
            Self::View(ViewKind::Potential) => Some(FigureView::Potential),
            Self::View(ViewKind::TimeSeries) => Some(FigureView::TimeSeries),
            Self::View(ViewKind::Bifurcation) => Some(FigureView::Bifurcation),
            Self::View(ViewKind::PeriodEnergy) => Some(FigureView::PeriodEnergy),
            _ => None,
        }
    }
}

/// The file made.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportFormat {
    /// The pixels, drawn `scale` times finer than on screen (1 to [`MAX_PNG_SCALE`]).
    Png {
        /// Pixels per point.
        scale: u32,
    },
    /// A vector figure (plot views only).
    Svg,
    /// The numbers: the trajectories' kept histories or the equilibria.
    Csv {
        /// Which numbers.
        data: DataKind,
        /// Trajectories: only the selected one.
        selected_only: bool,
    },
    /// The lecture file (the lecture only).
    LectureJson,
}

impl ExportFormat {
    /// The file name's extension.
    pub fn extension(self) -> &'static str {
        match self {
            Self::Png { .. } => "png",
            Self::Svg => "svg",
            Self::Csv { .. } => "csv",
            Self::LectureJson => "json",
        }
    }

    /// The media type.
    pub fn mime(self) -> &'static str {
        match self {
            Self::Png { .. } => "image/png",
            Self::Svg => "image/svg+xml",
            Self::Csv { .. } => "text/csv",
            Self::LectureJson => "application/json",
        }
    }
}

/// One export the user or a script asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ExportRequest {
    /// What.
    pub target: ExportTarget,
    /// As which file.
    pub format: ExportFormat,
}

impl ExportRequest {
    /// Whether this target can be made in this format, and why not.
    pub fn check(self) -> Result<Self, String> {
        let name = self.target.name();
        match (self.target, self.format) {
            (ExportTarget::Lecture, ExportFormat::LectureJson) => Ok(self),
            (ExportTarget::Lecture, _) => Err("the lecture is exported as json only".to_owned()),
            (_, ExportFormat::LectureJson) => Err(format!(
                "json is the lecture's format; {name} is a png, svg or csv"
            )),
            (_, ExportFormat::Png { scale }) if !(1..=MAX_PNG_SCALE).contains(&scale) => Err(
                format!("scale {scale}: allowed range is [1, {MAX_PNG_SCALE}] (pixels per point)"),
            ),
            (_, ExportFormat::Png { .. }) => Ok(self),
            (target, ExportFormat::Svg) if !target.has_svg() => Err(format!(
                "{name} has no vector figure (svg is made of phase_plane, potential, \
                 time_series, bifurcation, period_energy and poincare); export it as png"
            )),
            (
                target,
                ExportFormat::Csv {
                    data: DataKind::Section,
                    ..
                },
            ) if target != ExportTarget::View(ViewKind::Poincare) => Err(format!(
                "data section: the Poincaré section's points are the poincare view's csv, not {name}'s"
            )),
            (_, ExportFormat::Svg | ExportFormat::Csv { .. }) => Ok(self),
        }
    }

    /// The request a script makes: `export(view, format, options)` with `view` a target's
    /// name, `format` `png`, `svg`, `csv` or `json`, and the options `scale` (PNG, default 1),
    /// `data` (`trajectories` or `equilibria`, CSV; default the view's) and `selected` (CSV
    /// of the selected trajectory only).
    pub fn parse(view: &str, format: &str, options: &serde_json::Value) -> Result<Self, String> {
        let target = ExportTarget::from_name(view).ok_or_else(|| {
            format!(
                "unknown view '{view}': one of app, lecture, {}",
                ViewKind::ALL.map(ViewKind::name).join(", ")
            )
        })?;
        let option = |key: &str| options.get(key).filter(|v| !v.is_null());
        let format = match format {
            "png" => {
                let scale = match option("scale") {
                    None => 1,
                    Some(v) => v
                        .as_u64()
                        .and_then(|s| u32::try_from(s).ok())
                        .ok_or_else(|| {
                            format!(
                                "scale {v}: allowed range is [1, {MAX_PNG_SCALE}], a whole number"
                            )
                        })?,
                };
                ExportFormat::Png { scale }
            }
            "svg" => ExportFormat::Svg,
            "csv" => {
                let data = match option("data") {
                    None => default_data(target),
                    Some(v) => v.as_str().and_then(DataKind::from_name).ok_or_else(|| {
                        format!("data {v}: one of trajectories, equilibria, section")
                    })?,
                };
                let selected_only = match option("selected") {
                    None => false,
                    Some(v) => v
                        .as_bool()
                        .ok_or_else(|| format!("selected {v}: true or false"))?,
                };
                ExportFormat::Csv {
                    data,
                    selected_only,
                }
            }
            "json" => ExportFormat::LectureJson,
            other => {
                return Err(format!(
                    "unknown format '{other}': one of png, svg, csv, json"
                ));
            }
        };
        Self { target, format }.check()
    }
}

/// The numbers a CSV of `target` holds by default: the trajectories for the phase plane, φ(t)
/// and the 3D view, the equilibria for the others.
pub fn default_data(target: ExportTarget) -> DataKind {
    match target.figure_view() {
        Some(view) => view.default_data(),
        None => match target {
            ExportTarget::View(ViewKind::Scene) => DataKind::Trajectories,
            ExportTarget::View(ViewKind::Poincare) => DataKind::Section,
            _ => DataKind::Equilibria,
        },
    }
}

/// The entries for one view: PNG at each scale, SVG where it has a figure, its CSV.
fn view_entries_ui(
    ui: &mut egui::Ui,
    kind: ViewKind,
    title: &str,
    requests: &mut Vec<ExportRequest>,
) {
    let target = ExportTarget::View(kind);
    let ask = |requests: &mut Vec<ExportRequest>, format| {
        requests.push(ExportRequest { target, format });
    };
    ui.horizontal(|ui| {
        ui.label("PNG");
        for scale in PNG_SCALES {
            if ui
                .small_button(format!("{scale}×"))
                .on_hover_text(format!("{title} drawn {scale} times finer than on screen"))
                .clicked()
            {
                ask(requests, ExportFormat::Png { scale });
                ui.close();
            }
        }
    });
    if target.has_svg()
        && ui
            .button("SVG")
            .on_hover_text("A vector figure: axes with units, a caption with the parameters")
            .clicked()
    {
        ask(requests, ExportFormat::Svg);
        ui.close();
    }
    if kind == ViewKind::Bookmarks {
        if ui.button("lecture (JSON)").clicked() {
            requests.push(ExportRequest {
                target: ExportTarget::Lecture,
                format: ExportFormat::LectureJson,
            });
            ui.close();
        }
        return;
    }
    let data = default_data(target);
    if ui.button(format!("CSV ({})", data.name())).clicked() {
        ask(
            requests,
            ExportFormat::Csv {
                data,
                selected_only: false,
            },
        );
        ui.close();
    }
}

/// The "Export" menu: the window as PNG, each view shown, the numbers, the lecture.
pub fn export_menu_ui(
    ui: &mut egui::Ui,
    shown: &[ViewKind],
    has_selection: bool,
    free_support: bool,
    requests: &mut Vec<ExportRequest>,
) {
    ui.horizontal(|ui| {
        ui.label("window as PNG");
        for scale in PNG_SCALES {
            if ui
                .small_button(format!("{scale}×"))
                .on_hover_text(format!("The whole window drawn {scale} times finer"))
                .clicked()
            {
                requests.push(ExportRequest {
                    target: ExportTarget::Window,
                    format: ExportFormat::Png { scale },
                });
                ui.close();
            }
        }
    });
    ui.separator();
    for &kind in shown {
        if kind == ViewKind::Bookmarks {
            continue;
        }
        let title = kind.tab_title(free_support);
        ui.menu_button(title, |ui| view_entries_ui(ui, kind, title, requests));
    }
    ui.separator();
    let csv = |data, selected_only| ExportRequest {
        target: ExportTarget::View(ViewKind::PhasePlane),
        format: ExportFormat::Csv {
            data,
            selected_only,
        },
    };
    if ui
        .button("all trajectories (CSV)")
        .on_hover_text("t, φ, φ', E and the trajectory's index over the kept history")
        .clicked()
    {
        requests.push(csv(DataKind::Trajectories, false));
        ui.close();
    }
    if ui
        .add_enabled(
            has_selection,
            egui::Button::new("selected trajectory (CSV)"),
        )
        .clicked()
    {
        requests.push(csv(DataKind::Trajectories, true));
        ui.close();
    }
    if ui
        .button("equilibria (CSV)")
        .on_hover_text("φ*, kind, V'' and E of each equilibrium")
        .clicked()
    {
        requests.push(csv(DataKind::Equilibria, false));
        ui.close();
    }
    ui.separator();
    if ui
        .button("lecture (JSON)")
        .on_hover_text("The bookmarks as a lecture file, to open again or drop onto the app")
        .clicked()
    {
        requests.push(ExportRequest {
            target: ExportTarget::Lecture,
            format: ExportFormat::LectureJson,
        });
        ui.close();
    }
}

/// The "export" button in a view's tab bar (`title`: the view's, as its tab shows it): that
/// view's entries.
pub fn view_export_button_ui(
    ui: &mut egui::Ui,
    kind: ViewKind,
    title: &str,
    requests: &mut Vec<ExportRequest>,
) {
    ui.menu_button("export", |ui| view_entries_ui(ui, kind, title, requests))
        .response
        .on_hover_text(format!("Save {title} as PNG, SVG or CSV"));
}
