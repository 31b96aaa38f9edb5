//! Argument parsing. One table of commands and one table of options drive the parser and the
//! `--help` text (the ripgrep `FLAGS` pattern), so the two cannot drift.

use crate::error::CliError;
use std::f64::consts::{FRAC_PI_2, PI};
use std::path::PathBuf;

/// What to do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verb {
    /// Mobility report at one configuration.
    Mobility,
    /// Default deployment scenario to CSV and plots.
    Deploy,
    /// A built-in mechanism written as a mechanism file.
    Describe,
    /// The page with the 3D view of a motion (`view.rs`).
    View,
}

impl Verb {
    /// Every verb, in the order of `--help`.
    const ALL: [Verb; 4] = [Verb::Mobility, Verb::Deploy, Verb::Describe, Verb::View];

    /// The word on the command line.
    fn word(self) -> &'static str {
        match self {
            Verb::Mobility => "mobility",
            Verb::Deploy => "deploy",
            Verb::Describe => "describe",
            Verb::View => "view",
        }
    }
}

/// Which mechanism.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mech {
    /// The triple-SLE unit (SPEC §1).
    Sle3,
    /// The double-hoop truss (SPEC §2).
    Hoop,
    /// A mechanism file (SPEC §5), named by its path.
    File,
}

impl Mech {
    /// The word on the command line (`FILE` for a mechanism file's path).
    fn word(self) -> &'static str {
        match self {
            Mech::Sle3 => "sle3",
            Mech::Hoop => "hoop",
            Mech::File => "FILE",
        }
    }
}

/// One `screwfmu <verb> <mechanism>` command of the table.
pub struct CommandSpec {
    /// The verb.
    pub verb: Verb,
    /// The mechanism.
    pub mech: Mech,
    /// One line for `--help`.
    pub summary: &'static str,
}

/// One `--option VALUE` of the table.
pub struct FlagSpec {
    /// The option, with its leading dashes.
    pub name: &'static str,
    /// The value's placeholder in `--help`.
    pub value: &'static str,
    /// The commands that accept it.
    pub commands: &'static [(Verb, Mech)],
    /// What it does, for `--help` (default and admissible range included).
    pub help: &'static str,
}

/// The commands.
pub const COMMANDS: &[CommandSpec] = &[
    CommandSpec {
        verb: Verb::Mobility,
        mech: Mech::Sle3,
        summary: "mobility report of the triple-SLE unit (paper 1) at one drive angle β",
    },
    CommandSpec {
        verb: Verb::Mobility,
        mech: Mech::Hoop,
        summary: "mobility report of the double-hoop truss (paper 2) or of one of its sub-assemblies",
    },
    CommandSpec {
        verb: Verb::Deploy,
        mech: Mech::Sle3,
        summary: "default deployment of the triple-SLE unit (ω_A = sin t, β(0) = 0.1 rad, t in [0, 2] s) to CSV and SVG plots",
    },
    CommandSpec {
        verb: Verb::Deploy,
        mech: Mech::Hoop,
        summary: "default deployment of the double-hoop truss (cycloidal 10° -> 118° in 120 s) to CSV and SVG plots",
    },
    CommandSpec {
        verb: Verb::Mobility,
        mech: Mech::File,
        summary: "mobility report of the mechanism of a mechanism file (SPEC §5), whatever its DOF",
    },
    CommandSpec {
        verb: Verb::Deploy,
        mech: Mech::File,
        summary: "the default scenario of a mechanism file ([scenario]: cycloidal from drive.angle to `to` in \
                  `duration` s) to CSV and SVG plots; the mechanism must have DOF 1",
    },
    CommandSpec {
        verb: Verb::Describe,
        mech: Mech::Sle3,
        summary: "writes the triple-SLE unit (SPEC §1 defaults) as a mechanism file, assembled at β = 0.1",
    },
    CommandSpec {
        verb: Verb::Describe,
        mech: Mech::Hoop,
        summary: "writes the double-hoop truss (SPEC §2 defaults) or a sub-assembly as a mechanism file, \
                  assembled at θ = 10°",
    },
    CommandSpec {
        verb: Verb::View,
        mech: Mech::Sle3,
        summary: "the self-contained HTML page with the 3D view of the triple-SLE unit moving through its default scenario or a CSV's drive angles",
    },
    CommandSpec {
        verb: Verb::View,
        mech: Mech::Hoop,
        summary: "the self-contained HTML page with the 3D view of the double-hoop truss moving through its default scenario or a CSV's drive angles",
    },
    CommandSpec {
        verb: Verb::View,
        mech: Mech::File,
        summary: "the self-contained HTML page with the 3D view of a mechanism file's mechanism moving through its default \
                  scenario (placed by loop closure) or a CSV's drive angles; the mechanism must have DOF 1",
    },
];

const MOBILITY_SLE3: (Verb, Mech) = (Verb::Mobility, Mech::Sle3);
const MOBILITY_HOOP: (Verb, Mech) = (Verb::Mobility, Mech::Hoop);
const DEPLOY_SLE3: (Verb, Mech) = (Verb::Deploy, Mech::Sle3);
const DEPLOY_HOOP: (Verb, Mech) = (Verb::Deploy, Mech::Hoop);
const MOBILITY_FILE: (Verb, Mech) = (Verb::Mobility, Mech::File);
const DEPLOY_FILE: (Verb, Mech) = (Verb::Deploy, Mech::File);
const DESCRIBE_SLE3: (Verb, Mech) = (Verb::Describe, Mech::Sle3);
const DESCRIBE_HOOP: (Verb, Mech) = (Verb::Describe, Mech::Hoop);
const VIEW_SLE3: (Verb, Mech) = (Verb::View, Mech::Sle3);
const VIEW_HOOP: (Verb, Mech) = (Verb::View, Mech::Hoop);
const VIEW_FILE: (Verb, Mech) = (Verb::View, Mech::File);

/// The options.
pub const FLAGS: &[FlagSpec] = &[
    FlagSpec {
        name: "--beta",
        value: "RAD",
        commands: &[MOBILITY_SLE3],
        help: "drive angle β in rad, in (0, π/2]; a number or a multiple of pi (pi/4, 0.3*pi, pi/2); \
               the default is the default scenario's start. β = π/2 (flat) is the singular end: the \
               report says so and gives the DOF of the regular configurations next to it",
    },
    FlagSpec {
        name: "--angle",
        value: "RAD",
        commands: &[MOBILITY_FILE],
        help: "drive angle in rad (a number or a multiple of pi, as for --beta), in the file's \
               (drive.min, drive.max); the mechanism is placed there by loop closure",
    },
    FlagSpec {
        name: "--n",
        value: "N",
        commands: &[MOBILITY_HOOP, DEPLOY_HOOP, DESCRIBE_HOOP, VIEW_HOOP],
        help: "number of sides of the hoop, an integer >= 3",
    },
    FlagSpec {
        name: "--theta",
        value: "DEG",
        commands: &[MOBILITY_HOOP],
        help: "scissors angle θ in degrees, in (0, φ] (φ = 120° by default; θ = φ is the singular, \
               fully deployed end)",
    },
    FlagSpec {
        name: "--part",
        value: "PART",
        commands: &[MOBILITY_HOOP, DESCRIBE_HOOP],
        help: "the assembly to analyse or describe: hoop (the closed double hoop), one-sector (one side of each hoop \
               with the connected scissors at both ends) or two-sectors",
    },
    FlagSpec {
        name: "--out",
        value: "DIR",
        commands: &[DEPLOY_SLE3, DEPLOY_HOOP, DEPLOY_FILE],
        help: "output directory, created if missing",
    },
    FlagSpec {
        name: "--out",
        value: "FILE",
        commands: &[DESCRIBE_SLE3, DESCRIBE_HOOP],
        help: "the mechanism file to write (its directory must exist); '-' or no --out writes to stdout",
    },
    FlagSpec {
        name: "--out",
        value: "X.html",
        commands: &[VIEW_SLE3, VIEW_HOOP, VIEW_FILE],
        help: "the page to write (its directory is created if missing)",
    },
    FlagSpec {
        name: "--csv",
        value: "FILE",
        commands: &[VIEW_SLE3, VIEW_HOOP, VIEW_FILE],
        help: "a CSV of screwfmu deploy or of an FMU run whose time ('time' or 't') and drive-angle \
               ('beta', 'theta', 'angle' or 'q') columns give the motion to show; without it, the \
               default scenario",
    },
    FlagSpec {
        name: "--dt",
        value: "S",
        commands: &[DEPLOY_SLE3],
        help: "output interval in s; the 2 s of the scenario must be a whole number of intervals, \
               at most 200000",
    },
];

/// The admissible drive angles of `mobility sle3 --beta`: (0, π/2], the flat end included.
pub const BETA_MAX: f64 = FRAC_PI_2;

/// Default `--beta`: the default scenario's β(0).
pub const DEFAULT_BETA: f64 = 0.1;

/// Default `--dt` (s).
pub const DEFAULT_DT: f64 = 0.01;

/// Smallest `--dt` accepted (s): 2 s / 1e-5 s = 200000 intervals, a 43 MB CSV.
pub const MIN_DT: f64 = 1e-5;

/// What `--part` selects for the hoop's mobility report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HoopPart {
    /// The closed double hoop of N sectors.
    Hoop,
    /// One side of each hoop with the connected scissors at both of its ends (paper 2, Eq. 19).
    OneSector,
    /// Two sides (paper 2, Eq. 22).
    TwoSectors,
}

/// Arguments of `screwfmu mobility hoop`.
#[derive(Clone, Debug, PartialEq)]
pub struct HoopMobilityArgs {
    /// Number of sides; `None` means the mechanism's default (12).
    pub n: Option<u32>,
    /// Scissors angle θ (degrees), not yet range-checked (the range depends on φ); `None`
    /// means the hoop module's default configuration.
    pub theta_deg: Option<f64>,
    /// The assembly to analyse.
    pub part: HoopPart,
}

/// Arguments of `screwfmu deploy hoop`.
#[derive(Clone, Debug, PartialEq)]
pub struct HoopDeployArgs {
    /// Number of sides; `None` means the mechanism's default (12).
    pub n: Option<u32>,
    /// Output directory.
    pub out: PathBuf,
}

/// A parsed command line.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Print the help.
    Help,
    /// Print the version.
    Version,
    /// `mobility sle3`.
    MobilitySle3 {
        /// Drive angle (rad), in (0, π/2].
        beta: f64,
    },
    /// `deploy sle3`.
    DeploySle3 {
        /// Output directory.
        out: PathBuf,
        /// Output interval (s).
        dt: f64,
    },
    /// `mobility hoop`.
    MobilityHoop(HoopMobilityArgs),
    /// `deploy hoop`.
    DeployHoop(HoopDeployArgs),
    /// `mobility FILE`.
    MobilityFile {
        /// The mechanism file.
        path: PathBuf,
        /// `--angle` (rad), not yet range-checked (the range is the file's).
        angle: Option<f64>,
    },
    /// `deploy FILE`.
    DeployFile {
        /// The mechanism file.
        path: PathBuf,
        /// Output directory.
        out: PathBuf,
    },
    /// `describe sle3`.
    DescribeSle3 {
        /// Where to write the file; `None`: stdout.
        out: Option<PathBuf>,
    },
    /// `describe hoop`.
    DescribeHoop {
        /// Number of sides; `None` means the mechanism's default (12).
        n: Option<u32>,
        /// The assembly to describe.
        part: HoopPart,
        /// Where to write the file; `None`: stdout.
        out: Option<PathBuf>,
    },
    /// `view sle3|hoop|FILE`.
    View(crate::view::ViewArgs),
}

const SEE_HELP: &str = "see 'screwfmu --help'";

/// Parses the arguments after the program name.
pub fn parse(args: &[String]) -> Result<Command, CliError> {
    if args.iter().any(|a| a == "-h" || a == "--help") || args.first().is_some_and(|a| a == "help")
    {
        return Ok(Command::Help);
    }
    if args.iter().any(|a| a == "-V" || a == "--version") {
        return Ok(Command::Version);
    }
    let verbs: Vec<&str> = Verb::ALL.iter().map(|v| v.word()).collect();
    let Some(verb_arg) = args.first() else {
        return Err(CliError::usage(format!(
            "missing command: expected 'screwfmu <{}> <sle3|hoop|FILE> [OPTIONS]'; {SEE_HELP}",
            verbs.join("|")
        )));
    };
    let Some(verb) = Verb::ALL.into_iter().find(|v| v.word() == verb_arg) else {
        return Err(CliError::usage(format!(
            "unknown command '{verb_arg}': expected {}; {SEE_HELP}",
            quoted_or(&verbs)
        )));
    };
    let mechs: Vec<Mech> = COMMANDS
        .iter()
        .filter(|c| c.verb == verb)
        .map(|c| c.mech)
        .collect();
    let words: Vec<&str> = mechs
        .iter()
        .map(|m| match m {
            Mech::File => "a mechanism file",
            m => m.word(),
        })
        .collect();
    let Some(mech_arg) = args.get(1) else {
        let examples: Vec<String> = mechs
            .iter()
            .map(|m| format!("'screwfmu {verb_arg} {}'", m.word()))
            .collect();
        return Err(CliError::usage(format!(
            "'{verb_arg}' needs a mechanism: {}",
            examples.join(" or ")
        )));
    };
    let mech = match mechs
        .iter()
        .copied()
        .find(|m| *m != Mech::File && m.word() == mech_arg)
    {
        Some(m) => m,
        None if mechs.contains(&Mech::File) => file_argument(verb_arg, mech_arg, &words)?,
        None => {
            return Err(CliError::usage(format!(
                "unknown mechanism '{mech_arg}' for '{verb_arg}': expected {}; {SEE_HELP}",
                quoted_or(&words)
            )));
        }
    };
    let values = collect_flags(verb, mech, &args[2..])?;
    let get = |name: &str| {
        values
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.as_str())
    };
    let n = get("--n").map(parse_sides).transpose()?;
    let part = || match get("--part") {
        None | Some("hoop") => Ok(HoopPart::Hoop),
        Some("one-sector") => Ok(HoopPart::OneSector),
        Some("two-sectors") => Ok(HoopPart::TwoSectors),
        Some(other) => Err(CliError::usage(format!(
            "invalid value '{other}' for --part: expected hoop, one-sector or two-sectors"
        ))),
    };
    let path = || PathBuf::from(mech_arg);
    Ok(match (verb, mech) {
        (Verb::Mobility, Mech::Sle3) => Command::MobilitySle3 {
            beta: match get("--beta") {
                Some(v) => parse_beta(v)?,
                None => DEFAULT_BETA,
            },
        },
        (Verb::Deploy, Mech::Sle3) => Command::DeploySle3 {
            out: parse_out(get("--out"), "out/sle3")?,
            dt: match get("--dt") {
                Some(v) => parse_dt(v)?,
                None => DEFAULT_DT,
            },
        },
        (Verb::Mobility, Mech::Hoop) => Command::MobilityHoop(HoopMobilityArgs {
            n,
            theta_deg: get("--theta")
                .map(|v| parse_finite("--theta", v, "an angle in degrees"))
                .transpose()?,
            part: part()?,
        }),
        (Verb::Deploy, Mech::Hoop) => Command::DeployHoop(HoopDeployArgs {
            n,
            out: parse_out(get("--out"), "out/hoop")?,
        }),
        (Verb::Mobility, Mech::File) => Command::MobilityFile {
            path: path(),
            angle: get("--angle")
                .map(|v| parse_angle("--angle", v))
                .transpose()?,
        },
        (Verb::Deploy, Mech::File) => {
            let stem = path()
                .file_stem()
                .map_or("mechanism".into(), |s| s.to_string_lossy().into_owned());
            Command::DeployFile {
                path: path(),
                out: parse_out(get("--out"), &format!("out/{stem}"))?,
            }
        }
        (Verb::Describe, Mech::Sle3) => Command::DescribeSle3 {
            out: parse_file_out(get("--out"))?,
        },
        (Verb::Describe, Mech::Hoop) => Command::DescribeHoop {
            n,
            part: part()?,
            out: parse_file_out(get("--out"))?,
        },
        (Verb::View, m) => {
            use crate::view::Source;
            let (source, default_out) = match m {
                Mech::Sle3 => (Source::Sle3, "out/view/sle3.html".to_string()),
                Mech::Hoop => (Source::Hoop(n), "out/view/hoop.html".to_string()),
                Mech::File => {
                    let stem = path()
                        .file_stem()
                        .map_or("mechanism".into(), |s| s.to_string_lossy().into_owned());
                    (Source::File(path()), format!("out/view/{stem}.html"))
                }
            };
            Command::View(crate::view::ViewArgs {
                source,
                csv: get("--csv").map(PathBuf::from),
                out: parse_out(get("--out"), &default_out)?,
            })
        }
        (verb, mech) => {
            return Err(CliError::usage(format!(
                "'screwfmu {} {}' is not a command; {SEE_HELP}",
                verb.word(),
                mech.word()
            )));
        }
    })
}

/// The mechanism argument of a command that takes a file: an existing path, or an error that
/// says what was expected.
fn file_argument(verb: &str, arg: &str, words: &[&str]) -> Result<Mech, CliError> {
    let path = std::path::Path::new(arg);
    if path.exists() {
        return Ok(Mech::File);
    }
    // A bare word (no extension, no directory) was meant as a mechanism name.
    if path.extension().is_none() && path.parent().is_none_or(|p| p.as_os_str().is_empty()) {
        Err(CliError::usage(format!(
            "unknown mechanism '{arg}' for '{verb}': expected {} (no file '{arg}' exists); {SEE_HELP}",
            quoted_or(words)
        )))
    } else {
        Err(CliError::usage(format!(
            "cannot read mechanism file '{arg}': no such file"
        )))
    }
}

/// `'a', 'b' or 'c'` (words that are not identifiers stay unquoted).
fn quoted_or(words: &[&str]) -> String {
    let q: Vec<String> = words
        .iter()
        .map(|w| {
            if w.contains(' ') {
                (*w).to_string()
            } else {
                format!("'{w}'")
            }
        })
        .collect();
    match q.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        Some((last, _)) => last.clone(),
        None => String::new(),
    }
}

/// Pairs every option with its value, checking that it exists, applies to the command and is
/// given once.
fn collect_flags(
    verb: Verb,
    mech: Mech,
    rest: &[String],
) -> Result<Vec<(&'static str, String)>, CliError> {
    let command = command_name(verb, mech);
    let mut out: Vec<(&'static str, String)> = Vec::new();
    let mut it = rest.iter();
    while let Some(arg) = it.next() {
        if !arg.starts_with("--") {
            return Err(CliError::usage(format!(
                "unexpected argument '{arg}' for '{command}'; {SEE_HELP}"
            )));
        }
        let (name, inline) = match arg.split_once('=') {
            Some((n, v)) => (n, Some(v.to_string())),
            None => (arg.as_str(), None),
        };
        let named: Vec<&FlagSpec> = FLAGS.iter().filter(|f| f.name == name).collect();
        if named.is_empty() {
            return Err(CliError::usage(format!(
                "unknown option '{name}' for '{command}' (its options: {}); {SEE_HELP}",
                options_of(verb, mech)
            )));
        }
        let Some(spec) = named.iter().find(|f| f.commands.contains(&(verb, mech))) else {
            return Err(CliError::usage(format!(
                "option {name} does not apply to '{command}' (its options: {}); {SEE_HELP}",
                options_of(verb, mech)
            )));
        };
        let value = match inline {
            Some(v) => v,
            None => match it.next() {
                Some(v) => v.clone(),
                None => {
                    return Err(CliError::usage(format!(
                        "option {name} needs a value ({name} {})",
                        spec.value
                    )));
                }
            },
        };
        if out.iter().any(|(n, _)| *n == spec.name) {
            return Err(CliError::usage(format!("option {name} is given twice")));
        }
        out.push((spec.name, value));
    }
    Ok(out)
}

fn command_name(verb: Verb, mech: Mech) -> String {
    format!("screwfmu {} {}", verb.word(), mech.word())
}

fn options_of(verb: Verb, mech: Mech) -> String {
    let names: Vec<&str> = FLAGS
        .iter()
        .filter(|f| f.commands.contains(&(verb, mech)))
        .map(|f| f.name)
        .collect();
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}

/// A finite number, or a usage error naming the option and what was expected.
fn parse_finite(name: &str, v: &str, expected: &str) -> Result<f64, CliError> {
    match v.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        Ok(_) => Err(CliError::usage(format!(
            "invalid value '{v}' for {name}: not a finite number (expected {expected})"
        ))),
        Err(_) => Err(CliError::usage(format!(
            "invalid value '{v}' for {name}: not a number (expected {expected})"
        ))),
    }
}

/// An angle in rad: a number, or `pi`, `pi/D`, `Kpi`, `K*pi`, `K*pi/D` (also with `π`).
pub fn parse_angle(name: &str, v: &str) -> Result<f64, CliError> {
    const EXPECTED: &str = "an angle in rad such as 0.5, pi/4 or 0.3*pi";
    let s = v.trim().to_ascii_lowercase().replace('π', "pi");
    let Some((before, after)) = s.split_once("pi") else {
        return parse_finite(name, v, EXPECTED);
    };
    let bad = || {
        CliError::usage(format!(
            "invalid value '{v}' for {name}: not a number (expected {EXPECTED})"
        ))
    };
    let factor = match before.trim_end_matches('*').trim() {
        "" => 1.0,
        "-" => -1.0,
        k => parse_finite(name, k, EXPECTED).map_err(|_| bad())?,
    };
    let divisor = match after.trim() {
        "" => 1.0,
        d => match d.strip_prefix('/') {
            Some(d) => parse_finite(name, d, EXPECTED).map_err(|_| bad())?,
            None => return Err(bad()),
        },
    };
    let x = factor * PI / divisor;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(CliError::usage(format!(
            "invalid value '{v}' for {name}: not a finite angle (expected {EXPECTED})"
        )))
    }
}

/// `--beta`: an angle in (0, π/2].
fn parse_beta(v: &str) -> Result<f64, CliError> {
    let beta = parse_angle("--beta", v)?;
    // NOTE: `pi/2` parses to exactly FRAC_PI_2 (π and the division by 2 are both exact in
    // binary), so the flat end is reachable by name.
    if beta > 0.0 && beta <= BETA_MAX {
        Ok(beta)
    } else {
        Err(CliError::usage(format!(
            "--beta {v}: β = {beta} rad is outside the admissible range (0, π/2] = (0, {BETA_MAX}] rad \
             (0 is folded, π/2 flat)"
        )))
    }
}

/// `--dt`: an output interval that divides the 2 s scenario into at most 200000 whole steps.
fn parse_dt(v: &str) -> Result<f64, CliError> {
    let dt = parse_finite("--dt", v, "an interval in s such as 0.01")?;
    let stop = screwfmu::mechanisms::sle3::DEFAULT_STOP_TIME;
    if !(dt >= MIN_DT && dt <= stop) {
        return Err(CliError::usage(format!(
            "--dt {v}: the output interval must be in [{MIN_DT}, {stop}] s"
        )));
    }
    steps(stop, dt).map(|_| dt).ok_or_else(|| {
        CliError::usage(format!(
            "--dt {v}: the scenario's {stop} s is not a whole number of {dt} s intervals"
        ))
    })
}

/// The number of intervals of length `dt` in `[0, stop]`, when it is a whole number (to a
/// relative 1e-9: decimal intervals such as 0.01 are not exact in binary).
pub fn steps(stop: f64, dt: f64) -> Option<usize> {
    /// How far from a whole number `stop / dt` may be: far above the rounding of a decimal
    /// `dt` (≈ 1e-16 relative), far below any intended fraction of an interval.
    const WHOLE: f64 = 1e-9;
    let ratio = stop / dt;
    let n = ratio.round();
    ((ratio - n).abs() <= WHOLE * n && n >= 1.0).then_some(n as usize)
}

/// `--n`: an integer number of sides, at least 3.
fn parse_sides(v: &str) -> Result<u32, CliError> {
    match v.trim().parse::<u32>() {
        Ok(n) if n >= 3 => Ok(n),
        Ok(n) => Err(CliError::usage(format!(
            "--n {v}: a hoop needs at least 3 sides (N = {n} given)"
        ))),
        Err(_) => Err(CliError::usage(format!(
            "invalid value '{v}' for --n: expected a whole number of sides >= 3"
        ))),
    }
}

/// `--out FILE` of `describe`: `None` (stdout) when absent or `-`.
fn parse_file_out(v: Option<&str>) -> Result<Option<PathBuf>, CliError> {
    match v {
        Some("") => Err(CliError::usage("--out needs a file name, not ''")),
        Some("-") | None => Ok(None),
        Some(f) => Ok(Some(PathBuf::from(f))),
    }
}

/// `--out`, or the default directory.
fn parse_out(v: Option<&str>, default: &str) -> Result<PathBuf, CliError> {
    match v {
        Some("") => Err(CliError::usage("--out needs a directory name, not ''")),
        Some(dir) => Ok(PathBuf::from(dir)),
        None => Ok(PathBuf::from(default)),
    }
}

/// The `--help` text, from the tables.
pub fn help(hoop_available: bool) -> String {
    let mut s = String::new();
    s.push_str(concat!(
        "screwfmu ",
        env!("CARGO_PKG_VERSION"),
        " - screw-theory kinematics and dynamics of deployable scissor mechanisms\n\n"
    ));
    s.push_str(
        "USAGE:\n    screwfmu <COMMAND> <sle3|hoop|FILE> [OPTIONS]\n    (FILE: a mechanism file, SPEC §5; \
         see docs/mechanism-files.md)\n\nCOMMANDS:\n",
    );
    for c in COMMANDS {
        let name = command_name(c.verb, c.mech);
        let opts: Vec<String> = FLAGS
            .iter()
            .filter(|f| f.commands.contains(&(c.verb, c.mech)))
            .map(|f| format!("[{} {}]", f.name, f.value))
            .collect();
        s.push_str(&format!("    {name} {}\n", opts.join(" ")));
        let unavailable = if c.mech == Mech::Hoop && !hoop_available {
            " (not available in this build)"
        } else {
            ""
        };
        s.push_str(&wrap(&format!("{}{unavailable}", c.summary), 8, 92));
    }
    s.push_str("\nOPTIONS:\n");
    for f in FLAGS {
        s.push_str(&format!("    {} {}\n", f.name, f.value));
        s.push_str(&wrap(
            &format!("{} (default {})", f.help, default_of(f)),
            8,
            92,
        ));
    }
    s.push_str(
        "    -h, --help\n        print this help\n    -V, --version\n        print the version\n",
    );
    s.push_str(&format!(
        "\nOUTPUT of deploy sle3 (in --out): sle3_trajectory.csv (one row per output time; header\n\
         'name [unit]'; time, β, rate and acceleration of all 15 joints, position, angular and linear\n\
         velocity, angular and linear acceleration of all 12 bodies' centres of mass, world frame,\n\
         kinetic and potential energy, drive torque) and SVG plots like paper 1's Figs. 6-10:\n\
         sle3_angular_velocity.svg, sle3_linear_velocity.svg, sle3_angular_acceleration.svg,\n\
         sle3_linear_acceleration.svg, sle3_input_torque.svg, and sle3_energy.svg.\n\
         \nOUTPUT of deploy hoop (in --out; every {dt} s of the {stop} s scenario): hoop_trajectory.csv\n\
         (time, θ, its rate and acceleration, torque, energies, and the motion of paper 2's selected\n\
         components), hoop_fig18_angular_velocity.svg ... hoop_fig22_torque.svg like paper 2's\n\
         Figs. 18-22, and hoop_top_view.svg, hoop_side_view.svg.\n\
         \nOUTPUT of deploy FILE (in --out; {file_rows} output times over the scenario, the last one\n\
         before it when `to` is an end of the range): <name>_trajectory.csv (time, drive angle, rate\n\
         and acceleration, torque, kinetic and potential energy, and per body the position, angular\n\
         and linear velocity, angular and linear acceleration of its centre of mass, world frame) and\n\
         <name>_drive.svg, <name>_torque.svg, <name>_energy.svg, <name>_body_speeds.svg.\n\
         \nOUTPUT of describe: the mechanism file's TOML text (stdout or --out FILE).\n\
         \nConventions: SI units and rad (degrees where an option says so); world frame with z up (the\n\
         hoop's axis), origin at the fixed body's centre (hub 0; node OB_0); positive drive torque\n\
         does positive work as the drive angle (β, θ, a file's drive angle) increases.\n\
         \nEXIT STATUS: 0 success; 2 bad arguments, an unreadable or invalid mechanism file (or one\n\
         with DOF other than 1 for deploy), or unwritable output; 1 a failure of the computation.\n",
        dt = crate::hoop::DEPLOY_DT,
        file_rows = crate::file::INTERVALS + 1,
        stop = screwfmu::mechanisms::double_hoop::DEFAULT_STOP_TIME,
    ));
    s
}

/// The default of an option, in words, from the constants the commands use.
fn default_of(flag: &FlagSpec) -> String {
    let hoop = screwfmu::mechanisms::double_hoop::DoubleHoopParams::default();
    match (flag.name, flag.value) {
        ("--out", "FILE") => return "stdout".into(),
        ("--out", "X.html") => {
            return "out/view/sle3.html, out/view/hoop.html or out/view/<FILE's stem>.html".into();
        }
        ("--out", _) => return "out/sle3, out/hoop or out/<FILE's stem>".into(),
        ("--angle", _) => return "the file's drive.angle".into(),
        _ => {}
    }
    match flag.name {
        "--beta" => format!("{DEFAULT_BETA}"),
        "--n" => format!("{}", hoop.sides),
        "--theta" => format!("{}", crate::hoop::DEFAULT_THETA_DEG),
        "--part" => "hoop".into(),
        "--dt" => format!("{DEFAULT_DT}"),
        _ => "none".into(),
    }
}

/// Wraps `text` at `width` columns with an `indent`.
fn wrap(text: &str, indent: usize, width: usize) -> String {
    let mut out = String::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && indent + line.chars().count() + 1 + word.chars().count() > width {
            out.push_str(&" ".repeat(indent));
            out.push_str(&line);
            out.push('\n');
            line.clear();
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        out.push_str(&" ".repeat(indent));
        out.push_str(&line);
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn argv(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    #[test]
    fn angles_in_multiples_of_pi() {
        assert_eq!(parse_angle("--beta", "pi/2").unwrap(), FRAC_PI_2);
        assert_eq!(parse_angle("--beta", "π/4").unwrap(), PI / 4.0);
        assert_eq!(parse_angle("--beta", "0.3*pi").unwrap(), 0.3 * PI);
        assert_eq!(parse_angle("--beta", "2pi/8").unwrap(), 2.0 * PI / 8.0);
        assert_eq!(parse_angle("--beta", "0.25").unwrap(), 0.25);
        for bad in ["pie", "pi/", "x*pi", "pi*2", "nan", "inf", "", "1e999"] {
            assert!(parse_angle("--beta", bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn whole_steps_only() {
        assert_eq!(steps(2.0, 0.01), Some(200));
        assert_eq!(steps(2.0, 0.001), Some(2000));
        assert_eq!(steps(2.0, 2.0), Some(1));
        assert_eq!(steps(2.0, 0.3), None);
    }

    #[test]
    fn view_of_a_file_writes_out_view_stem_html_by_default() {
        let file = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/mechanisms/bennett.toml"
        );
        assert_eq!(
            parse(&argv(&format!("view {file}"))).unwrap(),
            Command::View(crate::view::ViewArgs {
                source: crate::view::Source::File(PathBuf::from(file)),
                csv: None,
                out: PathBuf::from("out/view/bennett.html"),
            })
        );
    }

    #[test]
    fn flags_parse_in_both_forms() {
        assert_eq!(
            parse(&argv("deploy sle3 --out=/tmp/x --dt 0.1")).unwrap(),
            Command::DeploySle3 {
                out: PathBuf::from("/tmp/x"),
                dt: 0.1
            }
        );
        assert!(parse(&argv("deploy sle3 --dt 0.1 --dt 0.2")).is_err());
        assert!(parse(&argv("deploy sle3 --beta 0.1")).is_err());
        assert!(parse(&argv("mobility sle3 extra")).is_err());
        assert_eq!(
            parse(&argv("mobility hoop --part two-sectors --n 6")).unwrap(),
            Command::MobilityHoop(HoopMobilityArgs {
                n: Some(6),
                theta_deg: None,
                part: HoopPart::TwoSectors
            })
        );
    }

    #[test]
    fn every_flag_applies_somewhere_and_is_documented() {
        for f in FLAGS {
            assert!(!f.commands.is_empty(), "{}", f.name);
            assert!(help(true).contains(f.name), "{}", f.name);
        }
    }
}
