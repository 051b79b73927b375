//! `gyrorotor snapshot`: renders the 3D view headless to a PNG (figures for slides, tests).

use glam::Vec3;

use super::UsageError;
use super::args::SnapshotArgs;
use crate::physics::{Params, State};
use crate::scene::placement::scene_pose;
use crate::scene::renderer::{Camera, SceneRenderer, frame_from_pose, headless_device};

/// Renders and writes the PNG; prints one line saying what was written.
pub(super) fn snapshot(params: &Params, args: &SnapshotArgs) -> Result<String, UsageError> {
    // Check the path before any GPU work: an unwritable path is bad input.
    let out = &args.out;
    if out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
        != Some("png")
    {
        return Err(UsageError(format!(
            "error: invalid value '{}' for '--out <FILE.png>': the file name must end in .png",
            out.display()
        )));
    }
    std::fs::write(out, []).map_err(|e| {
        UsageError(format!(
            "error: invalid value '{}' for '--out <FILE.png>': cannot write there ({e})",
            out.display()
        ))
    })?;
    let (device, queue) = headless_device().map_err(|e| {
        UsageError(format!(
            "error: cannot render: {e} (install a Vulkan driver, e.g. mesa-vulkan-drivers)"
        ))
    })?;
    let pose = scene_pose(
        params,
        State::new(args.phi, args.dphi),
        params.omega2_rad_per_s() * args.t,
    );
    let target = Vec3::new(
        0.0,
        params.a_m() as f32,
        -0.4 * (params.r_m() + params.e_m()) as f32,
    );
    let frame = frame_from_pose(
        &pose,
        params.r_m(),
        Camera::framing(pose.extent_m as f32, target),
    );
    let mut renderer = SceneRenderer::new(&device);
    let mut encoder = device.create_command_encoder(&Default::default());
    renderer.render(
        &device,
        &queue,
        &mut encoder,
        &frame,
        [args.width, args.height],
    );
    queue.submit([encoder.finish()]);
    let (w, h, pixels) = renderer
        .read_pixels(&device, &queue)
        .ok_or_else(|| UsageError("error: cannot read the rendered image back".into()))?;
    let image = image::RgbaImage::from_raw(w, h, pixels)
        .ok_or_else(|| UsageError("error: the rendered image has the wrong size".into()))?;
    image.save(out).map_err(|e| {
        UsageError(format!(
            "error: invalid value '{}' for '--out <FILE.png>': cannot write the PNG ({e})",
            out.display()
        ))
    })?;
    Ok(format!(
        "{{\"out\": {:?}, \"width\": {w}, \"height\": {h}}}\n",
        out.display().to_string()
    ))
}
