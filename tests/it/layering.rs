//! The layering of ARCHITECTURE.md holds: no module of the library names a module above it in
//! the chain the invariant lists (unit tests aside), so there is no import cycle between them.
//!
//! The order is read from ARCHITECTURE.md itself (the backticked names of the line "Nothing
//! points up the chain …"), so the document and the check cannot drift; every `crate::<module>`
//! path in the code of `src/<module>/**` and `src/<module>.rs` (comments and the `#[cfg(test)]`
//! tail of a file left out) must name the module itself or one below it.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The layers, lowest first, as ARCHITECTURE.md lists them.
fn layers() -> Vec<String> {
    let doc = std::fs::read_to_string(root().join("ARCHITECTURE.md")).unwrap();
    let line = doc
        .lines()
        .find(|l| l.contains("Nothing points up the chain"))
        .expect("ARCHITECTURE.md states the layering invariant");
    let chain = line.split(" (").next().unwrap_or(line);
    chain
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// The Rust files of module `m`: `src/m.rs` and everything under `src/m/`.
fn files_of(m: &str) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let file = root().join("src").join(format!("{m}.rs"));
    if file.exists() {
        out.push(file);
    }
    let mut stack = vec![root().join("src").join(m)];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The code of a file without comments and without its unit tests (everything from the first
/// `#[cfg(test)]` on: the project keeps them at the bottom).
fn code(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("#[cfg(test)]") {
            break;
        }
        if t.starts_with("//") {
            // Kept as an empty line, so that line numbers are the file's.
            out.push('\n');
            continue;
        }
        let no_comment = match line.find("//") {
            // NOTE: a `//` inside a string literal ends the scan of that line early, which can
            // only hide a path, never invent one.
            Some(k) => &line[..k],
            None => line,
        };
        out.push_str(no_comment);
        out.push('\n');
    }
    out
}

/// The arrows up the layers in `text` (module `m` at `rank`): `(line, target)`.
fn arrows_up(text: &str, rank: usize, layers: &[String]) -> Vec<(usize, String)> {
    let mut found = Vec::new();
    for (k, line) in code(text).lines().enumerate() {
        for (pos, _) in line.match_indices("crate::") {
            let rest = &line[pos + "crate::".len()..];
            let name: String = rest
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if let Some(r) = layers.iter().position(|l| *l == name)
                && r > rank
            {
                found.push((k + 1, name));
            }
        }
    }
    found
}

/// Every file of every layer, with its violations.
fn violations(layers: &[String]) -> Vec<String> {
    let mut bad = Vec::new();
    for (rank, m) in layers.iter().enumerate() {
        for f in files_of(m) {
            let text = std::fs::read_to_string(&f).unwrap();
            for (line, target) in arrows_up(&text, rank, layers) {
                let rel = f.strip_prefix(root()).unwrap_or(&f).display().to_string();
                bad.push(format!(
                    "{rel}:{line}: `{m}` names `{target}`, a layer above it"
                ));
            }
        }
    }
    bad
}

/// The one arrow up that is still there: `model::Data` owns kinematics' workspaces (issue 19
/// item 4: `Data` moves into `kinematics`). Any other arrow fails the test, and so does this
/// one's disappearance (remove it here then).
const KNOWN: &[(&str, &str)] = &[("src/model.rs", "kinematics")];

#[test]
fn no_module_names_a_layer_above_it() {
    let layers = layers();
    assert!(
        layers.len() >= 8 && layers.first().map(String::as_str) == Some("screw"),
        "the chain read from ARCHITECTURE.md: {layers:?}"
    );
    for m in &layers {
        assert!(
            !files_of(m).is_empty(),
            "ARCHITECTURE.md's layer `{m}` has no files under src/"
        );
    }
    let (known, bad): (Vec<String>, Vec<String>) = violations(&layers).into_iter().partition(|v| {
        KNOWN.iter().any(|(file, target)| {
            v.starts_with(&format!("{file}:")) && v.contains(&format!("names `{target}`"))
        })
    });
    assert!(bad.is_empty(), "arrows up the layers:\n{}", bad.join("\n"));
    assert!(
        !known.is_empty(),
        "the known arrow {KNOWN:?} is gone: remove it from KNOWN"
    );
}

/// The FMI layer names no module of the crate but the co-simulation core and the variable
/// tables (an FMI 3.0 layer beside it then needs nothing else either), and none of its files
/// passes 600 lines.
#[test]
fn fmi2_names_only_sim_and_variables_and_its_files_stay_short() {
    let layers = layers();
    let allowed = ["fmi2", "sim", "variables"];
    let mut bad = Vec::new();
    for f in files_of("fmi2") {
        let text = std::fs::read_to_string(&f).unwrap();
        let rel = f.strip_prefix(root()).unwrap_or(&f).display().to_string();
        let lines = text.lines().count();
        if lines > 600 {
            bad.push(format!("{rel}: {lines} lines"));
        }
        for (k, line) in code(&text).lines().enumerate() {
            for (pos, _) in line.match_indices("crate::") {
                let name: String = line[pos + 7..]
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                let module = layers.contains(&name) || !files_of(&name).is_empty();
                if module && !allowed.contains(&name.as_str()) {
                    bad.push(format!("{rel}:{}: names `{name}`", k + 1));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn the_check_sees_an_arrow_up_and_ignores_comments_and_unit_tests() {
    let layers: Vec<String> = ["screw", "graph", "model"].map(String::from).to_vec();
    let up = "use crate::screw::Twist;\nfn f() -> crate::model::Model { todo!() }\n";
    assert_eq!(arrows_up(up, 1, &layers), vec![(2, "model".to_string())]);
    let quiet = "/// See [`crate::model`].\nuse crate::screw::Twist; // crate::model\n\
                 #[cfg(test)]\nmod tests { use crate::model::Model; }\n";
    assert!(arrows_up(quiet, 1, &layers).is_empty());
    // A nested path of the same module and a name that is no layer are not arrows.
    let own = "use crate::graph::Body;\nuse crate::parameters;\n";
    assert!(arrows_up(own, 1, &layers).is_empty());
    assert!(Path::new(&root()).join("ARCHITECTURE.md").exists());
}
