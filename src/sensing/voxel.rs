//! Voxel baseline sensor (SAMP): filled in by the baselines work.
