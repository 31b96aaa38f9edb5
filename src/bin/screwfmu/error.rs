//! The command-line program's one error type and its exit codes.

use std::fmt;
use std::path::Path;

/// Exit code of a bad invocation: unknown command or option, bad or out-of-range value, an
/// input file that cannot be read or is not a valid mechanism file, an output directory that
/// cannot be written.
pub const EXIT_USAGE: u8 = 2;

/// Exit code of a failure of the computation itself (e.g. the solver meets a singular
/// configuration during a deployment).
pub const EXIT_FAILURE: u8 = 1;

/// Everything that can stop a command. Each variant renders as one line.
#[derive(Debug, Clone, PartialEq)]
pub enum CliError {
    /// The arguments are wrong (unknown command or flag, bad value).
    Usage(String),
    /// An output file or directory cannot be written.
    Output(String),
    /// An input file cannot be read or is not a valid mechanism file (for the command).
    Input(String),
    /// The computation failed.
    Engine(String),
}

impl CliError {
    /// A usage error.
    pub fn usage(msg: impl Into<String>) -> Self {
        Self::Usage(msg.into())
    }

    /// An output error for `path`.
    pub fn output(what: &str, path: &Path, err: impl fmt::Display) -> Self {
        Self::Output(format!("cannot {what} '{}': {err}", path.display()))
    }

    /// The process exit code for this error.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Usage(_) | Self::Output(_) | Self::Input(_) => EXIT_USAGE,
            Self::Engine(_) => EXIT_FAILURE,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let msg = match self {
            Self::Usage(m) | Self::Output(m) | Self::Input(m) | Self::Engine(m) => m,
        };
        // One line, whatever the message carries (e.g. an io::Error with a newline).
        let one_line: String = msg
            .chars()
            .map(|c| if c == '\n' || c == '\r' { ' ' } else { c })
            .collect();
        f.write_str(&one_line)
    }
}
