//! Cost of one `Road::wheels` call in a 1 kHz co-simulation at 10 m/s (x advances 0.01 m per
//! call), block synthesis amortised in.

use criterion::{criterion_group, criterion_main, Criterion};
use fullcar::road::{Road, RoadClass, RoadSpec};
use std::hint::black_box;

fn wheels_10ms_1khz(c: &mut Criterion) {
    let mut road = Road::new(RoadSpec::iso8608(RoadClass::E, 1)).unwrap();
    let mut x = 0.0;
    c.bench_function("road_wheels_10m_s_1kHz", |b| {
        b.iter(|| {
            x += 0.01;
            black_box(road.wheels(black_box(x), 2.65, 10.0))
        })
    });
}

fn block_synthesis(c: &mut Criterion) {
    let mut road = Road::new(RoadSpec::iso8608(RoadClass::E, 1)).unwrap();
    let step = road.block_length();
    let mut x = 0.0;
    c.bench_function("road_new_block", |b| {
        b.iter(|| {
            x += step;
            black_box(road.sample_both(black_box(x)))
        })
    });
}

criterion_group!(benches, wheels_10ms_1khz, block_synthesis);
criterion_main!(benches);
