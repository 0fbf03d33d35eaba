//! docs/claims-file.md documents every symbol a claims file may use: each family of the
//! registry, by its first entry and (a derived vector or matrix) its name, appears in it (so a new quantity cannot be added
//! without its documentation).

#[test]
fn every_registry_symbol_is_documented() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/claims-file.md");
    let doc = std::fs::read_to_string(&path).expect("docs/claims-file.md");
    let reg = ledger::registry::Registry::get();
    let mut missing = Vec::new();
    for f in reg.families() {
        let first = reg.name(f.offset);
        let last = reg.name(f.offset + f.rows * f.cols - 1);
        // Every family is named in the doc by its first entry (`M11`..`M55`, `m1`..`m5`); a
        // derived vector or matrix, which a claim may name as its target, also by the family.
        let named = |s: &str| doc.contains(&format!("`{s}`"));
        let derived = reg.kind(f.offset) == ledger::registry::Kind::Derived;
        let documented = named(first) && (f.rows * f.cols == 1 || !derived || named(&f.name));
        if !documented {
            missing.push(format!("{} ({first}..{last})", f.name));
        }
    }
    assert!(
        missing.is_empty(),
        "not in docs/claims-file.md: {missing:?}"
    );
}

/// The robot-file vocabulary is documented too: every family of the shipped robots'
/// registries is named in docs/claims-file.md by its family name, except the file's own
/// parameters and points, which are documented by their pattern (`<point>`, `J_<point>`).
#[test]
fn every_robot_vocabulary_family_is_documented() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let doc = std::fs::read_to_string(root.join("docs/claims-file.md")).expect("docs");
    assert!(doc.contains("`<point>`") && doc.contains("`J_<point>`"));
    let mut missing = Vec::new();
    for file in ["compass-gait.toml", "rabbit.toml"] {
        let spec = model::robot_file::load(root.join("robots").join(file)).expect("robot");
        let reg = ledger::registry::Registry::for_robot(&spec).expect("vocabulary");
        let points: Vec<String> = spec
            .points
            .iter()
            .filter_map(|p| ledger::robot::vocabulary::point_symbol(&p.name))
            .collect();
        for f in reg.families() {
            let own = spec.parameters.iter().any(|p| p.name == f.name)
                || points
                    .iter()
                    .any(|p| f.name == *p || f.name == format!("J_{p}"));
            if !own && !doc.contains(&format!("`{}`", f.name)) {
                missing.push(format!("{file}: {}", f.name));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "not in docs/claims-file.md: {missing:?}"
    );
}
