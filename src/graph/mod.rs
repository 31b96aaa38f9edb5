//! The mechanism graph: bodies joined by joints of any kind (one screw per coordinate), its
//! spanning tree and independent loops.
//!
//! Bodies and joints live in arenas (`Vec`) and are named by typed handles [`BodyId`] and
//! [`JointId`]. [`Topology::new`] grows a spanning tree from the fixed body by breadth-first
//! search; every joint left out of the tree (a *cut joint*) closes one independent loop, so the
//! number of loops is `joints − bodies + 1` for a connected graph.

mod body;
mod joint;
mod loops;

pub use body::{Body, BodyId};
pub use joint::{Joint, JointId, JointKind};
pub use loops::{GraphError, Loop, LoopId, Topology, TreeEdge};
