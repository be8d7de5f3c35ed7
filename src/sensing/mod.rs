//! Sensors on a scene around a character: InterFaceRays, contact labels, IIW, baseline sensors.
