//! The FullCar model behind the FMU: maps the variable table onto [`Simulator`]. No physics here.

use super::fullcar_expected::Expected;
use super::fullcar_table::{fullcar_output, Signal, FULLCAR_OUTPUTS};
use super::model::{FmuModel, Value, Values, Warnings};
use super::schema::{ModelInfo, VarType, Variable};
use super::vr;
use super::FULLCAR_INFO;
use crate::model::{static_tire_loads, Matrices, Modes};
use crate::num::Num;
use crate::sim::continuous::N_STATES;
use crate::sim::{Coupling, Outputs, Port, RoadSource, SimConfig, Simulator, MAX_STEPS_PER_CALL};
use crate::snapshot::{Snapshot, SnapshotError};
use crate::solver::cfd_max_step;
use crate::study::{Kind, ParameterSet};
use std::cell::OnceCell;

/// The simulator with its outputs computed at the first read after a change and kept until the
/// next (hosts read many outputs per step, or none: a step costs nothing for outputs not read).
#[derive(Clone)]
pub struct FullCar {
    sim: Simulator,
    out: OnceCell<Outputs>,
    calculated: Calculated,
    /// The Model Exchange states and derivatives of the current state, computed at the first
    /// read after a change ([`Simulator::continuous_state`]).
    me_state: Option<Box<MeState>>,
    /// Whether the initialization warnings and the first lift-off have been reported.
    warned_init: bool,
    warned_lift_off: bool,
    warned_expected: bool,
}

/// Why FullCar's comfort outputs stay 0 with an external seat (a note at initialization: the
/// configuration is lawful and the outputs are documented).
const EXTERNAL_SEAT_COMFORT: &str = "seat.coupling = 1: the seat is external, so FullCar has no seat acceleration and its seat.z/v/a and comfort.* outputs (aw, MTVV, VDV, A8, aren, VDVR) are 0, not a verdict; the ISO 2631-1 metrics are computed by the external seat (Seat.fmu's comfort.* outputs) or by Comfort.fmu fed with your seat's acceleration";

/// What FullCar expects from external tires (a note at initialization).
const EXTERNAL_TIRES: &str = "tire.coupling = 1: the tires are external, so the wheels carry the total forces wheel_*.f_z set by the host (e.g. Tire.fmu's hub.f_z); tire_*.force is that force minus the static load tire_*.f_static, and tire.lift_off_* and tire.min_force describe the forces applied; the external tire reports its own contact (the built-in tire's lift-off warning is off)";

/// The library's parameter set ([`ParameterSet`]) the FMU's parameter values hold. Each value was
/// checked against its row when it was set, and the rows are made from the library's list, so the
/// values go straight in.
pub fn parameters(values: &Values) -> ParameterSet {
    ParameterSet::from_checked(|p| {
        let v = FULLCAR_INFO
            .variable(p.name)
            .expect("every library parameter has its FMU row");
        match p.kind {
            Kind::Real => values.real(v.vr),
            Kind::Integer => f64::from(values.integer(v.vr)),
        }
    })
}

/// The coupling the FMU variables seat.coupling and tire.coupling describe.
pub fn coupling(values: &Values) -> Result<Coupling, String> {
    parameters(values).coupling().map_err(|e| e.to_string())
}

/// The simulator configuration the FMU variables describe ([`ParameterSet::config`]).
pub fn config(values: &Values) -> Result<SimConfig, String> {
    parameters(values).config().map_err(|e| e.to_string())
}

/// The calculated parameters: functions of the parameters alone, the same under Co-Simulation
/// (from the simulator built) and Model Exchange ([`Calculated::of_parameters`], no simulator).
#[derive(Clone, Debug)]
pub struct Calculated {
    /// modal.f1 .. modal.f8 (Hz): the undamped natural frequencies of K and M (paper eq. 3).
    modal: [f64; 8],
    /// solver.cfd_max_step (s): central differences' stability limit (paper eq. 8).
    cfd_max_step: f64,
    /// tire_*.f_static (N): the static tire loads of the weight distribution.
    f_static: [f64; 4],
    /// expected.* : the stationary method's seat values, evaluated at the first read.
    expected: Expected,
}

impl Calculated {
    /// From the parameter values with the built-in seat and tires (the equations Model Exchange
    /// integrates): the vehicle's matrices, its modes and its static loads, computed as the
    /// simulator computes them, without building one. `Err` names an invalid value, or the
    /// coupling that Model Exchange does not provide.
    pub fn of_parameters(values: &Values) -> Result<Self, String> {
        let cfg = config(values)?;
        if !coupling(values)?.is_builtin() {
            return Err(ME_COUPLING.into());
        }
        if values.integer(vr::TRADE_OFFS) == 1 {
            return Err(ME_TRADE_OFFS.into());
        }
        cfg.vehicle.validate().map_err(|e| e.to_string())?;
        let mats = Matrices::assemble(&cfg.vehicle);
        Ok(Self {
            modal: Modes::compute(&mats).natural_frequencies_hz,
            // With nonlinear elements, the limit of their stiffest configuration (as the
            // simulator reports it).
            cfd_max_step: match cfg.vehicle.elements.is_linear() {
                true => cfd_max_step(&mats),
                false => cfd_max_step(&Matrices::assemble(&crate::sim::stiffest_car(&cfg.vehicle))),
            },
            f_static: static_tire_loads(&cfg.vehicle),
            expected: Expected::of(values),
        })
    }

    /// The calculated parameter with value reference `r`.
    pub fn real(&self, r: u32) -> Option<f64> {
        match r {
            vr::MODAL_FIRST..=vr::MODAL_LAST => Some(self.modal[(r - vr::MODAL_FIRST) as usize]),
            vr::CFD_MAX_STEP => Some(self.cfd_max_step),
            vr::F_STATIC_FIRST..=vr::F_STATIC_LAST => {
                Some(self.f_static[(r - vr::F_STATIC_FIRST) as usize])
            }
            _ => self.expected.real(r),
        }
    }
}

/// Why the trade-offs have no Model Exchange form: their peaks and end-stop share are taken at
/// the internal grid points, which the host's integrator does not have.
pub(crate) const ME_TRADE_OFFS: &str = "seat.trade_offs = 1 is Co-Simulation only: Model \
     Exchange has no per-step meters for the seat's travel peaks and end-stop share or the floor's \
     Wk filter; set seat.trade_offs = 0 or use Co-Simulation";

/// Why a coupled configuration has no Model Exchange form.
pub(crate) const ME_COUPLING: &str = "seat.coupling and tire.coupling must be 0 under Model \
     Exchange (the built-in seat and tires); couple an external seat or tires through \
     Co-Simulation";

/// Model Exchange's states x and ẋ.
type MeState = ([f64; N_STATES], [f64; N_STATES]);

impl FullCar {
    /// The wrapped simulator.
    pub fn simulator(&self) -> &Simulator {
        &self.sim
    }

    /// Forgets what was computed from the previous state.
    fn refresh(&mut self) {
        self.out = OnceCell::new();
        self.me_state = None;
    }

    /// The outputs at the current communication point.
    fn outputs(&self) -> &Outputs {
        self.out.get_or_init(|| self.sim.outputs())
    }
}

/// The value `signal` gives for the simulator `sim` with outputs `o` (also the CLI's CSV columns,
/// so both name the same signals); Integer outputs as f64.
pub(crate) fn output_value(signal: Signal, o: &Outputs, sim: &Simulator) -> f64 {
    signal.value(o, sim.lift_off(), sim.trade_offs().as_ref())
}

/// 2^53: the largest grid step count for which t0 + n h is exact.
const MAX_GRID_STEPS: f64 = 9_007_199_254_740_992.0;

/// The first output of [`Outputs`] that is not finite, with its value (motion, forces and every
/// comfort metric, the cumulative ones included): after a step it means the motion or an
/// accumulator diverged.
fn first_non_finite(o: &Outputs) -> Option<(&'static str, f64)> {
    FULLCAR_OUTPUTS
        .iter()
        .filter_map(|row| match row.read {
            Signal::Field(f) => Some((row.var.name, f(o))),
            _ => None,
        })
        .find(|(_, x)| !x.is_finite())
}

/// The output of the largest magnitude, with its value (what a divergence reports when every
/// output is still finite).
fn largest_output(o: &Outputs) -> (&'static str, f64) {
    FULLCAR_OUTPUTS
        .iter()
        .filter_map(|row| match row.read {
            Signal::Field(f) => Some((row.var.name, f(o))),
            _ => None,
        })
        .fold(("?", 0.0), |a, b| if b.1.abs() > a.1.abs() { b } else { a })
}

impl Snapshot for FullCar {
    fn save(&self, out: &mut Vec<f64>) {
        self.sim.save(out);
    }

    /// On a snapshot that a step would call diverged ([`Simulator::is_finite`]: a corrupted
    /// accumulator, a state beyond 1e154) nothing changes.
    fn load(&mut self, input: &mut &[f64]) -> Result<(), SnapshotError> {
        let mut sim = self.sim.clone();
        sim.load(input)?;
        let out = sim.outputs();
        if !sim.is_finite() {
            let (name, x) = first_non_finite(&out).unwrap_or_else(|| largest_output(&out));
            return Err(SnapshotError(format!("output {name} would be {}", Num(x))));
        }
        self.sim = sim;
        self.out = OnceCell::from(out);
        self.me_state = None;
        Ok(())
    }
}

impl FmuModel for FullCar {
    fn info() -> &'static ModelInfo {
        &FULLCAR_INFO
    }

    fn build(values: &Values) -> Result<Self, String> {
        let mut sim = Simulator::new_coupled(config(values)?, coupling(values)?)
            .map_err(|e| e.to_string())?;
        sim.set_force_extrapolation(values.integer(vr::COUPLING_EXTRAPOLATION) == 1);
        // With an external seat the axes' outputs stay 0 (documented): no meters to run.
        if values.integer(vr::SEAT_AXES) == 1 && sim.coupling().seat == Port::Builtin {
            sim.enable_seat_axes().map_err(|e| e.to_string())?;
        }
        // Likewise the trade-offs (trade_offs.valid = 0 says they are not measured).
        if values.integer(vr::TRADE_OFFS) == 1 && sim.coupling().seat == Port::Builtin {
            sim.enable_trade_offs(values.real(vr::END_STOP_GAP))
                .map_err(|e| e.to_string())?;
        }
        let mut m = Self {
            out: OnceCell::new(),
            calculated: Calculated {
                modal: sim.natural_frequencies(),
                cfd_max_step: sim.cfd_max_step(),
                f_static: sim.static_tire_loads(),
                expected: Expected::of(values),
            },
            sim,
            me_state: None,
            warned_init: false,
            warned_lift_off: false,
            warned_expected: false,
        };
        m.refresh();
        Ok(m)
    }

    fn reset_time(&mut self, t0: f64) {
        self.sim.reset_time(t0);
        self.refresh();
    }

    fn apply_inputs(&mut self, values: &Values) -> Result<(), String> {
        // First: a later input refused must not leave outputs of the state before.
        self.refresh();
        // Until initialization is through, the expected.* values follow the speed set.
        if !self.warned_init {
            self.calculated.expected.follow_speed(values);
        }
        self.sim
            .set_speed(values.real(vr::SPEED))
            .map_err(|e| e.to_string())?;
        if matches!(self.sim.config().road, RoadSource::External) {
            let z = std::array::from_fn(|i| values.real(vr::ROAD_Z_FIRST + i as u32));
            let zdot = std::array::from_fn(|i| values.real_derivative(vr::ROAD_Z_FIRST + i as u32));
            self.sim
                .set_road_inputs(z, zdot)
                .map_err(|e| e.to_string())?;
        }
        if !self.sim.coupling().is_builtin() {
            let seat = (
                values.real(vr::SEAT_FORCE),
                values.real_derivative(vr::SEAT_FORCE),
            );
            let f = std::array::from_fn(|i| values.real(vr::TIRE_FORCE_FIRST + i as u32));
            let fdot =
                std::array::from_fn(|i| values.real_derivative(vr::TIRE_FORCE_FIRST + i as u32));
            self.sim
                .set_force_inputs(seat, (f, fdot))
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    fn check_step(&self, t_end: f64) -> Result<(), String> {
        let h = self.sim.config().step;
        let steps = ((t_end - self.sim.time()) / h).ceil();
        // One call takes at most MAX_STEPS_PER_CALL internal steps (a host splits longer
        // communication steps); in total at most 2^53, beyond which the grid time t0 + n h is no
        // longer exact in f64.
        if steps.is_nan() || steps > MAX_STEPS_PER_CALL {
            return Err(format!(
                "a step to t = {} s needs {} internal steps of solver.step = {} s, more than the \
                 {} one fmi2DoStep may take: use a shorter communication step",
                Num(t_end),
                Num(steps),
                Num(h),
                Num(MAX_STEPS_PER_CALL)
            ));
        }
        let total = self.sim.grid_steps() as f64 + steps;
        if total > MAX_GRID_STEPS {
            return Err(format!(
                "a step to t = {} s would take the run past 2^53 internal steps of {} s in total, \
                 beyond which the internal time grid is not exact",
                Num(t_end),
                Num(h)
            ));
        }
        Ok(())
    }

    fn advance(&mut self, t_end: f64) -> Result<(), String> {
        self.sim.advance(t_end).map_err(|e| e.to_string())?;
        self.refresh();
        // The outputs are built and scanned by name only when the state check fails.
        if self.sim.is_finite() {
            return Ok(());
        }
        let out = self.outputs();
        let why = "the motion or a comfort accumulator diverged (integrator unstable at this solver.step, or an input such as speed or an input derivative out of any physical range)";
        Err(match first_non_finite(out) {
            Some((name, x)) => format!(
                "{name} = {} at t = {} s is not finite: {why}",
                Num(x),
                Num(t_end)
            ),
            None => {
                let (name, x) = largest_output(out);
                format!(
                    "{name} = {} at t = {} s: a state or accumulator beyond 1e154 in magnitude, {why}",
                    Num(x),
                    Num(t_end)
                )
            }
        })
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    fn real(&self, r: u32) -> Option<f64> {
        match r {
            vr::MODAL_FIRST..=vr::MODAL_LAST
            | vr::CFD_MAX_STEP
            | vr::F_STATIC_FIRST..=vr::F_STATIC_LAST => self.calculated.real(r),
            r if vr::EXPECTED.contains(&r) => self.calculated.real(r),
            _ => match fullcar_output(VarType::Real, r)?.read {
                Signal::Count(_) => None,
                s => Some(output_value(s, self.outputs(), &self.sim)),
            },
        }
    }

    fn input_ignored(values: &Values, var: &Variable, value: &Value) -> Option<String> {
        let road_z = vr::ROAD_Z;
        let nonzero = matches!(value, Value::Real(x) if *x != 0.0);
        if vr::ROAD_V.contains(&var.vr) && nonzero {
            return Some(format!(
                "{} = {value} is ignored under Co-Simulation: it is the road rate of Model \
                 Exchange; give the rate of {} as its input derivative \
                 (fmi2SetRealInputDerivatives) (warned once per instance)",
                var.name,
                var.name.replace(".v_", ".z_")
            ));
        }
        (road_z.contains(&var.vr) && nonzero && values.integer(vr::ROAD_SOURCE) != 0).then(|| {
            format!(
                "{} = {value} is ignored: road.source = 1, the built-in road drives the wheels; \
                 set road.source = 0 to drive them from the road.z_* inputs (warned once per instance)",
                var.name
            )
        })
    }

    fn integer(&self, r: u32) -> Option<i32> {
        match fullcar_output(VarType::Integer, r)?.read {
            Signal::Count(f) => Some(f(self.sim.lift_off())),
            _ => None,
        }
    }

    fn warnings(&mut self, out: &mut Warnings) {
        if !self.warned_init {
            self.warned_init = true;
            if let Some(w) = self.sim.step_warning() {
                out.push(w);
            }
            if self.sim.coupling().seat == Port::External {
                out.note(EXTERNAL_SEAT_COMFORT.to_string());
            }
            if self.sim.coupling().tires == Port::External {
                out.note(EXTERNAL_TIRES.to_string());
            }
        }
        // Why expected.* read 0: known from the configuration at initialization, or once the
        // first read evaluated the day.
        if !self.warned_expected {
            if let Some(why) = self.calculated.expected.known_unavailable() {
                self.warned_expected = true;
                out.note(format!("expected.* are 0 (expected.valid = 0): {why}"));
            }
        }
        // The linear tire's range: with external tires the partner applies its own force law and
        // reports its own contact (Tire.fmu: tire.in_contact, tire.lift_off_count), so there is
        // no built-in tire to leave its range.
        if !self.warned_lift_off && self.sim.coupling().tires == Port::Builtin {
            if let Some(m) = self.sim.lift_off().warning() {
                self.warned_lift_off = true;
                out.push(m);
            }
        }
    }

    fn input_derivative_ignored(values: &Values, var: &Variable) -> Option<String> {
        let road_z = vr::ROAD_Z;
        let tire_f = vr::TIRE_FORCE;
        let why = match var.vr {
            vr::SPEED => "the speed is held over a communication step; set it at every communication point",
            r if road_z.contains(&r) && values.integer(vr::ROAD_SOURCE) != 0 => {
                "road.source = 1: the built-in road is used; set road.source = 0 to drive the wheels from the road.z_* inputs"
            }
            vr::SEAT_FORCE if values.integer(vr::SEAT_COUPLING) == 0 => {
                "seat.coupling = 0: the built-in seat is used"
            }
            r if tire_f.contains(&r) && values.integer(vr::TIRE_COUPLING) == 0 => {
                "tire.coupling = 0: the built-in tires are used"
            }
            _ => return None,
        };
        Some(format!("{}: input derivative ignored ({why})", var.name))
    }

    /// The external tire forces default to the static loads of the vehicle as parameterised, so
    /// an unconnected external-tire car stays in equilibrium whatever its masses and geometry.
    fn input_start(&self, r: u32) -> Option<f64> {
        Self::has_input_start(r)
            .then(|| self.sim.static_tire_loads()[(r - vr::TIRE_FORCE_FIRST) as usize])
    }

    fn has_input_start(r: u32) -> bool {
        vr::TIRE_FORCE.contains(&r)
    }

    /// Outputs change only in fmi2DoStep, except the tire forces, which with external tires are
    /// the input wheel_X.f_z minus its static load: ∂ tire_X.force / ∂ wheel_X.f_z = 1.
    fn feedthrough(&self, output: u32, input: u32) -> f64 {
        let tire_force = vr::TIRE_FORCE_OUTPUT_FIRST;
        let external = self.sim.coupling().tires == Port::External;
        let wheel = output.wrapping_sub(tire_force);
        f64::from(u8::from(
            external && wheel < 4 && input == vr::TIRE_FORCE_FIRST + wheel,
        ))
    }

    /// state.* and der(state.*) from the Co-Simulation solver ([`Simulator::continuous_state`]).
    fn local_real(&mut self, r: u32) -> Option<f64> {
        let (x, dx) = &**self
            .me_state
            .get_or_insert_with(|| Box::new(self.sim.continuous_state()));
        vr::state_index(r)
            .map(|i| x[i])
            .or_else(|| vr::derivative_index(r).map(|i| dx[i]))
    }

    /// The elements' event indicators (FMI 3.0 variables) at the solver's current q, q', by the
    /// functions Model Exchange evaluates.
    fn event_indicators(&self, out: &mut [f64]) {
        let k = self.sim.kinematics();
        crate::sim::continuous::elements::indicators_of(
            &self.sim.config().vehicle,
            &k.q,
            &k.qd,
            out,
        );
    }

    fn real_derivatives(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), u32> {
        let d = self.sim.output_derivatives();
        for (o, &r) in out.iter_mut().zip(vrs) {
            *o = match fullcar_output(VarType::Real, r).ok_or(r)?.read {
                Signal::Field(f) => Some(f(&d)).filter(|x| !x.is_nan()).ok_or(r)?,
                Signal::Run(_, Some(rate)) => rate(self.sim.lift_off()),
                _ => return Err(r),
            };
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::schema::{Causality, Start};
    use crate::model::{VehicleParams, PARAMETERS};
    use crate::solver::list as solver_list;

    /// The `solver` row's range is the solver list's codes, and every parameter of every solver
    /// has its Real parameter row with the list's start value and range.
    #[test]
    fn solver_parameters_have_their_rows() {
        let row = FULLCAR_INFO.variable("solver").unwrap();
        assert_eq!(row.min, Some(1.0));
        assert_eq!(row.max, Some(crate::solver::SOLVERS.len() as f64));
        for s in crate::solver::SOLVERS {
            assert!(row.description.contains(s.title), "{}", s.title);
        }
        for p in solver_list::all_params() {
            let v = FULLCAR_INFO.variable(p.name).unwrap();
            assert_eq!(v.start, Start::Real(p.default), "{}", p.name);
            assert_eq!((v.min, v.max), (Some(p.min), Some(p.max)), "{}", p.name);
            assert_eq!(v.description, p.description, "{}", p.name);
        }
    }

    /// The generated `solver` row names every solver of the list by code and title, and the
    /// generated parameter rows take consecutive value references in list order (whatever the
    /// list holds: a row added to it is described without a table edit).
    #[test]
    fn solver_rows_follow_the_list() {
        let each: Vec<String> = crate::solver::SOLVERS
            .iter()
            .map(|s| format!("{} {}", s.code, s.title))
            .collect();
        let row = FULLCAR_INFO.variable("solver").unwrap();
        assert_eq!(row.description, format!("Integrator: {}", each.join(", ")));
        for (k, p) in solver_list::all_params().enumerate() {
            let v = FULLCAR_INFO.variable(p.name).unwrap();
            assert_eq!(v.vr, vr::SOLVER_PARAM_FIRST + k as u32, "{}", p.name);
            assert_eq!(v.unit, p.unit, "{}", p.name);
            assert!(v.vr < vr::SOLVER_PARAM_END, "{}", p.name);
        }
    }

    /// The FMU's Table 1 parameters are the library's rows, in the order the value references
    /// assume (VEHICLE_FIRST + index), each with the paper's symbol in its description.
    #[test]
    fn vehicle_parameters_are_table_1() {
        for (i, p) in PARAMETERS.iter().enumerate() {
            let v = &FULLCAR_INFO.variables[i];
            assert_eq!(v.name, p.name);
            assert_eq!(v.vr, vr::VEHICLE_FIRST + i as u32, "{}", p.name);
            assert_eq!(v.start, Start::Real(p.default), "{}", p.name);
            for sym in p.symbol.split(',') {
                assert!(
                    v.description.contains(sym),
                    "{}: paper symbol {sym}",
                    p.name
                );
            }
        }
        assert_eq!(PARAMETERS.len() as u32, vr::VEHICLE_END - vr::VEHICLE_FIRST);
    }

    /// The FMU's parameters are the library's parameter set, row for row: the same names, types,
    /// units, defaults, ranges and descriptions, in the same order.
    #[test]
    fn the_parameter_rows_are_the_library_s_parameter_set() {
        let rows: Vec<_> = FULLCAR_INFO
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .collect();
        assert_eq!(rows.len(), crate::study::PARAMETERS.len());
        for (v, p) in rows.iter().zip(crate::study::PARAMETERS) {
            assert_eq!(v.name, p.name);
            let ty = match p.kind {
                Kind::Real => VarType::Real,
                Kind::Integer => VarType::Integer,
            };
            assert_eq!(v.ty, ty, "{}", p.name);
            let start = match p.kind {
                Kind::Real => Start::Real(p.default),
                Kind::Integer => Start::Integer(p.default as i32),
            };
            assert_eq!(v.start, start, "{}", p.name);
            assert_eq!(v.unit, p.unit, "{}", p.name);
            assert_eq!(
                (v.min, v.max),
                (Some(p.range.min), Some(p.range.max)),
                "{}",
                p.name
            );
            assert_eq!(v.description, p.description, "{}", p.name);
        }
    }

    /// A vehicle parameter set on the FMU reaches its field of the configuration.
    #[test]
    fn each_vehicle_parameter_reaches_its_field() {
        for (i, p) in PARAMETERS.iter().enumerate() {
            let mut values = Values::new(&FULLCAR_INFO);
            let pos = values
                .position(VarType::Real, vr::VEHICLE_FIRST + i as u32)
                .unwrap();
            let x = p.range.min + 0.25 * (p.range.max - p.range.min);
            values.store(pos, Value::Real(x));
            let cfg = config(&values).unwrap();
            assert_eq!(cfg.vehicle.get(p.name), Some(x), "{}", p.name);
            let others = PARAMETERS.iter().filter(|q| q.name != p.name);
            for q in others {
                assert_eq!(
                    cfg.vehicle.get(q.name),
                    Some(q.default),
                    "{} moved {}",
                    p.name,
                    q.name
                );
            }
        }
    }

    /// Every output row is served by `real` or `integer`, and a field row reads its field.
    #[test]
    fn every_output_is_dispatched() {
        let car = FullCar::build(&Values::new(&FULLCAR_INFO)).unwrap();
        let outputs: Vec<_> = FULLCAR_INFO
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .collect();
        assert_eq!(outputs.len(), FULLCAR_OUTPUTS.len());
        for v in outputs {
            let served = match v.ty {
                VarType::Integer => car.integer(v.vr).is_some(),
                _ => car.real(v.vr).is_some(),
            };
            assert!(served, "{}", v.name);
        }
        let mut o = Outputs::default();
        o.tire_force[3] = 7.0;
        o.comfort.vdvr = 9.0;
        let read = |name: &str| {
            let row = FULLCAR_OUTPUTS.iter().find(|r| r.var.name == name).unwrap();
            output_value(row.read, &o, car.simulator())
        };
        assert_eq!(read("tire_rl.force"), 7.0);
        assert_eq!(read("comfort.vdvr"), 9.0);
    }

    /// The tire force inputs' declared starts are the default vehicle's static loads (for other
    /// parameters the FMU uses theirs until the host sets the inputs: `input_start`).
    #[test]
    fn tire_force_starts_are_the_static_loads() {
        let f = crate::sim::static_tire_loads(&VehicleParams::default());
        for (w, name) in [
            "wheel_fr.f_z",
            "wheel_fl.f_z",
            "wheel_rr.f_z",
            "wheel_rl.f_z",
        ]
        .iter()
        .enumerate()
        {
            let Start::Real(x) = FULLCAR_INFO.variable(name).unwrap().start else {
                panic!("{name} has a Real start");
            };
            assert!((x - f[w]).abs() < 1e-5, "{name}: {x} vs {}", f[w]);
        }
    }

    #[test]
    fn default_values_give_the_default_config() {
        let cfg = config(&Values::new(&FULLCAR_INFO)).unwrap();
        let d = SimConfig::default();
        assert_eq!(cfg.vehicle, d.vehicle);
        assert_eq!(cfg.solver, d.solver);
        assert_eq!(cfg.step, d.step);
        assert_eq!(cfg.exposure_duration, d.exposure_duration);
        match (cfg.road, d.road) {
            (RoadSource::Builtin(a), RoadSource::Builtin(b)) => assert_eq!(a, b),
            _ => panic!("default road is the built-in one"),
        }
    }
}
