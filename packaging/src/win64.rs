//! The FMUs' Windows binary, `binaries/win64/<modelIdentifier>.dll` (issue 11; docs/windows.md).
//!
//! One DLL serves every FMU, as the Linux `.so` does (it reads the FMU's `resources/model.toml`).
//! It is cross-compiled here for [`TARGET`] by Debian's Rust (`rustc-web`, `cargo-web`, with its
//! std sources from `rust-web-src`: rustup cannot add targets on these machines), which builds std
//! for the target itself (`RUSTC_BOOTSTRAP=1 -Zbuild-std`), linked by mingw-w64's gcc. The DLL is
//! stripped (its debug info stays in `target/fmu-build-win64/`), carries no link time stamp (the
//! same sources give the same bytes), and imports only Windows system DLLs ([`SYSTEM_DLLS`]):
//! never mingw's runtime (`libgcc_s_seh-1.dll`, `libwinpthread-1.dll`, ...), which Windows hosts
//! do not have.

use crate::Res;
use crate::apt::{self, Unavailable};
use crate::msrv::{self, Needed, Version};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The FMI platform folder.
pub const PLATFORM: &str = "win64";

/// Rust's tier-1 64-bit MinGW target: Windows 10 and later (its std imports `ProcessPrng` from
/// Windows 10's `bcryptprimitives.dll`).
pub const TARGET: &str = "x86_64-pc-windows-gnu";

/// The Debian packages that give the cross toolchain.
pub const PACKAGES: [&str; 4] = [
    "rustc-web",
    "cargo-web",
    "rust-web-src",
    "gcc-mingw-w64-x86-64",
];

/// The only DLLs the FMU's DLL may import (lower case): Windows' own (those Rust's std uses;
/// `api-ms-win-core-synch-l1-2-0.dll` is the API set of `WaitOnAddress`).
pub const SYSTEM_DLLS: [&str; 8] = [
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "bcryptprimitives.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
    "advapi32.dll",
    "userenv.dll",
    "ws2_32.dll",
];

/// Debian's Rust among [`PACKAGES`]: upgraded together when the installed rustc is older than
/// the build needs (the std sources must be the compiler's own).
pub const RUST_PACKAGES: [&str; 3] = ["rustc-web", "cargo-web", "rust-web-src"];

/// The one command that installs [`PACKAGES`] from refreshed lists.
pub fn install_command() -> String {
    format!(
        "sudo apt-get update && sudo apt-get install {}",
        PACKAGES.join(" ")
    )
}

/// The rustc of the cross toolchain (`/usr/bin/rustc`, or `SCREWFMU_WIN64_RUSTC`).
fn debian_rustc() -> PathBuf {
    PathBuf::from(std::env::var("SCREWFMU_WIN64_RUSTC").unwrap_or_else(|_| "/usr/bin/rustc".into()))
}

/// `Err` (one line: the version found, the version needed and who needs it) when `found` is
/// older than `needed`.
fn check_rustc(found: Version, needed: &Needed, rustc: &Path) -> Res<()> {
    if found < needed.version {
        return Err(format!(
            "{} is rustc {found}, the win64 build needs rustc {} ({}'s rust-version)",
            rustc.display(),
            needed.version,
            needed.by
        ));
    }
    Ok(())
}

/// Installs the cross toolchain from refreshed package lists (module [`crate::apt`]) and makes
/// sure its rustc is as new as the library's dependency tree needs ([`crate::msrv`]), upgrading
/// Debian's Rust when it is older; the toolchain found, or why it cannot be had.
pub fn install(root: &Path) -> Result<Toolchain, Unavailable> {
    let what = "the win64 FMU binary";
    apt::ensure(&PACKAGES, what)?;
    let needed = msrv::needed(root, TARGET).map_err(Unavailable::Failed)?;
    let rustc = debian_rustc();
    let found = msrv::rustc_version(&rustc).map_err(Unavailable::Failed)?;
    if found < needed.version {
        println!(
            "xtask: {} is rustc {found}, the win64 build needs {} ({}): upgrading Debian's Rust",
            rustc.display(),
            needed.version,
            needed.by
        );
        apt::upgrade(&RUST_PACKAGES, what)?;
        let now = msrv::rustc_version(&rustc).map_err(Unavailable::Failed)?;
        check_rustc(now, &needed, &rustc).map_err(|e| {
            Unavailable::Failed(format!(
                "{e}, and apt-get update and upgrade of {} gave no newer one",
                RUST_PACKAGES.join(" ")
            ))
        })?;
    }
    // The rustc is checked above: only the programs are left to find.
    Toolchain::locate().map_err(Unavailable::Failed)
}

/// The cross toolchain's programs.
#[derive(Clone, Debug)]
pub struct Toolchain {
    cargo: PathBuf,
    rustc: PathBuf,
    gcc: String,
    strip: String,
    objdump: String,
}

/// Whether `program --version` runs.
fn runs(program: &Path) -> bool {
    Command::new(program)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

impl Toolchain {
    /// [`Self::locate`], with a rustc as new as the workspace at `root` needs; `Err` says what
    /// is missing or too old, in one line.
    pub fn find(root: &Path) -> Res<Toolchain> {
        let tc = Toolchain::locate()?;
        let needed = msrv::needed(root, TARGET)?;
        check_rustc(msrv::rustc_version(&tc.rustc)?, &needed, &tc.rustc)?;
        Ok(tc)
    }

    /// Debian's cargo and rustc (`/usr/bin`, or `SCREWFMU_WIN64_CARGO`, `SCREWFMU_WIN64_RUSTC`)
    /// with the std sources in the rustc's sysroot, and mingw-w64's gcc and binutils on PATH,
    /// whatever the rustc's version; `Err` says what is missing, in one line.
    fn locate() -> Res<Toolchain> {
        let var = |k: &str, d: &str| PathBuf::from(std::env::var(k).unwrap_or_else(|_| d.into()));
        let tc = Toolchain {
            cargo: var("SCREWFMU_WIN64_CARGO", "/usr/bin/cargo"),
            rustc: debian_rustc(),
            gcc: "x86_64-w64-mingw32-gcc".into(),
            strip: "x86_64-w64-mingw32-strip".into(),
            objdump: "x86_64-w64-mingw32-objdump".into(),
        };
        for p in [&tc.cargo, &tc.rustc] {
            if !runs(p) {
                return Err(format!("{} not found", p.display()));
            }
        }
        let sysroot = Command::new(&tc.rustc)
            .args(["--print", "sysroot"])
            .output()
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
            .unwrap_or_default();
        let std_src = Path::new(&sysroot).join("lib/rustlib/src/rust/library/std/Cargo.toml");
        if !std_src.exists() {
            return Err(format!(
                "{} has no std sources ({} missing)",
                tc.rustc.display(),
                std_src.display()
            ));
        }
        for p in [&tc.gcc, &tc.strip, &tc.objdump] {
            if !runs(Path::new(p)) {
                return Err(format!("{p} not found"));
            }
        }
        Ok(tc)
    }

    /// Release-builds the DLL into `root/target/fmu-build-win64`, strips it, checks its imports
    /// and returns its bytes. `rustflags` (`\x1f`-separated, as `CARGO_ENCODED_RUSTFLAGS`) are
    /// added to the target's (they do not reach build scripts).
    pub fn build(&self, root: &Path, rustflags: &str) -> Res<Vec<u8>> {
        let target_dir = root.join("target/fmu-build-win64");
        println!(
            "xtask: building the win64 FMU binary ({TARGET}, release, --target-dir {})",
            target_dir.display()
        );
        let mut flags: Vec<&str> = rustflags
            .split('\u{1f}')
            .filter(|s| !s.is_empty())
            .collect();
        // No link time stamp in the PE header: the same sources give the same DLL.
        flags.push("-Clink-arg=-Wl,--no-insert-timestamp");
        let env_target = TARGET.to_uppercase().replace('-', "_");
        let t0 = std::time::Instant::now();
        let status = Command::new(&self.cargo)
            .args([
                "build",
                "--release",
                "--lib",
                "-p",
                "screwfmu",
                "--target",
                TARGET,
            ])
            .arg("-Zbuild-std=std,panic_unwind")
            .arg("--target-dir")
            .arg(&target_dir)
            .current_dir(root)
            .env("RUSTC", &self.rustc)
            .env("RUSTC_BOOTSTRAP", "1")
            .env_remove("RUSTC_WRAPPER")
            .env(format!("CARGO_TARGET_{env_target}_LINKER"), &self.gcc)
            // Whole-program LTO in one codegen unit: the DLL with the std it builds itself is
            // 2.81 MB stripped without, 2.31 MB with (1.19 → 1.03 MB deflated), which keeps every
            // FMU with both binaries within 2 MB zipped. Floating-point results are unchanged
            // (LLVM does not reassociate without fast-math; tests/windows compares with Linux).
            .env("CARGO_PROFILE_RELEASE_LTO", "fat")
            .env("CARGO_PROFILE_RELEASE_CODEGEN_UNITS", "1")
            .env("CARGO_ENCODED_RUSTFLAGS", flags.join("\u{1f}"))
            .status()
            .map_err(|e| format!("{}: cannot start: {e}", self.cargo.display()))?;
        if !status.success() {
            return Err(format!(
                "cargo build of the win64 FMU binary failed ({status})"
            ));
        }
        let built = target_dir.join(TARGET).join("release/screwfmu.dll");
        let stripped = target_dir.join("screwfmu.dll");
        // strip writes the current time into the PE header unless given SOURCE_DATE_EPOCH
        let out = Command::new(&self.strip)
            .env("SOURCE_DATE_EPOCH", "0")
            .arg("--strip-all")
            .arg("-o")
            .arg(&stripped)
            .arg(&built)
            .output()
            .map_err(|e| format!("{}: cannot start: {e}", self.strip))?;
        if !out.status.success() {
            return Err(format!(
                "{} {}: {}",
                self.strip,
                built.display(),
                String::from_utf8_lossy(&out.stderr).trim()
            ));
        }
        let imports = self.check_imports(&stripped)?;
        println!(
            "xtask: the win64 FMU binary: built and stripped in {:.0} s, imports only {}",
            t0.elapsed().as_secs_f64(),
            imports.join(", ")
        );
        std::fs::read(&stripped).map_err(|e| format!("{}: {e}", stripped.display()))
    }

    /// The DLLs `dll` imports (as written in its import table), or an error naming the first
    /// that is not one of [`SYSTEM_DLLS`].
    pub fn check_imports(&self, dll: &Path) -> Res<Vec<String>> {
        let out = Command::new(&self.objdump)
            .arg("-p")
            .arg(dll)
            .output()
            .map_err(|e| format!("{}: cannot start: {e}", self.objdump))?;
        if !out.status.success() {
            return Err(format!("{} -p {} failed", self.objdump, dll.display()));
        }
        let imports = imported_dlls(&String::from_utf8_lossy(&out.stdout));
        check_import_list(&imports).map_err(|e| format!("{}: {e}", dll.display()))?;
        Ok(imports)
    }

    /// Compiles a C file into a DLL with mingw-w64's gcc (the tests' stand-ins).
    pub fn compile_dll(&self, c_file: &Path, out: &Path, libs: &[&str]) -> Res<()> {
        if let Some(d) = out.parent() {
            std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
        }
        let o = Command::new(&self.gcc)
            .args(["-shared", "-O2", "-s", "-o"])
            .arg(out)
            .arg(c_file)
            .args(libs)
            .output()
            .map_err(|e| format!("{}: cannot start: {e}", self.gcc))?;
        if o.status.success() {
            Ok(())
        } else {
            Err(format!(
                "{} {}: {}",
                self.gcc,
                c_file.display(),
                String::from_utf8_lossy(&o.stderr).trim()
            ))
        }
    }
}

/// The `DLL Name:` lines of `objdump -p`.
fn imported_dlls(objdump: &str) -> Vec<String> {
    objdump
        .lines()
        .filter_map(|l| l.trim().strip_prefix("DLL Name:"))
        .map(|s| s.trim().to_string())
        .collect()
}

/// `Err` unless every import is one of [`SYSTEM_DLLS`] (an empty list is an unread table).
fn check_import_list(imports: &[String]) -> Res<()> {
    if imports.is_empty() {
        return Err("no import table found".into());
    }
    match imports
        .iter()
        .find(|d| !SYSTEM_DLLS.contains(&d.to_ascii_lowercase().as_str()))
    {
        Some(bad) => Err(format!(
            "imports {bad}, which is not a Windows system DLL (a mingw runtime DLL that Windows \
             hosts do not have?)"
        )),
        None => Ok(()),
    }
}

/// Which binaries `cargo xtask fmu` puts into the FMUs (`--platforms`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Platforms {
    /// linux64, and win64 when the toolchain is installed (else a one-line note).
    #[default]
    Available,
    /// Exactly these (`--platforms linux64,win64`): a missing toolchain is an error.
    Listed {
        /// `binaries/linux64/*.so`.
        linux64: bool,
        /// `binaries/win64/*.dll`.
        win64: bool,
    },
}

impl Platforms {
    /// `linux64`, `win64` or both, comma-separated.
    pub fn parse(s: &str) -> Res<Platforms> {
        let (mut linux64, mut win64) = (false, false);
        for p in s.split(',') {
            match p.trim() {
                "linux64" => linux64 = true,
                PLATFORM => win64 = true,
                other => {
                    return Err(format!(
                        "--platforms {s}: unknown platform {other:?} (linux64, win64)"
                    ));
                }
            }
        }
        Ok(Platforms::Listed { linux64, win64 })
    }

    /// Whether the linux64 binary is built.
    pub fn linux64(self) -> bool {
        matches!(
            self,
            Platforms::Available | Platforms::Listed { linux64: true, .. }
        )
    }

    /// The win64 DLL for these options: built (`Some`), not asked for (`None`), or, for
    /// [`Platforms::Available`] without the toolchain, `None` after a one-line note that says
    /// how to install it.
    pub fn dll(self, root: &Path, rustflags: &str) -> Res<Option<Vec<u8>>> {
        self.dll_from(|| Toolchain::find(root), |tc| tc.build(root, rustflags))
    }

    /// [`Self::dll`] with the toolchain from `find`, the DLL from `build`.
    fn dll_from(
        self,
        find: impl FnOnce() -> Res<Toolchain>,
        build: impl FnOnce(&Toolchain) -> Res<Vec<u8>>,
    ) -> Res<Option<Vec<u8>>> {
        let required = match self {
            Platforms::Listed { win64: false, .. } => return Ok(None),
            Platforms::Listed { win64: true, .. } => true,
            Platforms::Available => false,
        };
        match find() {
            Ok(tc) => build(&tc).map(Some),
            Err(e) if required => Err(format!(
                "win64: {e}; install the toolchain: {}",
                install_command()
            )),
            Err(e) => {
                println!("{}", missing_note(&e));
                Ok(None)
            }
        }
    }
}

/// The line `cargo xtask fmu` prints when it packages without the win64 binaries.
fn missing_note(why: &str) -> String {
    format!(
        "xtask: no win64 binaries ({why}): install the toolchain with `{}`",
        install_command()
    )
}

/// The zip entry of the DLL in the FMU of `model_identifier`.
pub fn entry(model_identifier: &str, dll: &[u8]) -> (String, Vec<u8>, u32) {
    (
        format!("binaries/{PLATFORM}/{model_identifier}.dll"),
        dll.to_vec(),
        0o755,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_windows_system_dlls_may_be_imported() {
        let text = "\tDLL Name: KERNEL32.dll\n\tvma:  Hint/Ord Member-Name\n\
                    \tDLL Name: msvcrt.dll\n\tDLL Name: bcryptprimitives.dll\n";
        let imports = imported_dlls(text);
        assert_eq!(
            imports,
            ["KERNEL32.dll", "msvcrt.dll", "bcryptprimitives.dll"]
        );
        assert_eq!(check_import_list(&imports), Ok(()));
        for runtime in [
            "libgcc_s_seh-1.dll",
            "libwinpthread-1.dll",
            "libstdc++-6.dll",
        ] {
            let mut with = imports.clone();
            with.push(runtime.into());
            let e = check_import_list(&with).unwrap_err();
            assert!(e.contains(runtime), "{e}");
        }
        assert!(check_import_list(&[]).is_err());
    }

    #[test]
    fn platforms_parse() {
        let listed = |linux64, win64| Ok(Platforms::Listed { linux64, win64 });
        assert_eq!(Platforms::parse("linux64,win64"), listed(true, true));
        assert_eq!(Platforms::parse("win64, linux64"), listed(true, true));
        assert_eq!(Platforms::parse("linux64"), listed(true, false));
        assert_eq!(Platforms::parse("win64"), listed(false, true));
        assert!(Platforms::parse("win32").unwrap_err().contains("\"win32\""));
        assert!(Platforms::parse("").is_err());
        assert!(Platforms::Available.linux64());
    }

    #[test]
    fn a_missing_toolchain_is_a_note_by_default_and_an_error_when_win64_is_asked_for() {
        let missing = || Err::<Toolchain, _>("/usr/bin/rustc not found".to_string());
        let never = |_: &Toolchain| -> Res<Vec<u8>> { panic!("nothing to build") };
        assert_eq!(Platforms::Available.dll_from(missing, never), Ok(None));
        let e = Platforms::parse("linux64,win64")
            .unwrap()
            .dll_from(missing, never)
            .unwrap_err();
        assert!(
            e.contains("rustc not found") && e.contains(&install_command()),
            "{e}"
        );
        let linux_only = Platforms::parse("linux64").unwrap();
        let untouched = || -> Res<Toolchain> { panic!("not looked for") };
        assert_eq!(linux_only.dll_from(untouched, never), Ok(None));
        let note = missing_note("x");
        assert!(!note.contains('\n') && note.contains("sudo apt-get install rustc-web cargo-web"));
        assert!(note.contains("apt-get update"), "{note}");
    }

    /// The one line of a too-old Debian rustc names the version found, the version needed and
    /// the package that needs it; an equal or newer one passes.
    #[test]
    fn a_rustc_older_than_the_tree_needs_is_refused_in_one_line() {
        let needed = Needed {
            version: Version(1, 89, 0),
            by: "nalgebra 0.35.0".into(),
        };
        let rustc = Path::new("/usr/bin/rustc");
        let e = check_rustc(Version(1, 85, 0), &needed, rustc).unwrap_err();
        assert_eq!(
            e,
            "/usr/bin/rustc is rustc 1.85.0, the win64 build needs rustc 1.89.0 (nalgebra \
             0.35.0's rust-version)"
        );
        assert_eq!(check_rustc(Version(1, 89, 0), &needed, rustc), Ok(()));
        assert_eq!(check_rustc(Version(1, 96, 0), &needed, rustc), Ok(()));
    }
}
