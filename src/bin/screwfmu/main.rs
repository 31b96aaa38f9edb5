//! `screwfmu`: the command-line program of the project.
//!
//! ```text
//! screwfmu mobility sle3 [--beta RAD]
//! screwfmu mobility hoop [--n N] [--theta DEG] [--part hoop|one-sector|two-sectors]
//! screwfmu deploy sle3 [--out DIR] [--dt S]
//! screwfmu deploy hoop [--n N] [--out DIR]
//! screwfmu mobility FILE [--angle RAD]
//! screwfmu deploy FILE [--out DIR]
//! screwfmu describe sle3 [--out FILE]
//! screwfmu describe hoop [--n N] [--part PART] [--out FILE]
//! screwfmu view sle3|hoop|FILE [--n N] [--csv CSV] [--out X.html]
//! ```
//! Modules: `args` (the command and option tables, parsing, `--help`), `error` (the one error
//! type and its exit codes), `sle3` (the triple-SLE commands), `hoop` (the double hoop's),
//! `file` (a mechanism file's), `describe` (the built-ins as mechanism files), `table` (CSV),
//! `plot` (SVG line charts), `summary` (what deployments' summaries share), `view` (the 3D
//! page). Results go to stdout, one-line errors to stderr;
//! exit status 0, 2 (bad arguments or output, missing command) or 1 (computation failed).

mod args;
mod describe;
mod error;
mod file;
// NOTE: `hoop.rs` (the double hoop's commands) provides `AVAILABLE`, `mobility(&HoopMobilityArgs)`
// and `deploy(&HoopDeployArgs)`, the interface `args.rs` and `--help` rely on.
mod hoop;
mod plot;
mod sle3;
mod summary;
mod table;
mod view;

use args::Command;
use error::CliError;
use std::io::Write as _;
use std::process::ExitCode;

fn main() -> ExitCode {
    // A bug must still end in one line, not a backtrace (RUST_BACKTRACE may be set).
    std::panic::set_hook(Box::new(|info| {
        let msg = info.to_string().replace('\n', " ");
        eprintln!("screwfmu: internal error (please report): {msg}");
    }));
    let argv: Result<Vec<String>, _> = std::env::args_os()
        .skip(1)
        .map(|a| {
            a.into_string()
                .map_err(|a| CliError::usage(format!("argument {a:?} is not valid UTF-8")))
        })
        .collect();
    match argv.and_then(|a| run(&a)) {
        Ok(text) => {
            let mut out = std::io::stdout().lock();
            // NOTE: a closed stdout (e.g. `| head`) is not an error of ours.
            let _ = out.write_all(text.as_bytes());
            let _ = out.flush();
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("screwfmu: error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

/// Runs one command line; returns what goes to stdout.
fn run(argv: &[String]) -> Result<String, CliError> {
    match args::parse(argv)? {
        Command::Help => Ok(args::help(hoop::AVAILABLE)),
        Command::Version => Ok(concat!("screwfmu ", env!("CARGO_PKG_VERSION"), "\n").into()),
        Command::MobilitySle3 { beta } => sle3::mobility(beta),
        Command::DeploySle3 { out, dt } => sle3::deploy(&out, dt),
        Command::MobilityHoop(a) => hoop::mobility(&a),
        Command::DeployHoop(a) => hoop::deploy(&a),
        Command::MobilityFile { path, angle } => file::mobility(&path, angle),
        Command::DeployFile { path, out } => file::deploy(&path, &out),
        Command::DescribeSle3 { out } => describe::sle3(out.as_deref()),
        Command::DescribeHoop { n, part, out } => describe::hoop(n, part, out.as_deref()),
        Command::View(a) => view::view(&a),
    }
}
