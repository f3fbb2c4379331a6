//! Through the FMU's C API, run locally:
//! `cargo run --release --example long_run -- [HOURS] [RSS_STEPS]` (defaults 8 and 10^6).
//! 1. Resident memory over RSS_STEPS fmi2DoStep calls (with an FMU state saved, serialized and
//!    freed every 1000 steps): printed every tenth, with the spread over the second half.
//! 2. A HOURS-long drive on the built-in ISO 8608 class E road at 10 m/s, internal and
//!    communication step 1 ms: every output finite, the r.m.s. of seat.a, comfort.a_w, body.z and
//!    tire_fr.force per hour (first vs last within 5 %), and the live comfort outputs against an
//!    offline ISO 2631-1 evaluation (Wk filter + meter) of the recorded seat.a.
//!    Exits non-zero when a check fails.

#[path = "../tests/fmi_support/mod.rs"]
mod fmi_support;

use fmi_support::*;
use fullcar::comfort::{VibrationMeter, Weighting, WeightingFilter};

const H: f64 = 1e-3;

fn main() {
    let mut args = std::env::args().skip(1);
    let hours: f64 = args.next().map_or(8.0, |a| a.parse().expect("HOURS"));
    let rss_steps: u64 = args
        .next()
        .map_or(1_000_000, |a| a.parse().expect("RSS_STEPS"));
    let fmi = Fmi::load();
    let mut ok = true;

    // 1. RSS flatness.
    let i = fmi.instantiate("rss");
    i.init();
    let outs = outputs();
    let tenth = (rss_steps / 10).max(1);
    let mut samples = Vec::new();
    let t0 = std::time::Instant::now();
    for k in 0..rss_steps {
        assert_eq!(i.do_step(k as f64 * H, H), OK);
        let _ = i.get_real(&outs).unwrap();
        if k % 1000 == 0 {
            let s = i.get_state();
            let _ = i.serialize(s);
            i.free_state(s);
        }
        if (k + 1) % tenth == 0 {
            samples.push(fmi_support::rss_kib());
            println!(
                "RSS after {:>8} DoSteps: {:>7} KiB",
                k + 1,
                fmi_support::rss_kib()
            );
        }
    }
    let steady = &samples[samples.len() / 2..];
    let spread = steady.iter().max().unwrap() - steady.iter().min().unwrap();
    println!(
        "RSS over {rss_steps} DoSteps ({:.1} s): {} -> {} KiB, spread over the second half {spread} KiB",
        t0.elapsed().as_secs_f64(),
        samples[0],
        samples[samples.len() - 1]
    );
    ok &= spread <= 256;
    drop(i);

    // 2. The long drive.
    let n = (hours * 3600.0 / H).round() as usize;
    let per_hour = (3600.0 / H).round() as usize;
    let i = fmi.instantiate("drive");
    assert_eq!(i.set_integer(&[vr("road.class")], &[5]), OK);
    assert_eq!(i.set_real(&[vr("solver.step")], &[H]), OK);
    i.init();
    let watch: Vec<Vr> = ["seat.a", "comfort.a_w", "body.z", "tire_fr.force"]
        .iter()
        .map(|n| vr(n))
        .collect();
    let mut seat_a = Vec::with_capacity(n);
    let mut sums = vec![[0.0f64; 4]; n.div_ceil(per_hour)];
    let mut counts = vec![0usize; sums.len()];
    let mut finite = true;
    let t0 = std::time::Instant::now();
    let mut t = 0.0;
    for k in 0..n {
        // Communication points from the step counter (no accumulated t += h drift).
        let t_next = (k + 1) as f64 * H;
        assert_eq!(i.do_step(t, t_next - t), OK, "{:?}", i.messages());
        t = t_next;
        let y = i.get_real(&watch).unwrap();
        finite &= y.iter().all(|v| v.is_finite());
        seat_a.push(y[0]);
        counts[k / per_hour] += 1;
        for (s, v) in sums[k / per_hour].iter_mut().zip(&y) {
            *s += v * v;
        }
    }
    let all = i.get_real(&outputs()).unwrap();
    finite &= all.iter().all(|v| v.is_finite());
    println!(
        "{hours} h drive, class E, 10 m/s, {n} steps of 1 ms in {:.1} s wall: all outputs finite: {finite}",
        t0.elapsed().as_secs_f64()
    );
    ok &= finite;
    let names = ["seat.a", "comfort.a_w", "body.z", "tire_fr.force"];
    for (j, name) in names.iter().enumerate() {
        let rms: Vec<f64> = sums
            .iter()
            .zip(&counts)
            .map(|(s, &c)| (s[j] / c as f64).sqrt())
            .collect();
        let (first, last) = (rms[0], rms[rms.len() - 1]);
        let rel = (last - first) / first;
        println!(
            "r.m.s. of {name} per hour: {} ; last vs first {:+.2} %",
            rms.iter()
                .map(|r| format!("{r:.5e}"))
                .collect::<Vec<_>>()
                .join(" "),
            100.0 * rel
        );
        ok &= rel.abs() <= 0.05;
    }
    // Offline ISO 2631-1 evaluation of the recorded seat acceleration.
    let mut filter = WeightingFilter::new(Weighting::Wk, 1.0 / H).unwrap();
    let mut meter = VibrationMeter::new(H);
    for &a in &seat_a {
        meter.push(filter.process(a));
    }
    let live = i
        .get_real(&[
            vr("comfort.aw"),
            vr("comfort.vdv"),
            vr("comfort.mtvv"),
            vr("comfort.crest_factor"),
        ])
        .unwrap();
    let offline = [meter.aw(), meter.vdv(), meter.mtvv(), meter.crest_factor()];
    for (k, name) in ["aw", "vdv", "mtvv", "crest_factor"].iter().enumerate() {
        let same = live[k].to_bits() == offline[k].to_bits();
        println!(
            "comfort.{name}: live {:.9e}, offline {:.9e}, bit-identical: {same}",
            live[k], offline[k]
        );
        ok &= same;
    }
    if !ok {
        eprintln!("long_run: a check failed");
        std::process::exit(1);
    }
    println!("long_run: all checks passed");
}
