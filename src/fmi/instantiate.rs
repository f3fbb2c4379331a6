//! Creating an instance, the same for FMI 2.0 (fmi2Instantiate) and FMI 3.0
//! (fmi3InstantiateModelExchange, fmi3InstantiateCoSimulation): the checks of the instance name
//! and the interface, the model lookup, the logger and the instance, in safe Rust. Each version's
//! export reads its C arguments and says how its model is found and its logger made; the order of
//! the checks and their messages are this one function's.

use super::instance::Component;
use super::logger::Logger;
use super::registry;
use super::schema::ModelInfo;
use crate::fmi::fmi2::types::FMI2_ERROR;
use std::path::PathBuf;

/// Which interface the host instantiates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// The FMU integrates (fmi2CoSimulation, fmi3InstantiateCoSimulation).
    CoSimulation,
    /// The host integrates (fmi2ModelExchange, fmi3InstantiateModelExchange).
    ModelExchange,
}

/// Log categories of a logger made before the model is known.
pub type Categories = &'static [(&'static str, &'static str)];

/// What the host asked for, as read from the C arguments (`Err`: why an argument is unusable).
pub struct Request<'a> {
    /// The C function, for the messages (`fmi2Instantiate`, ...).
    pub func: &'a str,
    /// instanceName.
    pub name: Result<String, String>,
    /// The interface (FMI 2.0's fmuType may name none).
    pub interface: Result<Interface, String>,
    /// loggingOn.
    pub logging_on: bool,
}

/// Creates the instance, or logs why not through the host's logger (status Error, the message
/// prefixed with `func`) and returns `None`. `model` finds the model by the GUID or
/// instantiationToken, `logger` makes a logger (instance name, categories, logging on), and
/// `resources` reads the resources location (it may log through the instance's logger).
pub fn instantiate(
    req: Request<'_>,
    model: impl FnOnce() -> Result<&'static ModelInfo, String>,
    logger: impl Fn(&str, Categories, bool) -> Logger,
    resources: impl FnOnce(&Logger) -> Option<PathBuf>,
) -> Option<Box<dyn Component>> {
    let early = logger(req.name.as_deref().unwrap_or_default(), &[], false);
    let fail = |m: String| {
        early.status(FMI2_ERROR, &format!("{}: {m}", req.func));
        None
    };
    let name = match req.name {
        Err(e) => return fail(e),
        Ok(n) if n.trim().is_empty() => return fail("instanceName is empty".into()),
        Ok(n) => n,
    };
    let interface = match req.interface {
        Ok(i) => i,
        Err(e) => return fail(e),
    };
    let info = match model() {
        Ok(i) => i,
        Err(e) => return fail(e),
    };
    let log = logger(&name, info.log_categories, req.logging_on);
    let dir = resources(&log);
    match interface {
        Interface::CoSimulation => registry::instantiate(info, log, dir),
        Interface::ModelExchange => {
            registry::instantiate_model_exchange(info, log, dir).or_else(|| {
                fail(format!(
                    "{} provides Co-Simulation only (no <ModelExchange> in its \
                     modelDescription.xml)",
                    info.model_name
                ))
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::FULLCAR_INFO;

    fn request(name: &str, interface: Interface) -> Request<'static> {
        Request {
            func: "test",
            name: Ok(name.into()),
            interface: Ok(interface),
            logging_on: false,
        }
    }

    fn make(req: Request<'_>, info: &'static ModelInfo) -> Option<Box<dyn Component>> {
        instantiate(
            req,
            || Ok(info),
            |n, c, on| Logger::new(None, std::ptr::null_mut(), n, c, on),
            |_| None,
        )
    }

    /// A blank instance name is refused for both versions alike (FMI 2.0 once accepted one of
    /// spaces); each interface makes its instance; Comfort has no Model Exchange.
    #[test]
    fn one_set_of_checks_for_every_version() {
        for name in ["", "  ", "\t"] {
            assert!(make(request(name, Interface::CoSimulation), &FULLCAR_INFO).is_none());
        }
        let cs = make(request("a", Interface::CoSimulation), &FULLCAR_INFO).unwrap();
        let me = make(request("a", Interface::ModelExchange), &FULLCAR_INFO).unwrap();
        assert!(cs.capabilities().can_interpolate_inputs);
        assert!(!me.capabilities().can_interpolate_inputs);
        let comfort = &crate::fmi::companion_tables::COMFORT_INFO;
        assert!(make(request("a", Interface::ModelExchange), comfort).is_none());
        assert!(make(request("a", Interface::CoSimulation), comfort).is_some());
        let bad = Request {
            interface: Err("fmuType".into()),
            ..request("a", Interface::CoSimulation)
        };
        assert!(make(bad, &FULLCAR_INFO).is_none());
    }
}
