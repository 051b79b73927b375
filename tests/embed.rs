//! Embedding (issue 20, item 7): `embed=1` shows the views of the link's layout alone, with
//! play/pause and "open in full" (the same state without `embed=1`), and saves nothing.

#![allow(clippy::unwrap_used)] // tests may unwrap

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use gyrorotor::app::GyrorotorApp;
use gyrorotor::ui::layout::ViewKind;

const SIZE: [f32; 2] = [960.0, 540.0];

fn harness(app: GyrorotorApp) -> Harness<'static, GyrorotorApp> {
    Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| app)
}

const QUERY: &str = "?preset=tilted-eight&layout=h(phase_plane*0.5,potential*0.5)";

#[test]
fn embed_1_shows_the_layouts_views_alone_with_play_pause_and_open_in_full() {
    let (mut app, warnings) =
        GyrorotorApp::from_storage_and_query(None, &format!("{QUERY}&embed=1"));
    assert!(warnings.is_empty(), "{}", warnings.joined());
    assert!(app.embedded());
    app.set_link_base("https://example.org/gyrorotor/index.html".to_owned());
    let mut h = harness(app);
    h.run_steps(3);
    let shown: Vec<ViewKind> = h.state().shown_views().iter().map(|(k, _)| *k).collect();
    assert_eq!(shown, [ViewKind::PhasePlane, ViewKind::Potential]);
    // No parameters panel: the views fill the width.
    let left = h.state().shown_views()[0].1.min.x;
    let right = h.state().shown_views()[1].1.max.x;
    assert!(
        left < 10.0 && right > SIZE[0] - 10.0,
        "views from {left} to {right}"
    );
    // Of the controls, play/pause only; the parameters' sliders and the notice line are off.
    h.get_by_label("Pause").click();
    h.run_steps(2);
    assert!(!h.state().sim().is_running(), "play/pause works");
    for absent in ["Reset", "Clear", "Step", "copy link", "unwrapped φ"] {
        assert!(h.query_by_label(absent).is_none(), "{absent} is not shown");
    }
    assert!(
        h.state().layout().sliders.is_empty(),
        "no parameters panel: {:?}",
        h.state().layout().sliders
    );
    // "open in full": the same state, without embed=1.
    h.get_by_label("open in full");
    let full = h.state_mut().link().unwrap();
    assert!(!full.contains("embed"), "{full}");
    let query = full.split_once('?').unwrap().1;
    let (opened, warnings) = GyrorotorApp::from_storage_and_query(None, query);
    assert!(warnings.is_empty(), "{}", warnings.joined());
    assert!(!opened.embedded());
    assert_eq!(opened.link_state(), h.state().link_state());
}

#[test]
fn an_embedded_page_has_no_open_in_full_natively_and_saves_nothing() {
    let (app, _) = GyrorotorApp::from_storage_and_query(None, &format!("{QUERY}&embed=1"));
    let mut h = harness(app);
    h.run_steps(3);
    // Natively there is no address to open.
    assert!(h.query_by_label("open in full").is_none());
    h.get_by_label("Pause");
    // Nothing is saved: the reader's own session is not overwritten by the embedded state.
    let mut storage = MemoryStorage::default();
    eframe::App::save(h.state_mut(), &mut storage);
    assert!(storage.0.is_empty(), "{:?}", storage.0.keys());
    // The same state not embedded does save.
    let (mut full, _) = GyrorotorApp::from_storage_and_query(None, QUERY);
    eframe::App::save(&mut full, &mut storage);
    assert!(storage.0.contains_key(gyrorotor::app::SETTINGS_KEY));
}

#[derive(Default)]
struct MemoryStorage(std::collections::HashMap<String, String>);

impl eframe::Storage for MemoryStorage {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }
    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_owned(), value);
    }
    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }
    fn flush(&mut self) {}
}
