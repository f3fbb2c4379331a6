//! `simulate --outputs`: which of the FMU's outputs go into the CSV, by the names of the one
//! variable table (`src/fmi/fullcar_table.rs`), valued from the library's [`Outputs`].

use crate::fmi::fullcar_table::{Signal, FULLCAR_OUTPUTS};
use crate::sim::{Outputs, Simulator};

/// The paper's Figure 2 signals, the default selection.
pub const DEFAULT: &str = "seat.z,body.z,seat.a,body.a";

/// One CSV column: an FMU output.
#[derive(Debug, Clone, Copy)]
pub struct Column {
    /// The FMU output name, e.g. `seat.a`.
    pub name: &'static str,
    /// Its unit ("" for none).
    pub unit: &'static str,
    /// Its description in the variable table (a figure's panel title).
    pub description: &'static str,
    signal: Signal,
}

impl Column {
    /// The column's value in `o`, the outputs of `sim` (Integer outputs as f64).
    pub fn value(&self, o: &Outputs, sim: &Simulator) -> f64 {
        self.signal
            .value(o, sim.lift_off(), sim.trade_offs().as_ref())
    }
}

/// Every FMU output, in table order.
pub fn all() -> Vec<Column> {
    FULLCAR_OUTPUTS
        .iter()
        .map(|row| Column {
            name: row.var.name,
            unit: row.var.unit,
            description: row.var.description,
            signal: row.read,
        })
        .collect()
}

/// Parses `--outputs`: `all` or a comma-separated list of FMU output names (in the order given,
/// each once); an unknown name is an error listing the valid ones.
pub fn parse(spec: &str) -> Result<Vec<Column>, String> {
    let table = all();
    if spec.trim() == "all" {
        return Ok(table);
    }
    let mut cols: Vec<Column> = Vec::new();
    for name in spec.split(',').map(str::trim) {
        let Some(c) = table.iter().find(|c| c.name == name) else {
            let valid: Vec<&str> = table.iter().map(|c| c.name).collect();
            return Err(format!(
                "--outputs: '{name}' is not an output of FullCar; valid: all or a comma list of {}",
                valid.join(", ")
            ));
        };
        if cols.iter().any(|k| k.name == c.name) {
            return Err(format!("--outputs: '{name}' is given twice"));
        }
        cols.push(*c);
    }
    Ok(cols)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_is_the_table_and_lists_parse_in_order() {
        let a = parse("all").unwrap();
        assert_eq!(
            a.len(),
            FULLCAR_OUTPUTS.len(),
            "every output of the table, the Integer one too"
        );
        assert!(a.iter().any(|c| c.name == "tire.lift_off_count"));
        assert_eq!(a[0].name, "seat.z");
        let d = parse(DEFAULT).unwrap();
        let names: Vec<&str> = d.iter().map(|c| c.name).collect();
        assert_eq!(names, ["seat.z", "body.z", "seat.a", "body.a"]);
        let o = Outputs {
            body_a: 2.5,
            tire_force: [0.0, 7.0, 0.0, 0.0],
            ..Outputs::default()
        };
        let sim = Simulator::new(crate::sim::SimConfig::default()).unwrap();
        let c = parse("tire_fl.force, body.a, tire.lift_off_count").unwrap();
        assert_eq!(
            (
                c[0].value(&o, &sim),
                c[1].value(&o, &sim),
                c[2].value(&o, &sim)
            ),
            (7.0, 2.5, 0.0)
        );
        assert_eq!(c[0].unit, "N");
    }

    #[test]
    fn unknown_and_repeated_names_are_refused() {
        let e = parse("seat.z,seat_a").unwrap_err();
        assert!(
            e.contains("'seat_a'") && e.contains("seat.a, body.z"),
            "{e}"
        );
        assert!(parse("seat.z,seat.z").is_err());
        assert!(parse("").is_err());
    }
}
