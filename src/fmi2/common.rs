//! What every FMU unit shares, whatever it computes: the co-simulation states, the log
//! categories and the queued log, the instance's identity ([`Core`]: name, GUID, resource
//! location), the checks of `fmi2SetupExperiment` and `fmi2DoStep` arguments, and the envelope
//! of a serialized FMU state (magic, format version, GUID, checksum) with its [`Reader`].
//!
//! The mechanism instance (`instance`) and the spacecraft bus (`bus_instance`) both build on
//! these, so the rules an importer sees (allowed states, messages, time tolerance, the
//! treatment of a foreign or corrupted FMU state) are the same in every FMU.

use super::description::LOG_CATEGORIES;
use super::status::{Fmi2Error, Fmi2Res};
use crate::variables::{Causality, VarType, Variable};
use std::path::{Path, PathBuf};

/// The co-simulation states of FMI 2.0 that an instance can be in (StartAndEnd is "no
/// instance"; we never run steps asynchronously, so StepInProgress and StepCanceled never
/// happen).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi2DoStep`.
    StepComplete,
    /// After a discarded step (not produced by these FMUs, kept for the state mask).
    StepFailed,
    /// After `fmi2Terminate`.
    Terminated,
    /// After an error that makes the instance unusable except for reset and free.
    Error,
    /// Poisoned by a panic: only `fmi2FreeInstance` works.
    Fatal,
}

impl State {
    /// The byte that stands for the state in a serialized FMU state.
    pub fn code(self) -> u8 {
        match self {
            State::Instantiated => 1,
            State::InitializationMode => 2,
            State::StepComplete => 3,
            State::StepFailed => 4,
            State::Terminated => 5,
            State::Error => 6,
            State::Fatal => 7,
        }
    }

    /// The inverse of [`State::code`]; `None` for anything else, and for `Fatal` (a poisoned
    /// instance is never saved).
    pub fn from_code(c: u8) -> Option<Self> {
        Some(match c {
            1 => State::Instantiated,
            2 => State::InitializationMode,
            3 => State::StepComplete,
            4 => State::StepFailed,
            5 => State::Terminated,
            6 => State::Error,
            _ => return None,
        })
    }
}

/// Log categories, in [`LOG_CATEGORIES`] order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// `logEvents`.
    Events = 0,
    /// `logStatusWarning`.
    Warning = 1,
    /// `logStatusDiscard`.
    Discard = 2,
    /// `logStatusError`.
    Error = 3,
    /// `logStatusFatal`.
    Fatal = 4,
}

impl Category {
    /// Whether messages of this category reach the logger whatever `fmi2SetDebugLogging`
    /// says: errors and fatal errors do (as in the Modelica Reference FMUs, whose `logError`
    /// ignores the debug switches), so a host that switches debug logging off, as fmpy and
    /// FMI++ do after instantiating, still shows why a call returned `fmi2Error`.
    pub fn always_logged(self) -> bool {
        matches!(self, Category::Error | Category::Fatal)
    }
}

/// A message waiting to be sent to the importer's logger.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogRecord {
    /// Its category.
    pub category: Category,
    /// The text (never used as a format string).
    pub message: String,
}

/// Relative tolerance on `currentCommunicationPoint` (Reference-FMUs-style `isClose`): the
/// importer adds its step sizes in its own order, so its time may differ from ours by rounding
/// (a few ulps per step); 1e-12 · (1 + |t|) allows thousands of ulps and still rejects any time
/// an importer could mean as different.
pub const TIME_TOLERANCE: f64 = 1e-12;

/// The identity and the log of an instance: everything of it that is not its model.
#[derive(Debug)]
pub struct Core {
    name: String,
    guid: String,
    resource_dir: Option<PathBuf>,
    log_on: [bool; 5],
    log: Vec<LogRecord>,
}

impl Core {
    /// The core of a new instance. `resource_location` is the importer's
    /// `fmuResourceLocation`: a `file:` URI is decoded, anything else is ignored with a
    /// warning (no FMU of this crate needs resources). Errors and fatal errors are logged
    /// whatever `logging_on` and `fmi2SetDebugLogging` say ([`Category::always_logged`]).
    pub fn new(
        name: &str,
        guid: String,
        resource_location: Option<&str>,
        logging_on: bool,
    ) -> Self {
        let mut core = Self {
            name: name.to_string(),
            guid,
            resource_dir: None,
            log_on: [logging_on, logging_on, logging_on, true, true],
            log: Vec::new(),
        };
        if let Some(loc) = resource_location {
            match parse_file_uri(loc) {
                Some(p) => core.resource_dir = Some(p),
                None => core.push_log(
                    Category::Warning,
                    format!(
                        "fmi2Instantiate: fmuResourceLocation {loc:?} is not a file: URI; ignored \
                         (this FMU needs no resources)"
                    ),
                ),
            }
        }
        core
    }

    /// The instance name given at instantiation.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The GUID of the instance's model description.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The decoded resource directory, if a `file:` URI was given.
    pub fn resource_dir(&self) -> Option<&Path> {
        self.resource_dir.as_deref()
    }

    /// Queues a message if its category is on or is always logged.
    pub fn push_log(&mut self, category: Category, message: String) {
        if category.always_logged() || self.log_on[category as usize] {
            self.log.push(LogRecord { category, message });
        }
    }

    /// Takes the queued messages.
    pub fn drain_log(&mut self) -> Vec<LogRecord> {
        std::mem::take(&mut self.log)
    }

    /// `fmi2SetDebugLogging`: no categories switches all of them; an unknown category is an
    /// error and switches none. The switches of `logStatusError` and `logStatusFatal` are kept
    /// but do not silence them ([`Category::always_logged`]): the call controls debug output,
    /// not the reasons of failed calls.
    pub fn set_debug_logging(
        &mut self,
        on: bool,
        categories: &[String],
    ) -> Result<Fmi2Res, Fmi2Error> {
        if categories.is_empty() {
            self.log_on = [on; 5];
            return Ok(Fmi2Res::Ok);
        }
        let mut idx = Vec::new();
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(k) => idx.push(k),
                None => {
                    let names: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(Fmi2Error::error(format!(
                        "unknown log category {c:?}; the declared ones are {}",
                        names.join(", ")
                    )));
                }
            }
        }
        for k in idx {
            if let Some(x) = self.log_on.get_mut(k) {
                *x = on;
            }
        }
        Ok(Fmi2Res::Ok)
    }
}

/// The checks of `fmi2SetupExperiment`'s arguments: a defined tolerance is finite and > 0, the
/// start time finite, a defined stop time finite and not before the start.
pub fn check_experiment(
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
) -> Result<(), Fmi2Error> {
    if let Some(t) = tolerance
        && !(t.is_finite() && t > 0.0)
    {
        return Err(Fmi2Error::error(format!(
            "tolerance = {t} must be finite and > 0"
        )));
    }
    if !start.is_finite() {
        return Err(Fmi2Error::error(format!(
            "startTime = {start} is not finite"
        )));
    }
    if let Some(s) = stop
        && !(s.is_finite() && s >= start)
    {
        return Err(Fmi2Error::error(format!(
            "stopTime = {s} must be finite and >= startTime = {start}"
        )));
    }
    Ok(())
}

/// The checks of `fmi2DoStep(tc, h)` for an FMU at time `time` with stop time `stop`: `tc` is
/// the FMU's time (to [`TIME_TOLERANCE`]), `h` finite and > 0 and large enough to advance the
/// time, the step's end not beyond the stop time. Returns the step's end `tc + h`.
pub fn check_step(time: f64, stop: Option<f64>, tc: f64, h: f64) -> Result<f64, Fmi2Error> {
    if !tc.is_finite() || (tc - time).abs() > TIME_TOLERANCE * (1.0 + time.abs()) {
        return Err(Fmi2Error::error(format!(
            "currentCommunicationPoint = {tc} is not the FMU's time {time}"
        )));
    }
    if !(h.is_finite() && h > 0.0) {
        return Err(Fmi2Error::error(format!(
            "communicationStepSize = {h} must be finite and > 0"
        )));
    }
    let t_end = tc + h;
    if !t_end.is_finite() || t_end == tc {
        return Err(Fmi2Error::error(format!(
            "communicationStepSize = {h} does not advance the time {tc}"
        )));
    }
    if let Some(stop) = stop
        && t_end > stop + TIME_TOLERANCE * (1.0 + stop.abs())
    {
        return Err(Fmi2Error::error(format!(
            "the step to {t_end} goes beyond stopTime = {stop}"
        )));
    }
    Ok(t_end)
}

/// The variable with value reference `vr` in `vars`, which must be of type `ty` (`what`
/// names the C type in the message).
pub fn lookup<'a, R>(
    vars: &'a [Variable<R>],
    vr: u32,
    ty: VarType,
    what: &str,
) -> Result<&'a Variable<R>, Fmi2Error> {
    let v = vars.get(vr as usize).ok_or_else(|| {
        Fmi2Error::error(format!("no variable has value reference {vr} ({what})"))
    })?;
    if v.ty != ty {
        return Err(Fmi2Error::error(format!(
            "value reference {vr} is {} of type {:?}, not {what}",
            v.name, v.ty
        )));
    }
    Ok(v)
}

/// Whether `v` may be set in state `st` (FMI 2.0 co-simulation: fixed parameters before
/// `fmi2ExitInitializationMode`, inputs also in Step Mode, nothing else ever).
pub fn check_settable<R>(v: &Variable<R>, st: State) -> Result<(), Fmi2Error> {
    let ok = match v.causality {
        Causality::Parameter => {
            matches!(st, State::Instantiated | State::InitializationMode)
        }
        Causality::Input => matches!(
            st,
            State::Instantiated | State::InitializationMode | State::StepComplete
        ),
        _ => false,
    };
    if ok {
        Ok(())
    } else if v.causality == Causality::Parameter {
        Err(Fmi2Error::error(format!(
            "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode \
             (state is {st:?})",
            v.name
        )))
    } else {
        Err(Fmi2Error::error(format!(
            "{} (causality {:?}) cannot be set",
            v.name, v.causality
        )))
    }
}

const STATE_MAGIC: &[u8; 8] = b"SCREWFMU";

/// The start of a serialized FMU state: magic, the unit's format `version`, the GUID.
pub fn state_header(version: u32, guid: &str) -> Vec<u8> {
    let mut b = Vec::new();
    b.extend_from_slice(STATE_MAGIC);
    b.extend_from_slice(&version.to_le_bytes());
    b.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    b.extend_from_slice(guid.as_bytes());
    b
}

/// Appends the checksum that [`open_state`] verifies.
pub fn seal_state(b: &mut Vec<u8>) {
    let sum = checksum(b);
    b.extend_from_slice(&sum.to_le_bytes());
}

/// The error of a rejected serialized FMU state.
pub fn state_rejected(why: &str) -> Fmi2Error {
    Fmi2Error::error(format!("serialized FMU state rejected: {why}"))
}

/// Checks the envelope written by [`state_header`] … [`seal_state`] (magic, `version`, that
/// the GUID is `guid`, the checksum) before anything else is trusted, and returns a reader of
/// the unit's fields.
pub fn open_state<'a>(bytes: &'a [u8], version: u32, guid: &str) -> Result<Reader<'a>, Fmi2Error> {
    let bad = state_rejected;
    if bytes.len() < 8 + 8 {
        return Err(bad("too short"));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let mut r = Reader { b: body, pos: 0 };
    if r.take(8).ok_or_else(|| bad("too short"))? != STATE_MAGIC {
        return Err(bad("not a screwfmu FMU state"));
    }
    let found = r.u32().ok_or_else(|| bad("truncated"))?;
    if found != version {
        return Err(bad(&format!(
            "format version {found}, this FMU reads version {version}"
        )));
    }
    let glen = r.u32().ok_or_else(|| bad("truncated"))? as usize;
    let g = r.take(glen).ok_or_else(|| bad("truncated"))?;
    if g != guid.as_bytes() {
        return Err(bad(&format!(
            "it belongs to the model with GUID {}, this is {guid}",
            String::from_utf8_lossy(g),
        )));
    }
    let sum_ok = sum.try_into().map(u64::from_le_bytes).ok() == Some(checksum(body));
    if !sum_ok {
        return Err(bad("checksum mismatch (corrupted)"));
    }
    Ok(r)
}

/// FNV-1a 64 of `b` (detects corruption; not a cryptographic check).
pub fn checksum(b: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &x in b {
        h ^= u64::from(x);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Appends `x` bit-exact (little-endian bits).
pub fn put_f64(b: &mut Vec<u8>, x: f64) {
    b.extend_from_slice(&x.to_bits().to_le_bytes());
}

/// Reads the fields of a serialized FMU state; every read is bounds-checked (`None` past the
/// end).
#[derive(Debug)]
pub struct Reader<'a> {
    b: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    /// A reader of `b` from its start.
    pub fn new(b: &'a [u8]) -> Self {
        Self { b, pos: 0 }
    }
    /// The next `n` bytes.
    pub fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        let end = self.pos.checked_add(n)?;
        let s = self.b.get(self.pos..end)?;
        self.pos = end;
        Some(s)
    }
    /// A byte.
    pub fn u8(&mut self) -> Option<u8> {
        self.take(1).and_then(|s| s.first().copied())
    }
    /// A little-endian `u32`.
    pub fn u32(&mut self) -> Option<u32> {
        self.take(4)?.try_into().ok().map(u32::from_le_bytes)
    }
    /// A little-endian `i32`.
    pub fn i32(&mut self) -> Option<i32> {
        self.take(4)?.try_into().ok().map(i32::from_le_bytes)
    }
    /// An `f64` written by [`put_f64`].
    pub fn f64(&mut self) -> Option<f64> {
        self.take(8)?
            .try_into()
            .ok()
            .map(|a| f64::from_bits(u64::from_le_bytes(a)))
    }
    /// Whether every byte was read.
    pub fn is_done(&self) -> bool {
        self.pos == self.b.len()
    }
    /// The bytes not read yet, all taken.
    pub fn rest(&mut self) -> &'a [u8] {
        let s = self.b.get(self.pos..).unwrap_or(&[]);
        self.pos = self.b.len();
        s
    }
}

/// Decodes a `file:` URI (`file:/p`, `file:///p`, `file://localhost/p`; percent-encoded UTF-8;
/// a trailing slash is kept) into a path of this platform. `None` for anything else.
///
/// On Windows (what `pathlib.Path.as_uri()` and other hosts pass there) `file:///C:/dir` is the
/// drive path `C:\dir` and `file://server/share/dir` the UNC path `\\server\share\dir`.
pub fn parse_file_uri(uri: &str) -> Option<PathBuf> {
    file_uri_path(uri, cfg!(windows)).map(PathBuf::from)
}

/// [`parse_file_uri`]'s decoding, for a Windows (`windows`) or a POSIX host.
fn file_uri_path(uri: &str, windows: bool) -> Option<String> {
    let rest = uri
        .get(..5)
        .filter(|s| s.eq_ignore_ascii_case("file:"))
        .map(|_| &uri[5..])?;
    let (host, path) = if let Some(after) = rest.strip_prefix("//") {
        let slash = after.find('/')?;
        let (host, p) = after.split_at(slash);
        if host.eq_ignore_ascii_case("localhost") {
            ("", p)
        } else {
            (host, p)
        }
    } else if rest.starts_with('/') {
        ("", rest)
    } else {
        return None;
    };
    if !host.is_empty() && !windows {
        return None;
    }
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut k = 0;
    while k < bytes.len() {
        let c = bytes[k];
        if c == b'%' {
            let hex = bytes.get(k + 1..k + 3)?;
            let s = std::str::from_utf8(hex).ok()?;
            out.push(u8::from_str_radix(s, 16).ok()?);
            k += 3;
        } else {
            out.push(c);
            k += 1;
        }
    }
    let path = String::from_utf8(out).ok()?;
    if !windows {
        return Some(path);
    }
    let b = path.as_bytes();
    let drive = host.is_empty()
        && b.len() >= 3
        && b[1].is_ascii_alphabetic()
        && b[2] == b':'
        && b.get(3).is_none_or(|&c| c == b'/');
    let path = if drive {
        path[1..].to_string()
    } else if host.is_empty() {
        path
    } else {
        format!("//{host}{path}")
    };
    Some(path.replace('/', "\\"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_of_every_form() {
        let p = |s: &str| parse_file_uri(s).map(|p| p.to_string_lossy().into_owned());
        assert_eq!(p("file:///tmp/a b/").as_deref(), Some("/tmp/a b/"));
        assert_eq!(p("file:/tmp/x").as_deref(), Some("/tmp/x"));
        assert_eq!(p("file://localhost/tmp/x").as_deref(), Some("/tmp/x"));
        assert_eq!(
            p("FILE:///tmp/%C3%A9t%C3%A9%20x").as_deref(),
            Some("/tmp/été x")
        );
        assert_eq!(p("file:///tmp/%zz"), None);
        assert_eq!(p("file:///tmp/%C3"), None);
        assert_eq!(p("file://server/share"), None);
        assert_eq!(p("http://x/y"), None);
        assert_eq!(p("file:relative"), None);
        assert_eq!(p(""), None);
    }

    #[test]
    fn windows_file_uris_are_drive_and_unc_paths() {
        let w = |s: &str| file_uri_path(s, true);
        let want = |s: &str| Some(s.to_string());
        assert_eq!(w("file:///C:/Users/a%20b/res"), want(r"C:\Users\a b\res"));
        assert_eq!(w("file:/c:/x/"), want(r"c:\x\"));
        assert_eq!(w("file://localhost/D:/x"), want(r"D:\x"));
        assert_eq!(w("file:///Z:"), want("Z:"));
        assert_eq!(w("file:///C:/tmp/%C3%A9t%C3%A9"), want(r"C:\tmp\été"));
        assert_eq!(w("file://server/share/d"), want(r"\\server\share\d"));
        assert_eq!(w("file:///tmp/x"), want(r"\tmp\x"));
        assert_eq!(w("file:///C:/%zz"), None);
        assert_eq!(w("file:C:/x"), None);
        assert_eq!(w("http://x/C:/y"), None);
        assert_eq!(file_uri_path("file:///C:/x", false), want("/C:/x"));
    }

    #[test]
    fn state_envelope_round_trips_and_rejects_tampering() {
        let mut b = state_header(3, "{g}");
        put_f64(&mut b, 1.5);
        seal_state(&mut b);
        let mut r = open_state(&b, 3, "{g}").unwrap();
        assert_eq!(r.f64(), Some(1.5));
        assert!(r.is_done());
        assert!(open_state(&b, 4, "{g}").is_err());
        assert!(open_state(&b, 3, "{h}").is_err());
        let mut flipped = b.clone();
        flipped[20] ^= 1;
        assert!(open_state(&flipped, 3, "{g}").is_err());
    }
}
