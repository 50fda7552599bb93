//! What a design may claim: certificate levels, the bound they rest on, and
//! the robustness margin.
//!
//! ```text
//! DesignData + data form + [prior] --prior_bound::derive--> DR_req = E DD (or an assumed DR)
//!   --design (program (20), DR)--> K, LMI check
//!   --remainder test (data only)--> falsified or not
//!   --bisection on s (DR = s DR_req)--> margin s*
//!   --> Level: certified / conditional / falsified / infeasible / not certified
//! ```
//!
//! Levels (exit codes of `der design`):
//! - `certified` (0): the LMI check passed, the bound is DERIVED from the
//!   declared priors and the data ([`crate::design::prior_bound`]), the data do not
//!   falsify it, and the data carry information (T > n + m, rank [X0; U0] =
//!   n + m, a non-empty complement). Theorem 1 then holds for every plant of
//!   the model class inside the priors; the assumptions are listed.
//! - `conditional` (4): the LMI holds for a bound that is only assumed
//!   (typed in with `--dr`, or data whose estimator has no derived bound), or
//!   that the data cannot test: the text names the assumption.
//! - `falsified` (4): the data prove the bound false.
//! - `infeasible` (3): no gain.
//! - `not certified` (4): the LMI solution failed its check, or (in a
//!   simulation, where the true plant is known) the true remainder lies
//!   outside the bound: for a derived bound that would be a bug in the
//!   derivation, and it is never certified.

use crate::data::experiment::DesignData;
use crate::data::{DataSet, Matrix};
use crate::design::prior_bound::{derive, BoundError, Column, DataForm, DerivedBound, PriorParams};
use crate::design::remainder::Verdict;
use crate::design::{design, DesignError, DesignOptions, DesignOutcome};
use crate::params::DerivativeMethod;
use serde::Serialize;

/// n + m of the lumped model: the rank [X0; U0] must reach.
pub const NEEDED_RANK: usize = 5;

/// The certificate level.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Level {
    /// The guarantee holds for every plant inside the priors.
    Certified,
    /// The LMI holds for a bound that is assumed or untestable.
    Conditional,
    /// The data prove the bound false.
    Falsified,
    /// No gain: the program is infeasible (certificate checked) or unsolved.
    Infeasible,
    /// The LMI solution failed its check, or the true remainder (simulation)
    /// lies outside the bound.
    NotCertified,
}

impl std::fmt::Display for Level {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Level::Certified => "certified",
            Level::Conditional => "conditional",
            Level::Falsified => "falsified",
            Level::Infeasible => "infeasible",
            Level::NotCertified => "not certified",
        })
    }
}

impl Level {
    /// The exit code of `der design` for this level.
    pub fn exit_code(self) -> i32 {
        match self {
            Level::Certified => 0,
            Level::Infeasible => 3,
            Level::Conditional | Level::Falsified | Level::NotCertified => 4,
        }
    }
}

/// Which bound the design is to rest on.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum BoundRequest {
    /// Derive it from the priors and the data (the default).
    Derive,
    /// DR = dr [1 0; 0 1; 0 0], typed in (an assumption).
    Assumed {
        /// The scale dr (units of X1).
        dr: f64,
    },
}

/// The bound the design used.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum BoundUsed {
    /// Derived from the priors and the data.
    Derived(DerivedBound),
    /// Assumed; `why` says why it is not derived.
    Assumed {
        /// DD = diag(dd) (units of X1), DR = E DD.
        dd: [f64; 2],
        /// Why no derived bound is used.
        why: String,
    },
}

impl BoundUsed {
    /// DD = diag(dd) of DR = E DD (SI, units of X1).
    pub fn dd(&self) -> [f64; 2] {
        match self {
            BoundUsed::Derived(b) => b.dd,
            BoundUsed::Assumed { dd, .. } => *dd,
        }
    }

    /// ||DR|| = max(dd) (units of X1).
    pub fn norm(&self) -> f64 {
        let dd = self.dd();
        dd[0].max(dd[1])
    }
}

/// The robustness margin: the largest s for which the program with
/// DR = s DR_used passes its check (bisection).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Margin {
    /// Largest s found certified-feasible (0 when even s = 0 fails).
    pub s_feasible: f64,
    /// Smallest s found not certified-feasible (infinite when none was).
    pub s_failed: f64,
    /// s_feasible * ||DR_used|| (units of X1).
    pub norm: f64,
    /// Solves made.
    pub solves: usize,
}

/// How a design is to be certified.
#[derive(Debug, Clone)]
pub struct CertifyOptions {
    /// The program and its settings (`dr`, `dd` are set from `bound`).
    pub design: DesignOptions,
    /// Derived or assumed bound.
    pub bound: BoundRequest,
    /// The form of the data columns (`None`: an estimator with no derived
    /// bound, e.g. central differences).
    pub form: Option<DataForm>,
    /// The declared priors.
    pub prior: PriorParams,
    /// The data come from a simulation of the plant whose A, B the
    /// [`DesignData`] carries: the true remainder is known and is tested.
    pub truth_known: bool,
    /// Compute the robustness margin (a few more solves).
    pub margin: bool,
}

/// Everything a certified (or not) design reports.
#[derive(Debug, Clone, Serialize)]
pub struct Certificate {
    /// The level.
    pub level: Level,
    /// Why this level, one sentence each (the assumptions for `certified`
    /// and `conditional`).
    pub reasons: Vec<String>,
    /// The bound used.
    pub bound: BoundUsed,
    /// ||DR_used|| (units of X1): the bound the guarantee requires.
    pub required: f64,
    /// sqrt(lambda_max(X1 Pi X1')): what the data prove of ||R||.
    pub data_lower_bound: f64,
    /// The robustness margin, when computed and a gain exists.
    pub margin: Option<Margin>,
    /// The design at DR_used.
    pub outcome: DesignOutcome,
    /// Samples T and rank [X0; U0].
    pub samples: usize,
    /// rank [X0; U0].
    pub rank: usize,
    /// Why the data are too short or uninformative, when they are.
    pub data_problem: Option<String>,
}

/// Errors of a certification: those of the design.
pub type CertifyError = DesignError;

/// The form of data made by `derivative` with raw sampling `h` and slots
/// of `stride` raw periods (`None`: no derived bound for that estimator).
pub fn data_form(derivative: DerivativeMethod, h: f64, stride: usize) -> Option<DataForm> {
    match derivative {
        DerivativeMethod::Integral => Some(DataForm::Integral {
            tau: stride as f64 * h,
            h,
        }),
        DerivativeMethod::Exact => Some(DataForm::Exact),
        DerivativeMethod::Central | DerivativeMethod::SavitzkyGolay => None,
    }
}

/// The form of a data set, from its metadata lines (`derivative`, `h`,
/// `stride`, as `der collect` writes them). A file without them is taken as
/// derivative data with no derived bound.
pub fn data_form_of(data: &DataSet) -> Result<Option<DataForm>, String> {
    let meta = |key: &str| {
        data.meta
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.trim().to_string())
    };
    let Some(derivative) = meta("derivative") else {
        return Ok(None);
    };
    let method = match derivative.as_str() {
        "integral" => DerivativeMethod::Integral,
        "exact" => DerivativeMethod::Exact,
        _ => return Ok(None),
    };
    let number = |key: &str| -> Result<f64, String> {
        let v = meta(key).ok_or_else(|| {
            format!("`# derivative = {derivative}` needs a `# {key} = ...` metadata line")
        })?;
        v.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite() && *x > 0.0)
            .ok_or_else(|| format!("metadata `{key} = {v}` is not a positive number"))
    };
    if method == DerivativeMethod::Exact {
        return Ok(Some(DataForm::Exact));
    }
    let h = number("h")?;
    let stride = number("stride")?;
    if stride.fract() != 0.0 {
        return Err(format!(
            "metadata `stride = {stride}` is not a whole number"
        ));
    }
    Ok(data_form(method, h, stride as usize))
}

/// The columns of the design data.
fn columns(data: &DesignData) -> Vec<Column> {
    (0..data.x1.cols)
        .map(|k| Column {
            x1: [data.x1.get(0, k), data.x1.get(1, k), data.x1.get(2, k)],
            x0: [data.x0.get(0, k), data.x0.get(1, k), data.x0.get(2, k)],
            u0: [data.u0.get(0, k), data.u0.get(1, k)],
        })
        .collect()
}

/// Too short or uninformative data, in words (`None` when fine).
pub fn data_problem(samples: usize, rank: usize, x0: &Matrix, u0: &Matrix) -> Option<String> {
    let constant = (0..x0.rows).all(|i| x0.row(i).iter().all(|v| *v == x0.get(i, 0)))
        && (0..u0.rows).all(|i| u0.row(i).iter().all(|v| *v == u0.get(i, 0)));
    if samples > 0 && constant {
        return Some(format!(
            "the data are constant ({samples} identical samples): rank [X0; U0] = {rank}, \
             {NEEDED_RANK} needed; excite the plant"
        ));
    }
    if samples <= NEEDED_RANK {
        return Some(format!(
            "T = {samples} samples: at least {} are needed (T > n + m = {NEEDED_RANK}) for the \
             data to test the remainder bound at all",
            NEEDED_RANK + 1
        ));
    }
    if rank < NEEDED_RANK {
        return Some(format!(
            "rank [X0; U0] = {rank} < n + m = {NEEDED_RANK}: the experiment does not excite every \
             state and input direction (raise the excitation or the number of samples)"
        ));
    }
    None
}

/// The bound to use for these data and options.
fn bound_for(data: &DesignData, options: &CertifyOptions) -> Result<BoundUsed, BoundError> {
    if let crate::design::ProgramChoice::File(path) = &options.design.program {
        return Ok(BoundUsed::Assumed {
            dd: [1.0, 1.0],
            why: format!(
                "the spec {} states its own remainder set, which is not derived here",
                path.display()
            ),
        });
    }
    match (&options.bound, options.form) {
        (BoundRequest::Assumed { dr }, _) => Ok(BoundUsed::Assumed {
            dd: [*dr, *dr],
            why: format!("DR = {dr} [1 0; 0 1; 0 0] was typed in (--dr): an assumption"),
        }),
        (BoundRequest::Derive, None) => Ok(BoundUsed::Assumed {
            dd: [1.0, 1.0],
            why: "the data's derivative estimator has no derived error bound (use \
                  `derivative = integral`); DR = [1 0; 0 1; 0 0] is assumed"
                .to_string(),
        }),
        (BoundRequest::Derive, Some(form)) => derive(
            &columns(data),
            data.equilibrium.xe,
            data.equilibrium.ue,
            form,
            &options.prior,
        )
        .map(BoundUsed::Derived),
    }
}

fn design_at(
    data: &DesignData,
    base: &DesignOptions,
    dd: [f64; 2],
    s: f64,
) -> Result<DesignOutcome, DesignError> {
    let options = DesignOptions {
        dr: s,
        dd: Some(dd),
        ..base.clone()
    };
    design(data, &options)
}

/// Largest s in [0, inf) with a certified solve at DR = s E diag(dd), by
/// doubling from `s0` (known feasible) then bisection to 2 %.
fn margin(
    data: &DesignData,
    base: &DesignOptions,
    dd: [f64; 2],
    s0_feasible: bool,
) -> Result<Margin, DesignError> {
    let ok = |s: f64| -> Result<bool, DesignError> {
        design_at(data, base, dd, s).map(|o| o.lmi_certified && o.k.is_some())
    };
    let mut solves = 0;
    let (mut lo, mut hi) = if s0_feasible {
        (1.0, f64::INFINITY)
    } else {
        (0.0, 1.0)
    };
    if s0_feasible {
        let mut s = 2.0;
        for _ in 0..40 {
            solves += 1;
            if ok(s)? {
                lo = s;
                s *= 2.0;
            } else {
                hi = s;
                break;
            }
        }
    } else {
        solves += 1;
        if ok(1e-6)? {
            lo = 1e-6;
        } else {
            hi = 1e-6;
        }
    }
    while hi.is_finite() && hi - lo > 0.02 * hi && solves < 60 {
        let mid = 0.5 * (lo + hi);
        solves += 1;
        if ok(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(Margin {
        s_feasible: lo,
        s_failed: hi,
        norm: lo * dd[0].max(dd[1]),
        solves,
    })
}

/// Designs K and says what it certifies (see the module doc).
pub fn certify(data: &DesignData, options: &CertifyOptions) -> Result<Certificate, CertifyError> {
    let mut reasons = Vec::new();
    let bound = match bound_for(data, options) {
        Ok(b) => b,
        Err(e) => {
            // No derived bound: design for the assumed DR = E and say why.
            let why = e.to_string();
            reasons.push(why.clone());
            BoundUsed::Assumed {
                dd: [1.0, 1.0],
                why: format!("{why}; DR = [1 0; 0 1; 0 0] is assumed"),
            }
        }
    };
    let dd = bound.dd();
    let outcome = design_at(data, &options.design, dd, 1.0)?;
    let test = &outcome.remainder;
    let (samples, rank) = (test.samples, test.rank_w0);
    let problem = data_problem(samples, rank, &data.x0, &data.u0)
        .or_else(|| (test.complement_dim == 0).then(|| "the data have no complement: T <= rank [X0; U0], so they carry no information on the remainder".to_string()));
    let has_gain = outcome.k.is_some();
    let level = if !has_gain {
        if outcome.status == "infeasible" {
            reasons.push("the program is infeasible for this bound (certificate checked)".into());
        } else {
            reasons.push(format!("no gain: {}", outcome.verdict()));
        }
        Level::Infeasible
    } else if !outcome.lmi_certified {
        reasons.push(format!(
            "the LMI solution failed its check ({}): {}",
            outcome.status,
            outcome.check_failures.join("; ")
        ));
        Level::NotCertified
    } else if test.verdict == Verdict::FalsifiedByTheData {
        reasons.push(match &bound {
            BoundUsed::Derived(_) => format!(
                "the data falsify the DERIVED bound (lambda_min(DR DR' - X1 Pi X1') = {:.3e}): \
                 the plant, or its operating point, is outside the priors or the model class, \
                 or the measurements carry more noise than the declared \
                 `prior.current_noise` (a noise bound is needed to certify noisy data)",
                test.margin
            ),
            BoundUsed::Assumed { .. } => format!(
                "the data falsify the assumed bound (lambda_min(DR DR' - X1 Pi X1') = {:.3e}; \
                 the data prove ||R|| >= {:.3e})",
                test.margin,
                test.lower_bound.sqrt()
            ),
        });
        Level::Falsified
    } else if options.truth_known && test.true_remainder_outside() {
        reasons.push(format!(
            "the true remainder of the simulated plant lies outside the bound \
             (lambda_min(DR DR' - R R') = {:.3e})",
            test.true_bound_margin.unwrap_or(f64::NAN)
        ));
        Level::NotCertified
    } else if let Some(p) = &problem {
        reasons.push(p.clone());
        Level::Conditional
    } else {
        match &bound {
            BoundUsed::Derived(b) => {
                reasons.push(format!(
                    "the bound R R' <= DR DR' (||DR|| = {:.4e}) is derived from the priors and \
                     the data, which do not falsify it; it rests on:",
                    bound.norm()
                ));
                reasons.extend(b.assumptions.iter().map(|a| format!("  {a}")));
                Level::Certified
            }
            BoundUsed::Assumed { why, .. } => {
                reasons.push(why.clone());
                Level::Conditional
            }
        }
    };
    // What the data prove of ||R||, in SI (the design may run in per unit).
    let data_lower_bound = crate::design::remainder::projected_gram(&data.x1, &data.x0, &data.u0)
        .ok()
        .and_then(|(l, _)| crate::design::remainder::lambda_max(&l).ok())
        .map_or(f64::NAN, |v| v.max(0.0).sqrt());
    if let Some(p) = &problem {
        if !reasons.contains(p) {
            reasons.push(p.clone());
        }
    }
    // A user spec's set is its own: scaling DR means nothing there.
    let own_spec = matches!(
        options.design.program,
        crate::design::ProgramChoice::File(_)
    );
    let margin = if options.margin && !own_spec {
        Some(margin(data, &options.design, dd, outcome.lmi_certified)?)
    } else {
        None
    };
    Ok(Certificate {
        level,
        reasons,
        required: bound.norm(),
        data_lower_bound,
        bound,
        margin,
        outcome,
        samples,
        rank,
        data_problem: problem,
    })
}

impl Certificate {
    /// ||R|| of the true remainder (simulation only: the data's A, B are the
    /// simulated plant's), units of X1.
    pub fn true_norm(&self) -> Option<f64> {
        self.outcome
            .remainder
            .true_remainder
            .map(|r| r.max(0.0).sqrt())
    }

    /// The verdict line, the reasons and the three bounds, for a summary
    /// (bounds in SI, the units of X1: A/s for the current rows).
    pub fn describe(&self) -> String {
        let mut s = format!("certificate: {}\n", self.level);
        for r in &self.reasons {
            match r.strip_prefix("  ") {
                Some(sub) => s.push_str(&format!("      - {sub}\n")),
                None => s.push_str(&format!("  - {r}\n")),
            }
        }
        s.push_str(&format!(
            "remainder bound (units of X1): required ||DR|| = {:.4e} ({})\n",
            self.required,
            match &self.bound {
                BoundUsed::Derived(_) => "derived from the priors and the data",
                BoundUsed::Assumed { .. } => "assumed",
            },
        ));
        s.push_str(&format!(
            "  data lower bound ||R|| >= {:.4e} (what the data prove)\n",
            self.data_lower_bound
        ));
        if let Some(m) = &self.margin {
            s.push_str(&format!(
                "  robustness margin ||DR|| <= {:.4e}: the program passes its check up to s = {:.3} \
                 times the required DR and fails at s = {:.3} ({} solves){}\n",
                m.norm,
                m.s_feasible,
                m.s_failed,
                m.solves,
                if m.s_feasible >= 1.0 {
                    "; required <= margin"
                } else {
                    "; the margin is BELOW the required bound"
                }
            ));
        }
        s
    }
}
