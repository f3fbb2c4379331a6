//! Nonlinear suspension and seat elements: asymmetric and tabulated dampers, tabulated
//! (progressive) springs, bump and rebound stops (docs/domain.md section 6).
//!
//! An element sits where paper eq. 6 has a linear spring-damper: the seat (k1, c1) and each
//! axle's suspension (k2..k5, c2..c5; both corners of an axle alike, as Table 1 gives them). Its
//! elongation s = d·q is the one the matrices use (`Matrices::assemble`: extension positive,
//! measured from the static equilibrium), and its force F(s, s') is the tension it carries
//! (positive pulling its ends together), so it adds −d F to the generalised forces of eq. 6. The
//! linear element of the paper is F = k s + c s'. Here:
//!
//! * **damper**: c s' in bump (s' < 0) and r c s' in rebound (s' ≥ 0), r = `*.rebound_ratio`;
//!   or a tabulated curve F_d(s') through up to [`CURVE_POINTS`] points, piecewise linear and
//!   continued linearly past its ends with the end segments' slopes;
//! * **spring**: k s, or a tabulated curve F_s(s) (force over the static load against the
//!   elongation from the static equilibrium, so F_s(0) = 0), continued the same way;
//! * **stops**: beyond a gap g the bump stop (s < −g) adds −max(0, k_b p − c_b s') with
//!   penetration p = −s − g, the rebound stop (s > g) adds max(0, k_r p + c_r s') with p = s − g:
//!   a spring-damper contact that pushes and never pulls.
//!
//! The linear matrices of eq. 6 are assembled from the elements' linearisation about the static
//! equilibrium ([`ElementLaw::linear`]): the spring's slope at 0, the damper's mean of its bump
//! and rebound slopes at 0 (for a sine of any amplitude the describing function of c s' in bump
//! and r c s' in rebound, whose odd part is (1 + r) c / 2 s'), the stops not engaged (g > 0).
//! The solvers carry the remainder F − k_lin s − c_lin s' as a generalised force with its exact
//! derivatives ([`CarElements::remainder`]); with the paper's elements the remainder is zero and
//! no solver sees it ([`CarElements::is_linear`]).

use super::matrices::{body_point, wheel_positions, Dof, Mat8, Vec8, NWHEEL};
use super::params::{ParamInfo, Range, VehicleParams};
use crate::num::Num;

/// Points of a tabulated curve (the FMU's fixed number of table entries per curve).
pub const CURVE_POINTS: usize = 10;

/// Switching functions one element can have ([`ElementLaw::switch_slots`]): its two stops, then
/// the breakpoints inside a damper curve and a spring curve.
pub const SWITCH_SLOTS: usize = 2 + 2 * (CURVE_POINTS - 2);
/// The first damper slot and the first spring slot of [`ElementLaw::switch_slots`].
pub const DAMPER_SLOT: usize = 2;
/// See [`DAMPER_SLOT`].
pub const SPRING_SLOT: usize = DAMPER_SLOT + CURVE_POINTS - 2;
/// The value of a switching slot an element does not use: constant and nonzero, so it never
/// crosses (a host sees no event there).
pub const UNUSED_SWITCH: f64 = 1.0;

/// A piecewise-linear curve y(x) through its first `n` points (x strictly increasing),
/// continued linearly past both ends with the end segments' slopes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Curve {
    n: usize,
    x: [f64; CURVE_POINTS],
    y: [f64; CURVE_POINTS],
}

impl Curve {
    /// The value and the slope at `x` (at a breakpoint, the slope of the segment to its left).
    #[inline]
    pub fn eval(&self, x: f64) -> (f64, f64) {
        let mut i = 0;
        while i + 2 < self.n && x > self.x[i + 1] {
            i += 1;
        }
        let slope = (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i]);
        (self.y[i] + slope * (x - self.x[i]), slope)
    }

    /// The slope at 0: the mean of the slopes on either side when 0 is a breakpoint.
    pub fn slope_at_zero(&self) -> f64 {
        let left = self.eval(0.0).1;
        let right = self.eval(f64::EPSILON * self.span()).1;
        if left == right {
            left
        } else {
            0.5 * (left + right)
        }
    }

    /// The largest slope of any segment (the stiffest the element can get).
    pub fn max_slope(&self) -> f64 {
        (0..self.n - 1)
            .map(|i| (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i]))
            .fold(0.0, f64::max)
    }

    /// The breakpoints strictly inside the curve, where its slope changes (event indicators).
    pub fn breakpoints(&self) -> &[f64] {
        &self.x[1..self.n.max(2) - 1]
    }

    fn span(&self) -> f64 {
        self.x[self.n - 1] - self.x[0]
    }
}

/// A bump or rebound stop: gap, contact stiffness and damping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stop {
    /// Travel from the static equilibrium to contact (m).
    pub gap: f64,
    /// Contact stiffness (N/m); 0 = no stop.
    pub k: f64,
    /// Contact damping (N.s/m), acting only in contact.
    pub c: f64,
}

impl Stop {
    /// Whether there is a stop (k > 0).
    pub fn is_active(&self) -> bool {
        self.k > 0.0
    }
}

/// The nonlinear parameters of one element site (the seat, the front or the rear suspension),
/// as the parameter table holds them (whole numbers as f64, see [`PARAMETERS`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Site {
    /// Rebound over bump damping coefficient (1 = the paper's symmetric damper).
    pub rebound_ratio: f64,
    /// Points of the tabulated damper curve (0 = none, else 2..[`CURVE_POINTS`]).
    pub damper_points: f64,
    /// The damper curve's elongation rates s' (m/s, increasing).
    pub damper_v: [f64; CURVE_POINTS],
    /// The damper curve's forces (N, tension positive).
    pub damper_f: [f64; CURVE_POINTS],
    /// Points of the tabulated spring curve (0 = none).
    pub spring_points: f64,
    /// The spring curve's elongations from the static equilibrium (m, increasing).
    pub spring_x: [f64; CURVE_POINTS],
    /// The spring curve's forces over the static load (N).
    pub spring_f: [f64; CURVE_POINTS],
    /// The bump (compression) stop.
    pub bump_stop: Stop,
    /// The rebound (extension) stop.
    pub rebound_stop: Stop,
}

impl Default for Site {
    /// The paper's linear element.
    fn default() -> Self {
        Self {
            rebound_ratio: 1.0,
            damper_points: 0.0,
            damper_v: [0.0; CURVE_POINTS],
            damper_f: [0.0; CURVE_POINTS],
            spring_points: 0.0,
            spring_x: [0.0; CURVE_POINTS],
            spring_f: [0.0; CURVE_POINTS],
            bump_stop: Stop {
                gap: DEFAULT_GAP,
                k: 0.0,
                c: 0.0,
            },
            rebound_stop: Stop {
                gap: DEFAULT_GAP,
                k: 0.0,
                c: 0.0,
            },
        }
    }
}

/// The nonlinear parameters of the car's three element sites.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Elements {
    /// The seat (k1, c1).
    pub seat: Site,
    /// The front suspension (k2, k3, c2, c3), both corners.
    pub front: Site,
    /// The rear suspension (k4, k5, c4, c5), both corners.
    pub rear: Site,
}

/// A stop's default gap (m): a passenger car's or a tractor's typical 50-80 mm of bump travel
/// from the static position (Reimpell, The Automotive Chassis, 2001, 5.4); unused while k = 0.
pub const DEFAULT_GAP: f64 = 0.05;

/// Stop gaps (m).
pub const GAP: Range = Range {
    min: 1e-3,
    max: 1.0,
};
/// Rebound over bump damping ratios: from a damper softer in rebound to ten times stiffer (road
/// dampers are 1.5-4, Dixon, The Shock Absorber Handbook, 2007, 1.9).
pub const REBOUND_RATIO: Range = Range {
    min: 0.1,
    max: 10.0,
};
/// Stop contact stiffnesses (N/m); 0 = no stop.
pub const STOP_STIFFNESS: Range = Range { min: 0.0, max: 1e9 };
/// Table elongation rates (m/s) and elongations (m).
const TABLE_RATE: Range = Range {
    min: -10.0,
    max: 10.0,
};
const TABLE_TRAVEL: Range = Range {
    min: -1.0,
    max: 1.0,
};
/// Table forces (N).
const TABLE_FORCE: Range = Range {
    min: -1e7,
    max: 1e7,
};
const POINTS: Range = Range {
    min: 0.0,
    max: CURVE_POINTS as f64,
};

/// One row of the element parameter table: the vehicle row's description plus whether it is a
/// whole number (the point counts).
#[derive(Debug, Clone, Copy)]
pub struct ElementParam {
    /// Name, unit, default, range and slot, as the vehicle rows give them.
    pub info: ParamInfo,
    /// Whether the value is a whole number (the FMU's Integer).
    pub integer: bool,
}

macro_rules! row {
    ($site:ident, $name:expr, $unit:literal, $default:expr, $range:expr, $int:literal, $desc:expr, |$s:ident| $slot:expr) => {
        ElementParam {
            info: ParamInfo {
                name: $name,
                symbol: "",
                unit: $unit,
                description: $desc,
                default: $default,
                range: $range,
                slot: |p| {
                    let $s = &mut p.elements.$site;
                    $slot
                },
            },
            integer: $int,
        }
    };
}

macro_rules! table_rows {
    ($site:ident, $prefix:literal, $what:literal, $xfield:ident, $xname:literal, $xunit:literal, $xrange:expr, $xdesc:literal, $ffield:ident, $fname:literal, $fdesc:literal; $($i:literal),*) => {
        [$(
            row!($site, concat!($prefix, ".", $what, "_", $xname, $i), $xunit, 0.0, $xrange, false,
                 concat!($xdesc, " of point ", $i, " of the ", $prefix, " ", $what, " curve (used when ", $prefix, ".", $what, "_points >= ", $i, ")"),
                 |s| &mut s.$xfield[$i - 1]),
            row!($site, concat!($prefix, ".", $what, "_", $fname, $i), "N", 0.0, TABLE_FORCE, false,
                 concat!($fdesc, " at point ", $i, " of the ", $prefix, " ", $what, " curve"),
                 |s| &mut s.$ffield[$i - 1]),
        )*]
    };
}

macro_rules! site_rows {
    ($site:ident, $prefix:literal, $k:literal, $c:literal) => {{
        const SCALARS: [ElementParam; 9] = [
            row!($site, concat!($prefix, ".rebound_ratio"), "", 1.0, REBOUND_RATIO, false,
                 concat!("Rebound over bump damping of the ", $prefix, " damper: ", $c, " in bump (compression), this times ", $c, " in rebound (1 = the paper's symmetric damper)"),
                 |s| &mut s.rebound_ratio),
            row!($site, concat!($prefix, ".damper_points"), "", 0.0, POINTS, true,
                 concat!("Points of the tabulated ", $prefix, " damper curve (0 = none, the damper is ", $c, " with ", $prefix, ".rebound_ratio; 2..10 = the curve replaces both)"),
                 |s| &mut s.damper_points),
            row!($site, concat!($prefix, ".spring_points"), "", 0.0, POINTS, true,
                 concat!("Points of the tabulated ", $prefix, " spring curve (0 = none, the spring is ", $k, "; 2..10 = the curve replaces it)"),
                 |s| &mut s.spring_points),
            row!($site, concat!($prefix, ".bump_stop_gap"), "m", DEFAULT_GAP, GAP, false,
                 concat!("Compression travel of the ", $prefix, " element from the static equilibrium to its bump stop"),
                 |s| &mut s.bump_stop.gap),
            row!($site, concat!($prefix, ".bump_stop_k"), "N/m", 0.0, STOP_STIFFNESS, false,
                 concat!("Contact stiffness of the ", $prefix, " bump stop (0 = no stop)"),
                 |s| &mut s.bump_stop.k),
            row!($site, concat!($prefix, ".bump_stop_c"), "N.s/m", 0.0, super::params::DAMPING, false,
                 concat!("Contact damping of the ", $prefix, " bump stop (only in contact; the contact never pulls)"),
                 |s| &mut s.bump_stop.c),
            row!($site, concat!($prefix, ".rebound_stop_gap"), "m", DEFAULT_GAP, GAP, false,
                 concat!("Extension travel of the ", $prefix, " element from the static equilibrium to its rebound stop"),
                 |s| &mut s.rebound_stop.gap),
            row!($site, concat!($prefix, ".rebound_stop_k"), "N/m", 0.0, STOP_STIFFNESS, false,
                 concat!("Contact stiffness of the ", $prefix, " rebound stop (0 = no stop)"),
                 |s| &mut s.rebound_stop.k),
            row!($site, concat!($prefix, ".rebound_stop_c"), "N.s/m", 0.0, super::params::DAMPING, false,
                 concat!("Contact damping of the ", $prefix, " rebound stop (only in contact)"),
                 |s| &mut s.rebound_stop.c),
        ];
        const DAMPER: [ElementParam; 2 * CURVE_POINTS] = table_rows!($site, $prefix, "damper", damper_v, "v", "m/s", TABLE_RATE,
            "Elongation rate (extension positive)", damper_f, "f", "Damper force (tension positive)"; 1, 2, 3, 4, 5, 6, 7, 8, 9, 10);
        const SPRING: [ElementParam; 2 * CURVE_POINTS] = table_rows!($site, $prefix, "spring", spring_x, "x", "m", TABLE_TRAVEL,
            "Elongation from the static equilibrium (extension positive)", spring_f, "f", "Spring force over the static load (tension positive)"; 1, 2, 3, 4, 5, 6, 7, 8, 9, 10);
        concat_rows::<{ SITE_ROWS }>(&SCALARS, &DAMPER, &SPRING)
    }};
}

/// Rows per site: 9 scalars and two curves of [`CURVE_POINTS`] (x, f) pairs.
pub const SITE_ROWS: usize = 9 + 4 * CURVE_POINTS;

const fn concat_rows<const N: usize>(
    a: &[ElementParam],
    b: &[ElementParam],
    c: &[ElementParam],
) -> [ElementParam; N] {
    let mut out = [a[0]; N];
    let mut k = 0;
    let mut i = 0;
    while i < a.len() {
        out[k] = a[i];
        k += 1;
        i += 1;
    }
    i = 0;
    while i < b.len() {
        out[k] = b[i];
        k += 1;
        i += 1;
    }
    i = 0;
    while i < c.len() {
        out[k] = c[i];
        k += 1;
        i += 1;
    }
    out
}

const SEAT_ROWS: [ElementParam; SITE_ROWS] = site_rows!(seat, "seat", "seat.k", "seat.c");
const FRONT_ROWS: [ElementParam; SITE_ROWS] =
    site_rows!(front, "front", "front.k_susp", "front.c_susp");
const REAR_ROWS: [ElementParam; SITE_ROWS] = site_rows!(rear, "rear", "rear.k_susp", "rear.c_susp");

/// Every element parameter: the seat's, the front suspension's, the rear's (see [`Site`]).
pub const PARAMETERS: &[ElementParam] =
    &concat_rows::<{ 3 * SITE_ROWS }>(&SEAT_ROWS, &FRONT_ROWS, &REAR_ROWS);

/// A refused element: its parameter, value and why.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementError {
    /// The parameter at fault.
    pub name: String,
    /// Its value.
    pub value: f64,
    /// What is required, in words.
    pub why: String,
}

impl std::fmt::Display for ElementError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {} is invalid: {}",
            self.name,
            Num(self.value),
            self.why
        )
    }
}

impl std::error::Error for ElementError {}

/// Largest slope a damper curve may have (N.s/m), as the linear damping's range.
const MAX_DAMPER_SLOPE: f64 = super::params::DAMPING.max;
/// Largest slope a spring curve may have (N/m), as the linear stiffness's range.
const MAX_SPRING_SLOPE: f64 = super::params::STIFFNESS.max;

impl Site {
    /// Whether the site is the paper's linear element.
    pub fn is_linear(&self) -> bool {
        self.rebound_ratio == 1.0
            && self.damper_points == 0.0
            && self.spring_points == 0.0
            && !self.bump_stop.is_active()
            && !self.rebound_stop.is_active()
    }

    /// Checks the curves and the combinations a single row's range cannot: `prefix` names the
    /// site ("seat", "front", "rear").
    pub fn validate(&self, prefix: &str) -> Result<(), ElementError> {
        let bad = |what: &str, value: f64, why: String| ElementError {
            name: format!("{prefix}.{what}"),
            value,
            why,
        };
        let tables = [
            (
                "damper",
                self.damper_points,
                &self.damper_v,
                &self.damper_f,
                "v",
                MAX_DAMPER_SLOPE,
            ),
            (
                "spring",
                self.spring_points,
                &self.spring_x,
                &self.spring_f,
                "x",
                MAX_SPRING_SLOPE,
            ),
        ];
        for (what, points, x, y, xname, max_slope) in tables {
            let n = points as usize;
            if points == 0.0 {
                continue;
            }
            if points.fract() != 0.0 || !(2..=CURVE_POINTS).contains(&n) {
                return Err(bad(
                    &format!("{what}_points"),
                    points,
                    format!("must be 0 (no curve) or 2..{CURVE_POINTS}"),
                ));
            }
            for i in 1..n {
                if x[i] <= x[i - 1] {
                    return Err(bad(
                        &format!("{what}_{xname}{}", i + 1),
                        x[i],
                        format!(
                            "the curve's points must increase, and it is not above {prefix}.{what}_{xname}{i} = {}",
                            Num(x[i - 1])
                        ),
                    ));
                }
                let slope = (y[i] - y[i - 1]) / (x[i] - x[i - 1]);
                if !(0.0..=max_slope).contains(&slope) {
                    return Err(bad(
                        &format!("{what}_f{}", i + 1),
                        y[i],
                        format!(
                            "the {what} curve's slope between points {i} and {} is {} and must be in [0, {}] (a passive element: the force never falls as the {} grows)",
                            i + 1,
                            Num(slope),
                            Num(max_slope),
                            if what == "damper" { "rate" } else { "elongation" }
                        ),
                    ));
                }
            }
            let curve = Curve { n, x: *x, y: *y };
            let f0 = curve.eval(0.0).0;
            let scale = y[..n].iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if f0.abs() > 1e-9 * scale {
                return Err(bad(
                    &format!("{what}_f1"),
                    y[0],
                    format!(
                        "the {what} curve gives {} N at 0 and must give 0 there (its force is counted from the static equilibrium)",
                        Num(f0)
                    ),
                ));
            }
        }
        if self.damper_points != 0.0 && self.rebound_ratio != 1.0 {
            return Err(bad(
                "rebound_ratio",
                self.rebound_ratio,
                format!(
                    "must be 1 with a tabulated damper ({prefix}.damper_points = {}): the curve gives bump and rebound",
                    Num(self.damper_points)
                ),
            ));
        }
        Ok(())
    }
}

/// The force law of one element: its parameters with the linear k, c of Table 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementLaw {
    k: f64,
    c_bump: f64,
    c_rebound: f64,
    damper: Option<Curve>,
    spring: Option<Curve>,
    bump: Stop,
    rebound: Stop,
}

/// An element's tension and its derivatives.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Tension {
    /// F (N).
    pub f: f64,
    /// ∂F/∂s (N/m).
    pub ds: f64,
    /// ∂F/∂s' (N.s/m).
    pub dv: f64,
}

impl ElementLaw {
    /// The law of a site with linear stiffness `k` and (bump) damping `c`; `site` validated.
    pub fn new(site: &Site, k: f64, c: f64) -> Self {
        let curve = |n: f64, x: &[f64; CURVE_POINTS], y: &[f64; CURVE_POINTS]| {
            (n >= 2.0).then_some(Curve {
                n: n as usize,
                x: *x,
                y: *y,
            })
        };
        Self {
            k,
            c_bump: c,
            c_rebound: c * site.rebound_ratio,
            damper: curve(site.damper_points, &site.damper_v, &site.damper_f),
            spring: curve(site.spring_points, &site.spring_x, &site.spring_f),
            bump: site.bump_stop,
            rebound: site.rebound_stop,
        }
    }

    /// The tension at elongation `s` (m) and rate `v` (m/s), with its derivatives.
    #[inline]
    pub fn tension(&self, s: f64, v: f64) -> Tension {
        let (fs, ks) = match &self.spring {
            Some(c) => c.eval(s),
            None => (self.k * s, self.k),
        };
        let (fd, cd) = match &self.damper {
            Some(c) => c.eval(v),
            None if v >= 0.0 => (self.c_rebound * v, self.c_rebound),
            None => (self.c_bump * v, self.c_bump),
        };
        let mut t = Tension {
            f: fs + fd,
            ds: ks,
            dv: cd,
        };
        if self.bump.is_active() {
            let push = self.bump.k * (-s - self.bump.gap) - self.bump.c * v;
            if -s > self.bump.gap && push > 0.0 {
                t.f -= push;
                t.ds += self.bump.k;
                t.dv += self.bump.c;
            }
        }
        if self.rebound.is_active() {
            let pull = self.rebound.k * (s - self.rebound.gap) + self.rebound.c * v;
            if s > self.rebound.gap && pull > 0.0 {
                t.f += pull;
                t.ds += self.rebound.k;
                t.dv += self.rebound.c;
            }
        }
        t
    }

    /// The linearisation about the static equilibrium (k_lin, c_lin): see the module docs.
    pub fn linear(&self) -> (f64, f64) {
        let k = self.spring.map_or(self.k, |c| c.slope_at_zero());
        let c = match self.damper {
            Some(d) => d.slope_at_zero(),
            None if self.c_rebound == self.c_bump => self.c_bump,
            None => 0.5 * (self.c_bump + self.c_rebound),
        };
        (k, c)
    }

    /// The bump and the rebound stop (k = 0: none).
    pub fn stops(&self) -> [Stop; 2] {
        [self.bump, self.rebound]
    }

    /// The stiffest tangent the element can reach (N/m, N.s/m): the steepest spring segment
    /// with the stiffer stop engaged, and the steepest damper slope with that stop's damping.
    pub fn stiffest(&self) -> (f64, f64) {
        let k = self
            .spring
            .map_or(self.k, |c| c.max_slope().max(c.slope_at_zero()));
        let c = match self.damper {
            Some(d) => d.max_slope(),
            None => self.c_bump.max(self.c_rebound),
        };
        let stop = |s: &Stop| {
            if s.is_active() {
                (s.k, s.c)
            } else {
                (0.0, 0.0)
            }
        };
        let (kb, cb) = stop(&self.bump);
        let (kr, cr) = stop(&self.rebound);
        (k + kb.max(kr), c + cb.max(cr))
    }

    /// Where the force law switches, as functions of (s, s') that change sign there: each
    /// stop's contact set (bump: p − max(0, c_b s' / k_b) with p = −s − g_b, positive exactly
    /// where the stop pushes, so it crosses at contact and where the damping would start to
    /// pull; rebound alike with p = s − g_r and −s'), the damper's bump/rebound change (s') when
    /// its two slopes differ, and the tabulated curves' breakpoints (s' − v_i, s − x_i). `out`
    /// receives them.
    pub fn switches(&self, s: f64, v: f64, out: &mut Vec<f64>) {
        self.each_switch(s, v, |_, z| out.push(z));
    }

    /// [`ElementLaw::switches`] in a fixed layout of [`SWITCH_SLOTS`] (bump stop, rebound stop,
    /// [`CURVE_POINTS`] − 2 damper slots, as many spring slots), the same for every
    /// configuration; a slot this law does not use holds [`UNUSED_SWITCH`].
    pub fn switch_slots(&self, s: f64, v: f64, out: &mut [f64; SWITCH_SLOTS]) {
        out.fill(UNUSED_SWITCH);
        self.each_switch(s, v, |slot, z| out[slot] = z);
    }

    /// Calls `f(slot, value)` for each switching function (slots as [`Self::switch_slots`]).
    #[inline]
    fn each_switch(&self, s: f64, v: f64, mut f: impl FnMut(usize, f64)) {
        if self.bump.is_active() {
            f(
                0,
                -s - self.bump.gap - (self.bump.c * v / self.bump.k).max(0.0),
            );
        }
        if self.rebound.is_active() {
            f(
                1,
                s - self.rebound.gap - (-self.rebound.c * v / self.rebound.k).max(0.0),
            );
        }
        match &self.damper {
            Some(d) => {
                for (i, b) in d.breakpoints().iter().enumerate() {
                    f(DAMPER_SLOT + i, v - b);
                }
            }
            None if self.c_rebound != self.c_bump => f(DAMPER_SLOT, v),
            None => {}
        }
        if let Some(c) = &self.spring {
            for (i, b) in c.breakpoints().iter().enumerate() {
                f(SPRING_SLOT + i, s - b);
            }
        }
    }

    /// How many [`ElementLaw::switches`] the law has (fixed for a configuration).
    pub fn switch_count(&self) -> usize {
        let mut v = Vec::new();
        self.switches(0.0, 0.0, &mut v);
        v.len()
    }
}

/// The car's elements: the seat and the four corners, each with its elongation row d.
#[derive(Clone, Debug, PartialEq)]
pub struct CarElements {
    /// Seat, FR, FL, RR, RL.
    pub laws: [ElementLaw; 1 + NWHEEL],
    /// Elongation rows d (s = d·q), in the same order.
    pub rows: [Vec8; 1 + NWHEEL],
    /// Whether every element is the paper's linear one.
    linear: bool,
}

/// The generalised force of the elements' remainder over the linear matrices and its tangents.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Remainder {
    /// Generalised force −Σ d (F − k_lin s − c_lin s') (N, N m).
    pub force: Vec8,
    /// Its negative derivative with respect to q: Σ d dᵀ (∂F/∂s − k_lin).
    pub stiffness: Mat8,
    /// Its negative derivative with respect to q': Σ d dᵀ (∂F/∂s' − c_lin).
    pub damping: Mat8,
}

impl CarElements {
    /// The elements of vehicle `p` (its `elements` validated by [`VehicleParams::validate`]).
    pub fn new(p: &VehicleParams) -> Self {
        let e = &p.elements;
        let front = ElementLaw::new(&e.front, p.front_k_susp, p.front_c_susp);
        let rear = ElementLaw::new(&e.rear, p.rear_k_susp, p.rear_c_susp);
        let mut rows = [Vec8::zeros(); 1 + NWHEEL];
        rows[0] = -body_point(p.seat_x, p.seat_y);
        rows[0][Dof::Seat as usize] += 1.0;
        for (w, &(x, y)) in wheel_positions(p).iter().enumerate() {
            rows[1 + w] = body_point(x, y);
            rows[1 + w][Dof::WheelFr as usize + w] -= 1.0;
        }
        Self {
            laws: [
                ElementLaw::new(&e.seat, p.seat_k, p.seat_c),
                front,
                front,
                rear,
                rear,
            ],
            rows,
            linear: e.seat.is_linear() && e.front.is_linear() && e.rear.is_linear(),
        }
    }

    /// Whether every element is linear (then the matrices are the whole model).
    pub fn is_linear(&self) -> bool {
        self.linear
    }

    /// The elongations and rates of the elements at (q, q').
    #[inline]
    pub fn elongations(&self, q: &Vec8, qd: &Vec8) -> [(f64, f64); 1 + NWHEEL] {
        std::array::from_fn(|e| (self.rows[e].dot(q), self.rows[e].dot(qd)))
    }

    /// The remainder of the elements' forces over the linear matrices at (q, q'): what the
    /// solvers add to eq. 6's right-hand side, with its exact tangents (module docs).
    pub fn remainder(&self, q: &Vec8, qd: &Vec8) -> Remainder {
        let mut r = Remainder {
            force: Vec8::zeros(),
            stiffness: Mat8::zeros(),
            damping: Mat8::zeros(),
        };
        for (e, (s, v)) in self.elongations(q, qd).into_iter().enumerate() {
            let law = &self.laws[e];
            let (k, c) = law.linear();
            let t = law.tension(s, v);
            let d = &self.rows[e];
            r.force -= d * (t.f - k * s - c * v);
            let dd = d * d.transpose();
            r.stiffness += dd * (t.ds - k);
            r.damping += dd * (t.dv - c);
        }
        r
    }

    /// Each element's tension at (q, q') (N; seat, FR, FL, RR, RL).
    pub fn tensions(&self, q: &Vec8, qd: &Vec8) -> [f64; 1 + NWHEEL] {
        let s = self.elongations(q, qd);
        std::array::from_fn(|e| self.laws[e].tension(s[e].0, s[e].1).f)
    }
}

/// Sets the element parameter `name` of `p` after checking its row's range; `None` if no
/// element parameter has that name.
pub fn row(name: &str) -> Option<&'static ElementParam> {
    PARAMETERS.iter().find(|r| r.info.name == name)
}

impl Elements {
    /// Checks the three sites ([`Site::validate`]).
    pub fn validate(&self) -> Result<(), ElementError> {
        self.seat.validate("seat")?;
        self.front.validate("front")?;
        self.rear.validate("rear")
    }

    /// Whether all three sites are the paper's linear elements.
    pub fn is_linear(&self) -> bool {
        self.seat.is_linear() && self.front.is_linear() && self.rear.is_linear()
    }

    /// The sites that are not linear, for messages ("seat, front suspension").
    pub fn nonlinear_sites(&self) -> String {
        let mut v = Vec::new();
        for (name, s) in [
            ("seat", &self.seat),
            ("front suspension", &self.front),
            ("rear suspension", &self.rear),
        ] {
            if !s.is_linear() {
                v.push(name);
            }
        }
        v.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn site_with(f: impl FnOnce(&mut Site)) -> Site {
        let mut s = Site::default();
        f(&mut s);
        s
    }

    #[test]
    fn the_default_is_the_linear_element() {
        let law = ElementLaw::new(&Site::default(), 1000.0, 50.0);
        for (s, v) in [(0.01, 0.2), (-0.3, -1.0), (0.0, 0.0)] {
            let t = law.tension(s, v);
            assert_eq!(t.f, 1000.0 * s + 50.0 * v);
            assert_eq!((t.ds, t.dv), (1000.0, 50.0));
        }
        assert_eq!(law.linear(), (1000.0, 50.0));
        let p = VehicleParams::default();
        let e = CarElements::new(&p);
        assert!(e.is_linear());
        let r = e.remainder(&Vec8::repeat(0.01), &Vec8::repeat(-0.1));
        assert!(r.force.norm() < 1e-12, "{}", r.force);
        assert_eq!(r.stiffness, Mat8::zeros());
    }

    #[test]
    fn asymmetric_damper_follows_its_definition() {
        let law = ElementLaw::new(&site_with(|s| s.rebound_ratio = 3.0), 0.0, 100.0);
        assert_eq!(law.tension(0.0, -0.5).f, -50.0);
        assert_eq!(law.tension(0.0, 0.5).f, 150.0);
        assert_eq!(law.tension(0.0, 0.5).dv, 300.0);
        assert_eq!(law.linear().1, 200.0);
    }

    #[test]
    fn tabulated_curves_interpolate_and_extrapolate_linearly() {
        let site = site_with(|s| {
            s.damper_points = 3.0;
            s.damper_v[..3].copy_from_slice(&[-1.0, 0.0, 1.0]);
            s.damper_f[..3].copy_from_slice(&[-500.0, 0.0, 1500.0]);
            s.spring_points = 3.0;
            s.spring_x[..3].copy_from_slice(&[-0.1, 0.0, 0.05]);
            s.spring_f[..3].copy_from_slice(&[-1000.0, 0.0, 1000.0]);
        });
        site.validate("front").unwrap();
        let law = ElementLaw::new(&site, 7.0, 7.0);
        // Damper: 500 N.s/m in bump, 1500 in rebound, continued past ±1 m/s.
        assert_eq!(law.tension(0.0, -0.5).f, -250.0);
        assert_eq!(law.tension(0.0, 2.0).f, 3000.0);
        assert_eq!(law.tension(0.0, -2.0).f, -1000.0);
        // Spring: 10 kN/m in compression, 20 kN/m in extension, continued past its ends.
        assert_eq!(law.tension(-0.05, 0.0).f, -500.0);
        assert_eq!(law.tension(0.1, 0.0).f, 2000.0);
        assert_eq!(law.tension(0.1, 0.0).ds, 20000.0);
        assert_eq!(law.linear(), (15000.0, 1000.0));
        assert_eq!(law.stiffest(), (20000.0, 1500.0));
    }

    #[test]
    fn stops_push_beyond_their_gap_and_never_pull() {
        let site = site_with(|s| {
            s.bump_stop = Stop {
                gap: 0.02,
                k: 1e5,
                c: 1000.0,
            };
            s.rebound_stop = Stop {
                gap: 0.03,
                k: 2e5,
                c: 0.0,
            };
        });
        let law = ElementLaw::new(&site, 0.0, 0.0);
        assert_eq!(law.tension(-0.019, -1.0).f, 0.0);
        // 1 cm into the bump stop, closing at 0.1 m/s: 1000 N + 100 N of push.
        let t = law.tension(-0.03, -0.1);
        assert!((t.f + 1100.0).abs() < 1e-9, "{t:?}");
        assert_eq!((t.ds, t.dv), (1e5, 1000.0));
        // Leaving fast: the damping would pull, so the contact force is zero.
        assert_eq!(law.tension(-0.021, 1.0).f, 0.0);
        assert!((law.tension(0.035, 0.0).f - 1000.0).abs() < 1e-9);
        assert_eq!(law.linear(), (0.0, 0.0));
        assert_eq!(law.stiffest(), (2e5, 1000.0));
        assert_eq!(law.switch_count(), 2);
    }

    #[test]
    fn remainder_tangents_are_the_derivatives_of_its_force() {
        let mut p = VehicleParams::default();
        p.elements.front.rebound_ratio = 2.5;
        p.elements.rear.bump_stop = Stop {
            gap: 0.001,
            k: 3e5,
            c: 2000.0,
        };
        p.elements.seat.spring_points = 3.0;
        p.elements.seat.spring_x[..3].copy_from_slice(&[-0.1, 0.0, 0.1]);
        p.elements.seat.spring_f[..3].copy_from_slice(&[-5000.0, 0.0, 20000.0]);
        let e = CarElements::new(&p);
        assert!(!e.is_linear());
        let q = Vec8::from_fn(|i, _| 0.004 * (i as f64 - 3.3));
        let qd = Vec8::from_fn(|i, _| 0.03 * (2.1 - i as f64));
        let r = e.remainder(&q, &qd);
        let h = 1e-7;
        for j in 0..8 {
            let mut dq = q;
            dq[j] += h;
            let fd = (e.remainder(&dq, &qd).force - r.force) / h;
            let mut dv = qd;
            dv[j] += h;
            let fv = (e.remainder(&q, &dv).force - r.force) / h;
            for i in 0..8 {
                assert!(
                    (fd[i] + r.stiffness[(i, j)]).abs() < 1e-3 * (1.0 + r.stiffness[(i, j)].abs())
                );
                assert!((fv[i] + r.damping[(i, j)]).abs() < 1e-3 * (1.0 + r.damping[(i, j)].abs()));
            }
        }
    }

    #[test]
    fn curves_are_checked() {
        let bad = site_with(|s| {
            s.spring_points = 2.0;
            s.spring_x[..2].copy_from_slice(&[0.1, -0.1]);
        });
        let e = bad.validate("rear").unwrap_err();
        assert_eq!(e.name, "rear.spring_x2");
        assert!(e.to_string().contains("must increase"), "{e}");
        let off = site_with(|s| {
            s.damper_points = 2.0;
            s.damper_v[..2].copy_from_slice(&[-1.0, 1.0]);
            s.damper_f[..2].copy_from_slice(&[-100.0, 300.0]);
        });
        assert!(off
            .validate("seat")
            .unwrap_err()
            .to_string()
            .contains("must give 0 there"));
        let active = site_with(|s| {
            s.damper_points = 2.0;
            s.damper_v[..2].copy_from_slice(&[-1.0, 1.0]);
            s.damper_f[..2].copy_from_slice(&[300.0, -300.0]);
        });
        assert!(active
            .validate("seat")
            .unwrap_err()
            .to_string()
            .contains("passive"));
        let both = site_with(|s| {
            s.damper_points = 2.0;
            s.damper_v[..2].copy_from_slice(&[-1.0, 1.0]);
            s.damper_f[..2].copy_from_slice(&[-300.0, 300.0]);
            s.rebound_ratio = 2.0;
        });
        assert_eq!(
            both.validate("front").unwrap_err().name,
            "front.rebound_ratio"
        );
        let one = site_with(|s| s.damper_points = 1.0);
        assert_eq!(
            one.validate("front").unwrap_err().name,
            "front.damper_points"
        );
    }

    #[test]
    fn the_table_names_every_field_once() {
        let mut p = VehicleParams::default();
        for (i, r) in PARAMETERS.iter().enumerate() {
            assert!(
                PARAMETERS[i + 1..]
                    .iter()
                    .all(|b| b.info.name != r.info.name),
                "{}",
                r.info.name
            );
            assert!(r.info.range.contains(r.info.default), "{}", r.info.name);
            *(r.info.slot)(&mut p) = i as f64 + 0.5;
        }
        // Every slot is a distinct field: each still holds the value its own row wrote.
        for (i, r) in PARAMETERS.iter().enumerate() {
            assert_eq!(*(r.info.slot)(&mut p), i as f64 + 0.5, "{}", r.info.name);
        }
        assert_eq!(row("front.damper_v10").map(|r| r.integer), Some(false));
        assert_eq!(row("rear.spring_points").map(|r| r.integer), Some(true));
    }
}
