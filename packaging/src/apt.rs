//! Debian packages a task needs, installed by the task itself (docs/packaging.md): as root (CI,
//! these machines) or through password-less `sudo`, idempotently and quietly, with apt-get's
//! output in `target/apt.log`; otherwise an [`Unavailable::NotPermitted`] that says what to run.
//!
//! A fresh machine's package lists are as old as its image: installing from them gives old
//! versions (Debian's `rustc-web` 1.85 from bookworm main where bookworm-security has a newer
//! one). So the first install or upgrade of a run refreshes the lists (`apt-get update`), once
//! per run: [`REFRESHED`] is the xtask's one piece of process state.

use crate::Res;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;

/// Whether (and how) this run's `apt-get update` went: set by the first install or upgrade.
static REFRESHED: OnceLock<Result<(), String>> = OnceLock::new();

/// Why packages could not be had.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Unavailable {
    /// Not root and no password-less sudo: nothing was tried (the message says what to run).
    NotPermitted(String),
    /// apt-get ran and failed, or what it installed is not what the task needs.
    Failed(String),
}

impl Unavailable {
    /// The one-line message.
    pub fn message(&self) -> &str {
        match self {
            Unavailable::NotPermitted(m) | Unavailable::Failed(m) => m,
        }
    }
}

impl std::fmt::Display for Unavailable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.message())
    }
}

/// The version of `package` that dpkg has installed, or `None` when it is not installed.
pub fn installed_version(package: &str) -> Option<String> {
    let o = Command::new("dpkg-query")
        .args(["-W", "-f=${Status}\t${Version}", package])
        .output()
        .ok()?;
    let text = String::from_utf8_lossy(&o.stdout);
    let (status, version) = text.split_once('\t')?;
    (o.status.success() && status.ends_with(" installed")).then(|| version.trim().to_string())
}

/// Where apt-get's output goes: one log of the workspace for every task.
fn log() -> PathBuf {
    crate::root().join("target/apt.log")
}

/// Whether `package` is installed (dpkg's status "install ok installed").
pub fn installed(package: &str) -> bool {
    installed_version(package).is_some()
}

/// How apt-get runs here: directly as root, through `sudo -n` otherwise, or not at all.
fn privilege() -> Option<Vec<&'static str>> {
    let root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| o.stdout.trim_ascii() == b"0");
    if root {
        return Some(vec!["apt-get"]);
    }
    let sudo = Command::new("sudo")
        .args(["-n", "true"])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    sudo.then(|| vec!["sudo", "-n", "apt-get"])
}

/// Runs apt-get with `args` (prefixed by `how`), its output appended to `log`.
fn apt_get(how: &[&str], args: &[&str], log: &Path) -> Res<bool> {
    if let Some(dir) = log.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let out = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log)
        .map_err(|e| format!("{}: {e}", log.display()))?;
    let err = out
        .try_clone()
        .map_err(|e| format!("{}: {e}", log.display()))?;
    Command::new(how[0])
        .args(&how[1..])
        .args(args)
        .env("DEBIAN_FRONTEND", "noninteractive")
        .stdin(Stdio::null())
        .stdout(out)
        .stderr(err)
        .status()
        .map(|s| s.success())
        .map_err(|e| format!("{}: cannot start: {e}", how.join(" ")))
}

/// `apt-get update`, once per run (the first caller runs it; later ones get its result).
fn refresh(how: &[&str], log: &Path) -> Result<(), Unavailable> {
    REFRESHED
        .get_or_init(|| {
            println!(
                "xtask: refreshing Debian's package lists (apt-get update, log in {})",
                log.display()
            );
            let t0 = std::time::Instant::now();
            match apt_get(how, &["update", "-q"], log) {
                Ok(true) => {
                    println!(
                        "xtask: package lists refreshed ({:.0} s)",
                        t0.elapsed().as_secs_f64()
                    );
                    Ok(())
                }
                Ok(false) => Err(format!("apt-get update failed (see {})", log.display())),
                Err(e) => Err(e),
            }
        })
        .clone()
        .map_err(Unavailable::Failed)
}

/// Installs (or upgrades to the refreshed lists' candidates) `packages` with apt-get after this
/// run's refresh of the lists; `what` names the task in the messages.
fn install(packages: &[&str], what: &str) -> Result<(), Unavailable> {
    let log = &log();
    let Some(how) = privilege() else {
        return Err(Unavailable::NotPermitted(format!(
            "{} needs {} (not root and no password-less sudo: run `sudo apt-get update && sudo \
             apt-get install {}`)",
            what,
            packages.join(" "),
            packages.join(" ")
        )));
    };
    refresh(&how, log)?;
    println!(
        "xtask: installing {} for {what} (apt-get, log in {})",
        packages.join(" "),
        log.display()
    );
    let t0 = std::time::Instant::now();
    let args: Vec<&str> = ["install", "-y", "-q", "--no-install-recommends"]
        .into_iter()
        .chain(packages.iter().copied())
        .collect();
    match apt_get(&how, &args, log) {
        Ok(true) => {
            println!(
                "xtask: installed {} ({:.0} s)",
                packages
                    .iter()
                    .map(|p| format!("{p} {}", installed_version(p).unwrap_or_default()))
                    .collect::<Vec<_>>()
                    .join(", "),
                t0.elapsed().as_secs_f64()
            );
            Ok(())
        }
        Ok(false) => Err(Unavailable::Failed(format!(
            "apt-get install {} failed (see {})",
            packages.join(" "),
            log.display()
        ))),
        Err(e) => Err(Unavailable::Failed(e)),
    }
}

/// Installs those of `packages` that are missing, from freshly refreshed lists.
pub fn ensure(packages: &[&str], what: &str) -> Result<(), Unavailable> {
    let missing: Vec<&str> = packages.iter().copied().filter(|p| !installed(p)).collect();
    if missing.is_empty() {
        return Ok(());
    }
    install(&missing, what)
}

/// Upgrades `packages` (installed or not) to the candidates of freshly refreshed lists.
pub fn upgrade(packages: &[&str], what: &str) -> Result<(), Unavailable> {
    install(packages, what)
}

/// [`ensure`] for a task that cannot go on without the packages: every failure is its one line.
pub fn require(packages: &[&str], what: &str) -> Res<()> {
    ensure(packages, what).map_err(|e| e.message().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_installed_version_is_read_from_dpkg() {
        // dpkg itself is installed on every Debian machine, a made-up name on none.
        let v = installed_version("dpkg").expect("dpkg is installed");
        assert!(v.chars().next().is_some_and(|c| c.is_ascii_digit()), "{v}");
        assert!(installed("dpkg"));
        assert_eq!(installed_version("screwfmu-no-such-package"), None);
        assert!(!installed("screwfmu-no-such-package"));
    }
}
