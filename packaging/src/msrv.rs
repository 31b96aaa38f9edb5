//! The Rust version a build needs: the highest `rust-version` in the FMU library's dependency
//! tree for a target (normal and build dependencies, as `cargo metadata` resolves them from
//! `Cargo.lock`), and the version a `rustc` reports. The win64 build is made by Debian's rustc,
//! whose version is whatever the machine's package lists gave (docs/packaging.md).

use crate::Res;
use serde::Deserialize;
use std::collections::{HashMap, HashSet};
use std::path::Path;
use std::process::Command;

/// A Rust release, `major.minor.patch` (a missing patch is 0).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Version(pub u32, pub u32, pub u32);

impl Version {
    /// `1.89`, `1.89.0`; anything after the numbers (`-beta`, `+dfsg`) is ignored.
    pub fn parse(s: &str) -> Option<Version> {
        let core = s
            .trim()
            .split(|c: char| !(c.is_ascii_digit() || c == '.'))
            .next()?;
        let mut parts = core.split('.').map(str::parse::<u32>);
        let major = parts.next()?.ok()?;
        let minor = parts.next()?.ok()?;
        let patch = match parts.next() {
            Some(p) => p.ok()?,
            None => 0,
        };
        parts
            .next()
            .is_none()
            .then_some(Version(major, minor, patch))
    }
}

impl std::fmt::Display for Version {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}.{}", self.0, self.1, self.2)
    }
}

/// What a build needs: the version and the package that asks for it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Needed {
    /// The highest `rust-version` in the tree.
    pub version: Version,
    /// `name version` of a package that declares it.
    pub by: String,
}

#[derive(Deserialize)]
struct Metadata {
    packages: Vec<Package>,
    resolve: Resolve,
}

#[derive(Deserialize)]
struct Package {
    id: String,
    name: String,
    version: String,
    rust_version: Option<String>,
}

#[derive(Deserialize)]
struct Resolve {
    nodes: Vec<Node>,
}

#[derive(Deserialize)]
struct Node {
    id: String,
    deps: Vec<NodeDep>,
}

#[derive(Deserialize)]
struct NodeDep {
    pkg: String,
    dep_kinds: Vec<DepKind>,
}

#[derive(Deserialize)]
struct DepKind {
    kind: Option<String>,
}

/// The highest `rust-version` among `root_package` and what it depends on to build (not its
/// dev-dependencies), in `cargo metadata --format-version 1` output.
fn needed_in(metadata_json: &str, root_package: &str) -> Res<Needed> {
    let m: Metadata = serde_json::from_str(metadata_json)
        .map_err(|e| format!("cargo metadata: unexpected output: {e}"))?;
    let packages: HashMap<&str, &Package> = m.packages.iter().map(|p| (p.id.as_str(), p)).collect();
    let nodes: HashMap<&str, &Node> = m.resolve.nodes.iter().map(|n| (n.id.as_str(), n)).collect();
    let root = m
        .packages
        .iter()
        .find(|p| p.name == root_package)
        .ok_or_else(|| format!("cargo metadata: no package {root_package}"))?;
    let mut seen = HashSet::new();
    let mut stack = vec![root.id.as_str()];
    let mut best: Option<Needed> = None;
    while let Some(id) = stack.pop() {
        if !seen.insert(id) {
            continue;
        }
        if let Some(p) = packages.get(id)
            && let Some(v) = p.rust_version.as_deref().and_then(Version::parse)
            && best.as_ref().is_none_or(|b| v > b.version)
        {
            best = Some(Needed {
                version: v,
                by: format!("{} {}", p.name, p.version),
            });
        }
        let Some(node) = nodes.get(id) else { continue };
        for d in &node.deps {
            if d.dep_kinds.iter().any(|k| k.kind.as_deref() != Some("dev")) {
                stack.push(d.pkg.as_str());
            }
        }
    }
    best.ok_or_else(|| format!("no rust-version in {root_package}'s dependency tree"))
}

/// What the FMU library (`screwfmu`) needs to build for `target`, from the workspace at `root`
/// (its `Cargo.lock`, `--locked`), with the cargo that runs the xtask.
pub fn needed(root: &Path, target: &str) -> Res<Needed> {
    let out = crate::cargo()
        .args(["metadata", "--format-version", "1", "--locked"])
        .args(["--filter-platform", target, "--manifest-path"])
        .arg(root.join("Cargo.toml"))
        .output()
        .map_err(|e| format!("cargo metadata: cannot start: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cargo metadata failed: {}",
            String::from_utf8_lossy(&out.stderr)
                .lines()
                .next()
                .unwrap_or("")
        ));
    }
    needed_in(&String::from_utf8_lossy(&out.stdout), "screwfmu")
}

/// The version `rustc --version` reports (`rustc 1.85.0 (4d91de4e4 2025-02-17) ...`).
pub fn rustc_version(rustc: &Path) -> Res<Version> {
    let out = Command::new(rustc)
        .arg("--version")
        .output()
        .map_err(|e| format!("{}: cannot start: {e}", rustc.display()))?;
    let text = String::from_utf8_lossy(&out.stdout);
    text.split_whitespace()
        .nth(1)
        .and_then(Version::parse)
        .ok_or_else(|| {
            format!(
                "{} --version: unexpected {:?}",
                rustc.display(),
                text.trim()
            )
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn versions_parse_and_order_numerically() {
        assert_eq!(Version::parse("1.89"), Some(Version(1, 89, 0)));
        assert_eq!(Version::parse("1.85.0"), Some(Version(1, 85, 0)));
        assert_eq!(Version::parse("1.96.0-beta.1"), Some(Version(1, 96, 0)));
        assert_eq!(Version::parse("1.85.0+dfsg3"), Some(Version(1, 85, 0)));
        assert_eq!(Version::parse("1"), None);
        assert_eq!(Version::parse("x.y"), None);
        // Numeric, not textual: 1.9 < 1.85 < 1.89 < 1.100.
        assert!(Version(1, 9, 0) < Version(1, 85, 0));
        assert!(Version::parse("1.85.0") < Version::parse("1.89"));
        assert!(Version::parse("1.89") < Version::parse("1.100"));
        assert_eq!(Version(1, 89, 0).to_string(), "1.89.0");
    }

    /// A root with a normal dependency (1.80), a build dependency's dependency (1.89) and a
    /// dev-dependency (1.99): the build needs 1.89, the dev-dependency does not count.
    #[test]
    fn the_highest_rust_version_of_the_build_tree_counts_and_dev_dependencies_do_not() {
        let json = r#"{
          "packages": [
            {"id": "r", "name": "screwfmu", "version": "0.1.0", "rust_version": "1.85"},
            {"id": "a", "name": "a", "version": "1.0.0", "rust_version": "1.80"},
            {"id": "b", "name": "b", "version": "2.0.0", "rust_version": null},
            {"id": "c", "name": "c", "version": "3.1.4", "rust_version": "1.89"},
            {"id": "d", "name": "d", "version": "0.9.0", "rust_version": "1.99"}
          ],
          "resolve": {"nodes": [
            {"id": "r", "deps": [
              {"pkg": "a", "dep_kinds": [{"kind": null}]},
              {"pkg": "b", "dep_kinds": [{"kind": "build"}]},
              {"pkg": "d", "dep_kinds": [{"kind": "dev"}]}]},
            {"id": "a", "deps": []},
            {"id": "b", "deps": [{"pkg": "c", "dep_kinds": [{"kind": null}]}]},
            {"id": "c", "deps": [{"pkg": "a", "dep_kinds": [{"kind": null}]}]},
            {"id": "d", "deps": []}
          ]}
        }"#;
        let n = needed_in(json, "screwfmu").unwrap();
        assert_eq!(n.version, Version(1, 89, 0));
        assert_eq!(n.by, "c 3.1.4");
        assert!(
            needed_in(json, "nope")
                .unwrap_err()
                .contains("no package nope")
        );
    }

    /// The workspace's own tree, as cargo resolves it for the win64 target: at least the
    /// library's own `rust-version`, and it names a package of the tree.
    #[test]
    fn the_workspace_needs_at_least_its_own_rust_version() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let n = needed(root, "x86_64-pc-windows-gnu").unwrap();
        let manifest = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
        let own = manifest
            .lines()
            .find_map(|l| l.strip_prefix("rust-version = "))
            .and_then(|v| Version::parse(v.trim_matches('"')))
            .unwrap();
        assert!(n.version >= own, "{n:?} < {own}");
        assert!(!n.by.is_empty());
    }
}
