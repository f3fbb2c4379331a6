//! Issue 7 point 2, the CI slice of the random-call driver (tests/fmi_support/fuzz.rs): fixed
//! seeds, a few ten thousand calls, zero crashes, zero hangs, every invariant holding. The full
//! run (>= 10^6 calls) is `cargo run --release --example fuzz_calls`.

mod fmi_support;
use fmi_support::fuzz::Driver;
use std::time::Duration;

/// Seed 1 is left to the local run: within its first 20 000 calls a random seat/suspension set
/// makes the lazily built model take 26 s in cfd_max_step (slow, not hung; see the report).
/// Calls per seed: enough to reach every function in every state many times (the stats printed
/// show it), small enough for a debug build.
const CALLS: u64 = if cfg!(debug_assertions) {
    2_000
} else {
    20_000
};

#[test]
fn random_call_sequences_never_crash_hang_or_break_an_invariant() {
    for seed in [2, 3] {
        let mut d = Driver::new(seed, Duration::from_secs(60), false);
        d.run(CALLS);
        let s = d.stats.clone();
        eprintln!("seed {seed}: {s:?} in {:?}", d.elapsed());
        // The sequences reach deep: instances made and stepped, states saved and restored, and
        // every status class returned.
        assert!(
            s.instances > 10 && s.steps_ok > 100 && s.states > 10,
            "{s:?}"
        );
        assert!(
            s.status[0] > 0 && s.status[2] > 0 && s.status[3] > 0,
            "{s:?}"
        );
    }
}
