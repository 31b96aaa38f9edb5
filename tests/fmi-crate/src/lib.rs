//! A second, independent importer for the packaged FMUs: the rust-fmi family's `fmi` crate
//! (its own bindgen bindings of the FMI 2.0 headers, its own unzip and model-description
//! parser), used by `tests/golden.rs`. This crate shares no code with screwfmu.

use std::path::{Path, PathBuf};

/// The checkout's root (this crate sits at `tests/fmi-crate/`).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// A golden trajectory of `tests/golden/`: the start values of its first line
/// (`# start_values: name=value …`), the column names, one row of values per output point.
pub struct Golden {
    /// Parameters set before initialization.
    pub start_values: Vec<(String, f64)>,
    /// Column names: `time`, inputs, outputs.
    pub header: Vec<String>,
    /// Values in header order.
    pub rows: Vec<Vec<f64>>,
}

impl Golden {
    /// Reads `tests/golden/<name>`.
    pub fn read(name: &str) -> Result<Golden, String> {
        let path = root().join("tests/golden").join(name);
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut lines = text.lines();
        let first = lines.next().unwrap_or_default();
        let start = first
            .strip_prefix("# start_values:")
            .ok_or_else(|| format!("{name}: no start_values line"))?;
        let start_values = start
            .split_whitespace()
            .map(|kv| {
                let (k, v) = kv.split_once('=').ok_or(format!("{name}: {kv}"))?;
                Ok((
                    k.to_string(),
                    v.parse().map_err(|_| format!("{name}: {kv}"))?,
                ))
            })
            .collect::<Result<_, String>>()?;
        let header: Vec<String> = lines
            .next()
            .ok_or(format!("{name}: no header"))?
            .split(',')
            .map(String::from)
            .collect();
        let rows = lines
            .filter(|l| !l.is_empty())
            .map(|l| {
                l.split(',')
                    .map(|x| x.parse().map_err(|_| format!("{name}: {x}")))
                    .collect()
            })
            .collect::<Result<_, String>>()?;
        Ok(Golden {
            start_values,
            header,
            rows,
        })
    }

    /// The column index of `name`.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }
}
