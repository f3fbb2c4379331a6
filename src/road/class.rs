//! ISO 8608 road classes A-H and their roughness coefficients Gd(n0).

/// Spatial reference frequency of ISO 8608, n0 = 0.1 cycles/m.
pub const N0: f64 = 0.1;

/// An ISO 8608 road class, from A (very good) to H (very poor).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RoadClass {
    /// Gd(n0) = 16e-6 m^3.
    A,
    /// Gd(n0) = 64e-6 m^3.
    B,
    /// Gd(n0) = 256e-6 m^3.
    C,
    /// Gd(n0) = 1024e-6 m^3.
    D,
    /// Gd(n0) = 4096e-6 m^3 (the paper's rural road).
    E,
    /// Gd(n0) = 16384e-6 m^3.
    F,
    /// Gd(n0) = 65536e-6 m^3.
    G,
    /// Gd(n0) = 262144e-6 m^3.
    H,
}

/// Which value of a class's Gd(n0) range to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Bound {
    /// Lower limit of the class (the upper limit of the class below). ISO 8608 gives none for A:
    /// here it is mean / 2, the same factor as for the other classes.
    Lower,
    /// Geometric mean of the limits: the class value of ISO 8608.
    Mean,
    /// Upper limit of the class. ISO 8608 gives none for H: here it is mean * 2.
    Upper,
}

const ALL: [RoadClass; 8] = [
    RoadClass::A,
    RoadClass::B,
    RoadClass::C,
    RoadClass::D,
    RoadClass::E,
    RoadClass::F,
    RoadClass::G,
    RoadClass::H,
];

impl RoadClass {
    /// All classes, A to H.
    pub const ALL: [RoadClass; 8] = ALL;

    /// The class with FMU index `i` (`road.class`): 1..=8 maps to A..=H.
    pub fn from_index(i: i64) -> Option<Self> {
        usize::try_from(i.checked_sub(1)?)
            .ok()
            .and_then(|k| ALL.get(k).copied())
    }

    /// FMU index of the class: A = 1 ... H = 8.
    pub fn index(self) -> i64 {
        self as i64 + 1
    }

    /// The class named by one letter, either case ("E" or "e").
    pub fn from_letter(s: &str) -> Option<Self> {
        let mut chars = s.trim().chars();
        let c = chars.next()?.to_ascii_uppercase();
        if chars.next().is_some() || !c.is_ascii_uppercase() {
            return None;
        }
        ALL.get((c as u8).wrapping_sub(b'A') as usize).copied()
    }

    /// Upper-case letter of the class.
    pub fn letter(self) -> char {
        (b'A' + self as u8) as char
    }

    /// Gd(n0) in m^3 at n0 = 0.1 cycles/m (ISO 8608, waviness 2). Class means grow by a factor
    /// 4 per class from A = 16e-6 m^3; each class spans a factor 2 either side of its mean.
    pub fn gd_n0(self, bound: Bound) -> f64 {
        let mean = 16e-6 * 4f64.powi(self as i32);
        match bound {
            Bound::Lower => mean / 2.0,
            Bound::Mean => mean,
            Bound::Upper => mean * 2.0,
        }
    }
}

impl std::fmt::Display for RoadClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.letter())
    }
}
