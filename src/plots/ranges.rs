//! The parameters as the plots name and sweep them: each field's label with its unit, its
//! slider range (the range a bifurcation diagram sweeps and an overlay family spans) and the
//! overlay family's values.

use crate::physics::ParamField;

/// The slider range of a field, chosen for lectures (typing accepts the whole valid range).
pub fn slider_range(field: ParamField) -> (f64, f64) {
    match field {
        ParamField::E => (0.0, 0.2),
        ParamField::R => (0.01, 0.5),
        ParamField::Beta => (0.0, 90.0),
        ParamField::A => (-0.1, 0.1),
        ParamField::Omega2 => (0.0, 80.0),
        ParamField::G => (0.0, 20.0),
        ParamField::M => (0.1, 10.0),
        ParamField::X0 => (-0.2, 0.2),
    }
}

/// Fields with a slider (the ones that change the motion).
pub const MOTION_FIELDS: [ParamField; 6] = [
    ParamField::E,
    ParamField::R,
    ParamField::Beta,
    ParamField::A,
    ParamField::Omega2,
    ParamField::G,
];

/// Labels of the parameter fields, with units, as shown on the sliders.
pub fn field_label(field: ParamField) -> &'static str {
    match field {
        ParamField::E => "e [m]",
        ParamField::R => "r [m]",
        ParamField::Beta => "β [deg]",
        ParamField::A => "a [m]",
        ParamField::Omega2 => "ω2 [rad/s]",
        ParamField::G => "g [m/s²]",
        ParamField::M => "m [kg]",
        ParamField::X0 => "x0 [m]",
    }
}

/// Values of the overlay parameter: five, evenly over its slider range (the ends left out:
/// every slider range is valid, and r = 0 at an end would not be).
pub fn overlay_values(field: ParamField) -> [f64; 5] {
    let (lo, hi) = slider_range(field);
    std::array::from_fn(|k| lo + (hi - lo) * (k as f64 + 0.5) / 5.0)
}
