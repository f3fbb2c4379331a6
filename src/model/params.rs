//! Vehicle parameters (paper Table 1) with validation.
//!
//! One table, [`PARAMETERS`], names every quantity once: the CLI's `--set NAME=VALUE` and the FMU's
//! parameter variables use the same names, and validation reads its allowed range from it.

use std::fmt;

/// Which values a parameter accepts: a closed interval [min, max] of finite values.
///
/// The bounds are physical, not numerical: they comfortably contain every road vehicle (from a
/// kart to a loaded mining haul truck of ~600 t on ~4 m tyres) and every seat, and keep the
/// products the model forms (k/m, c/m, k h^2/m up to the largest step) far from overflow, so the
/// modal analysis and the matrix exponential stay well within f64. A value outside (a tire
/// stiffness of 1e150 N/m, a mass of 1e-300 kg) is an input error, refused when it is set.
/// Quantities that must be strictly positive have the smallest accepted value as `min` (FMI 2.0
/// has no exclusive bound), so the modelDescription, the set-time check and the exit-time check
/// say the same thing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Smallest accepted value.
    pub min: f64,
    /// Largest accepted value.
    pub max: f64,
}

/// Masses of seat plus occupant (kg).
pub const SEAT_MASS: Range = Range {
    min: 1.0,
    max: 2000.0,
};
/// Sprung masses (kg): a 10 kg trailer body up to a loaded 1000 t haul truck.
pub const BODY_MASS: Range = Range {
    min: 10.0,
    max: 1e6,
};
/// Unsprung mass per wheel (kg).
pub const WHEEL_MASS: Range = Range { min: 0.1, max: 1e5 };
/// Body moments of inertia (kg.m2).
pub const INERTIA: Range = Range { min: 0.1, max: 1e8 };
/// Spring stiffnesses (N/m): from a soft seat cushion to a steel mount; road tires are 1e5-1e7.
pub const STIFFNESS: Range = Range { min: 1.0, max: 1e9 };
/// Viscous dampings (N.s/m); 0 = undamped.
pub const DAMPING: Range = Range { min: 0.0, max: 1e7 };
/// CG-to-axle and CG-to-wheel distances (m).
pub const LENGTH: Range = Range {
    min: 0.01,
    max: 50.0,
};
/// Signed seat offsets from the CG (m).
pub const OFFSET: Range = Range {
    min: -50.0,
    max: 50.0,
};

/// Height of the seat surface above the body's centre of gravity (m): from a seat below the CG
/// (a low-slung cab) to a 10 m crane cab.
pub const SEAT_HEIGHT: Range = Range {
    min: -5.0,
    max: 10.0,
};

/// Daily exposure duration (s) the A(8), aren and VDVR outputs assume: at most one day.
pub const EXPOSURE_DURATION: Range = Range {
    min: 1.0,
    max: 86400.0,
};

impl Range {
    /// Whether `v` lies in the range (NaN never does).
    pub fn contains(self, v: f64) -> bool {
        v >= self.min && v <= self.max
    }

    /// Human-readable description, used in error messages.
    pub fn describe(self) -> String {
        use crate::num::Num;
        format!("in [{}, {}]", Num(self.min), Num(self.max))
    }
}

/// Static description of one vehicle parameter.
#[derive(Debug, Clone, Copy)]
pub struct ParamInfo {
    /// Public name (CLI `--set` and FMU variable name).
    pub name: &'static str,
    /// The paper's symbol (Table 1).
    pub symbol: &'static str,
    /// SI unit, as declared in the FMU's UnitDefinitions.
    pub unit: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// Table 1 value as printed (seat.h, which the paper lacks: the sourced default of docs/domain.md section 4a).
    pub default: f64,
    /// Accepted values.
    pub range: Range,
    /// The field of [`VehicleParams`] that holds it (for callers that checked the range already).
    pub slot: fn(&mut VehicleParams) -> &mut f64,
}

macro_rules! vehicle_params {
    ($( $field:ident, $name:literal, $sym:literal, $unit:literal, $default:expr, $range:ident, $desc:literal; )*) => {
        /// The full-car model's physical parameters, SI units.
        ///
        /// `Default` is paper Table 1 exactly as printed (lf = 1.55 m). The paper's Table 2 was
        /// evidently computed with lf = 1.50 m; see [`VehicleParams::paper_table2`].
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct VehicleParams {
            $( #[doc = $desc] pub $field: f64, )*
            /// The nonlinear elements at the seat and the suspensions (default: the paper's
            /// linear ones; [`super::elements`]).
            pub elements: super::elements::Elements,
        }

        /// Every vehicle parameter, in declaration order.
        pub const PARAMETERS: &[ParamInfo] = &[
            $( ParamInfo { name: $name, symbol: $sym, unit: $unit, description: $desc,
                           default: $default, range: $range, slot: |p| &mut p.$field }, )*
        ];

        impl Default for VehicleParams {
            fn default() -> Self {
                Self { $( $field: $default, )* elements: Default::default() }
            }
        }

        impl VehicleParams {
            /// Value of the parameter called `name`, if there is one.
            pub fn get(&self, name: &str) -> Option<f64> {
                match name {
                    $( $name => Some(self.$field), )*
                    _ => None,
                }
            }
        }
    };
}

vehicle_params! {
    seat_m, "seat.m", "m1", "kg", 100.0, SEAT_MASS, "Mass of the driver's seat with its occupant (m1)";
    seat_k, "seat.k", "k1", "N/m", 98935.0, STIFFNESS, "Seat stiffness (k1)";
    seat_c, "seat.c", "c1", "N.s/m", 615.0, DAMPING, "Seat damping (c1)";
    seat_x, "seat.x", "ls", "m", 0.234, OFFSET, "Longitudinal position of the seat ahead of the CG (ls)";
    seat_y, "seat.y", "bs", "m", 0.520, OFFSET, "Lateral position of the seat, positive to the left of the CG (bs)";
    body_m, "body.m", "m2", "kg", 3500.0, BODY_MASS, "Sprung (body) mass (m2)";
    body_i_pitch, "body.I_pitch", "Ip", "kg.m2", 4140.0, INERTIA, "Body pitch moment of inertia (Ip)";
    body_i_roll, "body.I_roll", "Ir", "kg.m2", 700.7, INERTIA, "Body roll moment of inertia (Ir)";
    lf, "geometry.lf", "lf", "m", 1.55, LENGTH, "Distance from the CG forward to the front axle (lf)";
    lr, "geometry.lr", "lr", "m", 1.98, LENGTH, "Distance from the CG back to the rear axle (lr)";
    bl, "geometry.bl", "bl", "m", 1.04, LENGTH, "Lateral distance from the CG to the left wheels (bl)";
    br, "geometry.br", "br", "m", 1.04, LENGTH, "Lateral distance from the CG to the right wheels (br)";
    wheel_m, "wheel.m", "m3..m6", "kg", 44.0, WHEEL_MASS, "Unsprung mass of each wheel (m3..m6)";
    front_k_susp, "front.k_susp", "k2,k3", "N/m", 96861.0, STIFFNESS, "Front suspension stiffness (k2, k3)";
    front_c_susp, "front.c_susp", "c2,c3", "N.s/m", 2460.0, DAMPING, "Front suspension damping (c2, c3)";
    rear_k_susp, "rear.k_susp", "k4,k5", "N/m", 52310.0, STIFFNESS, "Rear suspension stiffness (k4, k5; printed 'front' in Table 1)";
    rear_c_susp, "rear.c_susp", "c4,c5", "N.s/m", 2500.0, DAMPING, "Rear suspension damping (c4, c5)";
    front_k_tire, "front.k_tire", "k6,k7", "N/m", 200000.0, STIFFNESS, "Front tire stiffness (k6, k7)";
    front_c_tire, "front.c_tire", "c6,c7", "N.s/m", 615.0, DAMPING, "Front tire damping (c6, c7)";
    rear_k_tire, "rear.k_tire", "k8,k9", "N/m", 200000.0, STIFFNESS, "Rear tire stiffness (k8, k9)";
    rear_c_tire, "rear.c_tire", "c8,c9", "N.s/m", 615.0, DAMPING, "Rear tire damping (c8, c9)";
    seat_h, "seat.h", "hs", "m", 1.0, SEAT_HEIGHT, "Height of the seat surface above the body's CG (hs; not in the paper: docs/domain.md section 4a), the lever of pitch and roll in the seat's x and y accelerations";
}

/// A rejected parameter value: names the parameter, the value and the allowed range.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamError {
    /// No parameter has this name.
    Unknown(String),
    /// A nonlinear element's curve or combination refused ([`super::elements::Site::validate`]).
    Element(super::elements::ElementError),
    /// The value is outside the parameter's range.
    OutOfRange {
        /// Parameter name.
        name: &'static str,
        /// Rejected value.
        value: f64,
        /// Allowed range.
        range: Range,
    },
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::Unknown(name) => {
                let known: Vec<&str> = PARAMETERS.iter().map(|p| p.name).collect();
                write!(
                    f,
                    "unknown parameter '{name}' (known: {})",
                    known.join(", ")
                )
            }
            ParamError::Element(e) => e.fmt(f),
            ParamError::OutOfRange { name, value, range } => write!(
                f,
                "parameter {name} = {} is invalid: must be {}",
                crate::num::Num(*value),
                range.describe()
            ),
        }
    }
}

impl std::error::Error for ParamError {}

/// Static information about the parameter called `name`.
pub fn param_info(name: &str) -> Option<&'static ParamInfo> {
    PARAMETERS.iter().find(|p| p.name == name)
}

impl VehicleParams {
    /// Table 1 with lf = 1.50 m: the vehicle the paper's Table 2 was computed for
    /// (see the erratum in docs/domain.md section 1).
    pub fn paper_table2() -> Self {
        Self {
            lf: 1.50,
            ..Self::default()
        }
    }

    /// Sets one parameter by name after checking its range; on error nothing changes.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let info = param_info(name).ok_or_else(|| ParamError::Unknown(name.to_string()))?;
        if !info.range.contains(value) {
            return Err(ParamError::OutOfRange {
                name: info.name,
                value,
                range: info.range,
            });
        }
        *(info.slot)(self) = value;
        Ok(())
    }

    /// Checks every parameter; the first invalid one is reported.
    pub fn validate(&self) -> Result<(), ParamError> {
        for info in PARAMETERS {
            let value = self
                .get(info.name)
                .expect("every PARAMETERS entry has a value");
            if !info.range.contains(value) {
                return Err(ParamError::OutOfRange {
                    name: info.name,
                    value,
                    range: info.range,
                });
            }
        }
        let mut copy = *self;
        for row in super::elements::PARAMETERS {
            let value = *(row.info.slot)(&mut copy);
            if !row.info.range.contains(value) {
                return Err(ParamError::OutOfRange {
                    name: row.info.name,
                    value,
                    range: row.info.range,
                });
            }
        }
        self.elements.validate().map_err(ParamError::Element)
    }

    /// The linear car of eq. 6 about the static equilibrium: each element's k and c replaced by
    /// its linearisation ([`super::elements::ElementLaw::linear`]); the paper's car unchanged,
    /// bit for bit.
    pub fn linearized(&self) -> Self {
        if self.elements.is_linear() {
            return *self;
        }
        let mut p = *self;
        let e = super::elements::CarElements::new(self);
        (p.seat_k, p.seat_c) = e.laws[0].linear();
        (p.front_k_susp, p.front_c_susp) = e.laws[1].linear();
        (p.rear_k_susp, p.rear_c_susp) = e.laws[3].linear();
        p.elements = Default::default();
        p
    }

    /// Wheelbase lf + lr (m): the distance a rear wheel trails its front wheel.
    pub fn wheelbase(&self) -> f64 {
        self.lf + self.lr
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_table_1_as_printed() {
        let p = VehicleParams::default();
        assert_eq!(p.seat_m, 100.0);
        assert_eq!(p.body_m, 3500.0);
        assert_eq!(p.lf, 1.55);
        assert_eq!(p.rear_k_susp, 52310.0);
        assert_eq!(p.get("body.I_roll"), Some(700.7));
        assert!(p.validate().is_ok());
        assert_eq!(VehicleParams::paper_table2().lf, 1.50);
    }

    #[test]
    fn set_rejects_bad_values_and_keeps_the_old_one() {
        let mut p = VehicleParams::default();
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let err = p.set("seat.k", bad).unwrap_err();
            let msg = err.to_string();
            assert!(msg.contains("seat.k") && msg.contains("[1, 1e9]"), "{msg}");
        }
        assert_eq!(p.seat_k, 98935.0);
        assert!(p.set("seat.c", 0.0).is_ok());
        assert!(p
            .set("seat.c", -0.1)
            .unwrap_err()
            .to_string()
            .contains("[0, 1e7]"));
        assert!(p.set("seat.y", -0.52).is_ok());
        assert!(matches!(p.set("nope", 1.0), Err(ParamError::Unknown(_))));
        p.set("geometry.lf", 1.5).unwrap();
        assert_eq!(p.lf, 1.5);
    }

    #[test]
    fn table_names_are_unique() {
        for (i, a) in PARAMETERS.iter().enumerate() {
            assert!(
                PARAMETERS[i + 1..].iter().all(|b| b.name != a.name),
                "{}",
                a.name
            );
        }
    }
}
