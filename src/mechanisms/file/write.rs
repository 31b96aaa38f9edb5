//! [`MechanismFile`] → TOML text that [`super::parse`] reads back to the same values bit for bit.
//!
//! Numbers are written with Rust's `{:?}`, the shortest decimal that reads back to the same
//! `f64` (with a `.0` or an exponent, so always a TOML float: `0.5`, `1.0`, `-0.0`, `1e-5`,
//! `1e20` all match TOML's `float = int (exp | frac [exp])`); the writer never meets `inf` or
//! `nan` (a [`MechanismFile`] has none). Names are `[A-Za-z_][A-Za-z0-9_]*` and need no escapes.

use super::MechanismFile;
use crate::graph::JointKind;
use std::fmt::Write as _;

/// Width at which the opening comment's lists wrap.
const COMMENT_WIDTH: usize = 100;

impl MechanismFile {
    /// The file as TOML text, opening with a comment block (what it is, the numbering of bodies
    /// and joints, the cut joints, units).
    pub fn to_toml(&self) -> String {
        self.to_toml_with_notes(&[])
    }

    /// [`MechanismFile::to_toml`] with `notes` (paragraphs, wrapped into comment lines: where
    /// the mechanism comes from, what its numbering means) after the first line of the comment
    /// block.
    pub fn to_toml_with_notes(&self, notes: &[String]) -> String {
        let a = &self.assembly;
        let mut s = String::with_capacity(256 * (a.bodies.len() + a.joints.len()) + 4096);
        let fixed = &a.bodies[a.fixed.index()].name;
        let drive = &a.joints[a.drive.index()].name;
        let _ = writeln!(
            s,
            "# {}: a screwfmu mechanism file (SPEC §5), assembled at drive angle {} rad.",
            a.name,
            f(a.drive_angle)
        );
        for n in notes {
            wrap(&mut s, n);
        }
        let loops = a.joints.len() + 1 - a.bodies.len();
        s.push_str("#\n");
        let _ = writeln!(
            s,
            "# {} bodies, numbered from 0 in the order of the [[body]] tables (the number follows each\n\
             # header); {} {}joints, numbered likewise; {} independent loops. Fixed body: {fixed};\n\
             # drive: joint {drive}, admissible angles ({}, {}) rad.",
            a.bodies.len(),
            a.joints.len(),
            if a.joints.iter().all(|j| j.kind == JointKind::Revolute) {
                "revolute "
            } else {
                ""
            },
            loops,
            f(a.min),
            f(a.max),
        );
        let cut = cut_joints(self);
        if !cut.is_empty() {
            wrap(
                &mut s,
                &format!(
                    "Cut joints (the spanning tree grows breadth-first from {fixed}, one loop per cut joint): {}.",
                    cut.join(", ")
                ),
            );
        }
        s.push_str(
            "# A joint's second body turns relative to its first, positively about its axis.\n\
             # Units: SI (m, kg, s, rad). The world frame is the file's frame, fixed to the fixed body;\n\
             # com, point, axis and inertia are in it, in the configuration described. inertia is\n\
             # [I_xx, I_yy, I_zz, I_xy, I_yz, I_zx] about the centre of mass (products with the minus sign).\n\
             # [scenario]: rest-to-rest cycloid from drive.angle to `to` (rad) in `duration` (s).\n\n",
        );
        let _ = writeln!(s, "name = \"{}\"", a.name);
        let _ = writeln!(s, "fixed = \"{fixed}\"");
        let _ = writeln!(s, "gravity = {}", list(a.gravity.iter()));
        let _ = writeln!(
            s,
            "\n[drive]\njoint = \"{drive}\"\nangle = {}\nmin = {}\nmax = {}",
            f(a.drive_angle),
            f(a.min),
            f(a.max)
        );
        let _ = writeln!(
            s,
            "\n[scenario]\nto = {}\nduration = {}",
            f(self.scenario.to),
            f(self.scenario.duration)
        );
        for (k, b) in a.bodies.iter().enumerate() {
            let _ = writeln!(s, "\n[[body]] # {k}\nname = \"{}\"", b.name);
            let bare = b.mass == 0.0
                && b.com.coords == nalgebra::Vector3::zeros()
                && b.inertia == nalgebra::Matrix3::zeros();
            // NOTE: only the fixed body can be bare (mass 0); zeros of either sign read back as
            // +0, which compares equal.
            if k == a.fixed.index() && bare {
                continue;
            }
            let m = &b.inertia;
            let _ = writeln!(
                s,
                "mass = {}\ncom = {}\ninertia = {}",
                f(b.mass),
                list(b.com.coords.iter()),
                list(
                    [
                        m[(0, 0)],
                        m[(1, 1)],
                        m[(2, 2)],
                        m[(0, 1)],
                        m[(1, 2)],
                        m[(2, 0)]
                    ]
                    .iter()
                )
            );
        }
        for (k, j) in a.joints.iter().enumerate() {
            let _ = writeln!(
                s,
                "\n[[joint]] # {k}\nname = \"{}\"\nbodies = [\"{}\", \"{}\"]",
                j.name,
                a.bodies[j.parent.index()].name,
                a.bodies[j.child.index()].name,
            );
            // SPEC §6: `kind` only where it is not the default, so a revolute file is §5's.
            if j.kind != JointKind::Revolute {
                let _ = writeln!(s, "kind = \"{}\"", j.kind.name());
            }
            if let JointKind::Helical { pitch } = j.kind {
                let _ = writeln!(s, "pitch = {}", f(pitch));
            }
            let _ = writeln!(s, "point = {}", list(j.point.coords.iter()));
            if j.kind != JointKind::Spherical {
                let _ = writeln!(s, "axis = {}", list(j.axis.iter()));
            }
            if let Some(u2) = &j.axis2 {
                let _ = writeln!(s, "axis2 = {}", list(u2.iter()));
            }
        }
        if !self.extra.is_empty() {
            #[derive(serde::Serialize)]
            struct Extra<'a> {
                extra: &'a toml::Table,
            }
            match toml::to_string(&Extra { extra: &self.extra }) {
                Ok(t) => {
                    s.push('\n');
                    s.push_str(&t);
                }
                // NOTE: a table read from TOML always serializes; say so if one ever does not.
                Err(e) => {
                    let _ = writeln!(s, "\n# [extra] could not be written: {e}");
                }
            }
        }
        s
    }
}

/// An `f64` as a TOML float that reads back bit for bit.
fn f(x: f64) -> String {
    format!("{x:?}")
}

fn list<'a>(xs: impl Iterator<Item = &'a f64>) -> String {
    let v: Vec<String> = xs.map(|x| f(*x)).collect();
    format!("[{}]", v.join(", "))
}

/// The names of the joints left out of the spanning tree, in file order: the cut joints of
/// [`crate::graph::Topology`] (breadth-first from the fixed body, each body's joints in file
/// order), found without its loops, whose paths cost `O(loops · depth)`.
fn cut_joints(file: &MechanismFile) -> Vec<String> {
    let a = &file.assembly;
    let nb = a.bodies.len();
    let mut adjacency: Vec<Vec<(usize, usize)>> = vec![Vec::new(); nb];
    for (k, j) in a.joints.iter().enumerate() {
        adjacency[j.parent.index()].push((k, j.child.index()));
        adjacency[j.child.index()].push((k, j.parent.index()));
    }
    let mut seen = vec![false; nb];
    let mut in_tree = vec![false; a.joints.len()];
    let mut queue = std::collections::VecDeque::from([a.fixed.index()]);
    seen[a.fixed.index()] = true;
    while let Some(b) = queue.pop_front() {
        for &(k, other) in &adjacency[b] {
            if !seen[other] {
                seen[other] = true;
                in_tree[k] = true;
                queue.push_back(other);
            }
        }
    }
    a.joints
        .iter()
        .zip(&in_tree)
        .filter(|(_, t)| !**t)
        .map(|(j, _)| j.name.clone())
        .collect()
}

/// Appends `text` as comment lines of at most [`COMMENT_WIDTH`] characters.
fn wrap(s: &mut String, text: &str) {
    let mut line = String::from("#");
    for word in text.split_whitespace() {
        if line.len() > 1 && line.chars().count() + 1 + word.chars().count() > COMMENT_WIDTH {
            s.push_str(&line);
            s.push('\n');
            line = String::from("#");
        }
        line.push(' ');
        line.push_str(word);
    }
    if line.len() > 1 {
        s.push_str(&line);
        s.push('\n');
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::{Joint, Topology};
    use crate::mechanisms::double_hoop::{DoubleHoopParams, Part};
    use crate::mechanisms::file::builtin;

    #[test]
    fn the_cut_joints_are_the_topologys() {
        for d in [
            builtin::sle3(&Default::default()).unwrap(),
            builtin::double_hoop(&DoubleHoopParams::default(), Part::Hoop).unwrap(),
            builtin::double_hoop(&DoubleHoopParams::default(), Part::TwoSectors).unwrap(),
        ] {
            let a = d.file.assembly();
            let names: Vec<String> = a.bodies.iter().map(|b| b.name.clone()).collect();
            let joints: Vec<Joint> = a
                .joints
                .iter()
                .map(|j| Joint {
                    name: j.name.clone(),
                    parent: j.parent,
                    child: j.child,
                    kind: j.kind,
                })
                .collect();
            let t = Topology::new(&names, &joints, a.fixed).unwrap();
            let want: Vec<String> = t
                .loops
                .iter()
                .map(|l| a.joints[l.cut.index()].name.clone())
                .collect();
            assert_eq!(cut_joints(&d.file), want, "{}", a.name);
        }
    }
}
