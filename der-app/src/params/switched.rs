//! Settings of the switched converter model: the bridge, the DC link, the
//! carrier PWM, and how the bridge is modelled.

use super::ConfigError;
use serde::{Deserialize, Serialize};

/// The converter bridge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum BridgeKind {
    /// Three-phase two-level bridge (poles at +-v_dc/2).
    TwoLevel,
    /// Three-phase three-level neutral-point-clamped bridge (poles at
    /// +-v_dc/2 and 0), as in the paper's Section 4.5.
    #[default]
    ThreeLevel,
}

impl std::fmt::Display for BridgeKind {
    /// The name used in the configuration (`switched.bridge`).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            BridgeKind::TwoLevel => "two_level",
            BridgeKind::ThreeLevel => "three_level",
        })
    }
}

impl std::fmt::Display for ConverterKind {
    /// The name used in the configuration (`microgrid.converter`).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ConverterKind::Switched => "switched",
            ConverterKind::Averaged => "averaged",
        })
    }
}

/// Settings of the switched converter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SwitchedParams {
    /// Bridge topology.
    pub bridge: BridgeKind,
    /// DC-link voltage v_dc (V), an ideal source (NPC: two equal halves).
    pub v_dc: f64,
    /// Switching (carrier) frequency f_sw (Hz); the controller samples at f_sw.
    pub f_sw: f64,
    /// How the switched bridge's circuit is integrated between switching
    /// instants (the bridge-averaged model always uses RK4).
    pub integrator: Integrator,
    /// Largest RK4 step inside a switching segment (s), for the RK4
    /// integrator and the bridge-averaged model.
    pub max_step: f64,
}

/// Integration of the switched converter and its linear grid side.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// Exact between switching instants: the circuit is linear there, so
    /// its state moves by matrix exponentials (tabulated once per run);
    /// the nonlinear blocks (PLLs, bus-2 devices) are stepped once per
    /// carrier period from the exact voltages at its start, middle and end.
    #[default]
    Exact,
    /// Fixed RK4 steps of at most `max_step` between switching instants,
    /// the nonlinear blocks stepped with them (the previous integrator,
    /// kept as the reference).
    Rk4,
}

impl std::fmt::Display for Integrator {
    /// The name used in the configuration (`switched.integrator`).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Integrator::Exact => "exact",
            Integrator::Rk4 => "rk4",
        })
    }
}

impl Default for SwitchedParams {
    fn default() -> Self {
        Self {
            bridge: BridgeKind::ThreeLevel,
            v_dc: 1000.0,
            f_sw: 10_000.0,
            integrator: Integrator::Exact,
            max_step: 5e-6,
        }
    }
}

impl SwitchedParams {
    /// Range checks, naming the field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (field, v) in [
            ("switched.v_dc", self.v_dc),
            ("switched.f_sw", self.f_sw),
            ("switched.max_step", self.max_step),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ConfigError::Invalid {
                    field: field.into(),
                    value: v.to_string(),
                    reason: "must be a finite positive number".into(),
                });
            }
        }
        if self.max_step > 0.5 / self.f_sw {
            return Err(ConfigError::Invalid {
                field: "switched.max_step".into(),
                value: self.max_step.to_string(),
                reason: format!(
                    "must be at most half a carrier period ({} s)",
                    0.5 / self.f_sw
                ),
            });
        }
        Ok(())
    }

    /// Carrier period T = 1 / f_sw (s).
    pub fn period(&self) -> f64 {
        1.0 / self.f_sw
    }
}

/// How the bridge is modelled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ConverterKind {
    /// Switched bridge with carrier PWM.
    #[default]
    Switched,
    /// Bridge replaced by its carrier-period average (ideal sinusoidal source).
    Averaged,
}
