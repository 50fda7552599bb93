//! Enum-valued flags: the command line's own mirrors of the library's plain
//! enums (the library below `cli/` does not depend on clap).

use crate::params::{BridgeKind, ConverterKind, DerivativeMethod, ExcitationKind};
use crate::sim::PlantKind;

/// Which plant model to simulate (`--plant`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum PlantArg {
    /// The lumped model, eqs. (1)-(3).
    #[default]
    Lumped,
    /// The averaged model with the RLC filter.
    Filtered,
}

impl From<PlantArg> for PlantKind {
    fn from(a: PlantArg) -> Self {
        match a {
            PlantArg::Lumped => PlantKind::Lumped,
            PlantArg::Filtered => PlantKind::Filtered,
        }
    }
}

/// How the bridge is modelled (`--converter`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ConverterArg {
    /// Switched bridge with carrier PWM.
    Switched,
    /// Bridge replaced by its carrier-period average (ideal sinusoidal source).
    Averaged,
}

impl From<ConverterArg> for ConverterKind {
    fn from(a: ConverterArg) -> Self {
        match a {
            ConverterArg::Switched => ConverterKind::Switched,
            ConverterArg::Averaged => ConverterKind::Averaged,
        }
    }
}

/// The converter bridge (`--bridge`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum BridgeArg {
    /// Three-phase two-level bridge (poles at +-v_dc/2).
    TwoLevel,
    /// Three-phase three-level neutral-point-clamped bridge (poles at
    /// +-v_dc/2 and 0), as in the paper's Section 4.5.
    ThreeLevel,
}

impl From<BridgeArg> for BridgeKind {
    fn from(a: BridgeArg) -> Self {
        match a {
            BridgeArg::TwoLevel => BridgeKind::TwoLevel,
            BridgeArg::ThreeLevel => BridgeKind::ThreeLevel,
        }
    }
}

/// Derivative estimator (`--derivative`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DerivativeArg {
    /// Central difference (x(t+h) - x(t-h)) / 2h, eq. (25).
    Central,
    /// Savitzky-Golay derivative (window and order settings).
    #[value(name = "savitzky_golay", alias = "sg")]
    SavitzkyGolay,
    /// The model's exact derivative at the true state (simulation only).
    Exact,
    /// Derivative-free integral data over each hold slot (the default).
    Integral,
}

impl From<DerivativeArg> for DerivativeMethod {
    fn from(a: DerivativeArg) -> Self {
        match a {
            DerivativeArg::Central => DerivativeMethod::Central,
            DerivativeArg::SavitzkyGolay => DerivativeMethod::SavitzkyGolay,
            DerivativeArg::Exact => DerivativeMethod::Exact,
            DerivativeArg::Integral => DerivativeMethod::Integral,
        }
    }
}

/// Excitation of the data experiment (`--excitation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ExcitationArg {
    /// Random multilevel steps on both inputs, delta kept in its band.
    Multilevel,
    /// A sum of harmonics with random phases on each input, held over slots.
    Multisine,
}

impl From<ExcitationArg> for ExcitationKind {
    fn from(a: ExcitationArg) -> Self {
        match a {
            ExcitationArg::Multilevel => ExcitationKind::Multilevel,
            ExcitationArg::Multisine => ExcitationKind::Multisine,
        }
    }
}

/// Which data-driven design the microgrid's DER runs (`--design`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum DesignArg {
    /// Both; keep the better P/Q tracker.
    #[default]
    Auto,
    /// State feedback K.
    Plain,
    /// K with integral action K_i.
    Integral,
}

impl From<DesignArg> for crate::studies::microgrid::DesignChoice {
    fn from(a: DesignArg) -> Self {
        use crate::studies::microgrid::DesignChoice;
        match a {
            DesignArg::Auto => DesignChoice::Auto,
            DesignArg::Plain => DesignChoice::Plain,
            DesignArg::Integral => DesignChoice::Integral,
        }
    }
}
