//! Procedural labelled furniture and scene layouts (in progress).
