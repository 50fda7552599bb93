//! The one configuration of the application: plant, filter, PLL, limits,
//! simulation, experiment and noise settings, all in SI units, read from TOML.
//!
//! The defaults are the paper's case study (Section 4): L = 2.62 mH,
//! r = 3.5 ohm, vg = 380 V, omega_g = 377 rad/s, i_d = 15 A, i_q = 10 A. The
//! experiment differs from the paper's (h = 0.5 ms, T = 50, central
//! differences: [`ExperimentParams::paper`]) so that the design can be
//! certified: raw samples at the controller's 10 kHz, 500 slots of 0.2 ms
//! over the same 0.1 s, derivative-free integral data. `der params` prints
//! [`DEFAULT_TOML`], a commented file that parses to [`Config::default`].

pub mod microgrid;
pub mod prior;
pub mod switched;

pub use microgrid::MicrogridParams;
pub use prior::PriorParams;
pub use switched::{BridgeKind, ConverterKind, Integrator, SwitchedParams};

use serde::{Deserialize, Serialize};
use std::path::Path;

/// A configuration that could not be read or is inconsistent.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read config file {path}: {source}")]
    Io {
        /// File name.
        path: String,
        /// Cause.
        source: std::io::Error,
    },
    /// TOML syntax or a field of the wrong type / unknown field.
    #[error("{origin}: {message}")]
    Parse {
        /// File name (or `<string>`).
        origin: String,
        /// The TOML parser's message, with line and column.
        message: String,
    },
    /// A value out of its admissible range.
    #[error("config field `{field}` = {value}: {reason}")]
    Invalid {
        /// Dotted path of the field, e.g. `plant.l`.
        field: String,
        /// The offending value as text.
        value: String,
        /// Why it is rejected.
        reason: String,
    },
}

/// Parameters of the lumped model, eqs. (1)-(3) (filter folded into r, L).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlantParams {
    /// Series inductance L (H).
    pub l: f64,
    /// Series resistance r (ohm).
    pub r: f64,
    /// Grid voltage amplitude v_g (V).
    pub vg: f64,
    /// Grid frequency omega_g (rad/s).
    pub omega_g: f64,
}

impl Default for PlantParams {
    fn default() -> Self {
        Self {
            l: 2.62e-3,
            r: 3.5,
            vg: 380.0,
            omega_g: 377.0,
        }
    }
}

/// Current set-points i_d, i_q (A), the equilibrium's xe1, xe2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SetPoint {
    /// d-axis current reference (A).
    pub i_d: f64,
    /// q-axis current reference (A).
    pub i_q: f64,
}

impl Default for SetPoint {
    fn default() -> Self {
        Self {
            i_d: 15.0,
            i_q: 10.0,
        }
    }
}

/// RLC filter and grid impedance of Fig. 1, for the averaged filtered model.
///
/// Defaults: converter-side filter r_c = 0.1 ohm, L_c = 1.35 mH, C_f = 50 uF
/// are the inverter output filter of Pogaku, Prodanovic and Green, "Modeling,
/// analysis and testing of autonomous operation of an inverter-based
/// microgrid", IEEE Trans. Power Electron. 22(2), 2007, Table I (the lumped
/// model's source [20] in the paper). The grid side r_g = 3.4 ohm,
/// L_g = 1.27 mH is chosen so that r_c + r_g = 3.5 ohm and L_c + L_g = 2.62 mH,
/// the paper's lumped values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FilterParams {
    /// Filter resistance r_c (ohm).
    pub r_c: f64,
    /// Filter inductance L_c (H).
    pub l_c: f64,
    /// Filter capacitance C_f (F).
    pub c_f: f64,
    /// Grid resistance r_g (ohm).
    pub r_g: f64,
    /// Grid inductance L_g (H).
    pub l_g: f64,
}

impl Default for FilterParams {
    fn default() -> Self {
        Self {
            r_c: 0.1,
            l_c: 1.35e-3,
            c_f: 50e-6,
            r_g: 3.4,
            l_g: 1.27e-3,
        }
    }
}

/// SRF-PLL gains: omega = omega_g + kp v_q + ki * integral(v_q).
///
/// Defaults place the linearised loop s^2 + kp V s + ki V near
/// omega_n = 2 pi 20 rad/s, zeta = 0.707 for V = 380 V
/// (kp = 2 zeta omega_n / V, ki = omega_n^2 / V).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PllParams {
    /// Proportional gain ((rad/s)/V).
    pub kp: f64,
    /// Integral gain ((rad/s^2)/V).
    pub ki: f64,
}

impl Default for PllParams {
    fn default() -> Self {
        Self {
            kp: 0.4676,
            ki: 41.56,
        }
    }
}

/// Input saturation: each input is clamped to `[min, max]` where set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Limits {
    /// Limits of v_s (V).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_s: Option<[f64; 2]>,
    /// Limits of omega_s (rad/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub omega_s: Option<[f64; 2]>,
}

impl Limits {
    /// The inputs of `u` = [v_s, omega_s] outside their limits, each as a
    /// sentence naming the value and the configured range.
    pub fn violations(&self, u: &[f64; 2]) -> Vec<String> {
        let mut out = Vec::new();
        for ((v, lim), sig) in u
            .iter()
            .zip([self.v_s, self.omega_s])
            .zip(crate::signals::INPUTS)
        {
            if let Some([lo, hi]) = lim {
                if !(lo..=hi).contains(v) {
                    out.push(format!(
                        "{} = {v:.3} {} lies outside limits.{} = [{lo}, {hi}] {}",
                        sig.name, sig.unit, sig.name, sig.unit
                    ));
                }
            }
        }
        out
    }
}

/// A plant parameter that an event may change.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlantParam {
    /// Resistance r.
    R,
    /// Inductance L.
    L,
    /// Grid voltage v_g.
    Vg,
    /// Grid frequency omega_g.
    OmegaG,
}

impl std::str::FromStr for PlantParam {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "r" => Ok(Self::R),
            "l" => Ok(Self::L),
            "vg" => Ok(Self::Vg),
            "omega_g" => Ok(Self::OmegaG),
            other => Err(format!(
                "unknown plant parameter `{other}` (expected r, l, vg or omega_g)"
            )),
        }
    }
}

/// A timed event of a simulation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum EventSpec {
    /// New current set-points from time `t` (s); the controller moves to the
    /// equilibrium of the new set-point.
    SetPoint {
        /// Time (s).
        t: f64,
        /// New i_d reference (A).
        i_d: f64,
        /// New i_q reference (A).
        i_q: f64,
    },
    /// A plant parameter changes at time `t` (the controller is not told).
    Parameter {
        /// Time (s).
        t: f64,
        /// Which parameter.
        name: PlantParam,
        /// New value (SI).
        value: f64,
    },
}

impl EventSpec {
    /// Time of the event (s).
    pub fn time(&self) -> f64 {
        match *self {
            EventSpec::SetPoint { t, .. } | EventSpec::Parameter { t, .. } => t,
        }
    }
}

/// Simulation settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimParams {
    /// RK4 step (s); 1-10 us suits the fastest pole near -1336 rad/s and the
    /// filter resonance of the filtered model.
    pub step: f64,
    /// Length of a `der simulate` run (s).
    pub duration: f64,
    /// Sampling period of the controller (zero-order hold) (s).
    pub controller_period: f64,
    /// Period of the recorded trajectory (s).
    pub record_period: f64,
    /// Divergence bound: |x_i| beyond it stops the run as diverged.
    pub divergence_bound: [f64; 3],
    /// Timed events.
    pub events: Vec<EventSpec>,
}

impl Default for SimParams {
    fn default() -> Self {
        Self {
            step: 5e-6,
            duration: 0.5,
            controller_period: 1e-4,
            record_period: 5e-4,
            divergence_bound: [1e3, 1e3, 1e3],
            events: Vec::new(),
        }
    }
}

/// Excitation signal used by the data experiment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ExcitationKind {
    /// Random multilevel steps on both inputs, with the bounded scheme for
    /// omega_s that keeps delta inside `delta_band`.
    Multilevel,
    /// A sum of harmonics with random phases on each input, held over slots.
    Multisine,
}

impl std::fmt::Display for ExcitationKind {
    /// The name used in the configuration and in data files.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ExcitationKind::Multilevel => "multilevel",
            ExcitationKind::Multisine => "multisine",
        })
    }
}

/// How the derivative samples X1 are obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DerivativeMethod {
    /// Central difference (x(t+h) - x(t-h)) / 2h, eq. (25).
    Central,
    /// Savitzky-Golay derivative (window and order settings).
    SavitzkyGolay,
    /// The model's exact derivative at the true state (simulation only).
    Exact,
    /// Derivative-free integral data over each hold slot
    /// ([`crate::data::integral`]): average derivative and slot average.
    Integral,
}

impl std::fmt::Display for DerivativeMethod {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            DerivativeMethod::Central => "central",
            DerivativeMethod::SavitzkyGolay => "savitzky_golay",
            DerivativeMethod::Exact => "exact",
            DerivativeMethod::Integral => "integral",
        })
    }
}

/// Data experiment settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ExperimentParams {
    /// Sampling period h of the measurements (s).
    pub h: f64,
    /// Number of data samples T.
    pub samples: usize,
    /// Raw sampling periods between two data samples. The input is held over
    /// each data sample's slot of `stride * h`, so the derivative window
    /// around a sample never contains a switch. Default 2 at h = 0.1 ms:
    /// 500 integral-data slots of 0.2 ms span 0.1 s of history, the paper's
    /// figure (the paper: 50 samples, stride 4 at h = 0.5 ms; see
    /// [`ExperimentParams::paper`]).
    pub stride: usize,
    /// Seed of the excitation and noise generators.
    pub seed: u64,
    /// Excitation signal.
    pub excitation: ExcitationKind,
    /// Peak amplitude of the v_s excitation (V).
    pub v_s_amplitude: f64,
    /// Peak amplitude of the omega_s excitation (rad/s).
    pub omega_s_amplitude: f64,
    /// Number of levels of the multilevel signal in [-1, 1] (2 = binary).
    pub levels: usize,
    /// Band for |delta - xe3| (rad) kept by the multilevel omega_s scheme.
    pub delta_band: f64,
    /// Number of harmonics of the multisine.
    pub harmonics: usize,
    /// Derivative estimator for X1.
    pub derivative: DerivativeMethod,
    /// Savitzky-Golay window length (odd, in raw samples).
    pub sg_window: usize,
    /// Savitzky-Golay polynomial order (< window).
    pub sg_order: usize,
}

impl ExperimentParams {
    /// The paper's experiment: 50 samples over 0.1 s at h = 0.5 ms (stride
    /// 4), central differences (eq. 25); otherwise the defaults.
    pub fn paper() -> Self {
        Self {
            h: 5e-4,
            samples: 50,
            stride: 4,
            derivative: DerivativeMethod::Central,
            ..Self::default()
        }
    }
}

impl Default for ExperimentParams {
    fn default() -> Self {
        Self {
            h: 1e-4,
            samples: 500,
            stride: 2,
            seed: 1,
            excitation: ExcitationKind::Multilevel,
            v_s_amplitude: 10.0,
            omega_s_amplitude: 5.0,
            levels: 4,
            delta_band: 0.02,
            harmonics: 8,
            derivative: DerivativeMethod::Integral,
            sg_window: 3,
            sg_order: 2,
        }
    }
}

/// Measurement noise model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NoiseKind {
    /// No noise.
    None,
    /// n ~ N(0, sigma^2) (Section 4.4.1).
    Gaussian,
    /// n ~ U(-a, a), a = percent/100 * RMS of the clean signal (Section 4.4.2).
    Uniform,
}

/// Measurement noise settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NoiseParams {
    /// Noise model.
    pub kind: NoiseKind,
    /// Standard deviation of the Gaussian noise (in the channel's unit).
    pub sigma: f64,
    /// Uniform noise amplitude, % of the channel's RMS.
    pub percent_rms: f64,
    /// Measured states that get noise (names from `plant::STATES`).
    pub channels: Vec<String>,
}

impl Default for NoiseParams {
    fn default() -> Self {
        Self {
            kind: NoiseKind::None,
            sigma: 0.5,
            percent_rms: 10.0,
            channels: vec!["i_od".into(), "i_oq".into()],
        }
    }
}

/// The whole configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    /// Lumped plant parameters.
    pub plant: PlantParams,
    /// Current set-points.
    pub setpoint: SetPoint,
    /// RLC filter and grid impedance (filtered model).
    pub filter: FilterParams,
    /// SRF-PLL gains.
    pub pll: PllParams,
    /// Input saturation.
    pub limits: Limits,
    /// Simulation settings.
    pub simulation: SimParams,
    /// Data experiment settings.
    pub experiment: ExperimentParams,
    /// Measurement noise.
    pub noise: NoiseParams,
    /// Switched converter (bridge, DC link, PWM).
    pub switched: SwitchedParams,
    /// Three-bus microgrid study.
    pub microgrid: MicrogridParams,
    /// Declared ranges of the plant parameters and the noise bound: what a
    /// derived remainder bound, hence a certificate, rests on.
    pub prior: PriorParams,
    /// Column map of the user's own data files (`der design`, `der
    /// inspect`): key -> `NAME` or `NAME:SCALE`, as `--columns` (see
    /// [`crate::data::columns`]). Empty: der's own format.
    #[serde(skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub columns: std::collections::BTreeMap<String, String>,
}

/// Most data samples T an experiment may ask for (the design's LMI is
/// reduced to a size independent of T, but the data set is held in memory).
pub const MAX_SAMPLES: usize = 1_000_000;
/// Most raw integration samples (T x stride) an experiment may ask for.
pub const MAX_RAW_SAMPLES: usize = 20_000_000;

/// The default configuration as commented TOML (printed by `der params`).
pub const DEFAULT_TOML: &str = include_str!("default_config.toml");

fn invalid(field: &str, value: impl std::fmt::Display, reason: &str) -> ConfigError {
    ConfigError::Invalid {
        field: field.to_string(),
        value: value.to_string(),
        reason: reason.to_string(),
    }
}

fn positive(field: &str, v: f64) -> Result<(), ConfigError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(field, v, "must be a finite positive number"))
    }
}

fn non_negative(field: &str, v: f64) -> Result<(), ConfigError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(invalid(field, v, "must be a finite non-negative number"))
    }
}

/// `period / step` as an integer, or an error if it is not one (to 1e-9).
pub fn integer_ratio(field: &str, period: f64, step: f64) -> Result<usize, ConfigError> {
    let ratio = period / step;
    let n = ratio.round();
    if n < 1.0 || (ratio - n).abs() > 1e-9 * n.max(1.0) {
        return Err(invalid(
            field,
            period,
            &format!("must be a whole multiple of simulation.step = {step}"),
        ));
    }
    Ok(n as usize)
}

impl Config {
    /// Parse TOML text; `origin` names the source in messages.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, ConfigError> {
        let config: Config = toml::from_str(text).map_err(|e| ConfigError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        config.validate()?;
        Ok(config)
    }

    /// Read and validate a TOML file.
    pub fn from_file(path: &Path) -> Result<Self, ConfigError> {
        let text = crate::files::read_input(path).map_err(|source| ConfigError::Io {
            path: path.display().to_string(),
            source,
        })?;
        Self::from_toml_str(&text, &path.display().to_string())
    }

    /// The configuration as TOML (no comments; see [`DEFAULT_TOML`]).
    pub fn to_toml(&self) -> String {
        // Serialising plain structs of numbers, strings and arrays cannot fail.
        toml::to_string(self).unwrap_or_else(|e| format!("# cannot serialise config: {e}\n"))
    }

    /// Check ranges and the consistency of the periods.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let p = &self.plant;
        positive("plant.l", p.l)?;
        non_negative("plant.r", p.r)?;
        non_negative("plant.vg", p.vg)?;
        if !p.omega_g.is_finite() {
            return Err(invalid("plant.omega_g", p.omega_g, "must be finite"));
        }
        for (name, v) in [
            ("setpoint.i_d", self.setpoint.i_d),
            ("setpoint.i_q", self.setpoint.i_q),
        ] {
            if !v.is_finite() {
                return Err(invalid(name, v, "must be finite"));
            }
        }
        let f = &self.filter;
        non_negative("filter.r_c", f.r_c)?;
        positive("filter.l_c", f.l_c)?;
        positive("filter.c_f", f.c_f)?;
        non_negative("filter.r_g", f.r_g)?;
        positive("filter.l_g", f.l_g)?;
        non_negative("pll.kp", self.pll.kp)?;
        non_negative("pll.ki", self.pll.ki)?;
        for (name, lim) in [
            ("limits.v_s", self.limits.v_s),
            ("limits.omega_s", self.limits.omega_s),
        ] {
            if let Some([lo, hi]) = lim {
                if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                    return Err(invalid(
                        name,
                        format!("[{lo}, {hi}]"),
                        "needs finite min < max",
                    ));
                }
            }
        }
        let s = &self.simulation;
        positive("simulation.step", s.step)?;
        positive("simulation.duration", s.duration)?;
        integer_ratio("simulation.controller_period", s.controller_period, s.step)?;
        integer_ratio("simulation.record_period", s.record_period, s.step)?;
        for (i, b) in s.divergence_bound.iter().enumerate() {
            positive(&format!("simulation.divergence_bound[{i}]"), *b)?;
        }
        for (i, e) in s.events.iter().enumerate() {
            non_negative(&format!("simulation.events[{i}].t"), e.time())?;
            if let EventSpec::Parameter { name, value, .. } = e {
                let ok = match name {
                    PlantParam::L => value.is_finite() && *value > 0.0,
                    PlantParam::R | PlantParam::Vg => value.is_finite() && *value >= 0.0,
                    PlantParam::OmegaG => value.is_finite(),
                };
                if !ok {
                    return Err(invalid(
                        &format!("simulation.events[{i}].value"),
                        value,
                        "out of range for this parameter",
                    ));
                }
            }
        }
        let x = &self.experiment;
        positive("experiment.h", x.h)?;
        integer_ratio("experiment.h", x.h, s.step)?;
        if x.samples < crate::signals::MIN_SAMPLES {
            return Err(invalid(
                "experiment.samples",
                x.samples,
                &format!("must be at least {} (n + m)", crate::signals::MIN_SAMPLES),
            ));
        }
        if x.samples > MAX_SAMPLES {
            return Err(invalid(
                "experiment.samples",
                x.samples,
                &format!("must be at most {MAX_SAMPLES}"),
            ));
        }
        if x.samples.saturating_mul(x.stride) > MAX_RAW_SAMPLES {
            return Err(invalid(
                "experiment.stride",
                x.stride,
                &format!(
                    "samples x stride = {} x {} raw samples; at most {MAX_RAW_SAMPLES}",
                    x.samples, x.stride
                ),
            ));
        }
        non_negative("experiment.v_s_amplitude", x.v_s_amplitude)?;
        non_negative("experiment.omega_s_amplitude", x.omega_s_amplitude)?;
        positive("experiment.delta_band", x.delta_band)?;
        if x.levels < 2 {
            return Err(invalid("experiment.levels", x.levels, "must be at least 2"));
        }
        if x.harmonics < 1 {
            return Err(invalid(
                "experiment.harmonics",
                x.harmonics,
                "must be at least 1",
            ));
        }
        if x.sg_window < 3 || x.sg_window.is_multiple_of(2) {
            return Err(invalid(
                "experiment.sg_window",
                x.sg_window,
                "must be odd and >= 3",
            ));
        }
        if x.sg_order < 1 || x.sg_order >= x.sg_window {
            return Err(invalid(
                "experiment.sg_order",
                x.sg_order,
                "must be >= 1 and smaller than sg_window",
            ));
        }
        // Each data sample sits `stride / 2` raw samples into its slot of
        // `stride` raw samples; the input switches only at slot boundaries, so
        // the estimator's half window must fit: half <= stride / 2.
        let half = match x.derivative {
            DerivativeMethod::Central => 1,
            DerivativeMethod::SavitzkyGolay => x.sg_window / 2,
            DerivativeMethod::Exact | DerivativeMethod::Integral => 0,
        };
        if x.stride < 1 || half > x.stride / 2 {
            return Err(invalid(
                "experiment.stride",
                x.stride,
                &format!(
                    "the {} derivative needs {half} raw sample(s) on each side of a data sample \
                     with the input held, so stride must be at least {}",
                    x.derivative,
                    (2 * half).max(1)
                ),
            ));
        }
        self.switched.validate()?;
        self.microgrid.validate()?;
        self.prior.validate().map_err(|e| ConfigError::Invalid {
            field: format!("prior.{}", e.field),
            value: e.value,
            reason: e.reason.to_string(),
        })?;
        let n = &self.noise;
        non_negative("noise.sigma", n.sigma)?;
        non_negative("noise.percent_rms", n.percent_rms)?;
        for c in &n.channels {
            if crate::signals::state_index(c).is_none() {
                return Err(invalid(
                    "noise.channels",
                    c,
                    "unknown state (expected i_od, i_oq or delta)",
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_toml_parses_to_default_config() {
        let parsed = Config::from_toml_str(DEFAULT_TOML, "default").expect("default parses");
        assert_eq!(parsed, Config::default());
    }

    #[test]
    fn serialised_config_round_trips() {
        let c = Config::default();
        let back = Config::from_toml_str(&c.to_toml(), "rt").expect("round trip");
        assert_eq!(back, c);
    }

    #[test]
    fn unknown_field_is_an_error_with_its_line() {
        let err = Config::from_toml_str("[plant]\nlL = 1.0\n", "x.toml").unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.contains("x.toml") && msg.contains("lL") && msg.contains("line 2"),
            "{msg}"
        );
    }

    #[test]
    fn bad_range_names_the_field() {
        let err = Config::from_toml_str("[plant]\nl = -1.0\n", "x.toml").unwrap_err();
        assert!(err.to_string().contains("plant.l"), "{err}");
        let err = Config::from_toml_str(
            "[experiment]\nderivative = \"central\"\nstride = 1\n",
            "x.toml",
        )
        .unwrap_err();
        assert!(err.to_string().contains("experiment.stride"), "{err}");
    }

    #[test]
    fn events_parse_from_toml() {
        let text = "[[simulation.events]]\nkind = \"set_point\"\nt = 0.1\ni_d = 20.0\ni_q = 0.0\n\
                    [[simulation.events]]\nkind = \"parameter\"\nt = 0.2\nname = \"vg\"\nvalue = 370.0\n";
        let c = Config::from_toml_str(text, "ev").expect("events parse");
        assert_eq!(c.simulation.events.len(), 2);
        assert_eq!(c.simulation.events[1].time(), 0.2);
    }
}
