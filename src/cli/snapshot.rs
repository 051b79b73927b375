//! `gyrorotor snapshot`: renders the whole app or the 3D view alone, headless, to a PNG
//! (figures for slides, and what the tests use).
//!
//! The picture replaces `--out` only once it is complete: it is rendered first, then
//! written beside the target and renamed over it ([`crate::atomic_file`]). On any failure —
//! no adapter, a GPU error, a full disk — the old file is untouched and no temporary file is
//! left behind.

use serde::Serialize;

use super::UsageError;
use super::args::{SnapshotArgs, View};
use crate::atomic_file::AtomicFile;
use crate::physics::{Params, State};
use crate::scene::camera::Camera;
use crate::scene::gpu_errors::capture;
use crate::scene::placement::scene_pose;
use crate::scene::renderer::{SceneRenderer, frame_from_pose, headless_device};

/// What `snapshot` prints (one JSON line).
#[derive(Serialize)]
struct SnapshotOut {
    /// The file written, as given. A path that is not UTF-8 is shown lossily (each invalid
    /// byte sequence as U+FFFD), so the JSON is valid for every path.
    out: String,
    /// Width [px].
    width: u32,
    /// Height [px].
    height: u32,
}

/// Renders and writes the PNG; prints one JSON line saying what was written.
pub(super) fn snapshot(params: &Params, args: &SnapshotArgs) -> Result<String, UsageError> {
    let out = &args.out;
    let bad_out = |why: String| {
        UsageError::invalid_value("--out <FILE.png>", &out.display().to_string(), &why)
    };
    let is_png = out
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !is_png {
        return Err(bad_out("the file name must end in .png".into()));
    }
    // Check the place before any GPU work (an unwritable directory is bad input): the
    // temporary file beside the target. Dropped on any error below, it removes itself.
    let mut file =
        AtomicFile::create(out).map_err(|e| bad_out(format!("cannot write there ({e})")))?;
    let no_gpu = |e: String| UsageError::cannot_render(e);
    let drive = args.drive.resolve()?;
    if !drive.is_constant() {
        if args.view == View::Scene {
            return Err(UsageError(format!(
                "error: unexpected argument '--drive {}' for '--view scene': a programme applies to --view app only",
                drive.name()
            )));
        }
        super::state_flags::driven(params, drive)?;
    }
    let (w, h) = (args.width, args.height);
    let state = State::new(args.phi.unwrap_or(0.0), args.dphi.unwrap_or(0.0));
    let pixels = match args.view {
        View::App => {
            let start = (args.phi.is_some() || args.dphi.is_some()).then_some(state);
            crate::app::offscreen::render_app(
                params,
                drive,
                start,
                args.t,
                (&args.layout, args.theme),
                [w, h],
            )
            .map_err(no_gpu)?
        }
        View::Scene => render_scene(params, state, args.t, args.theme, [w, h]).map_err(no_gpu)?,
    };
    let image = image::RgbaImage::from_raw(w, h, pixels)
        .ok_or_else(|| UsageError("error: the rendered image has the wrong size".into()))?;
    image
        .write_with_encoder(image::codecs::png::PngEncoder::new(&mut file))
        .map_err(|e| bad_out(format!("cannot write the PNG ({e})")))?;
    file.commit()
        .map_err(|e| bad_out(format!("cannot write the PNG ({e})")))?;
    let mut text = serde_json::to_string(&SnapshotOut {
        out: out.to_string_lossy().into_owned(),
        width: w,
        height: h,
    })
    .map_err(UsageError::unformattable)?;
    text.push('\n');
    Ok(text)
}

/// The 3D view alone at state `y` and time `t_s` (the support turned by ω2 t).
fn render_scene(
    params: &Params,
    y: State,
    t_s: f64,
    theme: crate::plots::Theme,
    size_px: [u32; 2],
) -> Result<Vec<u8>, String> {
    let (device, queue) = headless_device()?;
    let pose = scene_pose(params, y, params.omega2_rad_per_s() * t_s);
    let frame =
        frame_from_pose(&pose, params.r_m(), Camera::for_scene(params, &pose)).in_theme(theme);
    // Every GPU error of the render ends as one line (not wgpu's default panic).
    capture(&device, || {
        let mut renderer = SceneRenderer::new(&device);
        let mut encoder = device.create_command_encoder(&Default::default());
        renderer.render(&device, &queue, &mut encoder, &frame, size_px);
        queue.submit([encoder.finish()]);
        renderer.read_pixels(&device, &queue)
    })?
    .map(|(_, _, pixels)| pixels)
    .ok_or_else(|| "cannot read the rendered image back".to_owned())
}
