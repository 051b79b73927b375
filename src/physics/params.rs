//! Physical parameters of the heavy gyrorotor (SI units) and the presets of the reference.
//!
//! See `../shared/physics.md` §1 (geometry) and §8 (presets).

use std::fmt;

use super::fields::{self, Field, ValueError};

/// The physical parameters, in SI units, validated on construction.
///
/// The fields are private so that every `Params` in the program has been checked:
/// build one with [`Params::new`] from [`ParamValues`] (by name), read it with the accessors.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "RawParams", into = "RawParams")]
pub struct Params {
    e_m: f64,
    r_m: f64,
    beta_deg: f64,
    a_m: f64,
    omega2_rad_per_s: f64,
    g_m_per_s2: f64,
    m_kg: f64,
    x0_m: f64,
}

/// One field of [`Params`], for error messages and UI labels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ParamField {
    /// Eccentricity e: distance from the shaft's piercing point P to the disc centre C [m].
    E,
    /// Disc radius r [m].
    R,
    /// Skew angle β between the disc plane and the shaft [deg].
    Beta,
    /// Signed offset a between the support axis and the rotor shaft [m].
    A,
    /// Rate ω2 of the support about the vertical axis [rad/s].
    Omega2,
    /// Gravitational acceleration g [m/s²].
    G,
    /// Disc mass m [kg] (enters the reactions only).
    M,
    /// Axial position x0 of P on the shaft [m] (enters the reactions and the picture; the
    /// motion only under a programmed support speed ω2(t), physics.md §9).
    X0,
}

pub use super::fields::Range;

impl ParamField {
    /// Every field, in display order.
    pub const ALL: [Self; 8] = [
        Self::E,
        Self::R,
        Self::Beta,
        Self::A,
        Self::Omega2,
        Self::G,
        Self::M,
        Self::X0,
    ];

    /// The fields that enter the motion (every one but m and x0): the parameters a
    /// bifurcation diagram or an atlas can sweep.
    pub const MOTION: [Self; 6] = [Self::E, Self::R, Self::Beta, Self::A, Self::Omega2, Self::G];

    /// Looks a field up by its machine name (`e`, `r`, `beta_deg`, `a`, `omega2`, `g`, `m`,
    /// `x0`).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.name() == name)
    }

    /// Short machine name, as used in JSON and URLs (`e`, `r`, `beta_deg`, …).
    pub fn name(self) -> &'static str {
        match self {
            Self::E => "e",
            Self::R => "r",
            Self::Beta => "beta_deg",
            Self::A => "a",
            Self::Omega2 => "omega2",
            Self::G => "g",
            Self::M => "m",
            Self::X0 => "x0",
        }
    }

    /// SI unit of the field.
    pub fn unit(self) -> &'static str {
        self.field().unit
    }

    /// The field's row in the state's table ([`super::fields`]): its names, unit, range.
    pub fn field(self) -> Field {
        match self {
            Self::E => fields::E,
            Self::R => fields::R,
            Self::Beta => fields::BETA_DEG,
            Self::A => fields::A,
            Self::Omega2 => fields::OMEGA2,
            Self::G => fields::G,
            Self::M => fields::M,
            Self::X0 => fields::X0,
        }
    }

    /// The allowed range. Bounds are generous but finite, so that every coefficient derived
    /// from a valid `Params` is finite (no overflow of ω2², no underflow of r²).
    pub fn range(self) -> Range {
        self.field().range()
    }

    /// "allowed range is [min, max] unit": the wording every front end uses for this field.
    pub fn allowed(self) -> String {
        self.field().allowed()
    }

    /// Reads a value of this field from text (a command-line flag, a link): a finite number
    /// in its range, or why not ([`Field::parse`]).
    pub fn parse_value(self, text: &str) -> Result<f64, ValueError> {
        self.field().parse(text)
    }

    /// Checks a number for this field (a value that is already a number, such as JSON's):
    /// itself where finite and in range, else why not, in the words of [`Self::parse_value`].
    pub fn validate(self, value: f64) -> Result<f64, ValueError> {
        self.field().check(value)
    }
}

/// Reads a finite number from text, or says why not: "not a number; {what}" or
/// "not finite; {what}".
pub fn parse_finite(text: &str, what: &str) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("not a number; {what}"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("not finite; {what}"))
    }
}

/// Reads a finite number in [min, max] from text, or says why not, naming the range:
/// "not a number; allowed range is [0, 1000] m", "not finite; …", "out of range; …".
pub fn parse_in_range(text: &str, min: f64, max: f64, unit: &str) -> Result<f64, String> {
    let what = format!("allowed range is [{min}, {max}] {unit}");
    let v = parse_finite(text, &what)?;
    if (min..=max).contains(&v) {
        Ok(v)
    } else {
        Err(format!("out of range; {what}"))
    }
}

impl fmt::Display for ParamField {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A parameter value that is not finite or out of its range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamError {
    /// The offending field.
    pub field: ParamField,
    /// The value that was given.
    pub value: f64,
}

impl ParamError {
    /// The allowed range of the offending field.
    pub fn range(&self) -> Range {
        self.field.range()
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {} is invalid: {}",
            self.field,
            self.value,
            self.field.allowed()
        )
    }
}

impl std::error::Error for ParamError {}

/// The parameters by name, in SI units (β in degrees), not yet validated: the one way to
/// build [`Params`] from numbers (`Params::new(ParamValues { beta_deg: 90.0, ..base })`), so
/// that every value is written next to its name and unit and cannot slip into the wrong slot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamValues {
    /// Eccentricity e [m], in [0, 1000].
    pub e_m: f64,
    /// Disc radius r [m], in [1e-6, 1000].
    pub r_m: f64,
    /// Skew angle β [deg], in [0, 90].
    pub beta_deg: f64,
    /// Signed offset a [m], in [−1000, 1000].
    pub a_m: f64,
    /// Support rate ω2 [rad/s], in [−1e4, 1e4].
    pub omega2_rad_per_s: f64,
    /// Gravitational acceleration g [m/s²], in [0, 1000].
    pub g_m_per_s2: f64,
    /// Disc mass m [kg], in [1e-9, 1e9].
    pub m_kg: f64,
    /// Axial position x0 of P on the shaft [m], in [−1000, 1000].
    pub x0_m: f64,
}

impl ParamValues {
    /// Value of one field (β in degrees).
    fn get(&self, field: ParamField) -> f64 {
        match field {
            ParamField::E => self.e_m,
            ParamField::R => self.r_m,
            ParamField::Beta => self.beta_deg,
            ParamField::A => self.a_m,
            ParamField::Omega2 => self.omega2_rad_per_s,
            ParamField::G => self.g_m_per_s2,
            ParamField::M => self.m_kg,
            ParamField::X0 => self.x0_m,
        }
    }

    /// Validates the values (see [`Params::new`]).
    pub fn validate(self) -> Result<Params, ParamError> {
        Params::new(self)
    }
}

impl Params {
    /// Validates and builds the parameters. Every field must be finite and in
    /// [`ParamField::range`]; the first offending field is reported.
    pub fn new(values: ParamValues) -> Result<Self, ParamError> {
        for field in ParamField::ALL {
            check(field, values.get(field))?;
        }
        Ok(Self::from_values_unchecked(values))
    }

    pub(crate) fn from_values_unchecked(v: ParamValues) -> Self {
        Self {
            e_m: v.e_m,
            r_m: v.r_m,
            beta_deg: v.beta_deg,
            a_m: v.a_m,
            omega2_rad_per_s: v.omega2_rad_per_s,
            g_m_per_s2: v.g_m_per_s2,
            m_kg: v.m_kg,
            x0_m: v.x0_m,
        }
    }

    /// The values by name (to change several fields at once:
    /// `Params::new(ParamValues { a_m: 0.0, ..p.values() })`).
    pub fn values(&self) -> ParamValues {
        ParamValues {
            e_m: self.e_m,
            r_m: self.r_m,
            beta_deg: self.beta_deg,
            a_m: self.a_m,
            omega2_rad_per_s: self.omega2_rad_per_s,
            g_m_per_s2: self.g_m_per_s2,
            m_kg: self.m_kg,
            x0_m: self.x0_m,
        }
    }

    /// Eccentricity e [m]: distance from P (where the shaft pierces the disc) to the centre C.
    pub fn e_m(&self) -> f64 {
        self.e_m
    }
    /// Disc radius r [m].
    pub fn r_m(&self) -> f64 {
        self.r_m
    }
    /// Skew angle β of the disc plane to the shaft [rad], in [0, π/2].
    pub fn beta_rad(&self) -> f64 {
        self.beta_deg.to_radians()
    }
    /// Skew angle β [deg], in [0, 90].
    pub fn beta_deg(&self) -> f64 {
        self.beta_deg
    }
    /// Signed offset a of the rotor shaft from the support axis [m] (a > 0: shaft on +y).
    pub fn a_m(&self) -> f64 {
        self.a_m
    }
    /// Constant rate ω2 of the support about the vertical axis [rad/s].
    pub fn omega2_rad_per_s(&self) -> f64 {
        self.omega2_rad_per_s
    }
    /// Gravitational acceleration g [m/s²].
    pub fn g_m_per_s2(&self) -> f64 {
        self.g_m_per_s2
    }
    /// Disc mass m [kg].
    pub fn m_kg(&self) -> f64 {
        self.m_kg
    }
    /// Axial position x0 of P on the shaft [m].
    pub fn x0_m(&self) -> f64 {
        self.x0_m
    }

    /// Value of one field (β in degrees).
    pub fn get(&self, field: ParamField) -> f64 {
        self.values().get(field)
    }

    /// A copy with one field changed, validated.
    pub fn with(&self, field: ParamField, value: f64) -> Result<Self, ParamError> {
        check(field, value)?;
        let mut out = *self;
        match field {
            ParamField::E => out.e_m = value,
            ParamField::R => out.r_m = value,
            ParamField::Beta => out.beta_deg = value,
            ParamField::A => out.a_m = value,
            ParamField::Omega2 => out.omega2_rad_per_s = value,
            ParamField::G => out.g_m_per_s2 = value,
            ParamField::M => out.m_kg = value,
            ParamField::X0 => out.x0_m = value,
        }
        Ok(out)
    }
}

impl Default for Params {
    /// The figure-eight preset.
    fn default() -> Self {
        Preset::FigureEight.params()
    }
}

fn check(field: ParamField, value: f64) -> Result<(), ParamError> {
    let Range { min, max } = field.range();
    if value.is_finite() && (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(ParamError { field, value })
    }
}

/// Serialised form of [`Params`] (field names as in the CLI and URLs, β in degrees).
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
struct RawParams {
    e: f64,
    r: f64,
    beta_deg: f64,
    a: f64,
    omega2: f64,
    g: f64,
    m: f64,
    x0: f64,
}

impl TryFrom<RawParams> for Params {
    type Error = ParamError;
    fn try_from(raw: RawParams) -> Result<Self, ParamError> {
        Self::new(ParamValues {
            e_m: raw.e,
            r_m: raw.r,
            beta_deg: raw.beta_deg,
            a_m: raw.a,
            omega2_rad_per_s: raw.omega2,
            g_m_per_s2: raw.g,
            m_kg: raw.m,
            x0_m: raw.x0,
        })
    }
}

impl From<Params> for RawParams {
    fn from(p: Params) -> Self {
        Self {
            e: p.e_m,
            r: p.r_m,
            beta_deg: p.beta_deg,
            a: p.a_m,
            omega2: p.omega2_rad_per_s,
            g: p.g_m_per_s2,
            m: p.m_kg,
            x0: p.x0_m,
        }
    }
}

/// The presets of the reference (physics.md §8). Each shows one kind of phase portrait.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Preset {
    /// a = 0, ω2 = 4 rad/s: one centre (0), one saddle (π).
    HeavyPendulum,
    /// a = 0, ω2 = 40 rad/s: past the pitchfork λ = 1; centres ±0.784, saddles 0 and π.
    FigureEight,
    /// a = 0.5 mm, ω2 = 40 rad/s: imperfect pitchfork, 4 equilibria, unequal saddles.
    TiltedEight,
    /// a = 10 mm, ω2 = 40 rad/s: outside the astroid; centre 1.246, saddle −2.486.
    OneSidedSeparatrix,
    /// e = 10 mm, a = 0, ω2 = 12 rad/s: Ω² < 0; centres 0 and π, saddles ±2.368 at one energy.
    DoubleFigureEight,
    /// β = atan(r/2e), a = 20 mm, ω2 = 10 rad/s: k_c = 0, a tilted pendulum.
    TiltedPendulum,
}

impl Preset {
    /// Every preset, in the reference's order.
    pub const ALL: [Self; 6] = [
        Self::HeavyPendulum,
        Self::FigureEight,
        Self::TiltedEight,
        Self::OneSidedSeparatrix,
        Self::DoubleFigureEight,
        Self::TiltedPendulum,
    ];

    /// Kebab-case name, as on the command line and in URLs.
    pub fn name(self) -> &'static str {
        match self {
            Self::HeavyPendulum => "heavy-pendulum",
            Self::FigureEight => "figure-eight",
            Self::TiltedEight => "tilted-eight",
            Self::OneSidedSeparatrix => "one-sided-separatrix",
            Self::DoubleFigureEight => "double-figure-eight",
            Self::TiltedPendulum => "tilted-pendulum",
        }
    }

    /// Every preset's name, comma-separated, in order: the one list every "allowed: …"
    /// message gives.
    pub fn names() -> String {
        Self::ALL.map(Self::name).join(", ")
    }

    /// Looks a preset up by its kebab-case name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    /// One line on what the preset shows.
    pub fn description(self) -> &'static str {
        match self {
            Self::HeavyPendulum => "slow support: one centre (0), one saddle (π)",
            Self::FigureEight => "past the pitchfork λ = 1: centres ±0.784, saddles 0 and π",
            Self::TiltedEight => "imperfect pitchfork: 4 equilibria, unequal saddles",
            Self::OneSidedSeparatrix => {
                "outside the astroid: one tilted well, one-sided separatrix"
            }
            Self::DoubleFigureEight => "Ω² < 0: centres 0 and π, two saddles at one energy",
            Self::TiltedPendulum => "k_c = 0 (tan β = r/2e): Ω², λ, ψ undefined, a tilted pendulum",
        }
    }

    /// The preset's parameters (e = 0.04 m, r = 0.12 m, β = 60°, g = 9.81 m/s², m = 1 kg,
    /// x0 = 0 unless the preset changes them).
    pub fn params(self) -> Params {
        let base = ParamValues {
            e_m: 0.04,
            r_m: 0.12,
            beta_deg: 60.0,
            a_m: 0.0,
            omega2_rad_per_s: 40.0,
            g_m_per_s2: 9.81,
            m_kg: 1.0,
            x0_m: 0.0,
        };
        let values = match self {
            Self::HeavyPendulum => ParamValues {
                omega2_rad_per_s: 4.0,
                ..base
            },
            Self::FigureEight => base,
            Self::TiltedEight => ParamValues {
                a_m: 0.0005,
                ..base
            },
            Self::OneSidedSeparatrix => ParamValues { a_m: 0.01, ..base },
            Self::DoubleFigureEight => ParamValues {
                e_m: 0.01,
                omega2_rad_per_s: 12.0,
                ..base
            },
            Self::TiltedPendulum => ParamValues {
                beta_deg: (base.r_m / (2.0 * base.e_m)).atan().to_degrees(),
                a_m: 0.02,
                omega2_rad_per_s: 10.0,
                ..base
            },
        };
        // The preset values are constants well inside every range (a test checks them
        // against `Params::new`), so they are taken as they are.
        Params::from_values_unchecked(values)
    }
}

impl fmt::Display for Preset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
