//! Each layer knows only the layers below it (ARCHITECTURE.md): no file of a layer names a
//! crate or a module it must not know of; and no two modules of src/ import each other in a
//! loop (a cycle of `use crate::…` / `super::…` paths between files): none is left.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a line: what comes before a `//` comment (doc comments included).
fn code_of(line: &str) -> &str {
    line.split("//").next().unwrap_or("")
}

/// Asserts that no file under `src/<layer>` names any of `banned` outside its comments;
/// returns how many files it read.
fn assert_layer_avoids(layer: &str, banned: &[&str]) -> usize {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("src")
        .join(layer);
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    let mut found = Vec::new();
    for file in &files {
        let text = fs::read_to_string(file).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = code_of(line);
            for word in banned {
                if code.contains(word) {
                    found.push(format!(
                        "{}:{}: names {word}: {line}",
                        file.display(),
                        n + 1
                    ));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "the {layer} layer names what it must not know of:\n{}",
        found.join("\n")
    );
    files.len()
}

#[test]
fn physics_does_not_depend_on_ui_or_gpu() {
    let files = assert_layer_avoids(
        "physics",
        &[
            "egui",
            "eframe",
            "wgpu",
            "crate::cli",
            "crate::app",
            "crate::ui",
            "crate::scene",
            "crate::sim",
        ],
    );
    assert!(files >= 8, "expected the physics sources, found {files}");
}

#[test]
fn sim_does_not_depend_on_ui_gpu_or_figures() {
    let files = assert_layer_avoids(
        "sim",
        &[
            "egui",
            "eframe",
            "wgpu",
            "crate::ui",
            "crate::app",
            "crate::cli",
            "crate::scene",
            "crate::figure",
        ],
    );
    assert!(files >= 4, "expected the sim sources, found {files}");
}

#[test]
fn scene_does_not_depend_on_the_panels_or_the_app() {
    let files = assert_layer_avoids("scene", &["crate::ui", "crate::app", "crate::cli"]);
    assert!(files >= 4, "expected the scene sources, found {files}");
}

/// The plot models know neither front end: no egui, no plotters, nothing of `ui`,
/// `figure`, `app`, `scene` or the GPU.
#[test]
fn plot_models_know_no_front_end() {
    let files = assert_layer_avoids(
        "plots",
        &[
            "egui",
            "eframe",
            "plotters",
            "wgpu",
            "crate::app",
            "crate::scene",
            "crate::cli",
            "crate::ui",
            "crate::figure",
        ],
    );
    assert!(files >= 7, "{files} files");
}

/// The figures sit beside `ui` (both draw `plots`' models): no egui, no app, no GPU, and
/// nothing of `ui`.
#[test]
fn figures_know_nothing_of_egui_the_app_or_the_gpu() {
    let files = assert_layer_avoids(
        "figure",
        &[
            "egui",
            "eframe",
            "wgpu",
            "crate::app",
            "crate::scene",
            "crate::cli",
            "crate::ui",
        ],
    );
    assert!(files >= 7, "{files} files");
}

#[test]
fn ui_does_not_depend_on_the_app_or_the_command_line() {
    let files = assert_layer_avoids("ui", &["crate::app", "crate::cli"]);
    assert!(files >= 10, "expected the ui sources, found {files}");
}

/// The module a file under `src/` is: `src/lib.rs` is `crate`, `src/a/mod.rs` and `src/a.rs`
/// are `crate::a`, `src/a/b.rs` is `crate::a::b`. `None` for the binary's files.
fn module_of(relative: &Path) -> Option<String> {
    let mut parts: Vec<String> = relative
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let file = parts.pop()?;
    let stem = file.strip_suffix(".rs")?;
    if parts.is_empty() && (stem == "main" || stem == "lib") {
        return (stem == "lib").then(|| "crate".to_owned());
    }
    if parts.first().is_some_and(|p| p == "bin") {
        return None;
    }
    if stem != "mod" {
        parts.push(stem.to_owned());
    }
    Some(
        std::iter::once("crate".to_owned())
            .chain(parts)
            .collect::<Vec<_>>()
            .join("::"),
    )
}

/// The text with its comments, string literals and char literals blanked out (lines kept).
fn strip_comments_and_strings(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            i += 2;
            while i < chars.len() && !(chars[i] == '*' && chars.get(i + 1) == Some(&'/')) {
                if chars[i] == '\n' {
                    out.push('\n');
                }
                i += 1;
            }
            i += 2;
        } else if c == 'r' && (next == Some('"') || next == Some('#')) && raw_string_at(&chars, i) {
            // r"…" or r#"…"#: ends at the quote followed by as many #.
            let mut j = i + 1;
            let mut hashes = 0;
            while chars.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            j += 1;
            loop {
                match chars.get(j) {
                    None => break,
                    Some('"') if (1..=hashes).all(|k| chars.get(j + k) == Some(&'#')) => {
                        j += 1 + hashes;
                        break;
                    }
                    Some('\n') => out.push('\n'),
                    Some(_) => {}
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j;
        } else if c == '"' {
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                if chars[i] == '\\' {
                    i += 1;
                }
                if chars.get(i) == Some(&'\n') {
                    out.push('\n');
                }
                i += 1;
            }
            out.push_str("\"\"");
            i += 1;
        } else if c == '\'' && char_literal_len(&chars, i).is_some() {
            i += char_literal_len(&chars, i).unwrap_or(1);
            out.push_str("' '");
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// Whether a raw string literal starts at `i` (`r"` or `r#…"`, not inside a name).
fn raw_string_at(chars: &[char], i: usize) -> bool {
    let is_name = |c: char| c.is_alphanumeric() || c == '_';
    // After nothing or a non-name, or the `b` of a byte string (`br"…"`).
    let starts_token = i == 0
        || !is_name(chars[i - 1])
        || (chars[i - 1] == 'b' && (i < 2 || !is_name(chars[i - 2])));
    let mut j = i + 1;
    while chars.get(j) == Some(&'#') {
        j += 1;
    }
    starts_token && chars.get(j) == Some(&'"')
}

/// The length of a char literal starting at `i` (`'a'`, `'\n'`, `'\u{7f}'`), `None` where the
/// quote starts a lifetime.
fn char_literal_len(chars: &[char], i: usize) -> Option<usize> {
    match (chars.get(i + 1), chars.get(i + 2)) {
        (Some('\\'), _) => (i + 3..(i + 12).min(chars.len()))
            .find(|&j| chars[j] == '\'')
            .map(|j| j - i + 1),
        (Some(_), Some('\'')) => Some(3),
        _ => None,
    }
}

/// The paths a use tree names, each as its segments: `a::{b, c::{d, e}}` is `a::b`, `a::c::d`,
/// `a::c::e` (`self` in a group names the group's prefix; `as` renamings are dropped).
fn use_tree_paths(tree: &str) -> Vec<Vec<String>> {
    fn expand(prefix: &[String], tree: &str, out: &mut Vec<Vec<String>>) {
        let tree = tree.trim();
        if tree.is_empty() {
            return;
        }
        let (head, group) = match tree.find('{') {
            Some(open) => (
                &tree[..open],
                Some(&tree[open + 1..tree.rfind('}').unwrap_or(tree.len())]),
            ),
            None => (tree, None),
        };
        let head = head.split(" as ").next().unwrap_or("");
        let mut path = prefix.to_vec();
        path.extend(
            head.split("::")
                .map(str::trim)
                .filter(|s| !s.is_empty() && *s != "self")
                .map(str::to_owned),
        );
        match group {
            None => out.push(path),
            Some(group) => {
                let mut depth = 0;
                let mut start = 0;
                for (k, ch) in group.char_indices() {
                    match ch {
                        '{' => depth += 1,
                        '}' => depth -= 1,
                        ',' if depth == 0 => {
                            expand(&path, &group[start..k], out);
                            start = k + 1;
                        }
                        _ => {}
                    }
                }
                expand(&path, &group[start..], out);
            }
        }
    }
    let mut out = Vec::new();
    expand(&[], tree, &mut out);
    out
}

/// One source file: its module and its code without comments and strings.
struct Source {
    module: String,
    code: String,
}

/// The module paths a file's code names: the trees of its `use` items and the
/// `crate::…` / `super::…` / `self::…` paths in its code, each as its segments, from the
/// file's module (`super` of an inline module stays in the file). A test module's
/// (`#[cfg(test)] mod tests`) are left out: tests may use what they test from anywhere.
fn named_paths(source: &Source) -> Vec<Vec<String>> {
    let code = &source.code;
    let mut paths = Vec::new();
    // Inline modules (`mod tests { … }`): how deep each byte is in them.
    let inline_depth = inline_module_depths(code);
    let bytes = code.as_bytes();
    let is_name = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let mut i = 0;
    while i < bytes.len() {
        let starts_token = i == 0 || !(is_name(bytes[i - 1]) || bytes[i - 1] == b':');
        if !code.is_char_boundary(i) {
            i += 1;
            continue;
        }
        let rest = &code[i..];
        if starts_token && (rest.starts_with("use ") || rest.starts_with("use\n")) {
            let end = rest.find(';').unwrap_or(rest.len());
            for path in use_tree_paths(&rest[4..end]) {
                paths.push((inline_depth[i], path));
            }
            i += end;
            continue;
        }
        if starts_token
            && ["crate::", "super::", "self::"]
                .iter()
                .any(|p| rest.starts_with(p))
        {
            let len = rest
                .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                .unwrap_or(rest.len());
            let path: Vec<String> = rest[..len]
                .split("::")
                .filter(|s| !s.is_empty())
                .map(str::to_owned)
                .collect();
            paths.push((inline_depth[i], path));
            i += len;
            continue;
        }
        i += 1;
    }
    paths
        .into_iter()
        .filter(|((_, in_test), _)| !in_test)
        .filter_map(|((depth, _), path)| absolute(&source.module, depth, &path))
        .collect()
}

/// For each byte of `code`, how many inline modules (`mod name { … }`) it is inside, and
/// whether one of them is a test module (`#[cfg(test)]`).
fn inline_module_depths(code: &str) -> Vec<(usize, bool)> {
    let mut depths = vec![(0, false); code.len() + 1];
    // The open inline modules: the brace depth each started at, and whether it is for tests.
    let mut open: Vec<(usize, bool)> = Vec::new();
    let mut braces = 0usize;
    let mut pending_module: Option<bool> = None;
    let bytes = code.as_bytes();
    for i in 0..bytes.len() {
        let starts_token =
            i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        if starts_token && code.is_char_boundary(i) && code[i..].starts_with("mod ") {
            let after = &code[i + 4..];
            let name_len = after
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(after.len());
            let before = code[..i].trim_end();
            let before = before
                .strip_suffix("pub(crate)")
                .or_else(|| before.strip_suffix("pub"))
                .unwrap_or(before)
                .trim_end();
            pending_module = after[name_len..]
                .trim_start()
                .starts_with('{')
                .then(|| before.ends_with("#[cfg(test)]"));
        }
        match bytes[i] {
            b'{' => {
                if let Some(test) = pending_module.take() {
                    open.push((braces, test));
                }
                braces += 1;
            }
            b'}' => {
                braces = braces.saturating_sub(1);
                if open.last().is_some_and(|(at, _)| *at == braces) {
                    open.pop();
                }
            }
            b';' => pending_module = None,
            _ => {}
        }
        depths[i] = (open.len(), open.iter().any(|(_, test)| *test));
    }
    depths
}

/// A path named in `module` (inside `inline_depth` inline modules) as an absolute path from
/// `crate`; `None` for paths into other crates.
fn absolute(module: &str, inline_depth: usize, path: &[String]) -> Option<Vec<String>> {
    let mut base: Vec<String> = module.split("::").map(str::to_owned).collect();
    let mut inline = inline_depth;
    let mut segments = path.iter().peekable();
    match segments.peek().map(|s| s.as_str()) {
        Some("crate") => {
            base = vec!["crate".to_owned()];
            segments.next();
        }
        Some("super") => {
            while segments.peek().is_some_and(|s| *s == "super") {
                segments.next();
                if inline > 0 {
                    inline -= 1;
                } else {
                    base.pop();
                }
            }
            if base.is_empty() {
                return None;
            }
        }
        Some("self") => {
            segments.next();
        }
        _ => return None,
    }
    base.extend(segments.cloned());
    Some(base)
}

/// The import graph: for each module, the modules its code names (not itself, its ancestors
/// or its descendants: a module's own hub and submodules are its parts, not its imports). A
/// path ends at the longest module it starts with; a name a hub re-exports from one of its
/// modules (`pub use child::Name`) leads to that module.
fn import_graph(sources: &[Source]) -> BTreeMap<String, BTreeSet<String>> {
    let modules: BTreeSet<String> = sources.iter().map(|s| s.module.clone()).collect();
    // Names re-exported by each module, and the module they come from.
    let mut reexports: BTreeMap<(String, String), String> = BTreeMap::new();
    for source in sources {
        for line in source.code.split(';') {
            let Some(tree) = ["pub use ", "pub(crate) use ", "pub(super) use "]
                .iter()
                .find_map(|p| line.find(p).map(|at| &line[at + p.len()..]))
            else {
                continue;
            };
            for path in use_tree_paths(tree) {
                let mut full: Vec<String> = source.module.split("::").map(str::to_owned).collect();
                match path.first().map(String::as_str) {
                    Some("crate" | "super" | "self") => match absolute(&source.module, 0, &path) {
                        Some(p) => full = p,
                        None => continue,
                    },
                    _ => full.extend(path.iter().cloned()),
                }
                let (Some(name), Some(target)) = (full.last(), longest_module(&modules, &full))
                else {
                    continue;
                };
                if target != source.module {
                    reexports.insert((source.module.clone(), name.clone()), target);
                }
            }
        }
    }
    let related = |a: &str, b: &str| {
        a == b || a.starts_with(&format!("{b}::")) || b.starts_with(&format!("{a}::"))
    };
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for source in sources {
        let edges = graph.entry(source.module.clone()).or_default();
        for path in named_paths(source) {
            let Some(mut target) = longest_module(&modules, &path) else {
                continue;
            };
            // The name after the module, followed through re-exports (a hub's `pub use` of
            // a sub-hub's), a few at most.
            if let Some(name) = path.get(target.split("::").count()) {
                for _ in 0..4 {
                    match reexports.get(&(target.clone(), name.clone())) {
                        Some(from) => target = from.clone(),
                        None => break,
                    }
                }
            }
            if !related(&source.module, &target) {
                edges.insert(target);
            }
        }
    }
    graph
}

/// The longest module `path` starts with.
fn longest_module(modules: &BTreeSet<String>, path: &[String]) -> Option<String> {
    (1..=path.len())
        .rev()
        .map(|n| path[..n].join("::"))
        .find(|m| modules.contains(m))
}

/// The import loops: the strongly connected components of more than one module (Tarjan).
fn cycles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<BTreeSet<String>> {
    struct Tarjan<'g> {
        graph: &'g BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'g str, usize>,
        low: BTreeMap<&'g str, usize>,
        stack: Vec<&'g str>,
        on_stack: BTreeSet<&'g str>,
        found: Vec<BTreeSet<String>>,
    }
    impl<'g> Tarjan<'g> {
        fn visit(&mut self, v: &'g str) {
            let n = self.index.len();
            self.index.insert(v, n);
            self.low.insert(v, n);
            self.stack.push(v);
            self.on_stack.insert(v);
            let graph = self.graph;
            for w in graph.get(v).into_iter().flatten() {
                let w = w.as_str();
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let low = self.low[v].min(self.low[w]);
                    self.low.insert(v, low);
                } else if self.on_stack.contains(w) {
                    let low = self.low[v].min(self.index[w]);
                    self.low.insert(v, low);
                }
            }
            if self.low[v] == self.index[v] {
                let mut component = BTreeSet::new();
                while let Some(w) = self.stack.pop() {
                    self.on_stack.remove(w);
                    component.insert(w.to_owned());
                    if w == v {
                        break;
                    }
                }
                if component.len() > 1 {
                    self.found.push(component);
                }
            }
        }
    }
    let mut t = Tarjan {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        found: Vec::new(),
    };
    for v in graph.keys() {
        if !t.index.contains_key(v.as_str()) {
            t.visit(v);
        }
    }
    t.found.sort();
    t.found
}

/// The sources of src/ (the library's: not `main.rs`).
fn library_sources() -> Vec<Source> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files
        .iter()
        .filter_map(|file| {
            let module = module_of(file.strip_prefix(&src).ok()?)?;
            let text = fs::read_to_string(file).unwrap();
            Some(Source {
                module,
                code: strip_comments_and_strings(&text),
            })
        })
        .collect()
}

/// One loop, written with the imports that close it: `a -> b -> a`.
fn describe(graph: &BTreeMap<String, BTreeSet<String>>, component: &BTreeSet<String>) -> String {
    let edges: Vec<String> = component
        .iter()
        .flat_map(|a| {
            graph[a]
                .iter()
                .filter(|b| component.contains(*b))
                .map(move |b| format!("{a} -> {b}"))
        })
        .collect();
    format!(
        "{{{}}}: {}",
        component.iter().cloned().collect::<Vec<_>>().join(", "),
        edges.join("; ")
    )
}

#[test]
fn no_import_cycles_between_modules() {
    let sources = library_sources();
    assert!(
        sources.len() > 100,
        "expected the sources of src/, found {}",
        sources.len()
    );
    let graph = import_graph(&sources);
    let found: Vec<String> = cycles(&graph).iter().map(|c| describe(&graph, c)).collect();
    assert!(
        found.is_empty(),
        "import cycles between modules of src/:\n{}",
        found.join("\n")
    );
}

/// The cycle check on made-up files: it finds a loop through `use` groups, inline `super::`
/// paths and a hub's re-export, and not the ties of a module to its own hub, nor its tests'.
#[test]
fn the_cycle_check_finds_loops_of_two_and_three_modules() {
    let file = |module: &str, text: &str| Source {
        module: module.to_owned(),
        code: strip_comments_and_strings(text),
    };
    let mut sources = vec![
        file("crate", "pub mod a;\npub mod hub;"),
        file("crate::a", "pub mod b;\npub mod c;\nuse super::hub::Thing;"),
        file(
            "crate::a::b",
            "use super::{c::{self, Other}, Hub};\nfn f() {}",
        ),
        file(
            "crate::a::c",
            "// use crate::a::b; in a comment\nfn g() { let s = \"crate::a::b\"; let c = '{'; \
             crate::Item::new(); }\nmod inner {\n    fn h() { super::super::b::f(); }\n}\n\
             #[cfg(test)]\nmod tests {\n    use crate::hub::Thing;\n}",
        ),
        file("crate::hub", "mod inner;\npub use inner::Thing;"),
        file(
            "crate::hub::inner",
            "pub struct Thing;\nfn h() { crate::a::b::f(); }",
        ),
    ];
    let graph = import_graph(&sources);
    assert_eq!(
        graph["crate::a::b"],
        BTreeSet::from(["crate::a::c".to_owned()])
    );
    // The inline module's `super::super::b` is `crate::a::b`; the comment, the string and
    // the tests are not imports.
    assert_eq!(
        graph["crate::a::c"],
        BTreeSet::from(["crate::a::b".to_owned()])
    );
    // `crate::hub::Thing` is the hub's re-export of `inner`'s.
    assert_eq!(
        graph["crate::a"],
        BTreeSet::from(["crate::hub::inner".to_owned()])
    );
    assert_eq!(
        cycles(&graph),
        vec![BTreeSet::from(
            ["crate::a::b", "crate::a::c"].map(str::to_owned)
        )]
    );
    // A loop of three: a::b -> a::c -> hub::inner (through the hub's re-export) -> a::b.
    sources[3] = file("crate::a::c", "use crate::hub::Thing;");
    let found = cycles(&import_graph(&sources));
    assert_eq!(
        found,
        vec![BTreeSet::from(
            ["crate::a::b", "crate::a::c", "crate::hub::inner"].map(str::to_owned)
        )]
    );
    // Without the import that closes it, no loop.
    sources[3] = file("crate::a::c", "fn g() {}");
    assert!(cycles(&import_graph(&sources)).is_empty());
}
