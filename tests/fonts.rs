//! The app's fonts are subsets (assets/fonts/subset.py): every character in the text the app
//! shows must still be in them, or it would draw as a box.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use std::collections::BTreeSet;
use std::fs;
use std::path::Path;

use eframe::egui::{self, FontFamily};
use gyrorotor::ui::theme::font_definitions;

/// The characters inside string literals of a Rust source (comments skipped).
fn literal_chars(source: &str, out: &mut BTreeSet<char>) {
    let mut chars = source.chars().peekable();
    let mut in_string = false;
    while let Some(c) = chars.next() {
        if in_string {
            match c {
                '\\' => {
                    chars.next();
                }
                '"' => in_string = false,
                c => {
                    out.insert(c);
                }
            }
        } else if c == '/' && chars.peek() == Some(&'/') {
            for c in chars.by_ref() {
                if c == '\n' {
                    break;
                }
            }
        } else if c == '\'' {
            // A char literal ('"' must not open a string); lifetimes have no closing quote.
            let mut ahead = chars.clone();
            let first = ahead.next();
            let second = ahead.next();
            if first == Some('\\') {
                chars.next();
                chars.next();
                chars.next();
            } else if second == Some('\'') {
                chars.next();
                chars.next();
            }
        } else if c == '"' {
            in_string = true;
        }
    }
}

fn fonts_have(family: &FontFamily, chars: &BTreeSet<char>) -> Vec<char> {
    let ctx = egui::Context::default();
    ctx.set_fonts(font_definitions());
    let mut output = ctx.run_ui(egui::RawInput::default(), |_| {});
    output.textures_delta.clear();
    let font = egui::FontId::new(14.0, family.clone());
    ctx.fonts_mut(|f| {
        chars
            .iter()
            .copied()
            .filter(|&c| !f.has_glyph(&font, c))
            .collect()
    })
}

#[test]
fn every_character_the_app_shows_is_in_its_fonts() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut chars = BTreeSet::new();
    let mut files = 0;
    // Each layer's folder and the folders under it (a view's own modules, say).
    let mut dirs: Vec<_> = ["ui", "app", "scene", "sim", "physics"]
        .into_iter()
        .map(|d| root.join(d))
        .collect();
    while let Some(dir) = dirs.pop() {
        for entry in fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                literal_chars(&fs::read_to_string(&path).unwrap(), &mut chars);
                files += 1;
            }
        }
    }
    assert!(files > 20, "read {files} files");
    // The scan finds the app's symbols (so it reads what it should).
    for c in ['φ', 'ω', 'β', 'Ω', 'λ', 'ψ', '²', '×', '—'] {
        assert!(chars.contains(&c), "{c} not found in the sources' strings");
    }
    let missing = fonts_have(&FontFamily::Proportional, &chars);
    assert!(
        missing.is_empty(),
        "not in the proportional font: {missing:?}"
    );
    // Plot read-outs (monospace): digits, Latin, Greek, minus; anything else falls back.
    let readout: BTreeSet<char> = "0123456789.,-−+= φω xyzE()[]".chars().collect();
    let missing = fonts_have(&FontFamily::Monospace, &readout);
    assert!(missing.is_empty(), "not in the monospace font: {missing:?}");
}

#[test]
fn a_character_outside_the_subset_is_reported_missing() {
    // The check above can fail: a CJK character is in neither subset.
    let probe: BTreeSet<char> = ['中', 'Ж'].into_iter().collect();
    assert_eq!(
        fonts_have(&FontFamily::Proportional, &probe),
        vec!['Ж', '中'],
        "Cyrillic is cut from the subset; CJK never was in the font"
    );
}
