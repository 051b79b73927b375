//! Warnings about ignored input (a link's values, saved settings, `set()`), kept small
//! whatever the input: at most [`MAX_SHOWN`] texts are kept (the rest are only counted), and a
//! value is quoted by at most [`MAX_QUOTED_CHARS`] characters. A crafted link of 10⁵ bad keys
//! thus costs a counter, not a notice line of megabytes re-drawn every frame.

/// Most warnings kept as text; beyond them a warning is only counted ("and N more").
pub const MAX_SHOWN: usize = 5;
/// Most characters of a value quoted in a warning (longer ones end in `…`).
pub const MAX_QUOTED_CHARS: usize = 32;

/// The first [`MAX_SHOWN`] warnings and how many there were in all.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Warnings {
    shown: Vec<String>,
    total: usize,
}

impl Warnings {
    /// No warnings.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a warning; its text is only made while fewer than [`MAX_SHOWN`] are kept.
    pub fn push_with(&mut self, text: impl FnOnce() -> String) {
        if self.shown.len() < MAX_SHOWN {
            self.shown.push(text());
        }
        self.total += 1;
    }

    /// Adds a warning.
    pub fn push(&mut self, text: String) {
        self.push_with(|| text);
    }

    /// How many warnings there were, kept or not.
    pub fn len(&self) -> usize {
        self.total
    }

    /// Whether there were none.
    pub fn is_empty(&self) -> bool {
        self.total == 0
    }

    /// The kept texts, oldest first (at most [`MAX_SHOWN`]).
    pub fn shown(&self) -> &[String] {
        &self.shown
    }

    /// How many were counted but not kept.
    pub fn more(&self) -> usize {
        self.total - self.shown.len()
    }

    /// The kept texts, then `and N more` where some were not kept: what a page shows.
    pub fn lines(&self) -> Vec<String> {
        let mut lines = self.shown.clone();
        if self.more() > 0 {
            lines.push(format!("and {} more", self.more()));
        }
        lines
    }

    /// One line: the kept texts joined by `; `, then `; and N more` where some were not kept.
    pub fn joined(&self) -> String {
        self.lines().join("; ")
    }
}

/// `text` as a warning quotes it: at most [`MAX_QUOTED_CHARS`] characters, then `…`.
pub fn quote(text: &str) -> String {
    match text.char_indices().nth(MAX_QUOTED_CHARS) {
        None => text.to_owned(),
        Some((end, _)) => format!("{}…", &text[..end]),
    }
}

/// A JSON value as a warning quotes it: its compact JSON text, cut after
/// [`MAX_QUOTED_CHARS`] characters; only that much is ever written, whatever the value's size.
pub fn quote_json(value: &serde_json::Value) -> String {
    let mut out = Bounded::default();
    // An error here only means the bound was reached: what was written is the prefix wanted.
    let complete = serde_json::to_writer(&mut out, value).is_ok();
    let text = String::from_utf8_lossy(&out.bytes);
    let mut quoted = quote(&text);
    if !complete && !quoted.ends_with('…') {
        quoted.push('…');
    }
    quoted
}

/// A writer that takes a few bytes more than a quote needs (room for a UTF-8 character cut
/// at the end) and then refuses more.
#[derive(Default)]
struct Bounded {
    bytes: Vec<u8>,
}

impl Bounded {
    /// Bytes kept: every character of a quote takes at most 4, plus one to tell "longer".
    const LIMIT: usize = 4 * MAX_QUOTED_CHARS + 4;
}

impl std::io::Write for Bounded {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let room = Self::LIMIT - self.bytes.len();
        if room == 0 {
            return Err(std::io::Error::other("quote bound reached"));
        }
        let n = buf.len().min(room);
        self.bytes.extend_from_slice(&buf[..n]);
        Ok(n)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// `values` as `a, b, c` with `unit` after each (`5 s, 10 s`).
pub fn list(values: &[f64], unit: &str) -> String {
    let items: Vec<String> = values.iter().map(|v| format!("{v}{unit}")).collect();
    items.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_handful_is_kept_and_the_rest_counted() {
        let mut w = Warnings::new();
        let mut made = 0;
        for k in 0..1000 {
            w.push_with(|| {
                made += 1;
                format!("w{k}")
            });
        }
        assert_eq!((w.len(), w.shown().len(), w.more()), (1000, MAX_SHOWN, 995));
        assert_eq!(
            made, MAX_SHOWN,
            "texts beyond the handful are not even made"
        );
        assert_eq!(w.joined(), "w0; w1; w2; w3; w4; and 995 more");
        assert!(Warnings::new().lines().is_empty());
    }

    #[test]
    fn quotes_cut_on_character_boundaries() {
        assert_eq!(quote("short"), "short");
        let long = "é".repeat(100);
        assert_eq!(quote(&long), format!("{}…", "é".repeat(MAX_QUOTED_CHARS)));
        let exact = "x".repeat(MAX_QUOTED_CHARS);
        assert_eq!(quote(&exact), exact);
        let json = serde_json::json!({"k": "ü".repeat(10_000)});
        let q = quote_json(&json);
        assert!(q.starts_with("{\"k\":\"üü") && q.ends_with('…'), "{q}");
        assert_eq!(q.chars().count(), MAX_QUOTED_CHARS + 1);
        assert_eq!(quote_json(&serde_json::json!([1, 2])), "[1,2]");
    }
}
