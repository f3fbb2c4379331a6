//! Variable values (FMI 3.0.1 section 2.2.6): fmi3Get/Set for every FMI 3.0 type, and the
//! variable dependencies. The table's four types are Float64 (Real), Int32 (Integer), Boolean
//! and String; a value reference may name an array view (its elements in order) and 0 names
//! `time`. Every other type has no variable: a request for none of them succeeds, a request
//! naming one fails with its value reference. Set is all or nothing (the shared set path checks
//! every value, naming the variable, the value and the allowed range, before storing any).

use super::{check_count, expand, guard, no_variables_of, scalars, slice, slice_mut, string, Slot};
use crate::fmi::fmi3::types::*;
use crate::fmi::model::Value;
use crate::fmi::schema::VarType;
use crate::fmi::state::Func;

/// Reads Float64s: scalars, arrays (their elements in order) and `time` (value reference 0, the
/// instance's current time).
///
/// # Safety
/// `value_references` holds `n_value_references` elements, `values` `n_values`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    guard(instance, Func::FMI3_GET_FLOAT64, |h| {
        // SAFETY: the lengths by the FMI contract (checked for NULL).
        let (vrs, out) = unsafe {
            (
                slice(value_references, n_value_references, "valueReferences")?,
                slice_mut(values, n_values, "values")?,
            )
        };
        let slots = expand(h.inner.info(), VarType::Real, vrs)?;
        check_count("nValues", n_values, &slots, vrs)?;
        let sc = scalars(&slots);
        let mut got = vec![0.0; sc.len()];
        h.inner.get_reals(&sc, &mut got)?;
        let indicators = if slots.iter().any(|s| matches!(s, Slot::EventIndicator(_))) {
            h.inner.event_indicator_values()?
        } else {
            Vec::new()
        };
        let mut it = got.into_iter();
        for (o, s) in out.iter_mut().zip(&slots) {
            *o = match s {
                Slot::Time => h.inner.last_successful_time(),
                Slot::Scalar(_) => it.next().expect("one value per scalar"),
                Slot::EventIndicator(i) => indicators[*i],
            };
        }
        Ok(())
    })
}

/// `func` reading `ty` variables (no `time` among them), each converted by `conv`.
///
/// # Safety
/// `vr` holds `nvr` elements, `value` `n_values`.
// The C functions' arguments, passed on.
#[allow(clippy::too_many_arguments)]
unsafe fn get_values<T>(
    c: fmi3Instance,
    func: Func,
    ty: VarType,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    n_values: usize,
    conv: impl Fn(Value) -> T,
) -> fmi3Status {
    guard(c, func, |h| {
        // SAFETY: the lengths by the FMI contract (checked for NULL).
        let (vrs, out) = unsafe {
            (
                slice(vr, nvr, "valueReferences")?,
                slice_mut(value, n_values, "values")?,
            )
        };
        let slots = expand(h.inner.info(), ty, vrs)?;
        check_count("nValues", n_values, &slots, vrs)?;
        let vals = h.inner.get(ty, &scalars(&slots))?;
        for (o, v) in out.iter_mut().zip(vals) {
            *o = conv(v);
        }
        Ok(())
    })
}

/// Reads Int32s (the table's Integers).
///
/// # Safety
/// `value_references` holds `n_value_references` elements, `values` `n_values`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is get_values'.
    unsafe {
        get_values(
            instance,
            Func::FMI3_GET_INT32,
            VarType::Integer,
            value_references,
            n_value_references,
            values,
            n_values,
            |v| match v {
                Value::Integer(i) => i,
                _ => unreachable!("Integer variables hold Integers"),
            },
        )
    }
}

/// Reads Booleans.
///
/// # Safety
/// `value_references` holds `n_value_references` elements, `values` `n_values`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is get_values'; written as bytes 0 / 1 (C bool).
    unsafe {
        get_values(
            instance,
            Func::FMI3_GET_BOOLEAN,
            VarType::Boolean,
            value_references,
            n_value_references,
            values.cast::<u8>(),
            n_values,
            |v| match v {
                Value::Boolean(b) => u8::from(b),
                _ => unreachable!("Boolean variables hold Booleans"),
            },
        )
    }
}

/// Reads Strings (valid until the next call on this instance).
///
/// # Safety
/// `value_references` holds `n_value_references` elements, `values` `n_values`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    guard(instance, Func::FMI3_GET_STRING, |h| {
        // SAFETY: the lengths by the FMI contract (checked for NULL).
        let (vrs, out) = unsafe {
            (
                slice(value_references, n_value_references, "valueReferences")?,
                slice_mut(values, n_values, "values")?,
            )
        };
        let slots = expand(h.inner.info(), VarType::String, vrs)?;
        check_count("nValues", n_values, &slots, vrs)?;
        let vals = h.inner.get(VarType::String, &scalars(&slots))?;
        h.hand_out_strings(vals, out);
        Ok(())
    })
}

/// `func` setting `ty` variables from C values converted by `conv`; `time` cannot be set, and a
/// value `conv` refuses is reported with the name of the variable it was meant for.
///
/// # Safety
/// `vr` holds `nvr` elements, `value` `n_values`.
// The C functions' arguments, passed on.
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<T: Copy>(
    c: fmi3Instance,
    func: Func,
    ty: VarType,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const T,
    n_values: usize,
    conv: impl Fn(T) -> Result<Value, String>,
) -> fmi3Status {
    guard(c, func, |h| {
        // SAFETY: the lengths by the FMI contract (checked for NULL).
        let (vrs, vals) = unsafe {
            (
                slice(vr, nvr, "valueReferences")?,
                slice(value, n_values, "values")?,
            )
        };
        let info = h.inner.info();
        let slots = expand(info, ty, vrs)?;
        check_count("nValues", n_values, &slots, vrs)?;
        if slots.contains(&Slot::Time) {
            return Err(
                "time (value reference 0) is the independent variable and cannot be set \
                 (fmi3DoStep advances it; under Model Exchange fmi3SetTime sets it)"
                    .into(),
            );
        }
        if let Some(Slot::EventIndicator(i)) =
            slots.iter().find(|s| matches!(s, Slot::EventIndicator(_)))
        {
            let name = info
                .model_exchange
                .map_or("?", |me| me.event_indicators[*i].name);
            return Err(format!(
                "{name} is an event indicator: the FMU computes it and it cannot be set"
            ));
        }
        let sc = scalars(&slots);
        let vals = vals
            .iter()
            .zip(&sc)
            .map(|(&v, &r)| {
                conv(v).map_err(|e| {
                    let name = info
                        .variables
                        .iter()
                        .find(|var| var.vr == r)
                        .map_or_else(|| format!("value reference {r}"), |v| v.name.to_string());
                    format!("{name}: {e}")
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        h.inner.set(ty, &sc, vals)
    })
}

/// Sets Float64s (parameters before initialization ends, inputs any time); all or nothing.
///
/// # Safety
/// `value_references` holds `n_value_references` elements, `values` `n_values`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is set_values'.
    unsafe {
        set_values(
            instance,
            Func::FMI3_SET_FLOAT64,
            VarType::Real,
            value_references,
            n_value_references,
            values,
            n_values,
            |v| Ok(Value::Real(v)),
        )
    }
}

/// Sets Int32s (the table's Integers); all or nothing.
///
/// # Safety
/// `value_references` holds `n_value_references` elements, `values` `n_values`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is set_values'.
    unsafe {
        set_values(
            instance,
            Func::FMI3_SET_INT32,
            VarType::Integer,
            value_references,
            n_value_references,
            values,
            n_values,
            |v| Ok(Value::Integer(v)),
        )
    }
}

/// Sets Booleans (read as bytes: any non-zero byte is true); all or nothing.
///
/// # Safety
/// `value_references` holds `n_value_references` elements, `values` `n_values`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is set_values'; a C bool is one byte.
    unsafe {
        set_values(
            instance,
            Func::FMI3_SET_BOOLEAN,
            VarType::Boolean,
            value_references,
            n_value_references,
            values.cast::<u8>(),
            n_values,
            |v| Ok(Value::Boolean(v != 0)),
        )
    }
}

/// Sets Strings; all or nothing.
///
/// # Safety
/// `value_references` holds `n_value_references` elements, `values` `n_values` C strings.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: each element is a C string by the FMI contract.
    let conv = |p: fmi3String| unsafe { string(p, "value") }.map(Value::String);
    // SAFETY: the caller's contract is set_values'.
    unsafe {
        set_values(
            instance,
            Func::FMI3_SET_STRING,
            VarType::String,
            value_references,
            n_value_references,
            values,
            n_values,
            conv,
        )
    }
}

/// No Float32 variables: fmi3OK for none, else fmi3Error naming the value reference.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *mut fmi3Float32,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_GET_FLOAT32,
            "Float32",
            value_references,
            n_value_references,
        )
    }
}

/// No Int8 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt8(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *mut fmi3Int8,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_GET_INT8,
            "Int8",
            value_references,
            n_value_references,
        )
    }
}

/// No UInt8 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt8(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *mut fmi3UInt8,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_GET_UINT8,
            "UInt8",
            value_references,
            n_value_references,
        )
    }
}

/// No Int16 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt16(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *mut fmi3Int16,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_GET_INT16,
            "Int16",
            value_references,
            n_value_references,
        )
    }
}

/// No UInt16 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt16(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *mut fmi3UInt16,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_GET_UINT16,
            "UInt16",
            value_references,
            n_value_references,
        )
    }
}

/// No UInt32 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *mut fmi3UInt32,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_GET_UINT32,
            "UInt32",
            value_references,
            n_value_references,
        )
    }
}

/// No Int64 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *mut fmi3Int64,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_GET_INT64,
            "Int64",
            value_references,
            n_value_references,
        )
    }
}

/// No UInt64 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *mut fmi3UInt64,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_GET_UINT64,
            "UInt64",
            value_references,
            n_value_references,
        )
    }
}

/// No Binary variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _value_sizes: *mut usize,
    _values: *mut fmi3Binary,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_GET_BINARY,
            "Binary",
            value_references,
            n_value_references,
        )
    }
}

/// No Float32 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *const fmi3Float32,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_SET_FLOAT32,
            "Float32",
            value_references,
            n_value_references,
        )
    }
}

/// No Int8 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt8(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *const fmi3Int8,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_SET_INT8,
            "Int8",
            value_references,
            n_value_references,
        )
    }
}

/// No UInt8 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt8(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *const fmi3UInt8,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_SET_UINT8,
            "UInt8",
            value_references,
            n_value_references,
        )
    }
}

/// No Int16 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt16(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *const fmi3Int16,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_SET_INT16,
            "Int16",
            value_references,
            n_value_references,
        )
    }
}

/// No UInt16 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt16(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *const fmi3UInt16,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_SET_UINT16,
            "UInt16",
            value_references,
            n_value_references,
        )
    }
}

/// No UInt32 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *const fmi3UInt32,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_SET_UINT32,
            "UInt32",
            value_references,
            n_value_references,
        )
    }
}

/// No Int64 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *const fmi3Int64,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_SET_INT64,
            "Int64",
            value_references,
            n_value_references,
        )
    }
}

/// No UInt64 variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _values: *const fmi3UInt64,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_SET_UINT64,
            "UInt64",
            value_references,
            n_value_references,
        )
    }
}

/// No Binary variables.
///
/// # Safety
/// `value_references` holds `n_value_references` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    _value_sizes: *const usize,
    _values: *const fmi3Binary,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract is no_variables_of's.
    unsafe {
        no_variables_of(
            instance,
            Func::FMI3_SET_BINARY,
            "Binary",
            value_references,
            n_value_references,
        )
    }
}

/// The dependencies are declared in the modelDescription.xml's `<ModelStructure>`; this
/// function is not provided (refused with that reason).
///
/// # Safety
/// `n_dependencies` writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    _value_reference: fmi3ValueReference,
    _n_dependencies: *mut usize,
) -> fmi3Status {
    guard(
        instance,
        Func::FMI3_GET_NUMBER_OF_VARIABLE_DEPENDENCIES,
        |_| Err(dependencies_refused()),
    )
}

/// See [`fmi3GetNumberOfVariableDependencies`].
///
/// # Safety
/// The arrays hold `n_dependencies` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    _dependent: fmi3ValueReference,
    _element_indices_of_dependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _element_indices_of_independents: *mut usize,
    _dependency_kinds: *mut fmi3DependencyKind,
    _n_dependencies: usize,
) -> fmi3Status {
    guard(instance, Func::FMI3_GET_VARIABLE_DEPENDENCIES, |_| {
        Err(dependencies_refused())
    })
}

fn dependencies_refused() -> String {
    "not provided: the dependencies are those of <ModelStructure> in the modelDescription.xml \
     (fmi3GetVariableDependencies is optional, FMI 3.0.1 section 2.2.10)"
        .into()
}
