//! FullCar's Model Exchange event indicators: the switching functions of the nonlinear seat and
//! suspension elements (`sim::continuous::elements`), a fixed layout of
//! `model::elements::SWITCH_SLOTS` per element (seat, FR, FL, RR, RL) so the count the
//! modelDescription declares never changes; a slot the configuration does not use reads 1.

use super::schema::EventIndicator;
use crate::model::elements::SWITCH_SLOTS;
use crate::sim::continuous::elements::N_ELEMENT_INDICATORS;

/// Value reference of the first event indicator (FMI 3.0 variables; after the element rows).
pub const EVENT_FIRST: u32 = 1200;

/// One element's [`SWITCH_SLOTS`] indicators from value reference `$first`, in slot order: `$el`
/// names it in the variable names, `$site` is its parameters' prefix; each breakpoint slot `$i` is
/// the curve's point `$p` = `$i` + 1.
macro_rules! element_events {
    ($first:expr, $el:literal, $site:literal) => {
        element_events!($first, $el, $site; 1 2, 2 3, 3 4, 4 5, 5 6, 6 7, 7 8, 8 9)
    };
    ($first:expr, $el:literal, $site:literal; $($i:literal $p:literal),*) => {
        [
            EventIndicator { name: concat!("event.", $el, ".bump_stop"), vr: $first, unit: "m", description: concat!("Bump stop of the ", $el, " element: penetration -s - ", $site, ".bump_stop_gap less max(0, ", $site, ".bump_stop_c s' / ", $site, ".bump_stop_k), positive exactly while the stop pushes (1 with ", $site, ".bump_stop_k = 0)") },
            EventIndicator { name: concat!("event.", $el, ".rebound_stop"), vr: $first + 1, unit: "m", description: concat!("Rebound stop of the ", $el, " element: s - ", $site, ".rebound_stop_gap less max(0, -", $site, ".rebound_stop_c s' / ", $site, ".rebound_stop_k), positive exactly while the stop pulls the ends together (1 with ", $site, ".rebound_stop_k = 0)") },
            $(EventIndicator { name: concat!("event.", $el, ".damper[", $i, "]"), vr: $first + 1 + $i, unit: "m/s", description: concat!("Damper of the ", $el, " element: s' - ", $site, ".damper_v", $p, " (breakpoint ", $i, " of the tabulated curve); slot 1 of a damper without a curve is s' when ", $site, ".rebound_ratio != 1 (1 when unused)") },)*
            $(EventIndicator { name: concat!("event.", $el, ".spring[", $i, "]"), vr: $first + 9 + $i, unit: "m", description: concat!("Spring of the ", $el, " element: s - ", $site, ".spring_x", $p, " (breakpoint ", $i, " of the tabulated curve; 1 when unused)") },)*
        ]
    };
}

/// The five elements' indicators, seat, FR, FL, RR, RL, in the order of
/// `sim::continuous::elements::indicators`.
pub const FULLCAR_EVENT_INDICATORS: &[EventIndicator] = &{
    let each: [[EventIndicator; SWITCH_SLOTS]; 5] = [
        element_events!(EVENT_FIRST, "seat", "seat"),
        element_events!(EVENT_FIRST + SWITCH_SLOTS as u32, "suspension_fr", "front"),
        element_events!(EVENT_FIRST + 2 * SWITCH_SLOTS as u32, "suspension_fl", "front"),
        element_events!(EVENT_FIRST + 3 * SWITCH_SLOTS as u32, "suspension_rr", "rear"),
        element_events!(EVENT_FIRST + 4 * SWITCH_SLOTS as u32, "suspension_rl", "rear"),
    ];
    let mut out = [each[0][0]; N_ELEMENT_INDICATORS];
    let mut k = 0;
    while k < N_ELEMENT_INDICATORS {
        out[k] = each[k / SWITCH_SLOTS][k % SWITCH_SLOTS];
        k += 1;
    }
    out
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_indicators_follow_the_slots_with_consecutive_value_references() {
        for (i, e) in FULLCAR_EVENT_INDICATORS.iter().enumerate() {
            assert_eq!(e.vr, EVENT_FIRST + i as u32, "{}", e.name);
        }
        let names: Vec<_> = FULLCAR_EVENT_INDICATORS.iter().map(|e| e.name).collect();
        assert_eq!(names[0], "event.seat.bump_stop");
        assert_eq!(names[2], "event.seat.damper[1]");
        assert_eq!(names[SWITCH_SLOTS - 1], "event.seat.spring[8]");
        assert_eq!(names[SWITCH_SLOTS + 10], "event.suspension_fr.spring[1]");
        assert_eq!(names[4 * SWITCH_SLOTS + 1], "event.suspension_rl.rebound_stop");
    }
}
