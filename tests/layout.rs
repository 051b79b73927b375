//! The tiled layout (issue 10): the layout's text form read back exactly, the live tree and
//! the layout in step, named layouts, bad layout text refused with a reason, and, through the
//! whole app, a layout the user changed by dragging surviving a restart and a link.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use eframe::egui;
use egui_kittest::Harness;
use gyrorotor::app::{GyrorotorApp, Settings, link, settings_from_storage};
use gyrorotor::ui::layout::{Layout, NamedLayout, Node, SplitDir, ViewKind};
use proptest::prelude::*;

fn harness(settings: Settings) -> Harness<'static, GyrorotorApp> {
    Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings, None))
}

/// Whether two sets of tiles are the same views in the same places, to a pixel (shares are
/// kept to 1/1000, under a pixel of a tile of 1000 points).
fn same_tiles(a: &[(ViewKind, egui::Rect)], b: &[(ViewKind, egui::Rect)]) -> bool {
    a.len() == b.len()
        && a.iter().zip(b).all(|((ka, ra), (kb, rb))| {
            ka == kb && (ra.min - rb.min).length() <= 1.0 && (ra.max - rb.max).length() <= 1.0
        })
}

fn shown(h: &Harness<'_, GyrorotorApp>) -> Vec<(ViewKind, egui::Rect)> {
    let mut v = h.state().shown_views().to_vec();
    v.sort_by_key(|(k, _)| k.name());
    v
}

fn kinds(h: &Harness<'_, GyrorotorApp>) -> Vec<ViewKind> {
    shown(h).into_iter().map(|(k, _)| k).collect()
}

#[test]
fn each_named_layout_reads_back_by_name_and_survives_the_live_tree() {
    for named in NamedLayout::ALL {
        let layout = named.layout();
        assert_eq!(layout.named(), Some(named));
        assert_eq!(layout.to_text(), named.name());
        assert_eq!(Layout::parse(named.name()).unwrap(), layout);
        // Its arrangement, read back, is the same layout.
        assert_eq!(Layout::parse(&layout.arrangement()).unwrap(), layout);
        let tree = layout.to_tree(egui::Id::unique(named.name()));
        assert_eq!(Layout::from_tree(&tree), layout, "{}", named.name());
    }
    // "all" holds every view; "lecture" the 3D view and the portrait only.
    assert_eq!(
        NamedLayout::All.layout().views().len(),
        ViewKind::ALL.len() - 1,
        "every view but the bookmarks"
    );
    assert_eq!(
        NamedLayout::Lecture.layout().views(),
        vec![ViewKind::Scene, ViewKind::PhasePlane]
    );
    let analysis = NamedLayout::Analysis.layout();
    for v in [
        ViewKind::PhasePlane,
        ViewKind::Bifurcation,
        ViewKind::PeriodEnergy,
    ] {
        assert!(analysis.contains(v));
    }
}

#[test]
fn an_arrangement_reads_with_its_shares_and_open_tab() {
    let text = "h(scene*0.25,v(phase_plane*0.7,tabs(potential,bifurcation!)*0.3)*0.75)";
    let layout = Layout::parse(text).unwrap();
    assert_eq!(layout.to_text(), text);
    let Some(Node::Split { dir, children }) = layout.root() else {
        panic!("a split")
    };
    assert_eq!(*dir, SplitDir::Horizontal);
    assert_eq!(children[0].1, 0.25);
    let Node::Split {
        children: right, ..
    } = &children[1].0
    else {
        panic!("a split")
    };
    let Node::Tabs { active, children } = &right[1].0 else {
        panic!("tabs")
    };
    assert_eq!(children[*active], Node::View(ViewKind::Bifurcation));
    // Shares are fractions of their split however they are written; equal ones are omitted.
    assert_eq!(
        Layout::parse("h(scene*2,phase_plane*6)").unwrap().to_text(),
        "h(scene*0.25,phase_plane*0.75)"
    );
    assert_eq!(
        Layout::parse(" h( scene , phase_plane ) ")
            .unwrap()
            .to_text(),
        "lecture"
    );
    // Nested splits of one direction merge, single children unwrap (as the live tree does).
    assert_eq!(
        Layout::parse("h(h(scene,phase_plane),tabs(potential))")
            .unwrap()
            .to_text(),
        "h(scene*0.25,phase_plane*0.25,potential*0.5)"
    );
}

#[test]
fn bad_layout_text_is_refused_with_a_reason() {
    for (text, says) in [
        ("h(scene,spam)", "unknown view \"spam\""),
        ("h(scene,scene)", "appears twice"),
        ("h(scene,phase_plane", "expected at the end"),
        ("h(scene*0,phase_plane)", "share \"0\""),
        ("h(scene*-1,phase_plane)", "share \"-1\""),
        ("h(scene*nan,phase_plane)", "share"),
        ("tabs(scene*0.5,potential)", "take no shares"),
        ("h(scene!,potential)", "only a tab may be marked open"),
        ("", "a view name"),
        ("scene)", "unexpected \")\""),
    ] {
        let why = Layout::parse(text).unwrap_err();
        assert!(why.contains(says), "{text:?}: {why}");
    }
    let deep = format!("{}scene{}", "h(".repeat(40), ")".repeat(40));
    assert!(Layout::parse(&deep).unwrap_err().contains("deeper"));
    let long = format!("h({})", vec!["scene"; 400].join(","));
    assert!(Layout::parse(&long).unwrap_err().contains("longer"));
}

#[test]
fn views_open_and_close_and_a_tab_is_brought_forward() {
    let standard = NamedLayout::Standard.layout();
    let without = standard.toggled(ViewKind::Atlas);
    assert!(!without.contains(ViewKind::Atlas));
    assert_eq!(without.views().len(), standard.views().len() - 1);
    let back = without.toggled(ViewKind::Atlas);
    assert!(back.contains(ViewKind::Atlas));
    // Closing everything leaves the empty layout, which reads back.
    let mut layout = standard.clone();
    for v in standard.views() {
        layout = layout.toggled(v);
    }
    assert_eq!(layout, Layout::none());
    assert_eq!(Layout::parse(&layout.to_text()).unwrap(), Layout::none());
    // Opening a tab behind another changes only which tab is open.
    let shown = standard.with_shown(ViewKind::Bifurcation);
    assert_ne!(shown, standard);
    assert_eq!(shown.views(), standard.views());
    assert!(shown.arrangement().contains("bifurcation!"));
}

/// Any layout: every view at most once, in nested splits (either direction, any shares) and
/// tab groups, up to four levels deep.
fn any_layout() -> impl Strategy<Value = Layout> {
    // A permutation of the views and a tree shape over a prefix of them.
    let leaf = Just(()).prop_map(|_| Shape::Leaf);
    let shape = leaf.prop_recursive(4, 16, 4, |inner| {
        prop_oneof![
            (
                any::<bool>(),
                prop::collection::vec((inner.clone(), 0.05f32..20.0), 2..4)
            )
                .prop_map(|(h, c)| Shape::Split(h, c)),
            (prop::collection::vec(inner, 2..4), 0usize..4).prop_map(|(c, a)| Shape::Tabs(c, a)),
        ]
    });
    (shape, Just(ViewKind::ALL.to_vec()).prop_shuffle()).prop_map(|(shape, views)| {
        let mut views = views.into_iter();
        let text = shape.text(&mut views);
        Layout::parse(&text).unwrap_or_else(|e| panic!("{text}: {e}"))
    })
}

#[derive(Clone, Debug)]
enum Shape {
    Leaf,
    Split(bool, Vec<(Shape, f32)>),
    Tabs(Vec<Shape>, usize),
}

impl Shape {
    /// The text of this shape over the next views (a branch that runs out of views is cut).
    fn text(&self, views: &mut impl Iterator<Item = ViewKind>) -> String {
        match self {
            Shape::Leaf => views.next().map_or(String::new(), |v| v.name().to_owned()),
            Shape::Split(h, children) => {
                let parts: Vec<String> = children
                    .iter()
                    .map(|(c, s)| (c.text(views), s))
                    .filter(|(t, _)| !t.is_empty())
                    .map(|(t, s)| format!("{t}*{s}"))
                    .collect();
                match parts.len() {
                    0 => String::new(),
                    _ => format!("{}({})", if *h { "h" } else { "v" }, parts.join(",")),
                }
            }
            Shape::Tabs(children, active) => {
                let parts: Vec<String> = children
                    .iter()
                    .map(|c| c.text(views))
                    .filter(|t| !t.is_empty())
                    .collect();
                match parts.len() {
                    0 => String::new(),
                    n => {
                        let open = active % n;
                        let marked: Vec<String> = parts
                            .into_iter()
                            .enumerate()
                            .map(|(k, t)| if k == open { format!("{t}!") } else { t })
                            .collect();
                        format!("tabs({})", marked.join(","))
                    }
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn any_layout_reads_back_from_its_text_and_from_the_live_tree(layout in any_layout()) {
        let text = layout.to_text();
        prop_assert_eq!(&Layout::parse(&text).unwrap(), &layout, "{}", text);
        let tree = layout.to_tree(egui::Id::unique("t"));
        prop_assert_eq!(&Layout::from_tree(&tree), &layout, "{}", text);
        // The text fits the bound on what is read.
        prop_assert!(text.len() <= gyrorotor::ui::layout::MAX_LAYOUT_BYTES);
    }
}

#[test]
fn the_generator_covers_splits_of_both_directions_tabs_and_every_view() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let (mut h, mut v, mut tabs, mut deep) = (false, false, false, false);
    let mut seen = std::collections::HashSet::new();
    for _ in 0..300 {
        let layout = any_layout().new_tree(&mut runner).unwrap().current();
        let text = layout.arrangement();
        h |= text.contains("h(");
        v |= text.contains("v(");
        tabs |= text.contains("tabs(");
        deep |= text.matches('(').count() >= 3;
        seen.extend(layout.views());
    }
    assert!(h && v && tabs && deep, "{h} {v} {tabs} {deep}");
    assert_eq!(seen.len(), ViewKind::ALL.len());
}

#[test]
fn a_named_layout_shows_its_views_and_only_those() {
    let mut h = harness(Settings::default());
    h.run_steps(3);
    // The standard layout: the 3D view, φ(t), the portrait, and V(φ) open in its tab group.
    assert_eq!(
        kinds(&h),
        vec![
            ViewKind::PhasePlane,
            ViewKind::Potential,
            ViewKind::Scene,
            ViewKind::TimeSeries
        ]
    );
    // The (λ, ψ) map has no tile there: the parameters panel draws it.
    assert!(h.state().lambda_psi_transform().is_some());
    h.state_mut().show_view(ViewKind::LambdaPsi);
    h.run_steps(3);
    assert!(kinds(&h).contains(&ViewKind::LambdaPsi));
    let tile = shown(&h)
        .into_iter()
        .find(|(k, _)| *k == ViewKind::LambdaPsi)
        .unwrap()
        .1;
    let map = *h.state().lambda_psi_transform().unwrap().frame();
    assert!(tile.contains_rect(map), "drawn in its tile, not the panel");
    h.state_mut().set_layout(NamedLayout::Analysis.layout());
    h.run_steps(3);
    assert_eq!(
        kinds(&h),
        vec![
            ViewKind::Bifurcation,
            ViewKind::PeriodEnergy,
            ViewKind::PhasePlane
        ]
    );
    assert!(h.state().bifurcation_view().transform().is_some());
    assert!(h.state().period_energy_view().transform().is_some());
    // Without a (λ, ψ) tile, the parameters panel draws the map again.
    assert!(h.state().lambda_psi_transform().is_some());
    h.state_mut().set_layout(NamedLayout::All.layout());
    h.run_steps(3);
    assert_eq!(kinds(&h).len(), ViewKind::ALL.len() - 1);
    // Every tile has room: none smaller than 150 × 150 points at 1600 × 1000.
    for (kind, rect) in shown(&h) {
        assert!(
            rect.width() >= 150.0 && rect.height() >= 150.0,
            "{kind:?}: {rect:?}"
        );
    }
    // Tiles do not overlap.
    let tiles = shown(&h);
    for (i, (a, ra)) in tiles.iter().enumerate() {
        for (b, rb) in &tiles[i + 1..] {
            let overlap = ra.intersect(*rb);
            assert!(
                overlap.width() <= 0.5 || overlap.height() <= 0.5,
                "{a:?} and {b:?} overlap"
            );
        }
    }
}

/// Drags the boundary between the 3D view and the portrait of the lecture layout 200 points
/// to the right; returns the layout after.
fn drag_the_lecture_split(h: &mut Harness<'_, GyrorotorApp>) -> Layout {
    h.state_mut().set_layout(NamedLayout::Lecture.layout());
    h.run_steps(3);
    let tiles = shown(h);
    let scene = tiles.iter().find(|(k, _)| *k == ViewKind::Scene).unwrap().1;
    let phase = tiles
        .iter()
        .find(|(k, _)| *k == ViewKind::PhasePlane)
        .unwrap()
        .1;
    // The gap between the two tiles is the resize handle.
    let boundary = egui::pos2(0.5 * (scene.right() + phase.left()), phase.center().y);
    common::drag(h, boundary, boundary + egui::vec2(200.0, 0.0), 10);
    h.run_steps(2);
    h.state().view().layout.clone()
}

#[test]
fn a_dragged_split_survives_a_restart_and_a_link() {
    let mut h = harness(Settings::default());
    h.run_steps(2);
    let before = shown(&h);
    let layout = drag_the_lecture_split(&mut h);
    assert_ne!(
        layout,
        NamedLayout::Lecture.layout(),
        "the drag changed the split"
    );
    let Some(Node::Split { children, .. }) = layout.root() else {
        panic!("a split: {layout}")
    };
    // The 3D view's share grew by about 200 of the ~1340 points the split spans.
    let scene_share = children[0].1;
    assert!(
        (0.6..0.7).contains(&scene_share),
        "{scene_share} ({layout})"
    );
    let rects = shown(&h);
    assert!(!same_tiles(&rects, &before));

    // Restart: the settings as saved, read back.
    let json = serde_json::to_string(&h.state().settings()).unwrap();
    let (settings, notice) = settings_from_storage(Some(&json));
    assert_eq!(notice, None);
    assert_eq!(settings.view.layout, layout);
    let mut restarted = harness(settings);
    restarted.run_steps(3);
    assert!(
        same_tiles(&shown(&restarted), &rects),
        "same tiles after a restart: {:?} vs {rects:?}",
        shown(&restarted)
    );

    // A link: the query carries the arrangement.
    let query = link::to_query(&h.state().link_state());
    assert!(query.contains("layout=h(scene*0."), "{query}");
    let (state, warnings) = link::parse_query(&query, &Settings::default());
    assert!(warnings.is_empty(), "{}", warnings.joined());
    let mut opened = harness(state.settings);
    opened.run_steps(3);
    assert!(
        same_tiles(&shown(&opened), &rects),
        "same tiles from the link"
    );
}

#[test]
fn a_link_names_a_named_layout_and_a_bad_one_is_ignored_with_a_warning() {
    let (state, warnings) = link::parse_query("layout=analysis", &Settings::default());
    assert!(warnings.is_empty());
    assert_eq!(state.settings.view.layout, NamedLayout::Analysis.layout());
    assert_eq!(
        link::to_query(&state),
        "layout=analysis",
        "written back by name"
    );
    let (state, warnings) = link::parse_query("layout=h(scene,nope)", &Settings::default());
    assert_eq!(state.settings.view.layout, Layout::default());
    assert!(
        warnings
            .joined()
            .contains("h(scene,nope) ignored: unknown view \"nope\""),
        "{}",
        warnings.joined()
    );
    // The default layout is not written.
    assert!(!link::to_query(&link::parse_query("", &Settings::default()).0).contains("layout"));
}

#[test]
fn a_damaged_saved_layout_keeps_the_rest_of_the_settings() {
    let mut settings = Settings::default();
    settings.view.phase_plane.contours = false;
    let mut json: serde_json::Value = serde_json::to_value(&settings).unwrap();
    json["view"]["layout"] = serde_json::json!("v(scene,");
    let (back, notice) = settings_from_storage(Some(&json.to_string()));
    assert_eq!(back.view.layout, Layout::default());
    assert!(
        !back.view.phase_plane.contours,
        "the other view options are kept"
    );
    let notice = notice.unwrap();
    assert!(notice.contains("view.layout"), "{notice}");
}

#[test]
fn closing_a_tab_takes_the_view_out_of_the_layout() {
    let mut h = harness(Settings::default());
    h.state_mut().set_layout(NamedLayout::Lecture.layout());
    h.run_steps(3);
    // The phase plane's tab: its close button is at the right end of the tab.
    let phase = shown(&h)
        .into_iter()
        .find(|(k, _)| *k == ViewKind::PhasePlane)
        .unwrap()
        .1;
    // The tab bar lies just above the pane; find the close button by scanning it.
    let mut closed = false;
    for dx in (4..260).step_by(4) {
        let pos = egui::pos2(phase.left() + dx as f32, phase.top() - 10.0);
        common::click(&mut h, pos, egui::PointerButton::Primary);
        if !h.state().view().layout.contains(ViewKind::PhasePlane) {
            closed = true;
            break;
        }
    }
    assert!(closed, "a click on the tab's close button closes it");
    assert_eq!(h.state().view().layout, Layout::view(ViewKind::Scene));
    assert_eq!(kinds(&h), vec![ViewKind::Scene]);
}

/// The views' registry holds every view once, each under its own kind, and hides them all.
#[test]
fn the_view_registry_holds_every_view_once() {
    use gyrorotor::ui::views::ViewStates;
    let mut states = ViewStates::default();
    let kinds: Vec<ViewKind> = states.each().iter().map(|v| v.kind()).collect();
    assert_eq!(kinds.len(), ViewKind::ALL.len());
    for kind in ViewKind::ALL {
        assert_eq!(kinds.iter().filter(|k| **k == kind).count(), 1, "{kind:?}");
        assert_eq!(states.get(kind).map(|v| v.kind()), Some(kind));
        assert_eq!(states.get_mut(kind).map(|v| v.title()), Some(kind.title()));
    }
    states.hide_all();
    assert!(states.each().iter().all(|v| v.rect().is_none()));
    // Every view with a plot area is in `layout()`'s list; the bookmarks list is not.
    let reported: Vec<ViewKind> = states.rects().into_iter().map(|(k, _)| k).collect();
    assert_eq!(reported.len(), ViewKind::ALL.len() - 1);
    assert!(!reported.contains(&ViewKind::Bookmarks));
    // Driven support only: the views about the one-degree-of-freedom drive.
    let driven_only: Vec<ViewKind> = states
        .each()
        .iter()
        .filter(|v| v.driven_only())
        .map(|v| v.kind())
        .collect();
    assert_eq!(
        driven_only,
        [
            ViewKind::LambdaPsi,
            ViewKind::PeriodEnergy,
            ViewKind::Bifurcation,
            ViewKind::Atlas,
            ViewKind::Poincare
        ]
    );
}
