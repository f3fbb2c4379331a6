//! CONTRIBUTING.md's "Adding a variable" worked example is a row the current table takes: its
//! field names are those of `fmi::schema::Row`, and the constructors, the initial dependency and
//! the `Outputs` fields it names exist in the code.

use std::path::Path;

fn read(p: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(p)).unwrap()
}

/// The example row: the first `Output {` line of the rust block after "## Adding a variable".
fn example_row() -> String {
    let doc = read("CONTRIBUTING.md");
    let section = &doc[doc.find("## Adding a variable").expect("the section")..];
    section
        .lines()
        .find(|l| l.trim_start().starts_with("Output {"))
        .expect("an Output row in the section")
        .to_string()
}

/// Names followed by `:` at the outermost brace level of `row` (the struct fields it sets).
fn fields(row: &str) -> Vec<String> {
    let (mut depth, mut paren, mut word, mut out) = (0, 0, String::new(), Vec::new());
    let chars: Vec<char> = row.chars().collect();
    for (i, &c) in chars.iter().enumerate() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            '(' => paren += 1,
            ')' => paren -= 1,
            _ => {}
        }
        if c.is_alphanumeric() || c == '_' {
            word.push(c);
        } else {
            if c == ':'
                && depth == 1
                && paren == 0
                && chars.get(i + 1) != Some(&':')
                && !word.is_empty()
            {
                out.push(word.clone());
            }
            word.clear();
        }
    }
    out
}

#[test]
fn the_adding_a_variable_example_uses_the_current_row_fields() {
    let row = example_row();
    let schema = read("src/fmi/schema.rs");
    let def = &schema[schema.find("pub struct Row<").expect("struct Row")..];
    let def = &def[..def.find("\n}").unwrap()];
    let want: Vec<String> = def
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub "))
        .filter_map(|l| l.split(':').next())
        .filter(|n| !n.contains(' '))
        .map(str::to_string)
        .collect();
    assert_eq!(fields(&row), want, "CONTRIBUTING example: {row}");

    let table = read("src/fmi/fullcar_table.rs");
    for name in [
        "real_output(",
        ".initial(INIT_DISPLACEMENT)",
        "Signal::Field(|o|",
    ] {
        assert!(row.contains(name), "the example no longer shows {name}");
        assert!(
            table.contains(name),
            "{name} is in CONTRIBUTING but not in the table"
        );
    }
    let outputs = read("src/sim/outputs.rs");
    for field in ["seat_z", "seat_mount_z"] {
        assert!(row.contains(&format!("o.{field}")));
        assert!(
            outputs.contains(&format!("pub {field}: f64")),
            "Outputs::{field}"
        );
    }
}
