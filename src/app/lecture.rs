//! Lectures: a named sequence of bookmarked states to step through in the hall.
//!
//! A bookmark keeps its state as the query string of a link ([`super::link`]): exact (every
//! digit of every parameter and initial condition), readable, and checked on the way back in
//! as a link is. A lecture is JSON (`{"format": "gyrorotor-lecture", "version": 1, "title",
//! "bookmarks": [{"name", "caption", "state"}]}`), and travels in a link as `lecture=` (in
//! the address' fragment, `#lecture=…`, which no server receives; `?lecture=` is read too)
//! with that JSON deflated and base64url-encoded, or `lecture=paper` for the built-in one.

use base64::Engine as _;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;

use super::Settings;
use super::link::{self, LinkState};

/// The `format` field of a lecture file.
pub const FORMAT: &str = "gyrorotor-lecture";
/// The version of the lecture format written.
pub const VERSION: u64 = 1;
/// Most bookmarks in a lecture read.
pub const MAX_BOOKMARKS: usize = 200;
/// Longest lecture file read [bytes] (and longest inflated `?lecture=`).
pub const MAX_LECTURE_BYTES: usize = 1 << 20;
/// Name of the built-in lecture in links (`?lecture=paper`).
pub const BUILT_IN_NAME: &str = "paper";

/// One bookmarked state.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Bookmark {
    /// Its name in the list.
    pub name: String,
    /// A one-line caption shown in presentation mode.
    #[serde(default)]
    pub caption: String,
    /// The state as a link's query string (without `?`).
    pub state: String,
}

impl Bookmark {
    /// A bookmark of `state`.
    pub fn of(name: &str, caption: &str, state: &LinkState) -> Self {
        Self {
            name: name.to_owned(),
            caption: caption.to_owned(),
            state: link::to_query(state),
        }
    }

    /// The state it holds, read as a link over `base` (warnings for what could not be used).
    pub fn link_state(&self, base: &Settings) -> (LinkState, super::warnings::Warnings) {
        link::parse_query(&self.state, base)
    }
}

/// A sequence of bookmarks.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Lecture {
    /// Its title.
    pub title: String,
    /// The bookmarks, in order.
    pub bookmarks: Vec<Bookmark>,
}

#[derive(serde::Serialize, serde::Deserialize)]
struct LectureFile {
    format: String,
    version: u64,
    #[serde(default)]
    title: String,
    bookmarks: Vec<Bookmark>,
}

impl Lecture {
    /// The lecture as its JSON file.
    pub fn to_json(&self) -> String {
        let file = LectureFile {
            format: FORMAT.to_owned(),
            version: VERSION,
            title: self.title.clone(),
            bookmarks: self.bookmarks.clone(),
        };
        // Strings and numbers only: serialising cannot fail.
        serde_json::to_string_pretty(&file).unwrap_or_default()
    }

    /// Reads a lecture file, or says why it cannot be read (then nothing changes).
    pub fn from_json(text: &str) -> Result<Self, String> {
        if text.len() > MAX_LECTURE_BYTES {
            return Err(format!(
                "the lecture file has {} bytes, more than the {MAX_LECTURE_BYTES} read",
                text.len()
            ));
        }
        let file: LectureFile = serde_json::from_str(text)
            .map_err(|e| format!("not a gyrorotor lecture file ({e})"))?;
        if file.format != FORMAT {
            return Err(format!(
                "not a gyrorotor lecture file (format \"{}\", expected \"{FORMAT}\")",
                file.format.chars().take(32).collect::<String>()
            ));
        }
        if file.version != VERSION {
            return Err(format!(
                "lecture format version {} is not supported (this app reads version {VERSION})",
                file.version
            ));
        }
        if file.bookmarks.len() > MAX_BOOKMARKS {
            return Err(format!(
                "{} bookmarks: at most {MAX_BOOKMARKS} are read",
                file.bookmarks.len()
            ));
        }
        Ok(Self {
            title: file.title,
            bookmarks: file.bookmarks,
        })
    }

    /// The lecture as the value of `lecture=`: its JSON, deflated, in base64url; the
    /// built-in lecture as its name ([`BUILT_IN_NAME`]).
    pub fn to_link_value(&self) -> String {
        if *self == Self::paper() {
            return BUILT_IN_NAME.to_owned();
        }
        let json = self.to_json();
        let deflated = miniz_oxide::deflate::compress_to_vec(json.as_bytes(), 9);
        URL_SAFE_NO_PAD.encode(deflated)
    }

    /// Reads the value of `?lecture=`: `paper` (the built-in lecture) or what
    /// [`Self::to_link_value`] writes.
    pub fn from_link_value(value: &str) -> Result<Self, String> {
        if value == BUILT_IN_NAME {
            return Ok(Self::paper());
        }
        let bytes = URL_SAFE_NO_PAD
            .decode(value.trim().trim_end_matches('='))
            .map_err(|_| "not a lecture link (the value is not base64url)".to_owned())?;
        let json = miniz_oxide::inflate::decompress_to_vec_with_limit(&bytes, MAX_LECTURE_BYTES)
            .map_err(|_| "not a lecture link (the value does not inflate)".to_owned())?;
        let text = String::from_utf8(json)
            .map_err(|_| "not a lecture link (the content is not text)".to_owned())?;
        Self::from_json(&text)
    }

    /// "The paper in ten states": the source paper's story, from the heavy pendulum to the
    /// elongation of librations and rotations against time.
    pub fn paper() -> Self {
        // (name, caption, link state): each state as a link writes it.
        const STATES: [(&str, &str, &str); 10] = [
            (
                "Heavy pendulum",
                "Slow support (ω2 = 4 rad/s): gravity wins, one centre below, one saddle on top.",
                "preset=heavy-pendulum&layout=lecture",
            ),
            (
                "The potential family (fig. 2)",
                "V(φ) for five eccentricities e: the wells deepen and move as e grows.",
                "overlay=e&layout=h(scene*0.4,v(phase_plane*0.5,potential*0.5)*0.6)",
            ),
            (
                "Before the trigger (λ > 1)",
                "ω2 = 30 rad/s: λ = k_g/k_c > 1, the centre at the bottom is still stable.",
                "omega2=30&layout=h(phase_plane*0.5,v(bifurcation*0.5,potential*0.5)*0.5)",
            ),
            (
                "Two new centres (fig. 3)",
                "ω2 = 40 rad/s: past λ = 1 the centre has split into a saddle and two centres.",
                "layout=h(phase_plane*0.5,v(bifurcation*0.5,potential*0.5)*0.5)",
            ),
            (
                "The figure eight (fig. 4a)",
                "The separatrix through the saddle at 0 is a figure eight, nested inside the one through π.",
                "ic=0.6,0;0.2,3;0,9;-2.5,12&layout=lecture",
            ),
            (
                "The imperfect eight (fig. 4b)",
                "An offset a ≠ 0 tilts V: one lobe of the eight grows, the pitchfork is imperfect.",
                "preset=tilted-eight&layout=lecture",
            ),
            (
                "Outside the astroid (fig. 4c)",
                "Past the fold on the astroid a centre–saddle pair has gone: a one-sided separatrix.",
                "preset=one-sided-separatrix&layout=h(phase_plane*0.6,lambda_psi*0.4)",
            ),
            (
                "The double figure eight (fig. 4d)",
                "Ω² < 0: two saddles, two centres, and a double figure eight.",
                "preset=double-figure-eight&layout=lecture",
            ),
            (
                "Elongation of a libration (fig. 5)",
                "φ(t) of a libration in one well: periodic, about the centre.",
                "ic=0.5,0&layout=h(phase_plane*0.5,time_series*0.5)",
            ),
            (
                "Elongation of a rotation (fig. 5)",
                "φ(t) of a rotation: φ grows without bound, faster over the saddles' tops.",
                "ic=0,12&unwrapped=1&layout=h(phase_plane*0.5,time_series*0.5)",
            ),
        ];
        Self {
            title: "The paper in ten states".to_owned(),
            bookmarks: STATES
                .iter()
                .map(|(name, caption, state)| Bookmark {
                    name: (*name).to_owned(),
                    caption: (*caption).to_owned(),
                    state: (*state).to_owned(),
                })
                .collect(),
        }
    }
}
