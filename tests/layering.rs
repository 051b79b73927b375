//! The physics layer knows nothing of the UI or the GPU: no file under src/physics names
//! egui, eframe or wgpu (ARCHITECTURE.md: each layer knows only the layers below it).

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use std::fs;
use std::path::Path;

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn physics_does_not_depend_on_ui_or_gpu() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/physics");
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    assert!(
        files.len() >= 8,
        "expected the physics sources, found {files:?}"
    );
    for file in files {
        let text = fs::read_to_string(&file).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for banned in [
                "egui",
                "eframe",
                "wgpu",
                "crate::cli",
                "crate::app",
                "crate::ui",
                "crate::scene",
                "crate::sim",
            ] {
                assert!(
                    !code.contains(banned),
                    "{}:{}: names {banned}: {line}",
                    file.display(),
                    n + 1
                );
            }
        }
    }
}
