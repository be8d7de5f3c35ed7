//! File importers (glTF 2.0, Wavefront OBJ). Filled in by the import work.
