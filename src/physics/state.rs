//! The state (φ, φ') of the driven support's one degree of freedom: a leaf module (the
//! state's table of fields, `fields`, reads it without reading the coefficients).

/// A state (φ, φ') of the one degree of freedom.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct State {
    /// Rotation angle φ of the disc about its shaft [rad] (φ = 0: C straight below the shaft).
    pub phi_rad: f64,
    /// Angular rate φ' [rad/s].
    pub dphi_rad_per_s: f64,
}

impl State {
    /// A state from φ [rad] and φ' [rad/s].
    pub fn new(phi_rad: f64, dphi_rad_per_s: f64) -> Self {
        Self {
            phi_rad,
            dphi_rad_per_s,
        }
    }
}
