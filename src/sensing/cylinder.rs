//! Cylinder baseline sensor (NSM / DAFNet): filled in by the baselines work.
