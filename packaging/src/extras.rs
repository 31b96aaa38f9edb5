//! Steps of the main job and the tests that need more than cargo and the venv: the small design
//! sweep on Dask (`examples/sweep.py`) and the second importer (the `fmi` crate, whose bindgen
//! build needs libclang, installed here from Debian's packages when missing).

use crate::{Res, cargo, root, run};
use std::path::Path;
use std::process::Command;

/// The main job's sweep: 4 preloads x 2 dampings on a LocalCluster (workers = cores), coarse
/// steps and 50 s runs (every point latches by then, the slowest at 44 s): under a minute on 2
/// cores (BENCHMARKS.md).
const SMALL_SWEEP: &[&str] = &[
    "--preload",
    "0.6,1.0,1.4,1.8",
    "--damping",
    "1,2",
    "--coulomb",
    "0",
    "--step",
    "0.05",
    "--stop",
    "50",
];

/// `examples/sweep.py` with SMALL_SWEEP into `out/sweep/`.
pub fn small_sweep(py: &Path) -> Res<()> {
    run(
        Command::new(py)
            .arg(root().join("examples/sweep.py"))
            .args(SMALL_SWEEP)
            .arg("--out")
            .arg(root().join("out/sweep")),
        "examples/sweep.py (a small design sweep on Dask)",
    )
}

/// The crate that runs the packaged FMUs through the `fmi` crate: its own workspace, so that
/// `cargo test --workspace` never needs libclang.
const FMI_CRATE: &str = "tests/fmi-crate/Cargo.toml";

/// fmt, clippy and the tests of the `fmi`-crate importer (after `cargo xtask fmu`), in
/// `target/fmi-crate`.
pub fn fmi_crate_tests() -> Res<()> {
    // bindgen loads libclang: Debian's libclang-dev, from refreshed lists when missing.
    crate::apt::require(&["libclang-dev"], "the fmi crate's bindgen build")?;
    let target = root().join("target/fmi-crate");
    let manifest = root().join(FMI_CRATE);
    run(
        cargo()
            .args(["fmt", "--check", "--manifest-path"])
            .arg(&manifest),
        "cargo fmt --check (tests/fmi-crate)",
    )?;
    for (args, what) in [
        (
            &["clippy", "--all-targets", "--locked"][..],
            "cargo clippy (tests/fmi-crate)",
        ),
        (
            &["test", "--locked"][..],
            "cargo test (tests/fmi-crate: the FMUs through the fmi crate)",
        ),
    ] {
        let mut cmd = cargo();
        cmd.args(args)
            .arg("--manifest-path")
            .arg(&manifest)
            .env("CARGO_TARGET_DIR", &target);
        if args[0] == "clippy" {
            cmd.args(["--", "-D", "warnings"]);
        }
        run(&mut cmd, what)?;
    }
    Ok(())
}
