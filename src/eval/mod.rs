//! Evaluation (paper §5.2, DESIGN §2 "Metrics"): the metrics, and the `eval` driver that runs
//! the Table-1 models on the regenerated test and paired sets and writes docs/EVAL.md.

pub mod metrics;
