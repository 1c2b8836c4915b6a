//! The paper's own report sections (PAPER.md): "The paper's claims against this run",
//! registered with the path problem, so a report has them exactly when its experiment
//! has path problems (or its `[report] sections` asks for them).

mod claims;

pub use claims::PaperClaims;
