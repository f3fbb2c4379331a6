//! Per-sample cost of the ISO 2631-1 seat comfort chain (Wk filter + online meter).

use criterion::{criterion_group, criterion_main, Criterion};
use fullcar::comfort::SeatComfort;
use std::hint::black_box;

fn seat_comfort(c: &mut Criterion) {
    let mut seat = SeatComfort::new(1000.0).unwrap();
    let mut x = 0.0f64;
    c.bench_function("SeatComfort::push (1 kHz)", |b| {
        b.iter(|| {
            x += 0.001;
            black_box(seat.push(black_box(x.sin())))
        })
    });
}

criterion_group!(benches, seat_comfort);
criterion_main!(benches);
