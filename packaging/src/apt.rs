//! Debian packages a task needs: installed by the task itself when it runs as root (CI, these
//! machines), idempotently and quietly; otherwise what is missing, with the install command.

use crate::Res;
use std::path::Path;
use std::process::{Command, Stdio};

/// Whether `package` is installed (dpkg's status "install ok installed").
pub fn installed(package: &str) -> bool {
    Command::new("dpkg-query")
        .args(["-W", "-f=${Status}", package])
        .output()
        .is_ok_and(|o| o.status.success() && o.stdout.ends_with(b" installed"))
}

fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| o.stdout.trim_ascii() == b"0")
}

/// Installs those of `packages` that are missing (`apt-get install --no-install-recommends`,
/// output into `log`; `apt-get update` first when the first try fails). `Err` (one line) when
/// some are missing and this is not root, or apt-get fails.
pub fn ensure(packages: &[&str], log: &Path) -> Res<()> {
    let missing: Vec<&str> = packages.iter().copied().filter(|p| !installed(p)).collect();
    if missing.is_empty() {
        return Ok(());
    }
    let command = format!("sudo apt-get install {}", missing.join(" "));
    if !is_root() {
        return Err(format!(
            "{} not installed (install: {command})",
            missing.join(", ")
        ));
    }
    println!(
        "xtask: installing {} (apt-get, log in {})",
        missing.join(" "),
        log.display()
    );
    if let Some(dir) = log.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let apt = |args: &[&str]| -> Res<bool> {
        let out = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(log)
            .map_err(|e| format!("{}: {e}", log.display()))?;
        let err = out
            .try_clone()
            .map_err(|e| format!("{}: {e}", log.display()))?;
        Command::new("apt-get")
            .args(args)
            .env("DEBIAN_FRONTEND", "noninteractive")
            .stdin(Stdio::null())
            .stdout(out)
            .stderr(err)
            .status()
            .map(|s| s.success())
            .map_err(|e| format!("apt-get: cannot start: {e}"))
    };
    let install: Vec<&str> = ["install", "-y", "-q", "--no-install-recommends"]
        .into_iter()
        .chain(missing.iter().copied())
        .collect();
    if apt(&install)? || (apt(&["update", "-q"])? && apt(&install)?) {
        Ok(())
    } else {
        Err(format!(
            "apt-get install {} failed (see {})",
            missing.join(" "),
            log.display()
        ))
    }
}
