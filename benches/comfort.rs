//! Per-sample cost of the ISO 2631-1 seat comfort chain (Wk filter + online meter).

use criterion::{criterion_group, criterion_main, Criterion};
use fullcar::comfort::{AxisMeter, MeterAxis};
use std::hint::black_box;

fn seat_comfort(c: &mut Criterion) {
    let mut seat = AxisMeter::new(MeterAxis::SEAT_Z, 1000.0, 4.0 * 3600.0).unwrap();
    let mut x = 0.0f64;
    c.bench_function("AxisMeter::push (seat z, 1 kHz)", |b| {
        b.iter(|| {
            x += 0.001;
            black_box(seat.push(black_box(x.sin())))
        })
    });
}

criterion_group!(benches, seat_comfort);
criterion_main!(benches);
