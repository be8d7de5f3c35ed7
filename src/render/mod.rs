//! Pictures of a frame.
