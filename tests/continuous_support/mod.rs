//! The continuous-time model's Jacobian check, shared by the linear and the nonlinear car's tests.

use fullcar::model::matrices::Vec4;
use fullcar::sim::continuous::{ContinuousCar, N_STATES};

/// J v from [`ContinuousCar::directional`] at `x` equals central differences of the right-hand
/// side to 1e-6 relative, for every state direction, the speed (10 m/s) and the road inputs
/// (`road`, the heights the car was given), with a step scaled to the direction's nominal; `what`
/// names the case in a failure.
pub fn assert_directional_matches_differences(
    car: &mut ContinuousCar,
    x: &[f64; N_STATES],
    road: [f64; 4],
    what: &str,
) {
    let nominal = ContinuousCar::nominals();
    let mut dirs: Vec<([f64; N_STATES], f64, Vec4)> = (0..N_STATES)
        .map(|i| {
            let mut v = [0.0; N_STATES];
            v[i] = 1.0;
            (v, 0.0, Vec4::zeros())
        })
        .collect();
    dirs.push(([0.0; N_STATES], 1.0, Vec4::zeros()));
    for w in 0..4 {
        let mut r = Vec4::zeros();
        r[w] = 1.0;
        dirs.push(([0.0; N_STATES], 0.0, r));
    }
    for (v, dspeed, droad) in dirs {
        let mut jv = [0.0; N_STATES];
        car.directional(x, &v, dspeed, &droad, &mut jv);
        let i = v.iter().position(|&e| e != 0.0);
        let eps = i.map_or(1e-6, |i| 1e-6 * nominal[i]);
        let eval = |car: &mut ContinuousCar, s: f64| {
            let mut y = *x;
            for k in 0..N_STATES {
                y[k] += s * v[k];
            }
            car.set_speed(10.0 + s * dspeed).unwrap();
            let z = Vec4::from(road) + droad * s;
            car.set_road_inputs(z.into(), [0.0; 4]).unwrap();
            let mut d = [0.0; N_STATES];
            car.derivatives(&y, &mut d);
            d
        };
        let (p, m) = (eval(car, eps), eval(car, -eps));
        eval(car, 0.0);
        let scale = jv.iter().fold(0.0f64, |a, b| a.max(b.abs())).max(1e-300);
        for k in 0..N_STATES {
            let fd = (p[k] - m[k]) / (2.0 * eps);
            assert!(
                (fd - jv[k]).abs() <= 1e-6 * scale.max(fd.abs()),
                "{what}, direction {i:?} (speed {dspeed}, road {droad:?}), row {k}: J v = {} \
                 vs finite difference {fd}",
                jv[k]
            );
        }
    }
}
