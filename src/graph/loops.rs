//! Spanning tree, cut joints and independent loops.

use super::{BodyId, Joint, JointId};
use std::collections::VecDeque;

/// Handle of an independent loop.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LoopId(pub u32);

/// How a body hangs on the spanning tree: the joint to its tree parent, and the sign with which
/// that joint's twist adds to the parent's twist (+1 when the joint's parent is the tree parent).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TreeEdge {
    /// The tree parent body.
    pub parent: BodyId,
    /// The joint between them.
    pub joint: JointId,
    /// +1.0 if `joint.parent == parent`, −1.0 if the joint points the other way.
    pub sign: f64,
}

/// One independent loop: the cut joint that closes it and the signed joints around it.
/// The loop equation is `Σ sign_j · Σ_k rate_jk · $_jk = 0` over the joints' coordinates `k`
/// (paper 2, Eqs. 14–18; one screw per coordinate, SPEC §6).
#[derive(Clone, Debug, PartialEq)]
pub struct Loop {
    /// The joint left out of the tree.
    pub cut: JointId,
    /// Joints of the loop with their signs (the cut joint included, with sign −1).
    pub joints: Vec<(JointId, f64)>,
    /// The coordinates of those joints (indices into [`Topology::offsets`]' numbering), each
    /// with its joint's sign, in the order of `joints`: the columns of the loop's block row of
    /// the screw constraint matrix. For revolute joints alone, coordinate = joint index.
    pub coords: Vec<(usize, f64)>,
}

/// Errors in a mechanism's graph.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GraphError {
    /// A joint names a body that does not exist.
    #[error("joint {joint} refers to body {body}, but there are only {bodies} bodies")]
    NoSuchBody {
        /// Joint name.
        joint: String,
        /// The bad body index.
        body: u32,
        /// Number of bodies.
        bodies: usize,
    },
    /// A joint joins a body to itself.
    #[error("joint {0} joins a body to itself")]
    SelfLoop(String),
    /// Some body cannot be reached from the fixed body.
    #[error("body {0} is not connected to the fixed body")]
    Disconnected(String),
}

/// The spanning tree rooted at the fixed body and the loops closed by the cut joints.
#[derive(Clone, Debug, PartialEq)]
pub struct Topology {
    /// The fixed body (root of the tree).
    pub root: BodyId,
    /// Bodies in breadth-first order from the root (root first).
    pub order: Vec<BodyId>,
    /// Per body (by index), its tree edge; `None` for the root.
    pub edges: Vec<Option<TreeEdge>>,
    /// Independent loops, one per cut joint.
    pub loops: Vec<Loop>,
    /// Joint `j`'s coordinates are `offsets[j]..offsets[j + 1]` (length joints + 1; the last is
    /// the number of coordinates).
    pub offsets: Vec<usize>,
}

impl Topology {
    /// Number of joint coordinates (the columns of the screw constraint matrix).
    pub fn ncoords(&self) -> usize {
        self.offsets.last().copied().unwrap_or(0)
    }

    /// The coordinates of joint `j`.
    #[inline]
    pub fn coords_of(&self, j: JointId) -> std::ops::Range<usize> {
        self.offsets[j.index()]..self.offsets[j.index() + 1]
    }

    /// The joint that coordinate `c` belongs to.
    pub fn joint_of_coord(&self, c: usize) -> JointId {
        JointId((self.offsets.partition_point(|&o| o <= c).saturating_sub(1)) as u32)
    }

    /// Builds the spanning tree by breadth-first search from `root` (joints tried in arena order)
    /// and one loop per cut joint.
    pub fn new(body_names: &[String], joints: &[Joint], root: BodyId) -> Result<Self, GraphError> {
        let nb = body_names.len();
        for j in joints {
            for b in [j.parent, j.child] {
                if b.index() >= nb {
                    return Err(GraphError::NoSuchBody {
                        joint: j.name.clone(),
                        body: b.0,
                        bodies: nb,
                    });
                }
            }
            if j.parent == j.child {
                return Err(GraphError::SelfLoop(j.name.clone()));
            }
        }
        let mut offsets = Vec::with_capacity(joints.len() + 1);
        offsets.push(0);
        for j in joints {
            offsets.push(offsets.last().copied().unwrap_or(0) + j.kind.coordinates());
        }
        let mut adjacency: Vec<Vec<(JointId, BodyId, f64)>> = vec![Vec::new(); nb];
        for (k, j) in joints.iter().enumerate() {
            let id = JointId(k as u32);
            adjacency[j.parent.index()].push((id, j.child, 1.0));
            adjacency[j.child.index()].push((id, j.parent, -1.0));
        }
        let mut edges: Vec<Option<TreeEdge>> = vec![None; nb];
        let mut seen = vec![false; nb];
        let mut in_tree = vec![false; joints.len()];
        let mut order = Vec::with_capacity(nb);
        let mut queue = VecDeque::from([root]);
        seen[root.index()] = true;
        while let Some(b) = queue.pop_front() {
            order.push(b);
            for &(jid, other, sign) in &adjacency[b.index()] {
                if !seen[other.index()] {
                    seen[other.index()] = true;
                    in_tree[jid.index()] = true;
                    edges[other.index()] = Some(TreeEdge {
                        parent: b,
                        joint: jid,
                        sign,
                    });
                    queue.push_back(other);
                }
            }
        }
        if let Some(k) = seen.iter().position(|s| !s) {
            return Err(GraphError::Disconnected(body_names[k].clone()));
        }
        let path = |mut b: BodyId| {
            let mut p: Vec<(JointId, f64)> = Vec::new();
            while let Some(e) = edges[b.index()] {
                p.push((e.joint, e.sign));
                b = e.parent;
            }
            p
        };
        let mut loops = Vec::new();
        for (k, j) in joints.iter().enumerate() {
            if in_tree[k] {
                continue;
            }
            // twist(child) − twist(parent) − rate·$_cut = 0, each twist a signed sum along
            // its root path; joints common to both paths cancel.
            let mut terms: Vec<(JointId, f64)> = Vec::new();
            let mut add = |jid: JointId, s: f64| {
                if let Some(t) = terms.iter_mut().find(|t| t.0 == jid) {
                    t.1 += s;
                } else {
                    terms.push((jid, s));
                }
            };
            for (jid, s) in path(j.child) {
                add(jid, s);
            }
            for (jid, s) in path(j.parent) {
                add(jid, -s);
            }
            add(JointId(k as u32), -1.0);
            terms.retain(|t| t.1 != 0.0);
            terms.sort_by_key(|t| t.0);
            let coords = terms
                .iter()
                .flat_map(|&(jid, s)| {
                    (offsets[jid.index()]..offsets[jid.index() + 1]).map(move |c| (c, s))
                })
                .collect();
            loops.push(Loop {
                cut: JointId(k as u32),
                joints: terms,
                coords,
            });
        }
        Ok(Self {
            root,
            order,
            edges,
            loops,
            offsets,
        })
    }
}
