//! Nanoseconds per internal step of the whole simulation loop (built-in ISO 8608 road + solver +
//! Wk comfort filter and meter), per solver, on the full car (paper Table 1) at h = 1 ms, 10 m/s.
//!
//! Target: <= 100 ns per step for the whole loop. Each iteration advances one
//! grid step through the public `Simulator::advance`, exactly as the CLI and the FMU drive it;
//! road block synthesis is amortised in (one FFT per 724 m, i.e. every 72 400 steps). The
//! components alone are in benches/road.rs, benches/solver.rs and benches/comfort.rs.

use criterion::{criterion_group, criterion_main, Criterion};
use fullcar::sim::{SimConfig, Simulator};
use fullcar::solver::SolverKind;
use std::hint::black_box;

fn whole_loop(c: &mut Criterion) {
    let mut group = c.benchmark_group("sim_step");
    for kind in [
        SolverKind::newmark_default(),
        SolverKind::CentralDifference,
        SolverKind::StateSpace,
    ] {
        let cfg = SimConfig {
            solver: kind,
            ..SimConfig::default()
        };
        let mut sim = Simulator::new(cfg).unwrap();
        sim.set_speed(10.0).unwrap();
        let h = sim.config().step;
        let mut n = 0u64;
        group.bench_function(kind.name(), |b| {
            b.iter(|| {
                n += 1;
                sim.advance(black_box(n as f64 * h)).unwrap();
                black_box(sim.weighted_seat_acceleration())
            })
        });
    }
    group.finish();
}

criterion_group!(benches, whole_loop);
criterion_main!(benches);
