//! Vehicle statics: the wheel loads that hold the car up in its static equilibrium. Eq. 6 measures
//! q from that equilibrium, so gravity appears only here, in the static tire forces that an
//! external (total-force) tire model must carry.

use super::matrices::corner_constants;
use super::{Dof, Matrices, Vec8, VehicleParams};

/// Standard gravity (m/s², ISO 80000-3), for the static wheel loads.
pub const GRAVITY: f64 = 9.80665;

/// Static tire loads (N, positive in compression) FR, FL, RR, RL: the tire forces that balance
/// gravity on the whole vehicle, K q_g = −g M u (u = 1 on the vertical DoFs, 0 on pitch and roll),
/// F = −kt q_g,wheel. They follow the weight distribution (lr / (lf + lr) of the sprung weight on
/// the front axle, the seat's weight at (ls, bs)) and sum to the total weight.
pub fn static_tire_loads(p: &VehicleParams) -> [f64; 4] {
    let mats = Matrices::assemble(p);
    let mut w = mats.mass_diagonal() * -GRAVITY;
    w[Dof::Pitch as usize] = 0.0;
    w[Dof::Roll as usize] = 0.0;
    let q = mats.k.lu().solve(&w).unwrap_or_else(Vec8::zeros);
    let (_, _, kt, _) = corner_constants(p);
    std::array::from_fn(|i| -kt[i] * q[Dof::WheelFr as usize + i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn static_loads_sum_to_the_weight_and_follow_the_axle_distribution() {
        let p = VehicleParams::default();
        let f = static_tire_loads(&p);
        let total = (p.seat_m + p.body_m + 4.0 * p.wheel_m) * GRAVITY;
        assert!((f.iter().sum::<f64>() - total).abs() < 1e-6 * total);
        // Moments about the CG: the front axle carries lr / (lf + lr) of the body weight.
        let front_body = f[0] + f[1] - 2.0 * p.wheel_m * GRAVITY;
        let rear_body = f[2] + f[3] - 2.0 * p.wheel_m * GRAVITY;
        let moment = front_body * p.lf - rear_body * p.lr - p.seat_m * GRAVITY * p.seat_x;
        assert!(moment.abs() < 1e-6 * total, "pitch moment {moment}");
        assert!(f.iter().all(|&x| x > 0.0));
    }
}
