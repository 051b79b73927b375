//! The WebAssembly entry point: starts the same app on the page's canvas, and replaces the
//! loading message with a readable one if it cannot start.

use wasm_bindgen::JsCast as _;

use crate::app::{GyrorotorApp, Start};

/// Id of the canvas in `index.html`.
pub const CANVAS_ID: &str = "gyrorotor_canvas";
/// Id of the loading / error message element in `index.html`.
pub const STATUS_ID: &str = "gyrorotor_status";

fn set_status(text: &str) {
    if let Some(el) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id(STATUS_ID))
    {
        el.set_text_content(Some(text));
        if text.is_empty() {
            let _ = el.set_attribute("hidden", "");
        } else {
            let _ = el.remove_attribute("hidden");
        }
    }
}

/// Starts the app on the page's canvas (called by the wasm binary's `main`).
pub fn start() {
    wasm_bindgen_futures::spawn_local(async {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let Some(canvas) = document
            .get_element_by_id(CANVAS_ID)
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            set_status("gyrorotor could not start: the page has no canvas.");
            return;
        };
        let runner = eframe::WebRunner::new();
        let result = runner
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| Ok(Box::new(GyrorotorApp::new(cc, Start::Restore)))),
            )
            .await;
        match result {
            Ok(()) => set_status(""),
            Err(e) => set_status(&format!(
                "gyrorotor could not start (WebGL2 or WebGPU is needed): {e:?}"
            )),
        }
    });
}
