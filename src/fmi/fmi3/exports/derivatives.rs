//! Partial derivatives (FMI 3.0.1 section 2.2.12): directional derivatives with FMI 3.0's
//! seed/sensitivity layout, and adjoint derivatives computed from them. Under Co-Simulation the
//! unknowns are outputs and the knowns inputs (the direct feedthrough at a communication point);
//! under Model Exchange the unknowns are state derivatives and the knowns states, `speed` and
//! the road heights (exact, from the model's matrices). Arrays count their elements in
//! `nSeed` / `nSensitivity`.

use super::{expand, guard, scalars, slice, slice_mut, Handle, Res, Slot};
use crate::fmi::fmi3::types::*;
use crate::fmi::schema::VarType;
use crate::fmi::state::Func;

/// Checks computed partial derivatives before the host sees them, like every output: a value that
/// is not finite (a seed near the largest double overflows) is an error naming the variable it
/// belongs to (`vrs[i]` for `values[i]`), and the host's buffer is left as it was. Both FMI
/// versions use it.
pub(crate) fn check_sensitivities(
    info: &crate::fmi::schema::ModelInfo,
    vrs: &[u32],
    values: &[f64],
    what: &str,
) -> Result<(), String> {
    let Some(i) = values.iter().position(|v| !v.is_finite()) else {
        return Ok(());
    };
    let r = vrs.get(i).copied().unwrap_or(u32::MAX);
    let name = info
        .variables
        .iter()
        .find(|v| v.ty == VarType::Real && v.vr == r)
        .map_or(format!("value reference {r}"), |v| v.name.to_string());
    Err(format!(
        "{what}[{i}] (for {name}) = {} is not finite: the seed is too large for the derivative \
         to be represented; scale it down",
        values[i]
    ))
}

/// The scalars `vrs` address as Float64 (arrays expanded); `time` is no unknown or known.
fn real_scalars(h: &Handle, vrs: &[u32], what: &str) -> Result<Vec<u32>, String> {
    let slots = expand(h.inner.info(), VarType::Real, vrs)?;
    if slots.contains(&Slot::Time) {
        return Err(format!(
            "{what}: time (value reference 0) has no partial derivatives here"
        ));
    }
    if slots.iter().any(|s| matches!(s, Slot::EventIndicator(_))) {
        return Err(format!(
            "{what}: event indicators have no partial derivatives here"
        ));
    }
    Ok(scalars(&slots))
}

/// The four arrays of a partial-derivative call, checked for NULL and their lengths.
struct Args<'a> {
    unknowns: Vec<u32>,
    knowns: Vec<u32>,
    seed: &'a [f64],
    sensitivity: &'a mut [f64],
}

/// # Safety
/// The arrays hold the given numbers of elements.
#[allow(clippy::too_many_arguments)]
unsafe fn args<'a>(
    h: &Handle,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> Result<Args<'a>, String> {
    // SAFETY: the lengths by the FMI contract (checked for NULL).
    let (u, k, seed, sensitivity) = unsafe {
        (
            slice(unknowns, n_unknowns, "unknowns")?,
            slice(knowns, n_knowns, "knowns")?,
            slice(seed, n_seed, "seed")?,
            slice_mut(sensitivity, n_sensitivity, "sensitivity")?,
        )
    };
    Ok(Args {
        unknowns: real_scalars(h, u, "unknowns")?,
        knowns: real_scalars(h, k, "knowns")?,
        seed,
        sensitivity,
    })
}

fn count(what: &str, n: usize, want: usize, of: &str) -> Res {
    if n == want {
        Ok(())
    } else {
        Err(format!(
            "{what} = {n}, but the {of} hold {want} value(s) (an array counts its elements)"
        ))
    }
}

/// Directional derivatives: `sensitivity = J * seed` with `J[u][k] = d unknown_u / d known_k`;
/// `nSeed` is the number of known values, `nSensitivity` that of unknown values.
///
/// # Safety
/// The arrays hold the given numbers of elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    guard(instance, Func::FMI3_GET_DIRECTIONAL_DERIVATIVE, |h| {
        // SAFETY: the caller's contract is args'.
        let a = unsafe {
            args(
                h,
                unknowns,
                n_unknowns,
                knowns,
                n_knowns,
                seed,
                n_seed,
                sensitivity,
                n_sensitivity,
            )
        }?;
        count("nSeed", n_seed, a.knowns.len(), "knowns")?;
        count("nSensitivity", n_sensitivity, a.unknowns.len(), "unknowns")?;
        let mut out = vec![0.0; a.sensitivity.len()];
        h.inner
            .directional_derivative(&a.unknowns, &a.knowns, a.seed, &mut out)?;
        check_sensitivities(h.inner.info(), &a.unknowns, &out, "sensitivity")?;
        a.sensitivity.copy_from_slice(&out);
        Ok(())
    })
}

/// Adjoint derivatives: `sensitivity = J^T * seed`, i.e. `sensitivity[k] = sum_u seed[u] *
/// d unknown_u / d known_k` (FMI 3.0.1 section 2.2.12.2), from one directional derivative per
/// known (the columns of `J`); `nSeed` is the number of unknown values, `nSensitivity` that of
/// known values.
///
/// # Safety
/// The arrays hold the given numbers of elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    guard(instance, Func::FMI3_GET_ADJOINT_DERIVATIVE, |h| {
        // SAFETY: the caller's contract is args'.
        let a = unsafe {
            args(
                h,
                unknowns,
                n_unknowns,
                knowns,
                n_knowns,
                seed,
                n_seed,
                sensitivity,
                n_sensitivity,
            )
        }?;
        count("nSeed", n_seed, a.unknowns.len(), "unknowns")?;
        count("nSensitivity", n_sensitivity, a.knowns.len(), "knowns")?;
        if let Some(s) = a.seed.iter().find(|s| !s.is_finite()) {
            return Err(format!("seed {s} is not finite"));
        }
        let mut column = vec![0.0; a.unknowns.len()];
        let mut out = vec![0.0; a.knowns.len()];
        for (k, o) in out.iter_mut().enumerate() {
            let mut e = vec![0.0; a.knowns.len()];
            e[k] = 1.0;
            h.inner
                .directional_derivative(&a.unknowns, &a.knowns, &e, &mut column)?;
            *o = column.iter().zip(a.seed).map(|(j, s)| j * s).sum();
        }
        check_sensitivities(h.inner.info(), &a.knowns, &out, "sensitivity")?;
        a.sensitivity.copy_from_slice(&out);
        Ok(())
    })
}
