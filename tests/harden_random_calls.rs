//! The CI slice of the random-call driver (tests/fmi_support/fuzz.rs) on every model: fixed
//! seeds, a few ten thousand calls each, zero crashes, zero hangs, every invariant holding. The
//! full run (>= 10^6 calls) is `cargo run --release --example fuzz_calls -- 1000000 1 extremes
//! MODEL`.

mod fmi_support;
use fmi_support::fuzz::Driver;
use std::time::Duration;

/// Seed 1 runs with extreme values (1e300, 1e-300, random bit patterns): before the parameters had
/// physical ranges, a random seat/suspension set made the lazily built model take 26 s there.
/// Calls per seed: enough to reach every function in every state many times (the stats printed
/// show it), small enough for a debug build.
const CALLS: u64 = if cfg!(debug_assertions) {
    2_000
} else {
    20_000
};

#[test]
fn random_call_sequences_never_crash_hang_or_break_an_invariant() {
    for seed in [1, 2, 3] {
        let mut d = Driver::new(seed, Duration::from_secs(60), seed == 1);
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

/// The same driver on the Seat and the Tire (and every further model of `cases::MODELS`), blobs
/// mutated bit by bit and field by field.
#[test]
fn random_calls_on_the_companions_never_crash_hang_or_break_an_invariant() {
    for info in &fmi_support::cases::MODELS[1..] {
        for seed in [2, 3] {
            let mut d = Driver::for_model(info, seed, Duration::from_secs(60), true);
            d.run(CALLS);
            let s = d.stats.clone();
            eprintln!(
                "{} seed {seed}: {s:?} in {:?}",
                info.model_name,
                d.elapsed()
            );
            assert!(
                s.instances > 10 && s.steps_ok > 100 && s.states > 10,
                "{s:?}"
            );
            assert!(s.status[0] > 0 && s.status[3] > 0, "{s:?}");
        }
    }
}
