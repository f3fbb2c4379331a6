//! Derivatives: directional derivatives, and the input and output time derivatives a
//! Co-Simulation master uses to interpolate over a step (FMI 2.0 sections 2.1.9 and 4.2.1).

use super::{guard, slice, slice_mut};
use crate::fmi::fmi2::types::*;
use crate::fmi::state::Func;

/// Directional derivatives: under Model Exchange of the state derivatives along the states and
/// inputs (exact, from the model's matrices); under Co-Simulation of the outputs along the inputs
/// at a communication point (the direct feedthrough).
///
/// # Safety
/// `v_unknown` and `dv_unknown` hold `n_unknown` elements, `v_known` and `dv_known` `n_known`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    v_unknown: *const fmi2ValueReference,
    n_unknown: usize,
    v_known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    guard(c, Func::GET_DIRECTIONAL_DERIVATIVE, |h| {
        // SAFETY: arrays of the given lengths by the FMI contract.
        let (unknowns, knowns, dv, out) = unsafe {
            (
                slice(v_unknown, n_unknown, "vUnknown_ref")?,
                slice(v_known, n_known, "vKnown_ref")?,
                slice(dv_known, n_known, "dvKnown")?,
                slice_mut(dv_unknown, n_unknown, "dvUnknown")?,
            )
        };
        // Checked finite before the host's buffer is written, like every output.
        let mut values = vec![0.0; out.len()];
        h.inner
            .directional_derivative(unknowns, knowns, dv, &mut values)?;
        crate::fmi::fmi3::exports::derivatives::check_sensitivities(
            h.inner.info(),
            unknowns,
            &values,
            "dvUnknown",
        )?;
        out.copy_from_slice(&values);
        Ok(())
    })
}

/// Time derivatives of Real inputs (order 1), used to extrapolate them linearly over the next step.
///
/// # Safety
/// `vr`, `order`, `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    guard(c, Func::SET_REAL_INPUT_DERIVATIVES, |h| {
        // SAFETY: nvr elements each by the FMI contract.
        let (vrs, ord, vals) = unsafe {
            (
                slice(vr, nvr, "vr")?,
                slice(order, nvr, "order")?,
                slice(value, nvr, "value")?,
            )
        };
        h.inner.set_real_input_derivatives(vrs, ord, vals)
    })
}

/// First time derivatives of Real outputs at the current communication point.
///
/// # Safety
/// `vr`, `order`, `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard(c, Func::GET_REAL_OUTPUT_DERIVATIVES, |h| {
        // SAFETY: nvr elements each by the FMI contract.
        let (vrs, ord, out) = unsafe {
            (
                slice(vr, nvr, "vr")?,
                slice(order, nvr, "order")?,
                slice_mut(value, nvr, "value")?,
            )
        };
        h.inner.get_real_output_derivatives(vrs, ord, out)
    })
}
