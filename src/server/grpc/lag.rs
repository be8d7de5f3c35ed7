//! How far a stream has fallen behind real time: the wait of the frame it is about to compute.
//! A frame the stream had to wait for arrived just now and anchors the count; a frame already
//! buffered when the stream came to it has waited since its place in real time, one
//! `1 / fps` after the frame before it. So a client that sends ahead of real time (a clip
//! streamed at once) is never late while the server keeps up with its fps, and a real-time
//! client whose frames queue behind each other is late by exactly their wait. Time the client
//! held the stream up by not reading its answers is not the server's lag
//! (docs/RELIABILITY.md "Overload").

use std::time::{Duration, Instant};

pub struct Lag {
    interval: Duration,
    /// A frame that arrived when the stream was waiting for it: (when, index).
    anchor: Option<(Instant, u64)>,
}

impl Lag {
    /// `fps` is the stream's frame rate (`start.fps`, validated positive).
    pub fn new(fps: f32) -> Lag {
        Lag {
            interval: Duration::from_secs_f64(1.0 / f64::from(fps.max(1e-3))),
            anchor: None,
        }
    }

    /// Frame `index` is read at `now`; `waited` says none was buffered, so it just arrived.
    /// Returns how long it has waited.
    pub fn frame(&mut self, index: u64, now: Instant, waited: bool) -> Duration {
        match self.anchor {
            Some((at, first)) if !waited && index >= first => {
                let slot = at + self.interval.mul_f64((index - first) as f64);
                now.saturating_duration_since(slot)
            }
            _ => {
                self.anchor = Some((now, index));
                Duration::ZERO
            }
        }
    }

    /// The client did not read its answers for `held`: the frames behind waited for it.
    pub fn client_held(&mut self, held: Duration) {
        if let Some((at, _)) = &mut self.anchor {
            *at += held;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MS: Duration = Duration::from_millis(1);

    /// 30 FPS frames arriving on time but computed 40 ms each: the backlog is the lag.
    #[test]
    fn a_real_time_stream_behind_the_server_is_late_by_its_backlog() {
        let t0 = Instant::now();
        let mut lag = Lag::new(25.0);
        assert_eq!(lag.frame(0, t0, true), Duration::ZERO);
        // Frame i arrived at 40·i ms and is reached at 50·i ms: buffered, 10·i ms late.
        for i in 1..20u64 {
            let late = lag.frame(i, t0 + 50 * MS * i as u32, false);
            assert!(late.abs_diff(10 * MS * i as u32) < MS / 10, "{i}: {late:?}");
        }
    }

    /// A clip sent at once, computed faster than its fps, is never late; slower, it is late by
    /// how much the server falls short of real time.
    #[test]
    fn a_stream_sent_ahead_is_late_only_behind_real_time() {
        let t0 = Instant::now();
        let mut lag = Lag::new(50.0);
        lag.frame(0, t0, true);
        for i in 1..100u64 {
            assert_eq!(lag.frame(i, t0 + 5 * MS * i as u32, false), Duration::ZERO);
        }
        let late = lag.frame(100, t0 + 2500 * MS, false);
        assert!(late.abs_diff(500 * MS) < MS / 10, "{late:?}");
    }

    /// A frame the stream waited for starts the count again: a pause is not lag.
    #[test]
    fn a_frame_waited_for_is_on_time() {
        let t0 = Instant::now();
        let mut lag = Lag::new(30.0);
        lag.frame(0, t0, true);
        let later = t0 + Duration::from_secs(5);
        assert_eq!(lag.frame(1, later, true), Duration::ZERO);
        let late = lag.frame(2, later + 100 * MS, false);
        assert!(late.abs_diff(100 * MS - lag.interval) < MS / 10, "{late:?}");
    }

    /// Time spent waiting for the client to read is taken off the lag.
    #[test]
    fn a_client_that_does_not_read_is_not_the_servers_lag() {
        let t0 = Instant::now();
        let mut lag = Lag::new(10.0);
        lag.frame(0, t0, true);
        lag.client_held(Duration::from_secs(2));
        assert_eq!(lag.frame(1, t0 + 2050 * MS, false), Duration::ZERO);
        let late = lag.frame(2, t0 + 2300 * MS, false);
        assert!(late.abs_diff(100 * MS) < MS / 10, "{late:?}");
    }
}
