//! The models this binary serves. fmi2Instantiate picks one by GUID, so one shared library can be
//! packaged as several FMUs (FullCar now; the Seat and Tire companions are one line each).

use super::fullcar::FullCar;
use super::instance::{Component, Instance};
use super::logger::Logger;
use super::model::FmuModel;
use super::model_exchange::{FullCarMe, MeModel};
use super::schema::ModelInfo;
use std::path::PathBuf;

/// A model's interface and its committed modelDescription.xml files (FMI 2.0 and 3.0).
pub struct Packaged {
    /// The interface.
    pub info: &'static ModelInfo,
    /// `modelDescription/<id>/modelDescription.xml` as committed (tests/fmi_generated_files.rs keeps
    /// it equal to what `crate::package` generates from `info`). Embedded so that `fullcar fmu`
    /// can tell a cdylib built from another interface than its own.
    pub model_description: &'static str,
    /// `modelDescription/fmi3/<id>/modelDescription.xml`, the FMI 3.0 one, likewise.
    pub model_description3: &'static str,
    new: New,
    /// The Model Exchange instance, for the models whose `info` declares `<ModelExchange>`.
    new_model_exchange: Option<New>,
}

/// Makes an instance from the host's logger and resources folder.
type New = fn(Logger, Option<PathBuf>) -> Box<dyn Component>;

fn boxed<M: FmuModel>(log: Logger, res: Option<PathBuf>) -> Box<dyn Component> {
    Box::new(Instance::co_simulation::<M>(log, res))
}

fn boxed_me<M: MeModel>(log: Logger, res: Option<PathBuf>) -> Box<dyn Component> {
    Box::new(Instance::model_exchange::<M>(log, res))
}

/// Every model, with its XML files.
pub const MODELS: &[Packaged] = &[
    Packaged {
        info: &super::FULLCAR_INFO,
        model_description: include_str!("../../modelDescription/FullCar/modelDescription.xml"),
        model_description3: include_str!(
            "../../modelDescription/fmi3/FullCar/modelDescription.xml"
        ),
        new: boxed::<FullCar>,
        new_model_exchange: Some(boxed_me::<FullCarMe>),
    },
    Packaged {
        info: &super::companion_tables::SEAT_INFO,
        model_description: include_str!("../../modelDescription/Seat/modelDescription.xml"),
        model_description3: include_str!("../../modelDescription/fmi3/Seat/modelDescription.xml"),
        new: boxed::<super::companions::SeatFmu>,
        new_model_exchange: Some(boxed_me::<super::companions::SeatMe>),
    },
    Packaged {
        info: &super::companion_tables::TIRE_INFO,
        model_description: include_str!("../../modelDescription/Tire/modelDescription.xml"),
        model_description3: include_str!("../../modelDescription/fmi3/Tire/modelDescription.xml"),
        new: boxed::<super::companions::TireFmu>,
        new_model_exchange: Some(boxed_me::<super::companions::TireMe>),
    },
    Packaged {
        info: &super::companion_tables::COMFORT_INFO,
        model_description: include_str!("../../modelDescription/Comfort/modelDescription.xml"),
        model_description3: include_str!(
            "../../modelDescription/fmi3/Comfort/modelDescription.xml"
        ),
        new: boxed::<super::companions::ComfortFmu>,
        new_model_exchange: None,
    },
];

/// The model whose GUID is `guid`.
pub fn model_by_guid(guid: &str) -> Option<&'static ModelInfo> {
    MODELS.iter().map(|p| p.info).find(|i| i.guid() == guid)
}

/// The model whose FMI 3.0 instantiationToken is `token`.
pub fn model_by_token(token: &str) -> Option<&'static ModelInfo> {
    MODELS
        .iter()
        .map(|p| p.info)
        .find(|i| i.instantiation_token() == token)
}

/// FMI 3.0 instantiationTokens of all models (for error messages).
pub fn tokens() -> Vec<String> {
    MODELS
        .iter()
        .map(|p| p.info.instantiation_token())
        .collect()
}

/// The model whose modelIdentifier is `id`.
pub fn packaged(id: &str) -> Option<&'static Packaged> {
    MODELS.iter().find(|p| p.info.model_identifier == id)
}

/// GUIDs of all models (for error messages).
pub fn guids() -> Vec<String> {
    MODELS.iter().map(|p| p.info.guid()).collect()
}

/// A new instance of `info`'s model.
pub fn instantiate(
    info: &'static ModelInfo,
    log: Logger,
    res: Option<PathBuf>,
) -> Option<Box<dyn Component>> {
    MODELS
        .iter()
        .find(|p| p.info.model_identifier == info.model_identifier)
        .map(|p| (p.new)(log, res))
}

/// A new Model Exchange instance of `info`'s model, if it provides Model Exchange (its row's
/// `new_model_exchange`).
pub fn instantiate_model_exchange(
    info: &'static ModelInfo,
    log: Logger,
    res: Option<PathBuf>,
) -> Option<Box<dyn Component>> {
    MODELS
        .iter()
        .find(|p| p.info.model_identifier == info.model_identifier)
        .and_then(|p| p.new_model_exchange)
        .map(|new| new(log, res))
}

#[cfg(test)]
mod tests {
    use super::MODELS;

    /// Every array view names existing scalars that agree in everything but their name, value
    /// reference and description, and its value reference is unique in the model (FMI 3.0 value
    /// references are unique across types).
    #[test]
    fn array_views_are_consistent() {
        for p in MODELS {
            let info = p.info;
            for a in info.arrays {
                let els = info.elements(a);
                assert_eq!(els.len(), a.elements.len(), "{}: unknown element", a.name);
                assert!(!els.is_empty(), "{}", a.name);
                let e0 = els[0];
                for e in &els {
                    assert_eq!(
                        (
                            e.ty,
                            e.causality,
                            e.variability,
                            e.initial,
                            e.unit,
                            e.min,
                            e.max
                        ),
                        (
                            e0.ty,
                            e0.causality,
                            e0.variability,
                            e0.initial,
                            e0.unit,
                            e0.min,
                            e0.max
                        ),
                        "{}: {} differs from {}",
                        a.name,
                        e.name,
                        e0.name
                    );
                }
                assert!(
                    info.variable(a.name).is_none(),
                    "{} is also a scalar",
                    a.name
                );
                assert!(
                    info.variables.iter().all(|v| v.vr != a.vr)
                        && info.arrays.iter().filter(|b| b.vr == a.vr).count() == 1,
                    "{}: value reference {} is taken",
                    a.name,
                    a.vr
                );
            }
            assert!(info.instantiation_token() != info.guid());
        }
    }

    /// A model has a Model Exchange constructor exactly when its description declares
    /// `<ModelExchange>`, and the instance it makes is of that model.
    #[test]
    fn model_exchange_constructors_match_the_descriptions() {
        for p in MODELS {
            assert_eq!(
                p.new_model_exchange.is_some(),
                p.info.model_exchange.is_some(),
                "{}",
                p.info.model_name
            );
            if let Some(new) = p.new_model_exchange {
                let log = super::Logger::new(None, std::ptr::null_mut(), "t", &[], false);
                let i = new(log, None);
                assert_eq!(i.info().model_identifier, p.info.model_identifier);
                assert!(i.capabilities().can_get_and_set_fmu_state);
            }
        }
    }

    /// Value references are unique across types, as FMI 3.0 requires (FMI 2.0 only per type):
    /// the one table serves both versions with the same numbers.
    #[test]
    fn value_references_are_unique_across_types() {
        for p in MODELS {
            let mut seen = std::collections::HashMap::new();
            for v in p.info.variables {
                if let Some(other) = seen.insert(v.vr, v.name) {
                    panic!(
                        "{}: {} and {} share vr {}",
                        p.info.model_name, other, v.name, v.vr
                    );
                }
            }
        }
    }
}
