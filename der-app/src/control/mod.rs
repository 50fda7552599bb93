//! Controllers beyond the plain state feedback of [`crate::sim::StateFeedback`]:
//!
//! - [`vector`]: conventional dq vector control (PI current loops with
//!   decoupling, bandwidth tuning), the baseline of Section 4.3;
//! - [`pq`]: P/Q tracking (Section 4.2, Fig. 3): a PLL and outer PI loops that
//!   turn power references into current references (eq. 5) for any inner
//!   current controller.
//!
//! All of them implement [`crate::sim::Controller`], so `sim::simulate` runs
//! them on either plant.

pub mod integral;
pub mod pq;
pub mod vector;

pub use pq::{PqController, PqSample, PqSettings, PqStep};
pub use vector::{VectorControl, VectorSettings};

/// Wrap an angle into (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    a.sin().atan2(a.cos())
}
