//! One table of the state's numbers: the parameters, J2, the speed programme's numbers and
//! the initial conditions, each with its name (as links, saved settings and `set()` carry
//! it), its command-line flag, its unit and its range (open or closed at each end).
//!
//! Every reader of the state reads a number through its [`Field`]: the link
//! (`app::link`), the saved settings (`app::saved`), the page's `set()` (`app::script`) and
//! the command line's `value_parser`s (`cli::args`). What is wrong with a value is a
//! [`ValueError`], worded once here ("out of range; allowed range is [0, 1000] m"); each
//! front end puts it after the name of what was given, quoting the value as it was typed.
//!
//! This module names no front end and no egui: it sits in `physics`, the lowest layer, so
//! that the command line and the app both reach it.

use std::fmt;

use super::state::State;

/// The allowed closed interval of one field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
}

/// Longest ramp [s].
pub const MAX_RAMP_S: f64 = 1.0e4;
/// Shortest ramp [s]: 10 ns. A ramp of T seconds has ω2' up to 1.5 |ω2_end − ω2| / T, so both
/// integrators must resolve the time T. DOP853 lands on T and steps within it, and resolves
/// it far below this (the motion converges to the impulse limit as T → 0: φ(1 s) of the
/// default disc ramped to 50 rad/s differs by 2.6e-8 rad between T = 1e-8 s and 1e-10 s), but
/// its step underflows between T = 1e-150 and 1e-200 s ("step size too small" at 1e-300).
/// The live fixed step resolves it with h·π/T ≤ 0.1, i.e. 3.1e6 sub-steps a 1 ms tick at
/// T = 1e-8 s (a tick spread over some 30 frames, `sim::MAX_SUBSTEPS_PER_FRAME`), and could
/// not below 7.3e-12 s (more than u32::MAX sub-steps a tick).
pub const MIN_RAMP_S: f64 = 1.0e-8;
/// Largest modulation frequency Ω [rad/s].
pub const MAX_MOD_OMEGA_RAD_PER_S: f64 = 1.0e4;

/// One end of an allowed interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct End {
    /// The bound.
    pub value: f64,
    /// Whether the bound itself is allowed (`[` or `]`) or not (`(` or `)`).
    pub closed: bool,
    /// Whether messages write the bound with an exponent (`1e-8`) rather than positionally.
    pub exponent: bool,
}

impl End {
    /// A bound that is allowed, written positionally.
    pub const fn closed(value: f64) -> Self {
        Self {
            value,
            closed: true,
            exponent: false,
        }
    }

    /// A bound that is not allowed, written positionally.
    pub const fn open(value: f64) -> Self {
        Self {
            value,
            closed: false,
            exponent: false,
        }
    }

    /// The same bound, written with an exponent in messages.
    pub const fn with_exponent(self) -> Self {
        Self {
            exponent: true,
            ..self
        }
    }

    fn text(self) -> String {
        if self.exponent {
            format!("{:e}", self.value)
        } else {
            format!("{}", self.value)
        }
    }
}

/// A number of the state: its names, unit and range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Field {
    /// Its name in links, saved settings and `set()` (`e`, `beta_deg`, `j2`, `omega2_end`).
    pub name: &'static str,
    /// Its command-line flag (`--e`, `--beta-deg`, `--j2`, `--omega2-end`).
    pub flag: &'static str,
    /// Its unit, as messages write it (`m`, `deg`, `kg m²`, `(relative)`).
    pub unit: &'static str,
    /// The lower end of its range.
    pub min: End,
    /// The upper end of its range.
    pub max: End,
}

/// Why a value cannot be used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Why {
    /// Text that does not read as a number.
    NotANumber,
    /// A number that is not finite (`inf`, `NaN`).
    NotFinite,
    /// A finite number outside the field's range.
    OutOfRange,
}

impl Why {
    /// "not a number", "not finite", "out of range".
    pub fn text(self) -> &'static str {
        match self {
            Self::NotANumber => "not a number",
            Self::NotFinite => "not finite",
            Self::OutOfRange => "out of range",
        }
    }
}

/// A value a field cannot take, and why: "out of range; allowed range is [0, 1000] m".
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValueError {
    /// What is wrong.
    pub why: Why,
    /// The field it was given for.
    pub field: Field,
}

impl fmt::Display for ValueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}; {}", self.why.text(), self.field.allowed())
    }
}

impl std::error::Error for ValueError {}

impl Field {
    /// A field with a closed range written positionally.
    pub const fn closed(
        name: &'static str,
        flag: &'static str,
        unit: &'static str,
        min: f64,
        max: f64,
    ) -> Self {
        Self {
            name,
            flag,
            unit,
            min: End::closed(min),
            max: End::closed(max),
        }
    }

    /// Its range as a closed interval (the ends whether or not they are allowed).
    pub const fn range(self) -> Range {
        Range {
            min: self.min.value,
            max: self.max.value,
        }
    }

    /// Whether `value` is allowed: finite and within the range, each end as it is open or
    /// closed.
    pub fn contains(self, value: f64) -> bool {
        let above = if self.min.closed {
            value >= self.min.value
        } else {
            value > self.min.value
        };
        let below = if self.max.closed {
            value <= self.max.value
        } else {
            value < self.max.value
        };
        value.is_finite() && above && below
    }

    /// "allowed range is [min, max] unit" (brackets for closed ends, parentheses for open
    /// ones): the one wording of every front end.
    pub fn allowed(self) -> String {
        let open = if self.min.closed { '[' } else { '(' };
        let close = if self.max.closed { ']' } else { ')' };
        format!(
            "allowed range is {open}{}, {}{close} {}",
            self.min.text(),
            self.max.text(),
            self.unit
        )
    }

    /// Checks a number (one that already is one, as JSON's): itself where allowed.
    pub fn check(self, value: f64) -> Result<f64, ValueError> {
        let why = if self.contains(value) {
            return Ok(value);
        } else if value.is_finite() {
            Why::OutOfRange
        } else {
            Why::NotFinite
        };
        Err(ValueError { why, field: self })
    }

    /// Checks a value that should be a number (JSON's `as_f64`): `None` is not a number.
    pub fn check_number(self, value: Option<f64>) -> Result<f64, ValueError> {
        match value {
            Some(v) => self.check(v),
            None => Err(ValueError {
                why: Why::NotANumber,
                field: self,
            }),
        }
    }

    /// Reads a number from text (a flag, a link): trimmed, finite, in range.
    pub fn parse(self, text: &str) -> Result<f64, ValueError> {
        let value: f64 = text.trim().parse().map_err(|_| ValueError {
            why: Why::NotANumber,
            field: self,
        })?;
        self.check(value)
    }
}

/// A number as it was typed: its value and its text, so that a message about it quotes what
/// was written (`1e300`, not the 301 digits of its value).
#[derive(Clone, Debug, PartialEq)]
pub struct Typed {
    /// The number.
    pub value: f64,
    /// The text it was read from, as given.
    pub text: String,
}

impl fmt::Display for Typed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

/// Largest |φ0| [rad] and |φ'0| [rad/s] of an initial condition, in every front end.
pub const MAX_IC_ABS: f64 = 1.0e6;

/// φ0 of an initial condition [rad].
pub const PHI0: Field = Field::closed("phi0", "--phi0", "rad", -MAX_IC_ABS, MAX_IC_ABS);
/// φ'0 of an initial condition [rad/s].
pub const DPHI0: Field = Field::closed("dphi0", "--dphi0", "rad/s", -MAX_IC_ABS, MAX_IC_ABS);

/// The support's moment of inertia J2 [kg m²]. J2 = 0 (a massless support) is allowed: the
/// support then turns with the disc's own inertia about the vertical, K = Jzz ≥ m r²/4 > 0.
/// The upper end is far beyond every disc of the allowed parameters that the free support is
/// meant to show; the driven support is the limit J2 → ∞.
pub const J2: Field = Field::closed("j2", "--j2", "kg m²", 0.0, 1.0e6);

/// The ramp's final speed ω2_end [rad/s] (ω2's range).
pub const OMEGA2_END: Field = Field::closed(
    "omega2_end",
    "--omega2-end",
    "rad/s",
    OMEGA2.min.value,
    OMEGA2.max.value,
);
/// The ramp's duration T [s].
pub const RAMP_S: Field = Field {
    name: "ramp_s",
    flag: "--ramp-s",
    unit: "s",
    min: End::closed(MIN_RAMP_S).with_exponent(),
    max: End::closed(MAX_RAMP_S),
};
/// The modulation's relative depth ε, in [0, 1).
pub const MOD_DEPTH: Field = Field {
    name: "mod_depth",
    flag: "--mod-depth",
    unit: "(relative)",
    min: End::closed(0.0),
    max: End::open(1.0),
};
/// The modulation's angular frequency Ω [rad/s], in (0, 1e4].
pub const MOD_OMEGA: Field = Field {
    name: "mod_omega",
    flag: "--mod-omega",
    unit: "rad/s",
    min: End::open(0.0),
    max: End::closed(MAX_MOD_OMEGA_RAD_PER_S),
};

/// Eccentricity e [m].
pub const E: Field = Field::closed("e", "--e", "m", 0.0, 1.0e3);
/// Disc radius r [m].
pub const R: Field = Field::closed("r", "--r", "m", 1.0e-6, 1.0e3);
/// Skew angle β [deg].
pub const BETA_DEG: Field = Field::closed("beta_deg", "--beta-deg", "deg", 0.0, 90.0);
/// Signed offset a [m].
pub const A: Field = Field::closed("a", "--a", "m", -1.0e3, 1.0e3);
/// Support rate ω2 [rad/s].
pub const OMEGA2: Field = Field::closed("omega2", "--omega2", "rad/s", -1.0e4, 1.0e4);
/// Gravitational acceleration g [m/s²].
pub const G: Field = Field::closed("g", "--g", "m/s²", 0.0, 1.0e3);
/// Disc mass m [kg].
pub const M: Field = Field::closed("m", "--m", "kg", 1.0e-9, 1.0e9);
/// Axial position x0 [m].
pub const X0: Field = Field::closed("x0", "--x0", "m", -1.0e3, 1.0e3);

/// The skew angle β in radians (`beta_rad`, `--beta-rad`): β's range in degrees, converted.
pub fn beta_rad() -> Field {
    Field::closed(
        "beta_rad",
        "--beta-rad",
        "rad",
        BETA_DEG.min.value.to_radians(),
        BETA_DEG.max.value.to_radians(),
    )
}

/// The table: every number of the state.
pub const TABLE: [Field; 15] = [
    E, R, BETA_DEG, A, OMEGA2, G, M, X0, J2, OMEGA2_END, RAMP_S, MOD_DEPTH, MOD_OMEGA, PHI0, DPHI0,
];

/// Why one initial condition cannot be used.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IcError {
    /// Text that is not `PHI0,DPHI0`.
    NotAPair,
    /// φ0 is not a number, not finite or out of [`PHI0`]'s range.
    Phi(ValueError),
    /// φ'0 likewise ([`DPHI0`]).
    Dphi(ValueError),
}

/// Checks an initial condition: both numbers in their fields' ranges.
pub fn check_initial_condition(ic: State) -> Result<State, IcError> {
    PHI0.check(ic.phi_rad).map_err(IcError::Phi)?;
    DPHI0.check(ic.dphi_rad_per_s).map_err(IcError::Dphi)?;
    Ok(ic)
}

/// Reads one initial condition `PHI0,DPHI0` (each number trimmed).
pub fn parse_initial_condition(text: &str) -> Result<State, IcError> {
    let (phi, dphi) = text.split_once(',').ok_or(IcError::NotAPair)?;
    let phi = PHI0.parse(phi).map_err(IcError::Phi)?;
    let dphi = DPHI0.parse(dphi).map_err(IcError::Dphi)?;
    Ok(State::new(phi, dphi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wording_names_each_end() {
        assert_eq!(E.allowed(), "allowed range is [0, 1000] m");
        assert_eq!(R.allowed(), "allowed range is [0.000001, 1000] m");
        assert_eq!(J2.allowed(), "allowed range is [0, 1000000] kg m²");
        assert_eq!(RAMP_S.allowed(), "allowed range is [1e-8, 10000] s");
        assert_eq!(MOD_DEPTH.allowed(), "allowed range is [0, 1) (relative)");
        assert_eq!(MOD_OMEGA.allowed(), "allowed range is (0, 10000] rad/s");
        assert_eq!(
            PHI0.parse(" 2e6").map_err(|e| e.to_string()),
            Err("out of range; allowed range is [-1000000, 1000000] rad".to_owned())
        );
    }

    #[test]
    fn open_ends_are_left_out() {
        assert!(MOD_DEPTH.contains(0.0) && !MOD_DEPTH.contains(1.0));
        assert!(!MOD_OMEGA.contains(0.0) && MOD_OMEGA.contains(1e4));
        assert!(!E.contains(f64::NAN) && !E.contains(f64::INFINITY));
        assert_eq!(E.parse("x").map_err(|e| e.why), Err(Why::NotANumber));
        assert_eq!(E.parse("inf").map_err(|e| e.why), Err(Why::NotFinite));
        assert_eq!(E.parse("1e300").map_err(|e| e.why), Err(Why::OutOfRange));
    }

    #[test]
    fn initial_conditions_are_read_once() {
        assert_eq!(parse_initial_condition(" 1, -2"), Ok(State::new(1.0, -2.0)));
        assert_eq!(parse_initial_condition("1"), Err(IcError::NotAPair));
        assert!(matches!(
            parse_initial_condition("2e6,0"),
            Err(IcError::Phi(_))
        ));
        assert!(matches!(
            check_initial_condition(State::new(0.0, f64::NAN)),
            Err(IcError::Dphi(_))
        ));
    }
}
