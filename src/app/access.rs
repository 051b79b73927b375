//! What the app shows of itself to tests, the page and the command line: its settings and
//! link, the views' rectangles and states of the last frame, and the few setters they use
//! (the layout, a view shown, the window's chrome).

use eframe::egui;

use super::{GyrorotorApp, Settings, link, script};
use crate::sim::Sim;
use crate::ui::ViewOptions;
use crate::ui::layout::{Layout, ViewKind};
use crate::ui::params;
use crate::ui::scene_view::SceneGpu;

impl GyrorotorApp {
    /// The current settings (what `save` stores).
    pub fn settings(&self) -> Settings {
        Settings {
            params: *self.sim.params(),
            initial_conditions: self.sim.initial_conditions(),
            view: self.view.clone(),
            rate: self.sim.rate(),
            support: self.sim.support(),
            drive: self.sim.drive(),
        }
    }

    /// The live simulation (for tests and the web API).
    pub fn sim(&self) -> &Sim {
        &self.sim
    }

    /// The view options.
    pub fn view(&self) -> &ViewOptions {
        &self.view
    }

    /// Shows "copy link", making links from this address (no query string).
    pub fn set_link_base(&mut self, base: String) {
        self.sharing.base = Some(base);
    }

    /// The state as a link describes it.
    pub fn link_state(&self) -> link::LinkState {
        link::LinkState {
            settings: self.settings(),
            running: self.sim.is_running(),
        }
    }

    /// The query string of the current state (without `?`), made again only when the state
    /// changed since the last call.
    pub fn query(&mut self) -> &str {
        let state = self.link_state();
        self.sharing.query.query(state)
    }

    /// How many times [`Self::query`] had to make the query string (for tests).
    pub fn query_computations(&self) -> u64 {
        self.sharing.query.computations()
    }

    /// The address of the current state as (query string, fragment), each without its `?`
    /// or `#`: the state in the query (what a server receives, kept short), the lecture
    /// being given in the fragment (`lecture=…&bookmark=N`, never sent to a server;
    /// [`link::split_address`]).
    pub fn address(&mut self) -> (String, String) {
        let pairs = self.presenter.address_pairs();
        let query = self.query().to_owned();
        link::split_address(&query, &pairs)
    }

    /// The link to the current state, where the front end gave an address: the base, then
    /// `?query` and `#fragment` where not empty ([`Self::address`]).
    pub fn link(&mut self) -> Option<String> {
        let base = self.sharing.base.clone()?;
        let (query, fragment) = self.address();
        Some(address_url(&base, &query, &fragment))
    }

    /// Whether the page is embedded (`embed=1`): the views alone.
    pub fn embedded(&self) -> bool {
        self.window.embed
    }

    /// Shows the views alone, with play/pause and "open in full" (`true`; `embed=1`), or
    /// the whole window (`false`).
    pub fn set_embedded(&mut self, embed: bool) {
        self.window.embed = embed;
    }

    /// The colour the views are blanked in (B, W), where they are.
    pub fn blank(&self) -> Option<super::Blank> {
        self.window.blank
    }

    /// The views' rectangles of the last frame, in egui points, and the layout.
    pub fn layout(&self) -> script::ScreenRects {
        script::ScreenRects {
            views: self.views.states.rects(),
            tiles: self
                .views
                .shown()
                .iter()
                .map(|(kind, rect)| (kind.name(), *rect))
                .collect(),
            arrangement: self.view.layout.to_text(),
            sliders: params::MOTION_FIELDS
                .into_iter()
                .filter_map(|f| self.param_editors.slider_rect(f).map(|r| (f.name(), r)))
                .collect(),
            controls: self.window.control_rects.iter().copied().collect(),
        }
    }

    /// Whether the 3D view draws (false without a renderer, or after a GPU error).
    pub fn scene_drawn(&self) -> bool {
        self.gpu.scene == SceneGpu::Ready
    }

    /// Draws the window's controls, parameters panel and notices (`true`, the default), or
    /// the views alone (a figure: `gyrorotor figure`, exports).
    pub fn set_chrome(&mut self, chrome: bool) {
        self.window.chrome = chrome;
    }

    /// Brings `view` on screen from the next frame: its tab opened where it is in a tab
    /// group, added beside the others where the layout lacks it.
    pub fn show_view(&mut self, view: ViewKind) {
        self.view.layout = self.view.layout.with_shown(view);
    }

    /// Sets the layout (applied from the next frame).
    pub fn set_layout(&mut self, layout: Layout) {
        self.view.layout = layout;
    }

    /// The views shown in the last frame, with their tiles' rectangles.
    pub fn shown_views(&self) -> &[(ViewKind, egui::Rect)] {
        self.views.shown()
    }

    /// The plot rectangle of `view` in the last frame (from the views' registry), where shown.
    pub fn view_rect(&self, view: ViewKind) -> Option<egui::Rect> {
        self.views.states.get(view).and_then(|v| v.rect())
    }

    /// The phase plane's last transform between screen and plot coordinates.
    pub fn phase_plane_transform(&self) -> Option<egui_plot::PlotTransform> {
        self.views.states.phase_plane.transform()
    }

    /// The phase plane's keyboard crosshair (φ as drawn, φ'), where the plot has the focus.
    pub fn phase_plane_cursor(&self) -> Option<crate::physics::State> {
        self.views.states.phase_plane.cursor()
    }

    /// The (λ, ψ) map's transform of the last frame (plot ↔ screen).
    pub fn lambda_psi_transform(&self) -> Option<egui_plot::PlotTransform> {
        self.views.states.lambda_psi.transform()
    }

    /// The (λ, ψ) map's trace, oldest first.
    pub fn ui_lambda_psi_trace(&self) -> Vec<[f64; 2]> {
        self.views.states.lambda_psi.trace().collect()
    }

    /// Sets the parameter the bifurcation diagram sweeps.
    pub fn set_bifurcation_field(&mut self, field: crate::physics::ParamField) {
        self.views.states.bifurcation.field = field;
    }

    /// The bifurcation diagram (its transform and transitions of the last frame).
    pub fn bifurcation_view(&self) -> &crate::ui::bifurcation::BifurcationView {
        &self.views.states.bifurcation
    }

    /// The regime atlas (its axes, cells, picture, curves and transform of the last frame).
    pub fn atlas_view(&self) -> &crate::ui::atlas::AtlasView {
        &self.views.states.atlas
    }

    /// The regime atlas, to set its axes or its time budget per frame (tests, benchmarks).
    pub fn atlas_view_mut(&mut self) -> &mut crate::ui::atlas::AtlasView {
        &mut self.views.states.atlas
    }

    /// The Poincaré section view (its section, its transform of the last frame).
    pub fn poincare_view(&self) -> &crate::ui::poincare::PoincareView {
        &self.views.states.poincare
    }

    /// The Poincaré section view, to set its numbers or its time budget per frame.
    pub fn poincare_view_mut(&mut self) -> &mut crate::ui::poincare::PoincareView {
        &mut self.views.states.poincare
    }

    /// The period–energy view (its transform and curves of the last frame).
    pub fn period_energy_view(&self) -> &crate::ui::period_energy::PeriodEnergyView {
        &self.views.states.period_energy
    }
}

/// `base`, then `?query` and `#fragment` where not empty.
pub fn address_url(base: &str, query: &str, fragment: &str) -> String {
    let mut url = base.to_owned();
    for (mark, part) in [('?', query), ('#', fragment)] {
        if !part.is_empty() {
            url.push(mark);
            url.push_str(part);
        }
    }
    url
}
