//! The xtask (`cargo xtask …`, alias in `.cargo/config.toml`):
//!
//! - `cargo xtask fmu [--hoop-n N | --mechanism FILE [--out PATH]] [--platforms linux64,win64]`:
//!   release-builds the one FMU binary of each platform (it serves every model, choosing by the
//!   `resources/model.toml` or `resources/mechanism.toml` of the FMU it sits in) and zips them
//!   deterministically into each FMU with its `modelDescription.xml` (rendered from the rlib: the
//!   same string as the committed file), its resources, `documentation/index.html` (with the 3D
//!   view) and `model.png`, into `target/fmu/<modelIdentifier>.fmu`; the binaries without their
//!   debug info, which stays in `target/` (modules `strip`, `win64`: the win64 DLL when its
//!   toolchain is installed, else a one-line note; `--platforms` makes the listed ones required).
//! - `cargo xtask run`: the README's main job: the FMUs, the CLI's default deployments into
//!   `out/`, each FMU's default experiment through fmpy into `out/fmu/` (CSV and SVG plots), and
//!   the torque-driven example `examples/torque_deployment.py` into `out/torque/`, and the
//!   attitude-coupling example `examples/attitude_coupling.py` (hoop on the spacecraft bus, both
//!   drives) into `out/coupling/`; each FMU's page with its 3D view goes to `out/view/`; and a
//!   small design sweep on Dask (`examples/sweep.py`) into `out/sweep/`. It installs the win64
//!   toolchain as the tests do (module `win64`), so the product has both binaries.
//! - `cargo xtask test`: fmt, clippy, the FMUs, `cargo test --workspace`, the memory harness
//!   `tests/memcheck.rs` under valgrind, the Python venv, Debian's Chromium when missing (the
//!   browser test) and `pytest tests/python` (with the call-sequence fuzzer on every packaged
//!   FMU), and the second importer's tests (`tests/fmi-crate`, the `fmi` crate; libclang-dev
//!   installed when missing).
//! - `cargo xtask fmi-crate`: those last tests alone (after `cargo xtask fmu`).
//! - `cargo xtask test` ends with the Windows leg (module `wine`: the win64 binaries under Wine
//!   with Windows fmpy, `tests/windows`), or says in one line why it skipped it;
//!   `cargo xtask test-windows` runs that leg alone.
//!
//! What the tasks install comes from refreshed package lists and is checked (modules `apt`,
//! `msrv`; docs/packaging.md). Every failure ends the task with a one-line message and a
//! non-zero exit code: 2 for bad arguments or a mechanism file that does not read, 1 otherwise.

mod apt;
mod doc;
mod extras;
mod msrv;
mod strip;
mod win64;
mod wine;

use screwfmu::fmi2::unit::{Served, Table};
use screwfmu::sim::{DEFAULT_HOOP_SIDES, Mechanism, MechanismKind};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

type Res<T> = Result<T, String>;

/// The workspace the xtask runs in: the parent of the `packaging` manifest that cargo names at
/// run time (`cargo run` sets `CARGO_MANIFEST_DIR` for the program), so that a copied or moved
/// checkout, whose xtask binary cargo does not rebuild, packages into itself; the path it was
/// built at only when it runs outside cargo.
fn root() -> PathBuf {
    workspace_root(
        std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from),
        Path::new(env!("CARGO_MANIFEST_DIR")),
    )
}

/// [`root`] from the run-time manifest directory (if any) and the build-time one: the first
/// whose parent holds this workspace's `packaging/Cargo.toml`.
fn workspace_root(run_time: Option<PathBuf>, build_time: &Path) -> PathBuf {
    run_time
        .iter()
        .map(PathBuf::as_path)
        .chain([build_time])
        .filter_map(Path::parent)
        .find(|w| w.join("packaging/Cargo.toml").is_file() && w.join("Cargo.toml").is_file())
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// How a task failed, as the CLI's exit codes say (docs/cli.md): bad arguments or input (a
/// mechanism file that does not read) are 2, a failed build or test is 1.
enum Failure {
    /// Exit 2: the command line or a file it names.
    Usage(String),
    /// Exit 1: the task ran and failed.
    Task(String),
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let task = |r: Res<()>| r.map_err(Failure::Task);
    let r = match args.first().map(String::as_str) {
        Some("fmu") => fmu_command(&args[1..]),
        Some("run") => task(run_main_job()),
        Some("test") => task(run_tests()),
        Some("test-windows") => task(run_windows_tests()),
        Some("fmi-crate") => task(extras::fmi_crate_tests()),
        _ => Err(Failure::Usage(
            "usage: cargo xtask fmu [--hoop-n N | --mechanism FILE [--out PATH]] \
             [--platforms linux64,win64] | run | test | test-windows | fmi-crate"
                .into(),
        )),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Usage(e)) => {
            eprintln!("xtask: {e}");
            ExitCode::from(2)
        }
        Err(Failure::Task(e)) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

/// `cargo xtask fmu …`: the options and a mechanism file are read and checked before anything
/// is built, so a mistake in either is one line and exit 2 at once, not after a cold build.
fn fmu_command(args: &[String]) -> Result<(), Failure> {
    let o = parse_fmu_options(args).map_err(Failure::Usage)?;
    match &o.mechanism {
        Some(file) => {
            let (bytes, mech) = read_file_mechanism(file).map_err(Failure::Usage)?;
            let binaries = fmu_binaries(o.platforms).map_err(Failure::Task)?;
            package_file_fmu_read(bytes, mech, o.out.as_deref(), &binaries)
                .map(|_| ())
                .map_err(Failure::Task)
        }
        None => build_fmus(&o).map(|_| ()).map_err(Failure::Task),
    }
}

/// Packaging options.
#[derive(Clone, Debug, Default)]
struct FmuOptions {
    /// N of the double hoop (None = the default, 12).
    hoop_n: Option<u32>,
    /// A mechanism file (SPEC §5) to package instead of the built-in FMUs.
    mechanism: Option<PathBuf>,
    /// Where to write the mechanism file's FMU (default `target/fmu/<name>.fmu`).
    out: Option<PathBuf>,
    /// The binaries to build (`--platforms`).
    platforms: win64::Platforms,
}

fn parse_fmu_options(args: &[String]) -> Res<FmuOptions> {
    let mut o = FmuOptions::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--hoop-n" => {
                let v = it.next().ok_or("--hoop-n needs a value")?;
                let n: u32 = v
                    .parse()
                    .map_err(|_| format!("--hoop-n {v}: not a whole number"))?;
                if n < 3 {
                    return Err(format!("--hoop-n {n}: the hoop needs N >= 3"));
                }
                o.hoop_n = Some(n);
            }
            "--mechanism" => {
                let v = it.next().ok_or("--mechanism needs a file")?;
                o.mechanism = Some(PathBuf::from(v));
            }
            "--out" => {
                let v = it.next().ok_or("--out needs a path")?;
                o.out = Some(PathBuf::from(v));
            }
            "--platforms" => {
                let v = it
                    .next()
                    .ok_or("--platforms needs a value: linux64,win64")?;
                o.platforms = win64::Platforms::parse(v)?;
            }
            other => return Err(format!("fmu: unknown option {other}")),
        }
    }
    if o.out.is_some() && o.mechanism.is_none() {
        return Err("fmu: --out is an option of --mechanism FILE".into());
    }
    if o.mechanism.is_some() && o.hoop_n.is_some() {
        return Err("fmu: --hoop-n and --mechanism exclude each other".into());
    }
    Ok(o)
}

/// The mechanisms to package with these options.
fn mechanisms(o: &FmuOptions) -> Vec<Mechanism> {
    MechanismKind::ALL
        .iter()
        .map(|&k| match (k, o.hoop_n) {
            (MechanismKind::DoubleHoop { .. }, Some(n)) => MechanismKind::DoubleHoop { n },
            _ => k,
        })
        .map(|k| k.mechanism())
        .collect()
}

/// Every FMU to package with these options: the mechanisms and the spacecraft bus.
fn units(o: &FmuOptions) -> Vec<Served> {
    mechanisms(o)
        .into_iter()
        .map(|m| Served::Mechanism(Box::new(m)))
        .chain([Served::Bus])
        .collect()
}

/// N of the hoop to build, or None for the other units.
fn hoop_n(t: &Table) -> Option<u32> {
    match t {
        Table::Mechanism(m) => match m.mechanism.kind() {
            Some(MechanismKind::DoubleHoop { n }) => Some(n),
            _ => None,
        },
        Table::Bus(_) => None,
    }
}

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}

fn run(cmd: &mut Command, what: &str) -> Res<()> {
    let status = cmd
        .current_dir(root())
        .status()
        .map_err(|e| format!("{what}: cannot start: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({status})"))
    }
}

fn build_fmus(o: &FmuOptions) -> Res<Vec<PathBuf>> {
    build_fmus_with(o, &fmu_binaries(o.platforms)?)
}

/// The one binary of each platform that every FMU carries.
struct Binaries {
    /// `binaries/linux64/<id>.so`, without debug info.
    linux64: Option<Vec<u8>>,
    /// `binaries/win64/<id>.dll`, stripped, its imports checked (module `win64`).
    win64: Option<Vec<u8>>,
}

/// The binaries of `platforms`: each built once, without debug info (kept beside it in
/// `target/`); win64 when its toolchain is present or asked for (module `win64`).
fn fmu_binaries(platforms: win64::Platforms) -> Res<Binaries> {
    let linux64 = match platforms.linux64() {
        true => Some(fmu_binary()?),
        false => None,
    };
    let win64 = platforms.dll(&root(), &reproducible_rustflags())?;
    Ok(Binaries { linux64, win64 })
}

/// The linux64 binary every FMU carries: built once, without debug info (kept beside it in
/// `target/`).
fn fmu_binary() -> Res<Vec<u8>> {
    let so = build_binary()?;
    let stripped = strip::strip_binary(&so)?;
    let binary = read_binary(&stripped.binary)?;
    println!(
        "xtask: the FMU binary without debug info: {} bytes (debug info in {})",
        binary.len(),
        stripped.debug.display()
    );
    Ok(binary)
}

/// [`build_fmus`] with the binaries already built.
fn build_fmus_with(o: &FmuOptions, binaries: &Binaries) -> Res<Vec<PathBuf>> {
    let out_dir = root().join("target/fmu");
    let mut fmus = Vec::new();
    for served in units(o) {
        let model_file = served.model_file();
        let table = served.table();
        let id = table.model_identifier().to_string();
        let default_options = hoop_n(&table).is_none_or(|n| n == DEFAULT_HOOP_SIDES);
        if default_options {
            let committed = root().join("modelDescription").join(format!("{id}.xml"));
            let on_disk = std::fs::read_to_string(&committed).unwrap_or_default();
            if on_disk != table.render() {
                return Err(format!(
                    "{} is stale: run UPDATE_EXPECT=1 cargo test --test it fmi2_golden",
                    committed.display()
                ));
            }
        }
        let resources = vec![(
            screwfmu::fmi2::unit::MODEL_FILE.to_string(),
            model_file.into_bytes(),
        )];
        let path = out_dir.join(format!("{id}.fmu"));
        package_fmu(&table, resources, binaries, &path)?;
        fmus.push(path);
    }
    Ok(fmus)
}

/// The example mechanism files, `examples/mechanisms/*.toml`, in name order.
fn example_files() -> Res<Vec<PathBuf>> {
    let dir = root().join("examples/mechanisms");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    Ok(files)
}

/// Every FMU `cargo xtask test` and `cargo xtask run` use: the built-ins and one per example
/// mechanism file, with one build of each platform's binary. Returns the FMUs with their
/// mechanisms (none for the bus).
fn build_all_fmus(platforms: win64::Platforms) -> Res<Vec<(PathBuf, Option<Mechanism>)>> {
    let binaries = fmu_binaries(platforms)?;
    let o = FmuOptions::default();
    let mut all: Vec<(PathBuf, Option<Mechanism>)> = build_fmus_with(&o, &binaries)?
        .into_iter()
        .zip(
            mechanisms(&o)
                .into_iter()
                .map(Some)
                .chain(std::iter::once(None)),
        )
        .collect();
    for file in example_files()? {
        let (path, mech) = package_file_fmu(&file, None, &binaries)?;
        all.push((path, Some(mech)));
    }
    Ok(all)
}

/// A mechanism file's bytes and its mechanism (read, checked and placed), or its one-line error.
fn read_file_mechanism(file: &Path) -> Res<(Vec<u8>, Mechanism)> {
    let bytes = read_mechanism_file(file)?;
    let mech = Mechanism::from_file_bytes(&bytes, &file.display().to_string())
        .map_err(|e| e.to_string())?;
    Ok((bytes, mech))
}

/// The FMU of a mechanism file with the binaries already built; returns its path and mechanism.
fn package_file_fmu(
    file: &Path,
    out: Option<&Path>,
    binaries: &Binaries,
) -> Res<(PathBuf, Mechanism)> {
    let (bytes, mech) = read_file_mechanism(file)?;
    package_file_fmu_read(bytes, mech, out, binaries)
}

/// `cargo xtask fmu --mechanism FILE [--out PATH]` once the file is read: the FMU with the file
/// verbatim in its `resources/`, where the binary reads it at `fmi2Instantiate`.
fn package_file_fmu_read(
    bytes: Vec<u8>,
    mech: Mechanism,
    out: Option<&Path>,
    binaries: &Binaries,
) -> Res<(PathBuf, Mechanism)> {
    let table = Served::Mechanism(Box::new(mech.clone())).table();
    let id = table.model_identifier().to_string();
    let path = out.map_or_else(
        || root().join("target/fmu").join(format!("{id}.fmu")),
        Path::to_path_buf,
    );
    let resources = vec![(screwfmu::fmi2::unit::MECHANISM_FILE.to_string(), bytes)];
    package_fmu(&table, resources, binaries, &path)?;
    Ok((path, mech))
}

/// A mechanism file's bytes (at most one more than [`screwfmu::mechanisms::file::MAX_FILE_BYTES`]
/// are read, so that the reader refuses a larger file).
fn read_mechanism_file(path: &Path) -> Res<Vec<u8>> {
    use screwfmu::mechanisms::file;
    use std::io::Read as _;
    let f = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut bytes = Vec::new();
    f.take(file::MAX_FILE_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(bytes)
}

fn read_binary(path: &Path) -> Res<Vec<u8>> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes one FMU: its description, the binaries as `binaries/linux64/<id>.so` and
/// `binaries/win64/<id>.dll`, the documentation page and `resources` (name under `resources/`,
/// bytes).
fn package_fmu(
    table: &Table,
    resources: Vec<(String, Vec<u8>)>,
    binaries: &Binaries,
    path: &Path,
) -> Res<()> {
    let id = table.model_identifier();
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![(
        "modelDescription.xml".into(),
        table.render().into_bytes(),
        0o644,
    )];
    if let Some(so) = &binaries.linux64 {
        entries.push((format!("binaries/linux64/{id}.so"), so.clone(), 0o755));
    }
    entries.extend(binaries.win64.as_deref().map(|d| win64::entry(id, d)));
    // The page (with its 3D view) and the icon; the page lists the binaries' platforms.
    let platforms = doc::platforms(entries.iter().map(|e| e.0.as_str()));
    let (html, icon) = match table {
        Table::Mechanism(t) => (doc::index_html(t, &platforms)?, doc::icon_png(t)?),
        Table::Bus(t) => (doc::bus_index_html(t, &platforms), doc::bus_icon_png()?),
    };
    entries.push(("documentation/index.html".into(), html.into_bytes(), 0o644));
    entries.push(("model.png".into(), icon, 0o644));
    for (name, bytes) in resources {
        entries.push((format!("resources/{name}"), bytes, 0o644));
    }
    entries.sort_by(|a, b| a.0.cmp(&b.0));
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    write_zip(path, &entries)?;
    let size = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
    println!("xtask: wrote {} ({size} bytes)", path.display());
    Ok(())
}

/// Release-builds the one binary every FMU carries (it serves the model its FMU's
/// `resources/model.toml` names) and returns the path of the shared library.
fn build_binary() -> Res<PathBuf> {
    let target_dir = root().join("target/fmu-build");
    println!(
        "xtask: building the FMU binary (release, --target-dir {})",
        target_dir.display()
    );
    run(
        cargo()
            .args([
                "build",
                "--release",
                "--lib",
                "-p",
                "screwfmu",
                "--target-dir",
            ])
            .arg(&target_dir)
            .env("CARGO_ENCODED_RUSTFLAGS", reproducible_rustflags()),
        "cargo build of the FMU binary",
    )?;
    Ok(target_dir.join("release/libscrewfmu.so"))
}

/// The caller's rustflags plus path remapping, so that the binary (its panic locations and debug
/// info) does not depend on where the checkout or the cargo home is: the same sources give the
/// same `.fmu` in any clone.
fn reproducible_rustflags() -> String {
    let mut flags: Vec<String> = match std::env::var("CARGO_ENCODED_RUSTFLAGS") {
        Ok(s) if !s.is_empty() => s.split('\u{1f}').map(String::from).collect(),
        _ => std::env::var("RUSTFLAGS")
            .unwrap_or_default()
            .split_whitespace()
            .map(String::from)
            .collect(),
    };
    flags.push(format!(
        "--remap-path-prefix={}=/screwfmu",
        root().display()
    ));
    let cargo_home = std::env::var("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|_| std::env::var("HOME").map(|h| Path::new(&h).join(".cargo")));
    if let Ok(h) = cargo_home {
        flags.push(format!("--remap-path-prefix={}=/cargo", h.display()));
    }
    flags.join("\u{1f}")
}

/// A deterministic zip: entries in the given (sorted) order, forward slashes, the fixed time
/// 1980-01-01 00:00:00, fixed permissions, deflate.
fn write_zip(path: &Path, entries: &[(String, Vec<u8>, u32)]) -> Res<()> {
    use zip::write::SimpleFileOptions;
    let tmp = path.with_extension("fmu.tmp");
    let file = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut z = zip::ZipWriter::new(file);
    for (name, data, mode) in entries {
        if name.contains('\\') {
            return Err(format!("zip entry {name} contains a backslash"));
        }
        let opts = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::default())
            .unix_permissions(*mode);
        z.start_file(name.as_str(), opts)
            .map_err(|e| format!("zip {name}: {e}"))?;
        z.write_all(data).map_err(|e| format!("zip {name}: {e}"))?;
    }
    z.finish().map_err(|e| format!("zip finish: {e}"))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The Python of the project's venv, created and filled from tests/python/requirements.txt.
fn venv_python() -> Res<PathBuf> {
    let venv = root().join(".venv");
    let py = venv.join("bin/python");
    if !py.exists() {
        println!("xtask: creating {}", venv.display());
        run(
            Command::new("python3").args(["-m", "venv"]).arg(&venv),
            "python3 -m venv .venv",
        )?;
    }
    run(
        Command::new(&py).args([
            "-m",
            "pip",
            "install",
            "-q",
            "--disable-pip-version-check",
            "-r",
            "tests/python/requirements.txt",
        ]),
        "pip install -r tests/python/requirements.txt",
    )?;
    // The pins fix each version; `pip check` that what an older venv already held fits them.
    run(
        Command::new(&py).args(["-m", "pip", "check", "--disable-pip-version-check"]),
        "pip check (the venv's packages against their requirements)",
    )?;
    Ok(py)
}

fn run_main_job() -> Res<()> {
    // The product has both binaries: the cross toolchain is installed as the tests install it;
    // where it cannot be (not root, no sudo; no apt-get), one line says why and the FMUs are
    // linux64 only.
    let win64 = match win64::install(&root()) {
        Ok(_) => true,
        Err(e) => {
            println!("xtask: packaging linux64 binaries only: {e}");
            false
        }
    };
    let all = build_all_fmus(win64::Platforms::Listed {
        linux64: true,
        win64,
    })?;
    cli_deployments()?;
    let paths: Vec<PathBuf> = all.iter().map(|f| f.0.clone()).collect();
    write_view_pages(&paths)?;
    let py = venv_python()?;
    let out = root().join("out/fmu");
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    for mech in all.iter().filter_map(|f| f.1.as_ref()) {
        write_inputs(
            mech,
            &out.join(format!("{}_inputs.csv", mech.model_identifier)),
        )?;
    }
    let fmus: Vec<&PathBuf> = all.iter().map(|f| &f.0).collect();
    write_bus_inputs(&out.join(format!(
        "{}_inputs.csv",
        screwfmu::variables::bus::MODEL_IDENTIFIER
    )))?;
    let mut cmd = Command::new(&py);
    cmd.arg("packaging/run_fmus.py").arg("--out").arg(&out);
    for f in fmus {
        cmd.arg(f);
    }
    run(&mut cmd, "fmpy run of the default experiments")?;
    let example = root().join("examples/torque_deployment.py");
    let torque_out = root().join("out/torque");
    run(
        Command::new(&py)
            .arg(&example)
            .arg("--out")
            .arg(&torque_out),
        "examples/torque_deployment.py (torque-driven hoop deployments)",
    )?;
    let coupling = root().join("examples/attitude_coupling.py");
    let coupling_out = root().join("out/coupling");
    for drive in ["spring", "cycloidal"] {
        run(
            Command::new(&py)
                .arg(&coupling)
                .args(["--drive", drive, "--out"])
                .arg(&coupling_out),
            &format!("examples/attitude_coupling.py --drive {drive} (hoop on the spacecraft bus)"),
        )?;
    }
    extras::small_sweep(&py)?;
    println!("xtask: main job done: FMUs in target/fmu/, results in out/");
    Ok(())
}

/// `out/view/<modelIdentifier>.html`: each FMU's documentation page (its 3D view of the default
/// scenario), as the FMU holds it.
fn write_view_pages(fmus: &[PathBuf]) -> Res<()> {
    use std::io::Read as _;
    let dir = root().join("out/view");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for fmu in fmus {
        let open = |e: String| format!("{}: {e}", fmu.display());
        let file = std::fs::File::open(fmu).map_err(|e| open(e.to_string()))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| open(e.to_string()))?;
        let mut page = String::new();
        zip.by_name("documentation/index.html")
            .map_err(|e| open(e.to_string()))?
            .read_to_string(&mut page)
            .map_err(|e| open(e.to_string()))?;
        let stem = fmu
            .file_stem()
            .map_or("fmu".into(), |s| s.to_string_lossy());
        let path = dir.join(format!("{stem}.html"));
        std::fs::write(&path, page).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    println!("xtask: wrote the FMUs' 3D pages into {}", dir.display());
    Ok(())
}

/// Debian's Chromium for the browser test (tests/python/test_view.py), from refreshed package
/// lists when missing.
fn ensure_chromium() -> Res<()> {
    const CHROMIUM: &str = "/usr/bin/chromium";
    apt::require(&["chromium"], "the browser test")?;
    match Path::new(CHROMIUM).exists() {
        true => Ok(()),
        false => Err(format!(
            "the browser test needs {CHROMIUM}, which the chromium package did not install"
        )),
    }
}

/// The default scenario at the default experiment's output points, as fmpy's input signal.
fn write_inputs(mech: &Mechanism, path: &Path) -> Res<()> {
    let n = ((mech.stop_time - mech.start_time) / mech.step_size).round() as usize;
    let mut s = String::from("time,angle_in,speed_in,accel_in,torque_in\n");
    for k in 0..=n {
        let t = mech.start_time + k as f64 * mech.step_size;
        let (q, qd, qdd) = (mech.scenario)(t);
        s.push_str(&format!("{t:?},{q:?},{qd:?},{qdd:?},0.0\n"));
    }
    std::fs::write(path, s).map_err(|e| format!("{}: {e}", path.display()))
}

/// The bus's input signal for the main job: a torque of 10 N·m about x from t = 1 s to 3 s
/// and a force of 20 N along y (through the attachment point) from t = 5 s to 6 s, at the
/// default experiment's output points.
fn write_bus_inputs(path: &Path) -> Res<()> {
    let (t0, t1, dt) = screwfmu::variables::bus::DEFAULT_EXPERIMENT;
    let n = ((t1 - t0) / dt).round() as usize;
    let mut s = String::from("time,force[1],force[2],force[3],torque[1],torque[2],torque[3]\n");
    for k in 0..=n {
        let t = t0 + k as f64 * dt;
        let tx = if (1.0..3.0).contains(&t) { 10.0 } else { 0.0 };
        let fy = if (5.0..6.0).contains(&t) { 20.0 } else { 0.0 };
        s.push_str(&format!("{t:?},0.0,{fy:?},0.0,{tx:?},0.0,0.0\n"));
    }
    std::fs::write(path, s).map_err(|e| format!("{}: {e}", path.display()))
}

/// `screwfmu deploy sle3|hoop` when the CLI and the subcommand exist; skipped otherwise.
fn cli_deployments() -> Res<()> {
    let has_cli = root().join("src/bin/screwfmu/main.rs").exists()
        || root().join("src/bin/screwfmu.rs").exists();
    if !has_cli {
        println!(
            "xtask: skipping the CLI deployments: the screwfmu binary is not in this tree yet"
        );
        return Ok(());
    }
    for (mech, out) in [("sle3", "out/sle3"), ("hoop", "out/hoop")] {
        let status = cargo()
            .args([
                "run",
                "-q",
                "--release",
                "--bin",
                "screwfmu",
                "--",
                "deploy",
                mech,
                "--out",
                out,
            ])
            .current_dir(root())
            .status()
            .map_err(|e| format!("cargo run --bin screwfmu: {e}"))?;
        match status.code() {
            Some(0) => println!("xtask: screwfmu deploy {mech} wrote {out}"),
            Some(2) => println!(
                "xtask: skipping screwfmu deploy {mech}: the CLI does not accept it yet (exit 2)"
            ),
            _ => return Err(format!("screwfmu deploy {mech} failed ({status})")),
        }
    }
    Ok(())
}

/// The Windows leg of `cargo xtask test` alone: the FMUs with both binaries, `pytest
/// tests/windows` under Wine (docs/windows.md).
fn run_windows_tests() -> Res<()> {
    let windows = windows_leg_toolchain()?;
    build_all_fmus(wine::platforms(&windows))?;
    wine::run_leg(&root(), &venv_python()?, windows)
}

/// The Windows leg's toolchain: `Ok(Err(why))` skips the leg (nothing may be installed here),
/// `Err` fails the tests (apt-get ran and could not give what the leg needs: a stale or broken
/// package source must not pass as a skipped leg).
fn windows_leg_toolchain() -> Res<Res<win64::Toolchain>> {
    match wine::toolchain_for_tests(&root()) {
        Ok(tc) => Ok(Ok(tc)),
        Err(apt::Unavailable::NotPermitted(why)) => Ok(Err(why)),
        Err(apt::Unavailable::Failed(why)) => Err(format!("the Windows leg: {why}")),
    }
}

/// The memory harness `tests/memcheck.rs` (the packaged FMUs through their C ABI: both drive
/// modes, both mechanisms and the bus, FMU states, bad calls) under valgrind memcheck: any
/// invalid read or write, use of uninitialized memory, or definite or indirect leak fails.
fn memcheck() -> Res<()> {
    apt::require(&["valgrind"], "the memory harness")?;
    // The features of the workspace test run above, so nothing is rebuilt.
    let out = cargo()
        .args(["test", "-p", "screwfmu", "--features", "panic-injection"])
        .args(["--test", "memcheck", "--no-run", "--message-format=json"])
        .current_dir(root())
        .output()
        .map_err(|e| format!("cargo test --test memcheck --no-run: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cargo test --test memcheck --no-run failed ({})",
            out.status
        ));
    }
    let json = String::from_utf8_lossy(&out.stdout);
    let exe = json
        .lines()
        .filter(|l| l.contains("\"name\":\"memcheck\""))
        .find_map(|l| {
            let (_, rest) = l.split_once("\"executable\":\"")?;
            rest.split_once('"').map(|(p, _)| PathBuf::from(p))
        })
        .ok_or("cargo did not report the memcheck harness's executable")?;
    println!("xtask: valgrind memcheck of {}", exe.display());
    let t0 = std::time::Instant::now();
    run(
        Command::new("valgrind")
            .args([
                "--tool=memcheck",
                "--quiet",
                "--leak-check=full",
                "--show-leak-kinds=definite,indirect",
                "--errors-for-leak-kinds=definite,indirect",
                "--error-exitcode=1",
            ])
            .arg(&exe),
        "valgrind memcheck of tests/memcheck.rs",
    )?;
    println!(
        "xtask: valgrind memcheck clean ({:.0} s)",
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

fn run_tests() -> Res<()> {
    let t0 = std::time::Instant::now();
    run(
        cargo().args(["fmt", "--all", "--check"]),
        "cargo fmt --check",
    )?;
    run(
        cargo().args([
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ]),
        "cargo clippy",
    )?;
    let windows = windows_leg_toolchain()?;
    build_all_fmus(wine::platforms(&windows))?;
    run(
        cargo().args([
            "test",
            "--workspace",
            "--features",
            "screwfmu/panic-injection",
        ]),
        "cargo test --workspace",
    )?;
    memcheck()?;
    let py = venv_python()?;
    ensure_chromium()?;
    run(
        // `--durations`: the slowest tests in the log, to keep CI's time in view.
        Command::new(&py).args(["-m", "pytest", "tests/python", "-q", "--durations=15"]),
        "pytest tests/python",
    )?;
    extras::fmi_crate_tests()?;
    wine::run_leg(&root(), &py, windows)?;
    println!(
        "xtask: all tests passed ({:.0} s)",
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A mistyped mechanism file or option is exit 2 and one line, found before any build (the
    /// file is read and placed first: `fmu_command` returns before `fmu_binaries` is called).
    #[test]
    fn a_bad_mechanism_file_or_option_is_a_usage_error_before_any_build() {
        let dir = std::env::temp_dir().join(format!("screwfmu-badfile-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let bad = dir.join("typo.toml");
        std::fs::write(&bad, "name = \"X\"\nbodies = 3\n").unwrap();
        let args = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let usage = |r: Result<(), Failure>| match r {
            Err(Failure::Usage(m)) => m,
            Err(Failure::Task(m)) => panic!("a task failure, not a usage error: {m}"),
            Ok(()) => panic!("accepted"),
        };
        let m = usage(fmu_command(&args(&["--mechanism", bad.to_str().unwrap()])));
        assert!(
            m.contains("typo.toml:2:1") && m.contains("bodies") && !m.contains('\n'),
            "{m}"
        );
        let m = usage(fmu_command(&args(&["--mechanism", "/nonexistent/x.toml"])));
        assert!(m.contains("/nonexistent/x.toml"), "{m}");
        assert!(usage(fmu_command(&args(&["--bogus"]))).contains("--bogus"));
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// A copied checkout (whose xtask binary still carries the original's path) packages into
    /// the copy: the run-time manifest directory wins when it is a workspace; the build-time one
    /// serves outside cargo or when the run-time one is not a workspace.
    #[test]
    fn the_workspace_is_where_cargo_runs_the_xtask_not_where_it_was_built() {
        let base = std::env::temp_dir().join(format!("screwfmu-root-{}", std::process::id()));
        let (original, copy) = (base.join("original"), base.join("copy"));
        for w in [&original, &copy] {
            std::fs::create_dir_all(w.join("packaging")).unwrap();
            std::fs::write(w.join("Cargo.toml"), "[workspace]\n").unwrap();
            std::fs::write(w.join("packaging/Cargo.toml"), "[package]\n").unwrap();
        }
        let (orig_pkg, copy_pkg) = (original.join("packaging"), copy.join("packaging"));
        assert_eq!(workspace_root(Some(copy_pkg.clone()), &orig_pkg), copy);
        assert_eq!(workspace_root(None, &orig_pkg), original);
        assert_eq!(
            workspace_root(Some(base.join("elsewhere")), &orig_pkg),
            original
        );
        let _ = std::fs::remove_dir_all(&base);
    }

    /// One FMU with both binaries: the same bytes each time it is packaged (the zip is the same
    /// function of its entries), one description for both platforms, the binaries under their
    /// platforms' folders, and the same description as the FMU with the Linux binary alone.
    #[test]
    fn an_fmu_with_both_binaries_is_packaged_to_the_same_bytes_with_one_description() {
        let dir = std::env::temp_dir().join(format!("screwfmu-package-{}", std::process::id()));
        let both = Binaries {
            linux64: Some(b"\x7fELF linux64 stand-in".to_vec()),
            win64: Some(b"MZ win64 stand-in".to_vec()),
        };
        let linux_only = Binaries {
            linux64: both.linux64.clone(),
            win64: None,
        };
        let table = Served::Bus.table();
        let id = table.model_identifier().to_string();
        let model = vec![("model.toml".to_string(), b"model = \"bus\"\n".to_vec())];
        let paths = ["a.fmu", "b.fmu", "linux.fmu"].map(|n| dir.join(n));
        package_fmu(&table, model.clone(), &both, &paths[0]).unwrap();
        package_fmu(&table, model.clone(), &both, &paths[1]).unwrap();
        package_fmu(&table, model, &linux_only, &paths[2]).unwrap();
        let bytes = paths.each_ref().map(|p| std::fs::read(p).unwrap());
        assert_eq!(bytes[0], bytes[1]);
        let entry = |k: usize, name: &str| -> Vec<u8> {
            use std::io::Read as _;
            let mut z = zip::ZipArchive::new(std::io::Cursor::new(&bytes[k])).unwrap();
            let mut out = Vec::new();
            z.by_name(name).unwrap().read_to_end(&mut out).unwrap();
            out
        };
        let dll = format!("binaries/win64/{id}.dll");
        let so = format!("binaries/linux64/{id}.so");
        assert_eq!(&entry(0, &dll), both.win64.as_ref().unwrap());
        assert_eq!(&entry(0, &so), both.linux64.as_ref().unwrap());
        assert_eq!(
            entry(0, "modelDescription.xml"),
            table.render().into_bytes()
        );
        assert_eq!(
            entry(0, "modelDescription.xml"),
            entry(2, "modelDescription.xml")
        );
        let page = String::from_utf8(entry(0, "documentation/index.html")).unwrap();
        assert!(page.contains("win64") && page.contains("linux64"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
