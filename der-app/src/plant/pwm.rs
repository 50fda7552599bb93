//! Sinusoidal carrier PWM, regularly sampled: the modulating signal of each
//! phase, m in [-1, 1], is sampled once per carrier period T and held, and
//! compared with a symmetric triangular carrier c(t) = 1 - 4t/T on [0, T/2],
//! -3 + 4t/T on [T/2, T] (peak at the period start, where the controller
//! samples).
//!
//! - Two-level bridge: pole +1 (v_dc / 2) while m > c(t), else -1. The high
//!   pulse is centred in the period and lasts (1 + m) T / 2.
//! - Three-level NPC bridge, phase-disposition PWM with two level-shifted
//!   in-phase carriers c_u = (c + 1) / 2 in [0, 1] and c_l = (c - 1) / 2 in
//!   [-1, 0]: pole +1 while m > c_u, -1 while m < c_l, else 0 (neutral point).
//!   The DC-link midpoint is taken as ideal (two equal stiff half-links).
//!
//! Either way the pole voltage averaged over the period is m v_dc / 2 exactly.

pub use crate::params::BridgeKind;

/// The pole levels (in units of v_dc / 2) over one carrier period, as
/// consecutive segments [start, end) in fractions of the period.
#[derive(Debug, Clone, PartialEq)]
pub struct PwmPattern {
    /// (start fraction, end fraction, levels of phases a, b, c in {-1, 0, 1}).
    pub segments: Vec<(f64, f64, [f64; 3])>,
    /// Whether some |m| was clamped to 1 (over-modulation).
    pub clamped: bool,
}

/// The on-interval [t0, T - t0) (fractions of T) where the carrier is below
/// `level` in [-1, 1]: c(t) < level for t in ((1 - level) / 4, 1 - (1 - level) / 4).
fn below(level: f64) -> (f64, f64) {
    let t0 = (1.0 - level) / 4.0;
    (t0, 1.0 - t0)
}

/// Switching edges of one phase: (fraction, level after the edge) plus the
/// level at the period start.
fn phase_edges(kind: BridgeKind, m: f64) -> (f64, [(f64, f64); 2]) {
    match kind {
        BridgeKind::TwoLevel => {
            let (t0, t1) = below(m);
            (-1.0, [(t0, 1.0), (t1, -1.0)])
        }
        BridgeKind::ThreeLevel => {
            if m >= 0.0 {
                // +1 where c_u < m, i.e. c < 2m - 1; else 0.
                let (t0, t1) = below(2.0 * m - 1.0);
                (0.0, [(t0, 1.0), (t1, 0.0)])
            } else {
                // -1 where c_l > m, i.e. c > 2m + 1; else 0.
                let (t0, t1) = below(2.0 * m + 1.0);
                (-1.0, [(t0, 0.0), (t1, -1.0)])
            }
        }
    }
}

/// The switching events of one carrier period, found analytically from the
/// comparison of the held modulating signals with the triangular carrier
/// (no search): the levels at the period start and, sorted by time, every
/// edge as (fraction of the period, phase, level after the edge). Two edges
/// per phase (a pulse centred in the period), so at most six; without
/// allocation, for the exact integrator's inner loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PwmEdges {
    /// Pole levels of phases a, b, c at the period start (units of v_dc / 2).
    pub start: [f64; 3],
    /// (fraction in [0, 1], phase 0..3, level after the edge); the first
    /// `count` entries are used, sorted by fraction.
    pub edges: [(f64, usize, f64); 6],
    /// Number of edges.
    pub count: usize,
    /// Whether some |m| was clamped to 1 (over-modulation).
    pub clamped: bool,
}

impl PwmEdges {
    /// The used edges.
    pub fn edges(&self) -> &[(f64, usize, f64)] {
        &self.edges[..self.count]
    }
}

/// The switching events of one carrier period for modulating signals `m`
/// (a, b, c); non-finite m counts as 0 (and as clamped).
pub fn edges(kind: BridgeKind, m: [f64; 3]) -> PwmEdges {
    let mut out = PwmEdges {
        start: [0.0; 3],
        edges: [(0.0, 0, 0.0); 6],
        count: 0,
        clamped: false,
    };
    for (k, &mk) in m.iter().enumerate() {
        let mc = if mk.is_finite() {
            mk.clamp(-1.0, 1.0)
        } else {
            0.0
        };
        out.clamped |= mc != mk;
        let (start, e) = phase_edges(kind, mc);
        out.start[k] = start;
        for (t, l) in e {
            out.edges[out.count] = (t, k, l);
            out.count += 1;
        }
    }
    // Insertion sort of six entries (stable: equal times keep phase order).
    for i in 1..out.count {
        let mut j = i;
        while j > 0 && out.edges[j - 1].0 > out.edges[j].0 {
            out.edges.swap(j - 1, j);
            j -= 1;
        }
    }
    out
}

/// The pattern of one carrier period for modulating signals `m` (a, b, c).
pub fn pattern(kind: BridgeKind, m: [f64; 3]) -> PwmPattern {
    let e = edges(kind, m);
    let mut levels = e.start;
    let mut segments = Vec::with_capacity(7);
    let mut t = 0.0;
    for &(te, k, l) in e.edges() {
        if te > t {
            segments.push((t, te, levels));
            t = te;
        }
        levels[k] = l;
    }
    if t < 1.0 {
        segments.push((t, 1.0, levels));
    }
    PwmPattern {
        segments,
        clamped: e.clamped,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mean_levels(p: &PwmPattern) -> [f64; 3] {
        let mut s = [0.0; 3];
        for (a, b, l) in &p.segments {
            for k in 0..3 {
                s[k] += (b - a) * l[k];
            }
        }
        s
    }

    #[test]
    fn period_average_is_the_modulating_signal() {
        for kind in [BridgeKind::TwoLevel, BridgeKind::ThreeLevel] {
            for m in [[0.8, -0.3, -0.5], [0.0, 0.99, -0.99], [-0.2, 0.1, 0.1]] {
                let p = pattern(kind, m);
                assert!(!p.clamped);
                let avg = mean_levels(&p);
                for k in 0..3 {
                    assert!((avg[k] - m[k]).abs() < 1e-12, "{kind:?} {m:?}: {avg:?}");
                }
                let total: f64 = p.segments.iter().map(|(a, b, _)| b - a).sum();
                assert!((total - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn three_level_uses_neighbouring_levels_and_clamps() {
        let p = pattern(BridgeKind::ThreeLevel, [0.5, -0.5, 0.0]);
        for (_, _, l) in &p.segments {
            assert!(l[0] >= 0.0 && l[1] <= 0.0, "{l:?}");
        }
        let p = pattern(BridgeKind::TwoLevel, [1.3, 0.0, -1.3]);
        assert!(p.clamped);
        assert!((mean_levels(&p)[0] - 1.0).abs() < 1e-12);
    }
}
