//! GPU errors (validation, out of memory, internal) as values instead of panics.
//!
//! wgpu hands every error that no error scope catches to the device's uncaptured-error
//! handler, whose default panics. Headless renders run inside error scopes
//! ([`capture`]) and end in one line of text; the app installs an [`ErrorLog`] as the handler
//! and turns what it records into a notice (the same works natively and in the browser,
//! where errors arrive asynchronously).

use std::sync::{Arc, Mutex, PoisonError};

use eframe::wgpu;

/// A wgpu error as one line: its kind and its description with line breaks folded.
pub fn one_line(error: &wgpu::Error) -> String {
    let kind = match error {
        wgpu::Error::OutOfMemory { .. } => return "GPU out of memory".to_owned(),
        wgpu::Error::Validation { .. } => "GPU validation error",
        wgpu::Error::Internal { .. } => "GPU internal error",
    };
    let text = error.to_string();
    let folded: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    format!("{kind}: {}", folded.join(" "))
}

/// The errors no scope caught, recorded by the device's uncaptured-error handler.
#[derive(Clone, Debug, Default)]
pub struct ErrorLog {
    errors: Arc<Mutex<Vec<String>>>,
}

impl ErrorLog {
    /// A log installed as `device`'s uncaptured-error handler (replacing wgpu's default,
    /// which panics).
    pub fn install(device: &wgpu::Device) -> Self {
        let log = Self::default();
        let errors = Arc::clone(&log.errors);
        device.on_uncaptured_error(Arc::new(move |error: wgpu::Error| {
            errors
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .push(one_line(&error));
        }));
        log
    }

    /// The errors recorded since the last call (oldest first), emptying the log.
    pub fn take(&self) -> Vec<String> {
        std::mem::take(&mut *self.errors.lock().unwrap_or_else(PoisonError::into_inner))
    }
}

/// Runs `work` with every error it causes on `device` caught by error scopes (out of memory,
/// validation, internal); the first one caught ends the result as `Err` (one line). Blocks
/// on the scopes' results, so native only (headless renders).
#[cfg(not(target_arch = "wasm32"))]
pub fn capture<T>(device: &wgpu::Device, work: impl FnOnce() -> T) -> Result<T, String> {
    let out_of_memory = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
    let validation = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let internal = device.push_error_scope(wgpu::ErrorFilter::Internal);
    let value = work();
    // Popped innermost first, as scopes must be.
    let errors = [internal.pop(), validation.pop(), out_of_memory.pop()].map(pollster::block_on);
    match errors.iter().flatten().next() {
        Some(error) => Err(one_line(error)),
        None => Ok(value),
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    /// A texture of zero width: a validation error on every backend.
    fn invalid_texture(device: &wgpu::Device) -> wgpu::Texture {
        device.create_texture(&wgpu::TextureDescriptor {
            label: Some("invalid on purpose"),
            size: wgpu::Extent3d {
                width: 0,
                height: 4,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8Unorm,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        })
    }

    #[test]
    fn a_validation_error_in_a_scope_is_one_line_not_a_panic() {
        let (device, _queue) = crate::scene::renderer::headless_device().unwrap();
        let err = capture(&device, || invalid_texture(&device)).unwrap_err();
        assert!(err.starts_with("GPU validation error: "), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        // Nothing wrong: the value comes back.
        assert_eq!(capture(&device, || 7).unwrap(), 7);
    }

    #[test]
    fn an_uncaptured_error_is_logged_not_a_panic() {
        let (device, _queue) = crate::scene::renderer::headless_device().unwrap();
        let log = ErrorLog::install(&device);
        assert!(log.take().is_empty());
        let _texture = invalid_texture(&device);
        let errors = log.take();
        assert_eq!(errors.len(), 1, "{errors:?}");
        assert!(
            errors[0].starts_with("GPU validation error: "),
            "{errors:?}"
        );
        assert!(log.take().is_empty(), "taken once");
    }
}
