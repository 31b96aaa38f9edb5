//! The file's shape as serde sees it: every key optional and spanned, so that the validation can
//! say which key is missing and where every value is. Unknown keys are refused here
//! (`deny_unknown_fields`); `[extra]` is free-form.

use serde::Deserialize;
use toml::Spanned;

/// A list of numbers with its span and each element's.
pub(super) type Numbers = Spanned<Vec<Spanned<f64>>>;

/// The top level of a mechanism file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawFile {
    pub name: Option<Spanned<String>>,
    pub fixed: Option<Spanned<String>>,
    pub gravity: Option<Numbers>,
    pub drive: Option<Spanned<RawDrive>>,
    pub scenario: Option<Spanned<RawScenario>>,
    pub extra: Option<toml::Table>,
    pub body: Option<Spanned<Vec<Spanned<RawBody>>>>,
    pub joint: Option<Spanned<Vec<Spanned<RawJoint>>>>,
}

/// `[drive]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawDrive {
    pub joint: Option<Spanned<String>>,
    pub angle: Option<Spanned<f64>>,
    pub min: Option<Spanned<f64>>,
    pub max: Option<Spanned<f64>>,
}

/// `[scenario]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawScenario {
    pub to: Option<Spanned<f64>>,
    pub duration: Option<Spanned<f64>>,
}

/// One `[[body]]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawBody {
    pub name: Option<Spanned<String>>,
    pub mass: Option<Spanned<f64>>,
    pub com: Option<Numbers>,
    pub inertia: Option<Numbers>,
}

/// One `[[joint]]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawJoint {
    pub name: Option<Spanned<String>>,
    pub bodies: Option<Spanned<Vec<Spanned<String>>>>,
    pub point: Option<Numbers>,
    pub axis: Option<Numbers>,
    pub kind: Option<Spanned<String>>,
    pub pitch: Option<Spanned<f64>>,
    pub axis2: Option<Numbers>,
}

/// The file read leniently (unknown keys ignored, every value kept as TOML), only to find which
/// body or joint a schema error is in: the table whose header comes last before it.
#[derive(Deserialize)]
pub(super) struct Outline {
    pub drive: Option<Spanned<serde::de::IgnoredAny>>,
    pub scenario: Option<Spanned<serde::de::IgnoredAny>>,
    pub extra: Option<Spanned<serde::de::IgnoredAny>>,
    #[serde(default)]
    pub body: Vec<Spanned<OutlineItem>>,
    #[serde(default)]
    pub joint: Vec<Spanned<OutlineItem>>,
}

/// A body or joint of the [`Outline`].
#[derive(Deserialize)]
pub(super) struct OutlineItem {
    pub name: Option<toml::Value>,
}
