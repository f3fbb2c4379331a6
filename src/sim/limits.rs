//! Bounds on the work of one call, so that no accepted input can freeze a host.

/// Most internal steps one call may take: one fmi2DoStep of the FullCar (internal steps of
/// solver.step) or of the Seat (RK4 substeps of seat.step). About a second of work at the
/// measured cost per step (66-90 ns for the FullCar, far less for the Seat); at h = 1 ms it is
/// 10^4 s (2.8 h) of driving per call. A longer communication step is refused with this limit in
/// the message (the host splits it), instead of running for minutes with no way to stop it.
pub const MAX_STEPS_PER_CALL: f64 = 1e7;
