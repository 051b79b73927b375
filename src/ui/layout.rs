//! The arrangement of the views: a tree of side-by-side and stacked splits and of tab groups
//! over the views, with a short text form that the settings and links carry
//! (`h(scene*0.58,v(phase_plane*0.6,tabs(potential!,bifurcation)))`), a few named layouts, and
//! the conversion to and from the live `egui_tiles` tree the user drags, splits and resizes.
//!
//! Text form: a view's name; or `h(…)` (side by side), `v(…)` (stacked), `tabs(…)` over
//! comma-separated children. A split's child may end in `*SHARE` (its fraction of the split,
//! omitted where the children share equally); a tab group's open tab ends in `!` (else the
//! first is open). Every view appears at most once; `none` is the empty layout.

use std::fmt::{self, Write as _};

use egui_tiles::{Container, Linear, LinearDir, Tabs, Tile, TileId, Tiles, Tree};

/// The views a layout arranges.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ViewKind {
    /// The 3D view of the apparatus.
    Scene,
    /// The phase plane (φ, φ').
    PhasePlane,
    /// The potential V(φ).
    Potential,
    /// φ(t) of the selected trajectory.
    TimeSeries,
    /// The period–energy families T(E).
    PeriodEnergy,
    /// The bifurcation diagram φ*(p).
    Bifurcation,
    /// The regime atlas over two parameters.
    Atlas,
    /// The (λ, ψ) map with the astroid.
    LambdaPsi,
    /// The stroboscopic Poincaré section of the modulated drive.
    Poincare,
    /// The lecture's bookmarks.
    Bookmarks,
}

impl ViewKind {
    /// Every view, in the order the Views menu lists them.
    pub const ALL: [Self; 10] = [
        Self::Scene,
        Self::PhasePlane,
        Self::Potential,
        Self::TimeSeries,
        Self::PeriodEnergy,
        Self::Bifurcation,
        Self::Atlas,
        Self::LambdaPsi,
        Self::Poincare,
        Self::Bookmarks,
    ];

    /// The name in layouts, links and `layout()` (snake case).
    pub fn name(self) -> &'static str {
        match self {
            Self::Scene => "scene",
            Self::PhasePlane => "phase_plane",
            Self::Potential => "potential",
            Self::TimeSeries => "time_series",
            Self::PeriodEnergy => "period_energy",
            Self::Bifurcation => "bifurcation",
            Self::Atlas => "atlas",
            Self::LambdaPsi => "lambda_psi",
            Self::Poincare => "poincare",
            Self::Bookmarks => "bookmarks",
        }
    }

    /// The view of that name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|v| v.name() == name)
    }

    /// The title on its tab.
    pub fn title(self) -> &'static str {
        match self {
            Self::Scene => "3D view",
            Self::PhasePlane => "Phase plane (φ, φ')",
            Self::Potential => "Potential V(φ)",
            Self::TimeSeries => "Elongation φ(t)",
            Self::PeriodEnergy => "Period T(E)",
            Self::Bifurcation => "Bifurcation φ*(p)",
            Self::Atlas => "Regime atlas",
            Self::LambdaPsi => "(λ, ψ) map",
            Self::Poincare => "Poincaré section",
            Self::Bookmarks => "Bookmarks",
        }
    }

    /// The title on its tab with the support free (`free_support`) or driven: with a free
    /// support the potential view shows the reduced system's U_eff(φ) [J], and says so; every
    /// other title is [`Self::title`]. (Layout names and links keep their own names.)
    pub fn tab_title(self, free_support: bool) -> &'static str {
        match self {
            Self::Potential if free_support => "Effective potential U_eff(φ)",
            _ => self.title(),
        }
    }
}

/// Direction of a split.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SplitDir {
    /// Side by side (`h`).
    Horizontal,
    /// Stacked (`v`).
    Vertical,
}

/// One node of a layout.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// A view.
    View(ViewKind),
    /// A split: its children with their fractions of it (summing to 1).
    Split {
        /// Side by side or stacked.
        dir: SplitDir,
        /// The children and their fractions.
        children: Vec<(Node, f32)>,
    },
    /// A tab group.
    Tabs {
        /// The tabs, in order.
        children: Vec<Node>,
        /// The open tab's index.
        active: usize,
    },
}

/// Decimals of a share in the text form (shares are rounded to them, so that a layout read
/// back from the live tree is stable while nothing moves).
const SHARE_DECIMALS: i32 = 3;
/// Longest layout text read [bytes] (every view in nested splits takes under 300).
pub const MAX_LAYOUT_BYTES: usize = 1024;
/// Deepest nesting read.
const MAX_DEPTH: usize = 12;

fn round_share(share: f32) -> f32 {
    let scale = 10f32.powi(SHARE_DECIMALS);
    (share * scale).round() / scale
}

/// Smallest share kept (a tile never shrinks to nothing through rounding).
const MIN_SHARE: f32 = 0.001;

/// Fractions summing to 1, rounded, at least [`MIN_SHARE`] each; the largest takes what the
/// rounding of the others leaves, so that normalising again changes nothing. Equal weights
/// where the given ones are unusable.
fn normalised(weights: &[f32]) -> Vec<f32> {
    let sum: f32 = weights.iter().sum();
    let usable = sum.is_finite() && sum > 0.0 && weights.iter().all(|w| *w >= 0.0);
    let n = weights.len().max(1) as f32;
    let fractions: Vec<f32> = weights
        .iter()
        .map(|w| if usable { w / sum } else { 1.0 / n })
        .collect();
    let largest = fractions
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or(0, |(k, _)| k);
    let mut out: Vec<f32> = fractions
        .iter()
        .map(|f| round_share(*f).max(MIN_SHARE))
        .collect();
    if let Some(rest) = out.get(largest).copied() {
        let others: f32 = out.iter().sum::<f32>() - rest;
        out[largest] = round_share(1.0 - others).max(MIN_SHARE);
    }
    out
}

/// An arrangement of views (or none at all).
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    root: Option<Node>,
}

/// The layouts one click away.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NamedLayout {
    /// 3D view and time series on the left, the portrait over the other views (tabs) on the
    /// right; the (λ, ψ) map in the parameters panel.
    Standard,
    /// For the hall: the 3D view beside the portrait.
    Lecture,
    /// The portrait beside the bifurcation diagram over T(E).
    Analysis,
    /// Every view of the system at once (the bookmarks apart).
    All,
}

impl NamedLayout {
    /// Every named layout.
    pub const ALL: [Self; 4] = [Self::Standard, Self::Lecture, Self::Analysis, Self::All];

    /// Its name (in links: `layout=lecture`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::Lecture => "lecture",
            Self::Analysis => "analysis",
            Self::All => "all",
        }
    }

    /// The named layout of that name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|l| l.name() == name)
    }

    /// What it shows, for its button's hover text.
    pub fn description(self) -> &'static str {
        match self {
            Self::Standard => "3D view and φ(t); the phase plane over V(φ) and the analysis views",
            Self::Lecture => "The 3D view beside the phase plane, for the hall",
            Self::Analysis => "The phase plane beside the bifurcation diagram and T(E)",
            Self::All => "Every view at once",
        }
    }

    /// The arrangement.
    pub fn layout(self) -> Layout {
        let text = match self {
            Self::Standard => {
                "h(v(scene*0.7,time_series*0.3)*0.55,\
                 v(phase_plane*0.6,tabs(potential!,period_energy,bifurcation,atlas,poincare)*0.4)*0.45)"
            }
            Self::Lecture => "h(scene*0.5,phase_plane*0.5)",
            Self::Analysis => "h(phase_plane*0.5,v(bifurcation*0.5,period_energy*0.5)*0.5)",
            Self::All => {
                "v(h(scene,phase_plane,potential,time_series)*0.5,\
                 h(period_energy,bifurcation,atlas,lambda_psi,poincare)*0.5)"
            }
        };
        // The texts above are valid (a test reads each).
        Layout::parse(text).unwrap_or_else(|_| Layout::view(ViewKind::PhasePlane))
    }
}

impl Default for Layout {
    /// The standard layout.
    fn default() -> Self {
        NamedLayout::Standard.layout()
    }
}

impl Layout {
    /// The empty layout (every view closed).
    pub fn none() -> Self {
        Self { root: None }
    }

    /// One view alone.
    pub fn view(view: ViewKind) -> Self {
        Self {
            root: Some(Node::View(view)),
        }
    }

    /// The root node, if any view is shown.
    pub fn root(&self) -> Option<&Node> {
        self.root.as_ref()
    }

    /// The named layout this one is, if any (shares compared as written, to their rounding).
    pub fn named(&self) -> Option<NamedLayout> {
        NamedLayout::ALL.into_iter().find(|n| n.layout() == *self)
    }

    /// The views it shows or holds in tabs, in text order.
    pub fn views(&self) -> Vec<ViewKind> {
        fn walk(node: &Node, out: &mut Vec<ViewKind>) {
            match node {
                Node::View(v) => out.push(*v),
                Node::Split { children, .. } => children.iter().for_each(|(c, _)| walk(c, out)),
                Node::Tabs { children, .. } => children.iter().for_each(|c| walk(c, out)),
            }
        }
        let mut out = Vec::new();
        if let Some(root) = &self.root {
            walk(root, &mut out);
        }
        out
    }

    /// Whether it holds `view` (shown, or in a tab behind another).
    pub fn contains(&self, view: ViewKind) -> bool {
        self.views().contains(&view)
    }

    /// The text form: the named layout's name where it is one, else the arrangement.
    pub fn to_text(&self) -> String {
        match self.named() {
            Some(n) => n.name().to_owned(),
            None => self.arrangement(),
        }
    }

    /// The arrangement in the text form (never a name).
    pub fn arrangement(&self) -> String {
        fn write(node: &Node, out: &mut String) {
            match node {
                Node::View(v) => out.push_str(v.name()),
                Node::Split { dir, children } => {
                    out.push_str(match dir {
                        SplitDir::Horizontal => "h(",
                        SplitDir::Vertical => "v(",
                    });
                    let equal = children
                        .iter()
                        .all(|(_, s)| (s - children[0].1).abs() < 1e-3);
                    for (k, (child, share)) in children.iter().enumerate() {
                        if k > 0 {
                            out.push(',');
                        }
                        write(child, out);
                        if !equal {
                            // `{}` of an f32 is its shortest form: 0.6, not 0.6000000238.
                            let _ = write!(out, "*{share}");
                        }
                    }
                    out.push(')');
                }
                Node::Tabs { children, active } => {
                    out.push_str("tabs(");
                    for (k, child) in children.iter().enumerate() {
                        if k > 0 {
                            out.push(',');
                        }
                        write(child, out);
                        if k == *active && k > 0 {
                            out.push('!');
                        }
                    }
                    out.push(')');
                }
            }
        }
        let mut out = String::new();
        match &self.root {
            None => out.push_str("none"),
            Some(root) => write(root, &mut out),
        }
        out
    }

    /// Reads a layout: a named layout's name or an arrangement (see the module's text form).
    pub fn parse(text: &str) -> Result<Self, String> {
        let text = text.trim();
        if let Some(named) = NamedLayout::from_name(text) {
            return Ok(named.layout());
        }
        if text == "none" {
            return Ok(Self::none());
        }
        if text.len() > MAX_LAYOUT_BYTES {
            return Err(format!(
                "a layout of {} bytes is longer than the {MAX_LAYOUT_BYTES} read",
                text.len()
            ));
        }
        let mut parser = Parser {
            text,
            at: 0,
            seen: Vec::new(),
        };
        let node = parser.node(0)?;
        parser.skip_space();
        if parser.at != text.len() {
            return Err(format!(
                "unexpected {} at character {}",
                quote_rest(&text[parser.at..]),
                parser.at + 1
            ));
        }
        Ok(Self {
            root: Some(normalise(node)),
        })
    }

    /// The layout with `view` added (beside the rest, on the right) or, where it is there
    /// already, taken out.
    pub fn toggled(&self, view: ViewKind) -> Self {
        if self.contains(view) {
            return Self {
                root: self.root.clone().and_then(|r| without(r, view)),
            };
        }
        let root = match self.root.clone() {
            None => Node::View(view),
            Some(Node::Split {
                dir: SplitDir::Horizontal,
                children,
            }) => {
                // The new view takes an equal part; the others keep their proportions.
                let n = children.len() as f32 + 1.0;
                let mut children: Vec<(Node, f32)> = children
                    .into_iter()
                    .map(|(c, s)| (c, s * (n - 1.0) / n))
                    .collect();
                children.push((Node::View(view), 1.0 / n));
                split(SplitDir::Horizontal, children)
            }
            Some(other) => split(
                SplitDir::Horizontal,
                vec![(other, 0.5), (Node::View(view), 0.5)],
            ),
        };
        Self { root: Some(root) }
    }

    /// The layout with `view` on screen: its tab opened where a tab group holds it, added
    /// beside the rest where it is absent.
    pub fn with_shown(&self, view: ViewKind) -> Self {
        fn open(node: &mut Node, view: ViewKind) -> bool {
            match node {
                Node::View(v) => *v == view,
                Node::Split { children, .. } => children.iter_mut().any(|(c, _)| open(c, view)),
                Node::Tabs { children, active } => {
                    match children.iter_mut().position(|c| open(c, view)) {
                        Some(k) => {
                            *active = k;
                            true
                        }
                        None => false,
                    }
                }
            }
        }
        if !self.contains(view) {
            return self.toggled(view);
        }
        let mut shown = self.clone();
        if let Some(root) = &mut shown.root {
            open(root, view);
        }
        shown
    }

    /// The live tree of this layout (every view in a tab group of its own, as the tree keeps
    /// them, so that each has a title to drag it by).
    pub fn to_tree(&self, id: eframe::egui::Id) -> Tree<ViewKind> {
        let mut tiles = Tiles::default();
        match &self.root {
            None => Tree::empty(id),
            Some(root) => {
                let root = insert(&mut tiles, root);
                Tree::new(id, root, tiles)
            }
        }
    }

    /// The layout of a live tree (tab groups of one view read as that view).
    pub fn from_tree(tree: &Tree<ViewKind>) -> Self {
        Self {
            root: tree
                .root()
                .and_then(|root| read(&tree.tiles, root, 0))
                .map(normalise),
        }
    }
}

impl fmt::Display for Layout {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_text())
    }
}

impl serde::Serialize for Layout {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(&self.to_text())
    }
}

impl<'de> serde::Deserialize<'de> for Layout {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let text = <String as serde::Deserialize>::deserialize(deserializer)?;
        Self::parse(&text).map_err(serde::de::Error::custom)
    }
}

/// What the layout text may hold, for messages.
pub fn allowed_layouts() -> String {
    let names: Vec<&str> = NamedLayout::ALL.iter().map(|n| n.name()).collect();
    let views: Vec<&str> = ViewKind::ALL.iter().map(|v| v.name()).collect();
    format!(
        "allowed: {}, none, or an arrangement such as h(scene,v(phase_plane,potential)) of the views {}",
        names.join(", "),
        views.join(", ")
    )
}

fn quote_rest(rest: &str) -> String {
    let shown: String = rest.chars().take(12).collect();
    format!("\"{shown}\"")
}

fn split(dir: SplitDir, children: Vec<(Node, f32)>) -> Node {
    let shares = normalised(&children.iter().map(|(_, s)| *s).collect::<Vec<_>>());
    Node::Split {
        dir,
        children: children
            .into_iter()
            .zip(shares)
            .map(|((c, _), s)| (c, s))
            .collect(),
    }
}

/// The node in the form the live tree keeps: single-child containers replaced by the child,
/// a split inside a split of the same direction merged into it, tabs inside tabs flattened
/// into them, shares rounded and summing to 1.
fn normalise(node: Node) -> Node {
    match node {
        Node::View(v) => Node::View(v),
        Node::Split { dir, children } => {
            let mut flat: Vec<(Node, f32)> = Vec::new();
            let total: f32 = children.iter().map(|(_, s)| *s).sum();
            for (child, share) in children {
                let share = if total > 0.0 { share / total } else { 0.0 };
                match normalise(child) {
                    Node::Split {
                        dir: inner,
                        children: grand,
                    } if inner == dir => {
                        flat.extend(grand.into_iter().map(|(g, s)| (g, s * share)));
                    }
                    other => flat.push((other, share)),
                }
            }
            if flat.len() == 1 {
                return flat.remove(0).0;
            }
            split(dir, flat)
        }
        Node::Tabs { children, active } => {
            let mut flat: Vec<Node> = Vec::new();
            let mut flat_active = 0;
            for (k, child) in children.into_iter().enumerate() {
                if k == active {
                    flat_active = flat.len();
                }
                match normalise(child) {
                    Node::Tabs {
                        children: grand,
                        active: inner,
                    } => {
                        if k == active {
                            flat_active = flat.len() + inner;
                        }
                        flat.extend(grand);
                    }
                    other => flat.push(other),
                }
            }
            if flat.len() == 1 {
                return flat.remove(0);
            }
            Node::Tabs {
                children: flat,
                active: flat_active,
            }
        }
    }
}

/// Takes `view` out of `node`; `None` where nothing is left.
fn without(node: Node, view: ViewKind) -> Option<Node> {
    match node {
        Node::View(v) if v == view => None,
        Node::View(v) => Some(Node::View(v)),
        Node::Split { dir, children } => {
            let kept: Vec<(Node, f32)> = children
                .into_iter()
                .filter_map(|(c, s)| without(c, view).map(|c| (c, s)))
                .collect();
            match kept.len() {
                0 => None,
                _ => Some(normalise(split(dir, kept))),
            }
        }
        Node::Tabs { children, active } => {
            let mut kept = Vec::new();
            let mut kept_active = 0;
            for (k, c) in children.into_iter().enumerate() {
                if let Some(c) = without(c, view) {
                    if k <= active {
                        kept_active = kept.len();
                    }
                    kept.push(c);
                }
            }
            match kept.len() {
                0 => None,
                _ => Some(normalise(Node::Tabs {
                    children: kept,
                    active: kept_active,
                })),
            }
        }
    }
}

fn insert(tiles: &mut Tiles<ViewKind>, node: &Node) -> TileId {
    match node {
        Node::View(v) => {
            let pane = tiles.insert_pane(*v);
            tiles.insert_tab_tile(vec![pane])
        }
        Node::Split { dir, children } => {
            let ids: Vec<TileId> = children.iter().map(|(c, _)| insert(tiles, c)).collect();
            let dir = match dir {
                SplitDir::Horizontal => LinearDir::Horizontal,
                SplitDir::Vertical => LinearDir::Vertical,
            };
            let mut linear = Linear::new(dir, ids.clone());
            for (id, (_, share)) in ids.iter().zip(children) {
                linear.shares.set_share(*id, *share);
            }
            tiles.insert_container(linear)
        }
        Node::Tabs { children, active } => {
            let ids: Vec<TileId> = children
                .iter()
                .map(|c| match c {
                    // A view in a tab group is a pane of it (not a group of its own).
                    Node::View(v) => tiles.insert_pane(*v),
                    other => insert(tiles, other),
                })
                .collect();
            let mut tabs = Tabs::new(ids.clone());
            if let Some(id) = ids.get(*active) {
                tabs.set_active(*id);
            }
            tiles.insert_container(tabs)
        }
    }
}

fn read(tiles: &Tiles<ViewKind>, id: TileId, depth: usize) -> Option<Node> {
    if depth > 2 * MAX_DEPTH {
        return None;
    }
    match tiles.get(id)? {
        Tile::Pane(v) => Some(Node::View(*v)),
        Tile::Container(Container::Tabs(tabs)) => {
            let mut children = Vec::new();
            let mut active = 0;
            for child in &tabs.children {
                if let Some(node) = read(tiles, *child, depth + 1) {
                    if tabs.active == Some(*child) {
                        active = children.len();
                    }
                    children.push(node);
                }
            }
            match children.len() {
                0 => None,
                1 => children.pop(),
                _ => Some(Node::Tabs { children, active }),
            }
        }
        Tile::Container(Container::Linear(linear)) => {
            let dir = match linear.dir {
                LinearDir::Horizontal => SplitDir::Horizontal,
                LinearDir::Vertical => SplitDir::Vertical,
            };
            let children: Vec<(Node, f32)> = linear
                .children
                .iter()
                .filter_map(|c| read(tiles, *c, depth + 1).map(|n| (n, linear.shares[*c])))
                .collect();
            match children.len() {
                0 => None,
                1 => children.into_iter().next().map(|(n, _)| n),
                _ => Some(split(dir, children)),
            }
        }
        Tile::Container(Container::Grid(grid)) => {
            // Not made by this app; read as a side-by-side split of its children.
            let children: Vec<(Node, f32)> = grid
                .children()
                .filter_map(|c| read(tiles, *c, depth + 1).map(|n| (n, 1.0)))
                .collect();
            match children.len() {
                0 => None,
                1 => children.into_iter().next().map(|(n, _)| n),
                _ => Some(split(SplitDir::Horizontal, children)),
            }
        }
    }
}

struct Parser<'a> {
    text: &'a str,
    at: usize,
    seen: Vec<ViewKind>,
}

impl Parser<'_> {
    fn skip_space(&mut self) {
        while self.text[self.at..].starts_with(' ') {
            self.at += 1;
        }
    }

    fn eat(&mut self, c: char) -> bool {
        self.skip_space();
        if self.text[self.at..].starts_with(c) {
            self.at += c.len_utf8();
            true
        } else {
            false
        }
    }

    fn word(&mut self) -> &str {
        self.skip_space();
        let start = self.at;
        let rest = &self.text[start..];
        let len = rest
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        self.at += len;
        &self.text[start..start + len]
    }

    fn error_here(&self, what: &str) -> String {
        let rest = &self.text[self.at..];
        if rest.is_empty() {
            format!("{what} expected at the end")
        } else {
            format!(
                "{what} expected at character {} ({})",
                self.at + 1,
                quote_rest(rest)
            )
        }
    }

    fn node(&mut self, depth: usize) -> Result<Node, String> {
        if depth > MAX_DEPTH {
            return Err(format!("nested deeper than {MAX_DEPTH} levels"));
        }
        let at = self.at;
        let word = self.word().to_owned();
        if word.is_empty() {
            return Err(self.error_here("a view name, h(, v( or tabs("));
        }
        match word.as_str() {
            "h" | "v" | "tabs" => {
                if !self.eat('(') {
                    return Err(self.error_here("\"(\""));
                }
                let mut children: Vec<(Node, Option<f32>, bool)> = Vec::new();
                loop {
                    let child = self.node(depth + 1)?;
                    let share = if self.eat('*') {
                        Some(self.share()?)
                    } else {
                        None
                    };
                    let open = self.eat('!');
                    children.push((child, share, open));
                    if self.eat(',') {
                        continue;
                    }
                    if self.eat(')') {
                        break;
                    }
                    return Err(self.error_here("\",\" or \")\""));
                }
                if word == "tabs" {
                    if children.iter().any(|(_, s, _)| s.is_some()) {
                        return Err(format!("tabs at character {} take no shares (*)", at + 1));
                    }
                    let active = children.iter().position(|(_, _, open)| *open).unwrap_or(0);
                    Ok(Node::Tabs {
                        children: children.into_iter().map(|(c, _, _)| c).collect(),
                        active,
                    })
                } else {
                    if children.iter().any(|(_, _, open)| *open) {
                        return Err(format!(
                            "only a tab may be marked open (!); {word}( at character {} is a split",
                            at + 1
                        ));
                    }
                    let given: Vec<f32> = children.iter().filter_map(|(_, s, _)| *s).collect();
                    let mean = if given.is_empty() {
                        1.0
                    } else {
                        given.iter().sum::<f32>() / given.len() as f32
                    };
                    let dir = if word == "h" {
                        SplitDir::Horizontal
                    } else {
                        SplitDir::Vertical
                    };
                    Ok(split(
                        dir,
                        children
                            .into_iter()
                            .map(|(c, s, _)| (c, s.unwrap_or(mean)))
                            .collect(),
                    ))
                }
            }
            name => {
                let Some(view) = ViewKind::from_name(name) else {
                    return Err(format!("unknown view \"{name}\" at character {}", at + 1));
                };
                if self.seen.contains(&view) {
                    return Err(format!("the view {name} appears twice"));
                }
                self.seen.push(view);
                Ok(Node::View(view))
            }
        }
    }

    fn share(&mut self) -> Result<f32, String> {
        self.skip_space();
        let start = self.at;
        let rest = &self.text[start..];
        let len = rest
            .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == 'E' || c == '-'))
            .unwrap_or(rest.len());
        self.at += len;
        match rest[..len].parse::<f32>() {
            Ok(s) if s.is_finite() && s > 0.0 && s <= 1000.0 => Ok(s),
            _ => Err(format!(
                "share \"{}\" at character {}: a number more than 0 and at most 1000 expected",
                &rest[..len],
                start + 1
            )),
        }
    }
}
