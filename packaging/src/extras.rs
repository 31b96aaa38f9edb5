//! Steps of the main job and the tests that need more than cargo and the venv: the small design
//! sweep on Dask (`examples/sweep.py`) and the second importer (the `fmi` crate, whose bindgen
//! build needs libclang, installed here from Debian's packages when missing).

use crate::{Res, cargo, root, run};
use std::path::Path;
use std::process::{Command, Stdio};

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
    ensure_libclang()?;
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

/// Debian's libclang-dev (bindgen loads libclang), installed quietly when it is not.
fn ensure_libclang() -> Res<()> {
    let installed = Command::new("dpkg-query")
        .args(["-W", "-f=${Status}", "libclang-dev"])
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("install ok installed"));
    if installed {
        return Ok(());
    }
    println!("xtask: installing libclang-dev (the fmi crate's bindgen build needs libclang)");
    let apt = |args: &[&str]| {
        Command::new("apt-get")
            .args(args)
            .env("DEBIAN_FRONTEND", "noninteractive")
            .stdout(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
    };
    let install = [
        "install",
        "-y",
        "-qq",
        "--no-install-recommends",
        "libclang-dev",
    ];
    if apt(&install) || (apt(&["update", "-qq"]) && apt(&install)) {
        Ok(())
    } else {
        Err(
            "libclang-dev is not installed and `apt-get install libclang-dev` failed \
             (run it as root, or install libclang another way)"
                .into(),
        )
    }
}
