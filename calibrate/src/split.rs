//! Segments of recordings, and which are fitted to and which judge the fit.
//!
//! A twin cannot know the arm's posture at an arbitrary sample (friction keeps a
//! history), so each segment starts the simulated arm settled under its first measured
//! pressures and scores only after a burn-in, once the start has been forgotten: dry
//! friction remembers only the last few moves. Segments never cross recordings.

use crate::Recording;

/// Samples [start, end) of recording `recording`; scored from `start + burn_in`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Segment {
    pub recording: usize,
    pub start: usize,
    pub end: usize,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Split {
    pub train: Vec<Segment>,
    pub holdout: Vec<Segment>,
    /// Samples at each segment's start that are simulated but not scored.
    pub burn_in: usize,
}

impl Split {
    /// Cut every recording into segments of `length` samples (a shorter tail is kept if
    /// it has more than the burn-in). Recordings flagged `held_out` judge only; when none
    /// is, every `holdout_every`-th segment of each recording is held out instead.
    pub fn new(
        recordings: &[Recording],
        held_out: &[bool],
        length: usize,
        burn_in: usize,
        holdout_every: usize,
    ) -> Split {
        let any_held_out = held_out.iter().any(|&h| h);
        let mut split = Split { train: Vec::new(), holdout: Vec::new(), burn_in };
        for (r, rec) in recordings.iter().enumerate() {
            let mut k = 0;
            let mut start = 0;
            while start + burn_in < rec.len() {
                let end = (start + length).min(rec.len());
                let segment = Segment { recording: r, start, end };
                let judge = if any_held_out {
                    held_out[r]
                } else {
                    holdout_every > 0 && k % holdout_every == holdout_every - 1
                };
                if judge {
                    split.holdout.push(segment)
                } else {
                    split.train.push(segment)
                }
                start = end;
                k += 1;
            }
        }
        split
    }

    pub fn scored(&self, segments: &[Segment]) -> usize {
        segments.iter().map(|s| s.end.saturating_sub(s.start + self.burn_in)).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rec(n: usize) -> Recording {
        Recording::of_pam_arm(
            "r",
            (0..n).map(|i| i as f64 * 0.2).collect(),
            vec![[0.2; 24]; n],
            vec![[0.2; 24]; n],
            vec![[0.0; 3]; n],
        )
    }

    #[test]
    fn segments_cover_each_recording_once_and_alternate_or_follow_the_flags() {
        let recs = [rec(230), rec(95)];
        let s = Split::new(&recs, &[false, false], 50, 10, 4);
        let mut all: Vec<Segment> = s.train.iter().chain(&s.holdout).copied().collect();
        all.sort_by_key(|g| (g.recording, g.start));
        assert_eq!(all.iter().filter(|g| g.recording == 0).map(|g| g.end - g.start).sum::<usize>(), 230);
        assert_eq!(all.iter().filter(|g| g.recording == 1).map(|g| g.end - g.start).sum::<usize>(), 95);
        assert_eq!(s.holdout, vec![Segment { recording: 0, start: 150, end: 200 }]);
        let s = Split::new(&recs, &[false, true], 50, 10, 4);
        assert!(s.holdout.iter().all(|g| g.recording == 1) && s.train.iter().all(|g| g.recording == 0));
        assert_eq!(s.scored(&s.holdout), 40 + 35);
    }
}
