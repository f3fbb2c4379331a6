//! Issue 7 point 4: eight instances stepped concurrently on eight threads give, bit for bit, what
//! the same eight runs give one after another (no shared mutable state in the FMU).

mod fmi_support;
use fmi_support::*;

const H: f64 = 0.01;
const STEPS: usize = 200;

/// One run: instance `k` (its own road seed and seat mass), STEPS steps, every output each step.
fn run_one(fmi: &Fmi, k: i32) -> Vec<u64> {
    let i = fmi.instantiate(&format!("car{k}"));
    assert_eq!(i.set_integer(&[vr("road.seed")], &[k]), OK);
    assert_eq!(i.set_real(&[vr("seat.m")], &[80.0 + k as f64]), OK);
    i.init();
    run(&i, 0.0, H, STEPS)
        .into_iter()
        .flatten()
        .map(f64::to_bits)
        .collect()
}

#[test]
fn eight_threads_are_bit_identical_to_sequential_runs() {
    let fmi = Fmi::load();
    let sequential: Vec<Vec<u64>> = (0..8).map(|k| run_one(&fmi, k)).collect();
    // Distinct runs, so equality below is not trivially true.
    assert!(sequential.windows(2).all(|w| w[0] != w[1]));
    let concurrent: Vec<Vec<u64>> = std::thread::scope(|s| {
        let fmi = &fmi;
        let handles: Vec<_> = (0..8).map(|k| s.spawn(move || run_one(fmi, k))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for k in 0..8 {
        assert!(
            sequential[k] == concurrent[k],
            "instance {k} differs on its thread"
        );
    }
}
