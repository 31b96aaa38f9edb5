//! The FMU binary without debug info, and that debug info kept beside the FMUs for backtraces.
//!
//! The release build carries DWARF line tables (`debug = 1`) and a symbol table: 9.5 MB of the
//! 10.7 MB library (docs/packaging.md has the figures). The FMUs get the library through
//! `objcopy --strip-all` (the dynamic symbol table, which holds the FMI exports, stays), with a
//! `.gnu_debuglink` to the separated debug info in `target/fmu/debug/`, which is also filed under
//! its build ID (`target/fmu/debug/.build-id/xx/yyyy….debug`, as gdb and other debuggers look
//! it up). Both outputs are functions of the input bytes alone, so the packaging stays
//! deterministic.
//!
//! To resolve a backtrace of a packaged FMU:
//! `gdb -iex 'set debug-file-directory target/fmu/debug' …`, or
//! `addr2line -f -C -e target/fmu/debug/libscrewfmu.so.debug <offset>`; the unstripped library
//! itself stays at `target/fmu-build/release/libscrewfmu.so`.

use crate::{Res, root, run};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The stripped binary, and its debug info, of the shared library `so`.
pub struct Stripped {
    /// The library without debug info or symbol table (what the FMUs carry).
    pub binary: PathBuf,
    /// The debug info (`objcopy --only-keep-debug`).
    pub debug: PathBuf,
}

fn objcopy() -> Command {
    Command::new(std::env::var("OBJCOPY").unwrap_or_else(|_| "objcopy".into()))
}

/// Splits `so` into `target/fmu/debug/<name>.debug` and the stripped `<so>.stripped`, which
/// links to the former; the debug file is also filed under the library's build ID.
pub fn strip_binary(so: &Path) -> Res<Stripped> {
    let name = so
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| format!("{}: not a file name", so.display()))?;
    let debug_dir = root().join("target/fmu/debug");
    std::fs::create_dir_all(&debug_dir).map_err(|e| format!("{}: {e}", debug_dir.display()))?;
    let debug = debug_dir.join(format!("{name}.debug"));
    let binary = so.with_file_name(format!("{name}.stripped"));
    let missing = "(objcopy comes with binutils: apt-get install binutils)";
    run(
        objcopy().arg("--only-keep-debug").arg(so).arg(&debug),
        &format!("objcopy --only-keep-debug {name} {missing}"),
    )?;
    run(
        objcopy()
            .arg("--strip-all")
            .arg(format!("--add-gnu-debuglink={}", debug.display()))
            .arg(so)
            .arg(&binary),
        &format!("objcopy --strip-all {name} {missing}"),
    )?;
    if let Some(hex) = build_id(so)?.filter(|h| h.len() > 2) {
        let dir = debug_dir.join(".build-id").join(&hex[..2]);
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let by_id = dir.join(format!("{}.debug", &hex[2..]));
        std::fs::copy(&debug, &by_id).map_err(|e| format!("{}: {e}", by_id.display()))?;
    }
    Ok(Stripped { binary, debug })
}

/// The GNU build ID of the ELF file `so` (its `.note.gnu.build-id` note, dumped by objcopy), if
/// it has one.
fn build_id(so: &Path) -> Res<Option<String>> {
    let dump = so.with_extension("build-id");
    let status = objcopy()
        .arg(format!(
            "--dump-section=.note.gnu.build-id={}",
            dump.display()
        ))
        .arg(so)
        .arg(so.with_extension("build-id.elf"))
        .stderr(std::process::Stdio::null())
        .status()
        .map_err(|e| format!("objcopy: cannot start: {e}"))?;
    let _ = std::fs::remove_file(so.with_extension("build-id.elf"));
    if !status.success() {
        return Ok(None); // no such note: nothing to file under it
    }
    let note = std::fs::read(&dump).map_err(|e| format!("{}: {e}", dump.display()))?;
    let _ = std::fs::remove_file(&dump);
    // An ELF note: namesz, descsz, type (u32 each), the name padded to 4 bytes, the descriptor.
    let word = |at: usize| -> Option<usize> {
        Some(u32::from_le_bytes(note.get(at..at + 4)?.try_into().ok()?) as usize)
    };
    let id = (|| {
        let (namesz, descsz) = (word(0)?, word(4)?);
        let desc = 12 + namesz.div_ceil(4) * 4;
        note.get(desc..desc + descsz)
    })();
    Ok(id.map(|d| d.iter().map(|b| format!("{b:02x}")).collect()))
}
