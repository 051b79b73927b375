//! `gyrorotor figure`: a plot view as an SVG figure, or its data as CSV, without a window
//! (`crate::figure`, the code the app's export uses).
//!
//! The trajectories start at `--ic` (default: the parameters' showcase trajectories) and run
//! for `--t` seconds in the app's live simulation (`sim::Sim`, in its fixed ticks), so the
//! figure shows what the app shows after that time. The file replaces `--out` only once it
//! is complete ([`crate::atomic_file`]): on any failure the old file is untouched.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use serde::Serialize;

use super::UsageError;
use super::parse::{parse_motion_param, parse_theme};
use super::progress::Progress;
use crate::app::Settings;
use crate::app::offscreen::{self, AppPicture};
use crate::atomic_file::AtomicFile;
use crate::figure::{self, DataKind, FigureOptions, FigureView, MAX_SIZE_PX, MIN_SIZE_PX};
use crate::physics::fields::{self, IcError};
use crate::physics::free_support::Support;
use crate::physics::{Drive, ParamField, Params, PhasePortrait, State, parse_in_range};
use crate::sim::clock::MAX_STEPS_PER_FRAME;
use crate::sim::{DT_S, Intent, MAX_TRAJECTORIES, Sim, showcase_initial_conditions};
use crate::ui::ViewOptions;
use crate::ui::layout::{Layout, ViewKind};
use crate::ui::potential::PotentialOptions;
use crate::ui::time_series::TimeSeriesOptions;

/// Longest simulated time of `figure` [s] (the kept history is the last 60 s).
pub const MAX_FIGURE_T_S: f64 = 1000.0;

/// `figure`'s arguments.
#[derive(Debug, Args)]
pub struct FigureArgs {
    /// The view: phase-plane, potential, time-series, bifurcation, period-energy (SVG, PNG
    /// or CSV); scene (the 3D view), atlas, lambda-psi or app (the whole window) (PNG only);
    /// poincare (with --drive modulated: PNG, SVG, or its points as CSV).
    #[arg(value_name = "VIEW", value_parser = parse_view)]
    pub view: CliView,
    /// PNG only: pixels per point, a whole number in [1, 8]: the picture has
    /// (width·K) × (height·K) pixels, the layout of a width × height figure drawn K times
    /// finer (as the app's export at K×).
    #[arg(long, value_name = "K", default_value = "1", allow_hyphen_values = true, value_parser = parse_scale)]
    pub scale: u32,
    /// Output file: FILE.svg (the figure), FILE.png (the app's pixels) or FILE.csv (its
    /// data: see --data). A name that starts with '-' is a file name here (`--out -.svg`).
    #[arg(long, value_name = "FILE", allow_hyphen_values = true)]
    pub out: PathBuf,
    /// Width of the figure [px = SVG user units], in [240, 8192].
    #[arg(long, value_name = "PX", default_value = "800", allow_hyphen_values = true, value_parser = parse_size)]
    pub width: u32,
    /// Height of the figure [px = SVG user units], in [240, 8192].
    #[arg(long, value_name = "PX", default_value = "600", allow_hyphen_values = true, value_parser = parse_size)]
    pub height: u32,
    /// The trajectories' starts, `PHI0,DPHI0;PHI0,DPHI0;…` [rad, rad/s] (`""`: none; at most
    /// 100). Default: the parameters' showcase trajectories.
    #[arg(long, value_name = "PHI0,DPHI0;…", allow_hyphen_values = true, value_parser = parse_ics)]
    pub ic: Option<InitialConditions>,
    /// How long the trajectories run [s], in [0, 1000] (the app keeps the last 60 s).
    #[arg(long, value_name = "S", default_value = "10", allow_hyphen_values = true, value_parser = parse_t)]
    pub t: f64,
    /// The selected trajectory (from 0): the one φ(t) shows, drawn thicker in the phase
    /// plane, whose energy the potential marks; in a CSV of the trajectories, the only one.
    #[arg(long, value_name = "N")]
    pub trajectory: Option<usize>,
    /// bifurcation: the parameter swept over its slider range (e, r, beta_deg, a, omega2, g;
    /// default omega2).
    #[arg(long, value_name = "NAME", value_parser = parse_motion_param)]
    pub param: Option<ParamField>,
    /// potential: V for five values of this parameter over its slider range (e, r,
    /// beta_deg, a, omega2, g).
    #[arg(long, value_name = "NAME", value_parser = parse_motion_param)]
    pub overlay: Option<ParamField>,
    /// time-series: φ'(t) too.
    #[arg(long)]
    pub dphi: bool,
    /// The theme: dark, light or projector (default: light for an SVG, the print look; dark
    /// for a PNG, the app's look).
    #[arg(long, value_name = "NAME", value_parser = parse_theme)]
    pub theme: Option<crate::plots::Theme>,
    /// CSV only: `trajectories` (index,t_s,phi_rad,dphi_rad_per_s,energy per kept sample) or
    /// `equilibria` (phi_rad,kind,v2,energy). Default: trajectories for phase-plane and
    /// time-series, equilibria for the other views.
    #[arg(long, value_name = "KIND", value_parser = parse_data)]
    pub data: Option<DataKind>,
    /// PNG only: the support, driven (constant ω2) or free (--support free --j2 KG_M2: the
    /// app's free mode, the phase plane showing the reduced system).
    #[arg(skip)]
    pub support: super::state_flags::SupportArgs,
    /// A programmed support speed ω2(t) (--drive ramp|modulated and its numbers): for a PNG
    /// (the app under the programme) and for the view poincare, which needs --drive
    /// modulated (PNG, or its points as CSV).
    #[arg(skip)]
    pub drive: super::state_flags::DriveArgs,
    /// poincare: starts along φ' = 0 (default 24, as the app's view). Its points (FILE.csv)
    /// take `gyrorotor poincare`'s limits: [1, 1000]. The picture (FILE.png) is the app's
    /// view, which draws [2, 200] (its slider's range).
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = parse_starts)]
    pub starts: Option<u64>,
    /// poincare: periods sampled per start (default 300, as the app's view). Its points
    /// (FILE.csv) take `gyrorotor poincare`'s limits: [1, 100000], starts × periods at most
    /// 1000000, periods × 2π/Ω at most 1e5 s. The picture (FILE.png) is the app's view, which
    /// draws [10, 5000] periods and at most 200000 points (its sliders' ranges: the points it
    /// redraws every frame).
    #[arg(long, value_name = "K", allow_hyphen_values = true, value_parser = parse_periods)]
    pub periods: Option<u64>,
}

/// A view `figure` makes: a plot view (SVG, PNG, CSV), or the 3D view or the whole app
/// (PNG).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CliView {
    /// A plot view.
    Plot(FigureView),
    /// A view drawn only by the app: the 3D view (`scene`), the regime atlas (`atlas`), the
    /// (λ, ψ) map (`lambda-psi`).
    AppOnly(ViewKind),
    /// The whole window.
    App,
}

/// The views only the app draws, by their names here.
const APP_ONLY: [(&str, ViewKind); 4] = [
    ("scene", ViewKind::Scene),
    ("atlas", ViewKind::Atlas),
    ("lambda-psi", ViewKind::LambdaPsi),
    ("poincare", ViewKind::Poincare),
];

impl CliView {
    fn name(self) -> &'static str {
        match self {
            Self::Plot(v) => v.name(),
            Self::AppOnly(kind) => APP_ONLY
                .iter()
                .find(|(_, k)| *k == kind)
                .map_or("app", |(name, _)| name),
            Self::App => "app",
        }
    }

    /// The app's layout that shows this view (the whole window: the standard layout).
    fn layout(self) -> Layout {
        let kind = match self {
            Self::Plot(FigureView::PhasePlane) => ViewKind::PhasePlane,
            Self::Plot(FigureView::Potential) => ViewKind::Potential,
            Self::Plot(FigureView::TimeSeries) => ViewKind::TimeSeries,
            Self::Plot(FigureView::Bifurcation) => ViewKind::Bifurcation,
            Self::Plot(FigureView::PeriodEnergy) => ViewKind::PeriodEnergy,
            Self::AppOnly(kind) => kind,
            Self::App => return Layout::default(),
        };
        Layout::view(kind)
    }
}

/// Initial conditions as `--ic` gives them.
#[derive(Clone, Debug, PartialEq)]
pub struct InitialConditions(pub Vec<State>);

/// What `figure` prints (one JSON line).
#[derive(Serialize)]
struct FigureOut {
    /// The file written, as given (lossily where the path is not UTF-8).
    out: String,
    /// The view's name.
    view: &'static str,
    /// `svg`, `png` or `csv`.
    format: &'static str,
    /// PNG only: its size [px].
    #[serde(skip_serializing_if = "Option::is_none")]
    width_px: Option<u32>,
    /// PNG only: its height [px].
    #[serde(skip_serializing_if = "Option::is_none")]
    height_px: Option<u32>,
    /// CSV only: `trajectories` or `equilibria`.
    #[serde(skip_serializing_if = "Option::is_none")]
    data: Option<&'static str>,
    /// Size of the file written [bytes].
    bytes: usize,
}

/// The file's kind, from the name's extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Svg,
    Png,
    Csv,
}

/// Makes the figure or the data, writes it atomically, prints one JSON line.
pub(super) fn figure(params: &Params, args: &FigureArgs) -> Result<String, UsageError> {
    let out = &args.out;
    let format = format_of(out)?;
    let cli_view = args.view;
    if cli_view == CliView::AppOnly(ViewKind::Poincare) && format != Format::Png {
        if args.scale != 1 {
            return Err(scale_needs_png(args.scale));
        }
        return section_file(params, args, format);
    }
    let view = plot_view(cli_view, format, out)?;
    check_size(args, format)?;
    let Checked {
        support,
        drive,
        poincare_counts,
    } = check_flags(params, args, view, format)?;
    let starts = starts_of(params, args, view, format)?;
    // The place is checked before any work (an unwritable directory is bad input): the
    // temporary file beside the target, removed again if anything below fails.
    let file =
        AtomicFile::create(out).map_err(|e| bad_out(out, format!("cannot write there ({e})")))?;
    if format == Format::Png {
        let picture = AppPicture {
            settings: Settings {
                params: *params,
                initial_conditions: starts,
                view: ViewOptions {
                    potential: PotentialOptions {
                        overlay: args.overlay,
                    },
                    time_series: TimeSeriesOptions {
                        show_dphi: args.dphi,
                        ..TimeSeriesOptions::default()
                    },
                    layout: cli_view.layout(),
                    theme: args.theme.unwrap_or(crate::plots::Theme::Dark),
                    ..ViewOptions::default()
                },
                rate: 1.0,
                support,
                drive,
            },
            selected: args.trajectory,
            bifurcation_field: args.param,
            t_s: args.t,
            chrome: cli_view == CliView::App,
            size_pt: [args.width, args.height],
            scale: args.scale,
            poincare_counts,
        };
        return png(&picture, args, file);
    }
    let motion = (support, drive);
    svg_or_csv(params, args, (view, format), motion, &starts, file)
}

/// "error: invalid value 'FILE' for '--out <FILE>': WHY".
fn bad_out(out: &Path, why: impl std::fmt::Display) -> UsageError {
    UsageError::invalid_value("--out <FILE>", &out.display().to_string(), &why.to_string())
}

/// `--scale` other than 1 beside a file that is not a PNG.
fn scale_needs_png(scale: u32) -> UsageError {
    UsageError::invalid_value(
        "--scale <K>",
        &scale.to_string(),
        "applies to a .png --out only",
    )
}

/// The file's kind, from the extension of `--out`.
fn format_of(out: &Path) -> Result<Format, UsageError> {
    let extension = out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match extension.as_deref() {
        Some("svg") => Ok(Format::Svg),
        Some("csv") => Ok(Format::Csv),
        Some("png") => Ok(Format::Png),
        _ => Err(bad_out(
            out,
            "the file name must end in .svg (the figure), .png (its pixels) or .csv (its data)",
        )),
    }
}

/// The plot view drawn (a PNG of an app-only view: the phase plane's, unused), or why the
/// view cannot be made in this format.
fn plot_view(cli_view: CliView, format: Format, out: &Path) -> Result<FigureView, UsageError> {
    match (cli_view, format) {
        (CliView::Plot(v), _) => Ok(v),
        (_, Format::Png) => Ok(FigureView::PhasePlane),
        (other, _) => Err(bad_out(
            out,
            format!("the view {} is made as a PNG only (FILE.png)", other.name()),
        )),
    }
}

/// `--scale` only for a PNG, and the PNG's pixels within [`MAX_SIZE_PX`].
fn check_size(args: &FigureArgs, format: Format) -> Result<(), UsageError> {
    if args.scale != 1 && format != Format::Png {
        return Err(scale_needs_png(args.scale));
    }
    for (flag, size) in [("--width", args.width), ("--height", args.height)] {
        if format == Format::Png && u64::from(size) * u64::from(args.scale) > u64::from(MAX_SIZE_PX)
        {
            return Err(UsageError::invalid_value(
                "--scale <K>",
                &args.scale.to_string(),
                &format!(
                    "{flag} {size} × {} is more than {MAX_SIZE_PX} px",
                    args.scale
                ),
            ));
        }
    }
    Ok(())
}

/// Each flag only where it applies to the view and the format; the support, the programme
/// and (for the view poincare) the section's counts.
fn check_flags(
    params: &Params,
    args: &FigureArgs,
    view: FigureView,
    format: Format,
) -> Result<Checked, UsageError> {
    let cli_view = args.view;
    let plot = matches!(cli_view, CliView::Plot(_));
    let only = |flag: &str, given: bool, applies: bool, to: &str| {
        if given && !applies {
            Err(UsageError(format!(
                "error: unexpected argument '{flag}' for view {}: it applies to {to} only",
                cli_view.name()
            )))
        } else {
            Ok(())
        }
    };
    only(
        "--param",
        args.param.is_some(),
        plot && view == FigureView::Bifurcation,
        "bifurcation",
    )?;
    only(
        "--overlay",
        args.overlay.is_some(),
        plot && view == FigureView::Potential,
        "potential",
    )?;
    only(
        "--dphi",
        args.dphi,
        plot && view == FigureView::TimeSeries,
        "time-series",
    )?;
    only(
        "--data",
        args.data.is_some(),
        format == Format::Csv,
        "a .csv --out",
    )?;
    only(
        "--data section",
        args.data == Some(DataKind::Section),
        false,
        "poincare --out FILE.csv",
    )?;
    let support = args.support.resolve()?;
    let free = support != Support::Driven;
    let driven_only = matches!(
        cli_view,
        CliView::Plot(FigureView::Bifurcation | FigureView::PeriodEnergy)
    ) && format != Format::Png;
    if free && driven_only {
        return Err(UsageError(format!(
            "error: unexpected argument '--support free' for view {}: its figure is about the \
             driven support's one degree of freedom (ω2 constant); a free support's are \
             phase-plane, potential, time-series, and scene or app as a PNG",
            cli_view.name()
        )));
    }
    let drive = args.drive.resolve()?;
    if !drive.is_constant() {
        if support != crate::physics::free_support::Support::Driven {
            super::state_flags::refuse_programme(drive)?;
        }
        super::state_flags::driven(params, drive)?;
    }
    let section = cli_view == CliView::AppOnly(ViewKind::Poincare);
    only("--starts", args.starts.is_some(), section, "poincare")?;
    only("--periods", args.periods.is_some(), section, "poincare")?;
    // The view's ranges, then '--drive modulated', then the section's size.
    let poincare_counts = if section {
        Some(section_counts(args, drive, true)?)
    } else {
        None
    };
    Ok(Checked {
        support,
        drive,
        poincare_counts,
    })
}

/// What [`check_flags`] finds the flags ask for.
struct Checked {
    support: Support,
    drive: Drive,
    /// The view poincare's starts and periods.
    poincare_counts: Option<(usize, u64)>,
}

/// The trajectories' starts (`--ic`, else the showcase ones), with `--trajectory` among them
/// and a trajectory for a time-series figure.
fn starts_of(
    params: &Params,
    args: &FigureArgs,
    view: FigureView,
    format: Format,
) -> Result<Vec<State>, UsageError> {
    let portrait = PhasePortrait::new(crate::physics::Coefficients::from_params(params));
    let starts = match &args.ic {
        Some(InitialConditions(ics)) => ics.clone(),
        None => showcase_initial_conditions(&portrait),
    };
    if let Some(n) = args.trajectory
        && n >= starts.len()
    {
        let allowed = match starts.len() {
            0 => "there is no trajectory".to_owned(),
            k => format!("allowed range is [0, {}] ({k} trajectories)", k - 1),
        };
        return Err(UsageError::invalid_value(
            "--trajectory <N>",
            &n.to_string(),
            &format!("out of range; {allowed}"),
        ));
    }
    let plot = matches!(args.view, CliView::Plot(_));
    if plot && view == FigureView::TimeSeries && format != Format::Csv && starts.is_empty() {
        return Err(UsageError::invalid_value(
            "--ic <PHI0,DPHI0;…>",
            "",
            "time-series needs a trajectory",
        ));
    }
    Ok(starts)
}

/// The app's pixels (`--out FILE.png`), written to `file`.
fn png(
    picture: &AppPicture,
    args: &FigureArgs,
    mut file: AtomicFile,
) -> Result<String, UsageError> {
    let out = &args.out;
    let [w, h] = picture.size_px();
    let pixels = offscreen::render(picture).map_err(UsageError::cannot_render)?;
    let image = image::RgbaImage::from_raw(w, h, pixels)
        .ok_or_else(|| UsageError("error: the rendered image has the wrong size".into()))?;
    let mut png = Vec::new();
    image
        .write_with_encoder(image::codecs::png::PngEncoder::new(&mut png))
        .map_err(|e| bad_out(out, format!("cannot encode the PNG ({e})")))?;
    file.write_all(&png)
        .and_then(|()| file.commit())
        .map_err(|e| bad_out(out, format!("cannot write the file ({e})")))?;
    json_line(&FigureOut {
        out: out.to_string_lossy().into_owned(),
        view: args.view.name(),
        format: "png",
        width_px: Some(w),
        height_px: Some(h),
        data: None,
        bytes: png.len(),
    })
}

/// The figure (`--out FILE.svg`) or its data (`--out FILE.csv`) after the live simulation
/// ran for `--t`, written to `file`.
fn svg_or_csv(
    params: &Params,
    args: &FigureArgs,
    (view, format): (FigureView, Format),
    (support, drive): (Support, Drive),
    starts: &[State],
    mut file: AtomicFile,
) -> Result<String, UsageError> {
    let mut sim = Sim::new(*params, starts);
    // As the app starts from settings: the support, then the programme.
    sim.apply(Intent::SetSupport(support));
    sim.apply(Intent::SetDrive(drive));
    if let Some(n) = args.trajectory {
        sim.apply(Intent::Select(n));
    }
    {
        let progress = Progress::new("figure: simulating", ticks_for(&sim, args.t), "ticks");
        run_for_with(&mut sim, args.t, |n| progress.inc(n));
    }
    // The portrait of the instantaneous potential at the export's time (a programme).
    sim.refresh_instantaneous();
    let data = match format {
        Format::Csv => Some(args.data.unwrap_or(view.default_data())),
        Format::Svg | Format::Png => None,
    };
    let text = match data {
        Some(DataKind::Trajectories) => figure::trajectories_csv(&sim, args.trajectory),
        Some(DataKind::Equilibria) => figure::shown_equilibria_csv(&sim),
        // Refused above: the section is `section_csv`'s.
        Some(DataKind::Section) => String::new(),
        None => {
            let options = FigureOptions {
                width_px: args.width,
                height_px: args.height,
                overlay: args.overlay,
                bifurcation_field: args.param.unwrap_or(ParamField::Omega2),
                show_dphi: args.dphi,
                theme: args.theme.unwrap_or(crate::plots::Theme::Light),
                ..FigureOptions::default()
            };
            figure::svg(view, &sim, &options)
                .map_err(|e| UsageError(format!("error: cannot make the figure: {e}")))?
                .svg
        }
    };
    let out = &args.out;
    file.write_all(text.as_bytes())
        .and_then(|()| file.commit())
        .map_err(|e| bad_out(out, format!("cannot write the file ({e})")))?;
    json_line(&FigureOut {
        out: out.to_string_lossy().into_owned(),
        view: view.name(),
        format: match format {
            Format::Svg => "svg",
            Format::Png => "png",
            Format::Csv => "csv",
        },
        width_px: None,
        height_px: None,
        data: data.map(DataKind::name),
        bytes: text.len(),
    })
}

/// What `figure` prints: one JSON line.
fn json_line(out: &FigureOut) -> Result<String, UsageError> {
    let mut line = serde_json::to_string(out).map_err(UsageError::unformattable)?;
    line.push('\n');
    Ok(line)
}

/// The view poincare without `--drive modulated`.
fn needs_modulation() -> UsageError {
    UsageError(
        "error: the view poincare needs '--drive modulated' with '--mod-depth EPS' and '--mod-omega RAD_PER_S' (the section samples once per period 2π/Ω)".into(),
    )
}

/// `--starts` and `--periods` of the view poincare (the view's defaults where not given).
/// Its points (`--out FILE.csv`) take `gyrorotor poincare`'s limits
/// ([`super::poincare::check_section_size`]); its picture (`--out FILE.png`) is the app's
/// view, whose ranges are its sliders' ([`crate::ui::poincare::STARTS_RANGE`],
/// [`crate::ui::poincare::PERIODS_RANGE`], [`crate::ui::poincare::MAX_POINTS`]: what it
/// redraws every frame), so a picture outside them is refused with the reason.
fn section_counts(
    args: &FigureArgs,
    drive: crate::physics::Drive,
    picture: bool,
) -> Result<(usize, u64), UsageError> {
    use crate::ui::poincare::{
        DEFAULT_PERIODS, DEFAULT_STARTS, MAX_POINTS, PERIODS_RANGE, STARTS_RANGE,
    };
    let starts = args.starts.unwrap_or(DEFAULT_STARTS as u64);
    let periods = args.periods.unwrap_or(DEFAULT_PERIODS);
    if picture {
        let refuse = |flag: &str, value: u64, allowed: String| {
            Err(UsageError(format!(
                "error: invalid value '{value}' for '{flag}': the picture (.png) is the app's Poincaré view, which draws {allowed} (its sliders' ranges: the points it redraws every frame); its points as --out FILE.csv, or `gyrorotor poincare`, take more"
            )))
        };
        let (s_min, s_max) = (STARTS_RANGE.0 as u64, STARTS_RANGE.1 as u64);
        if !(s_min..=s_max).contains(&starts) {
            return refuse("--starts <N>", starts, format!("[{s_min}, {s_max}] starts"));
        }
        if !(PERIODS_RANGE.0..=PERIODS_RANGE.1).contains(&periods) {
            return refuse(
                "--periods <K>",
                periods,
                format!("[{}, {}] periods", PERIODS_RANGE.0, PERIODS_RANGE.1),
            );
        }
        if starts * periods > MAX_POINTS {
            return refuse(
                "--periods <K>",
                periods,
                format!("at most {MAX_POINTS} points (starts × periods)"),
            );
        }
    }
    let period_s = drive.period_s().ok_or_else(needs_modulation)?;
    super::poincare::check_section_size(starts, periods, period_s)?;
    // starts ≤ MAX_STARTS (1000): fits usize.
    Ok((starts as usize, periods))
}

/// `figure poincare --out FILE.csv` or `FILE.svg`: the view's section (its starts along
/// φ' = 0, its integrator and tolerance), computed to the end, as [`figure::section_csv`]
/// or [`figure::section_svg`] draws it.
fn section_file(params: &Params, args: &FigureArgs, format: Format) -> Result<String, UsageError> {
    let out = &args.out;
    match args.data {
        None => {}
        Some(DataKind::Section) if format == Format::Csv => {}
        Some(_) if format != Format::Csv => {
            return Err(UsageError(
                "error: unexpected argument '--data' for view poincare: it applies to a .csv --out only".into(),
            ));
        }
        Some(other) => {
            return Err(UsageError(format!(
                "error: invalid value '{}' for '--data <KIND>': the view poincare's CSV is its section; allowed: section",
                other.name()
            )));
        }
    }
    if args.support.resolve()? != crate::physics::free_support::Support::Driven {
        return Err(UsageError(
            "error: unexpected argument '--support free' for view poincare: the section is the driven support's modulated programme".into(),
        ));
    }
    let drive = args.drive.resolve()?;
    if !matches!(drive, crate::physics::Drive::Modulated { .. }) {
        return Err(needs_modulation());
    }
    let d = super::state_flags::driven(params, drive)?;
    let (starts, periods) = section_counts(args, drive, false)?;
    let mut file =
        AtomicFile::create(out).map_err(|e| bad_out(out, format!("cannot write there ({e})")))?;
    let options = crate::physics::integrators::AdaptiveOptions::with_tolerance(
        crate::ui::poincare::TOLERANCE,
    );
    let mut job = crate::sim::PoincareJob::new(
        d,
        crate::physics::poincare::section_starts(starts),
        periods,
        options,
    )
    .map_err(|e| UsageError(format!("error: cannot compute the section: {e}")))?;
    let progress = Progress::new("figure poincare", starts as u64 * periods, "points");
    while !job.is_complete() {
        let before = job.points_done();
        job.work(usize::MAX);
        progress.inc((job.points_done() - before) as u64);
    }
    drop(progress);
    if let Some((i, e)) = job.error() {
        return Err(UsageError(format!(
            "error: integration failed for start {i} ({e})"
        )));
    }
    let (text, size, data) = if format == Format::Svg {
        let mut sim = Sim::new(*params, &[]);
        sim.apply(Intent::SetDrive(drive));
        let options = FigureOptions {
            width_px: args.width,
            height_px: args.height,
            theme: args.theme.unwrap_or(crate::plots::Theme::Light),
            ..FigureOptions::default()
        };
        let svg = figure::section_svg(&sim, &job, 0, &options)
            .map_err(|e| UsageError(format!("error: cannot make the figure: {e}")))?;
        (svg.svg, Some((args.width, args.height)), None)
    } else {
        (
            figure::section_csv(&job),
            None,
            Some(DataKind::Section.name()),
        )
    };
    file.write_all(text.as_bytes())
        .and_then(|()| file.commit())
        .map_err(|e| bad_out(out, format!("cannot write the file ({e})")))?;
    json_line(&FigureOut {
        out: out.to_string_lossy().into_owned(),
        view: "poincare",
        format: if format == Format::Svg { "svg" } else { "csv" },
        width_px: size.map(|s| s.0),
        height_px: size.map(|s| s.1),
        data,
        bytes: text.len(),
    })
}

/// Runs the live simulation for `t_s` seconds: ⌊t_s / DT_S⌉ ticks, in frames as the app
/// takes them (each within its frame budget; the motion does not depend on the frames).
pub fn run_for(sim: &mut Sim, t_s: f64) {
    run_for_with(sim, t_s, |_| {});
}

/// [`run_for`], reporting the ticks of each frame to `done_ticks` (the progress bar).
fn run_for_with(sim: &mut Sim, t_s: f64, mut done_ticks: impl FnMut(u64)) {
    if sim.trajectories().is_empty() {
        return;
    }
    // t_s ≤ MAX_FIGURE_T_S: at most 10⁶ ticks, exact.
    let ticks = (t_s / DT_S).round() as u64;
    let mut done = 0;
    while done < ticks {
        let ask = (ticks - done).min(MAX_STEPS_PER_FRAME);
        let taken = sim.advance(ask as f64 * DT_S);
        done_ticks(taken);
        done += taken;
    }
}

/// The ticks [`run_for`] takes for `t_s` seconds (none without trajectories).
fn ticks_for(sim: &Sim, t_s: f64) -> u64 {
    if sim.trajectories().is_empty() {
        0
    } else {
        (t_s / DT_S).round() as u64
    }
}

fn parse_view(s: &str) -> Result<CliView, String> {
    let name = s.trim();
    if name == "app" {
        return Ok(CliView::App);
    }
    if let Some((_, kind)) = APP_ONLY.iter().find(|(n, _)| *n == name) {
        return Ok(CliView::AppOnly(*kind));
    }
    FigureView::from_name(name)
        .map(CliView::Plot)
        .ok_or_else(|| {
            format!(
                "unknown view; allowed: {}, scene, atlas, lambda-psi, poincare, app",
                FigureView::names()
            )
        })
}

fn parse_starts(s: &str) -> Result<u64, String> {
    super::poincare::parse_starts(s)
}

fn parse_periods(s: &str) -> Result<u64, String> {
    super::poincare::parse_periods(s)
}

fn parse_scale(s: &str) -> Result<u32, String> {
    let k = parse_in_range(s, 1.0, 8.0, "")?;
    if k.fract() == 0.0 {
        Ok(k as u32)
    } else {
        Err("not a whole number; allowed: 1, 2, … 8".into())
    }
}

fn parse_data(s: &str) -> Result<DataKind, String> {
    DataKind::from_name(s.trim()).ok_or_else(|| {
        let names = DataKind::ALL.map(DataKind::name).join(", ");
        format!("unknown data; allowed: {names}")
    })
}

fn parse_size(s: &str) -> Result<u32, String> {
    let what = format!("allowed range is whole numbers in [{MIN_SIZE_PX}, {MAX_SIZE_PX}] px");
    let v =
        parse_in_range(s, f64::from(MIN_SIZE_PX), f64::from(MAX_SIZE_PX), "px").map_err(|e| {
            e.split(';')
                .next()
                .map_or(what.clone(), |why| format!("{why}; {what}"))
        })?;
    if v.fract() != 0.0 {
        return Err(format!("not a whole number; {what}"));
    }
    // Whole and within [MIN_SIZE_PX, MAX_SIZE_PX]: exact.
    Ok(v as u32)
}

fn parse_t(s: &str) -> Result<f64, String> {
    parse_in_range(s, 0.0, MAX_FIGURE_T_S, "s")
}

/// `PHI0,DPHI0;PHI0,DPHI0;…`: each number finite within ±1e6 (the state's
/// [`fields::PHI0`], [`fields::DPHI0`], as links read them); an empty text is none.
fn parse_ics(s: &str) -> Result<InitialConditions, String> {
    let text = s.trim();
    if text.is_empty() {
        return Ok(InitialConditions(Vec::new()));
    }
    let mut out = Vec::new();
    for (k, part) in text.split(';').enumerate() {
        let ic = fields::parse_initial_condition(part).map_err(|e| match e {
            IcError::NotAPair => format!("trajectory {k}: '{}' is not PHI0,DPHI0", part.trim()),
            IcError::Phi(e) => format!("trajectory {k}: φ0 {e}"),
            IcError::Dphi(e) => format!("trajectory {k}: φ'0 {e}"),
        })?;
        out.push(ic);
    }
    if out.len() > MAX_TRAJECTORIES {
        return Err(format!(
            "{} trajectories; at most {MAX_TRAJECTORIES} are allowed",
            out.len()
        ));
    }
    Ok(InitialConditions(out))
}
