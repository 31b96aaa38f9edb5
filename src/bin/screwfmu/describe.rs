//! `screwfmu describe sle3|hoop`: a built-in mechanism written as a mechanism file (SPEC §5),
//! by [`screwfmu::mechanisms::file::builtin`].

use crate::args::HoopPart;
use crate::error::CliError;
use screwfmu::mechanisms::double_hoop::{DoubleHoopParams, Part};
use screwfmu::mechanisms::file::builtin::{self, Described};
use std::path::Path;

/// `describe sle3`: the file's text (for stdout), or a one-line note when written to `out`.
pub fn sle3(out: Option<&Path>) -> Result<String, CliError> {
    let d = builtin::sle3(&Default::default()).map_err(|e| CliError::Engine(e.to_string()))?;
    emit(&d, out)
}

/// `describe hoop`.
pub fn hoop(n: Option<u32>, part: HoopPart, out: Option<&Path>) -> Result<String, CliError> {
    let p = DoubleHoopParams {
        sides: n.map_or(DoubleHoopParams::default().sides, |n| n as usize),
        ..DoubleHoopParams::default()
    };
    let part = match part {
        HoopPart::Hoop => Part::Hoop,
        HoopPart::OneSector => Part::OneSector,
        HoopPart::TwoSectors => Part::TwoSectors,
    };
    let d = builtin::double_hoop(&p, part).map_err(|e| CliError::usage(format!("--n: {e}")))?;
    emit(&d, out)
}

fn emit(d: &Described, out: Option<&Path>) -> Result<String, CliError> {
    let text = d.to_toml();
    match out {
        None => Ok(text),
        Some(path) => {
            std::fs::write(path, &text).map_err(|e| CliError::output("write", path, e))?;
            let a = d.file.assembly();
            Ok(format!(
                "wrote {} ({}: {} bodies, {} joints)\n",
                path.display(),
                a.name,
                a.bodies.len(),
                a.joints.len()
            ))
        }
    }
}
