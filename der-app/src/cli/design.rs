//! `der design`: the arguments and their design options.

use crate::design::certify::BoundRequest;
use crate::design::{Bases, DesignOptions, ProgramChoice};
use crate::params::PlantParams;
use std::path::PathBuf;

/// The certificate levels, as `der design --help` lists them.
pub const LEVELS_HELP: &str = "Certificate levels (JSON `level`, and the exit code):
  certified      (0) the LMI check passed, the remainder bound R R' <= DR DR' is DERIVED from
                 the [prior] section and the data (integral or exact data), the data do not
                 falsify it, and they carry information (T > n + m, rank [X0; U0] = n + m);
                 the assumptions it rests on are listed
  conditional    (4) the LMI holds for a bound that is only assumed (--dr, a user spec, or an
                 estimator with no derived error bound: central, savitzky_golay) or that the
                 data cannot test (too few samples, rank-deficient or constant data)
  falsified      (4) the data prove the bound false
  infeasible     (3) no K for this bound
  not certified  (4) the LMI solution failed its check
Every design also reports the robustness margin: the largest multiple of DR for which the
program still passes its check (bisection), next to the required bound and the data's lower
bound.";

/// The column map, as `der design --help` and `der inspect --help` give it.
pub const COLUMNS_HELP: &str =
    "The user's own data (--columns, or a [columns] section of --config):
  --columns KEY=NAME[:SCALE],...   which column of the file is which column of a data set,
                                   and the factor to SI units (SI value = file value x SCALE)
  keys: t, i_od, i_oq, delta, v_s, omega_s, di_od, di_oq, ddelta (derivatives)
  e.g.  --columns t=time:1e-3,i_od=Id:1e-3,i_oq=Iq:1e-3,delta=theta,v_s=Vs,omega_s=w
        (time in ms, currents in mA); --columns overrides the [columns] entries key by key.
  A key left out is looked for under its standard header (`i_od [A]`) or bare key (`i_od`).
  Without the three derivative columns the derivatives are estimated by central differences
  (the first and last samples dropped; a design is then at most conditional). Unmapped
  columns are ignored and listed. `# xe = ...` / `# ue = ...` lines (SI units) give the
  equilibrium; without them the configuration's set-point is used, and said so.
  .npy: a 2-D array, one row per sample, columns by 0-based index (--columns t=0,i_od=1,...).
  .mat: one vector variable per column, by name; variables xe and ue give the equilibrium.";

/// `der design`.
#[derive(Debug, clap::Args)]
#[command(after_help = format!("{LEVELS_HELP}\n\n{COLUMNS_HELP}"))]
pub struct DesignArgs {
    /// The data set: CSV written by `der collect`, or the user's own CSV,
    /// `.npy` or `.mat` read through --columns / a [columns] config section.
    #[arg(long, value_name = "FILE")]
    pub data: PathBuf,
    /// Column map of the user's own file: KEY=NAME or KEY=NAME:SCALE,
    /// comma-separated (repeatable); e.g. `t=time:1e-3,i_od=Id,i_oq=Iq`.
    #[arg(long, value_name = "KEY=NAME[:SCALE],...")]
    pub columns: Vec<String>,
    /// A spec of one's own instead of the built-in program (20); it must
    /// declare data X1, X0, U0 and `output K`.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["decay", "kmax"])]
    pub spec: Option<PathBuf>,
    /// Decay rate alpha (1/s): Re eig(A + BK) < -alpha.
    #[arg(long, value_name = "ALPHA")]
    pub decay: Option<f64>,
    /// Gain limit ||K|| <= KMAX (with --decay; in the design's units).
    #[arg(long, value_name = "KMAX", requires = "decay")]
    pub kmax: Option<f64>,
    /// Integral action: design [K K_i] on the state augmented with the
    /// integrals z of the current errors (u = ue + K x~ + K_i z), so the
    /// currents have no steady-state error when the plant changes.
    #[arg(long)]
    pub integral: bool,
    /// Omega = omega I in (20).
    #[arg(long, default_value_t = 1e-3)]
    pub omega: f64,
    /// Assume DR = dr * [1 0; 0 1; 0 0] (units of X1) instead of deriving
    /// the bound from the priors: the design is then at most `conditional`.
    #[arg(long)]
    pub dr: Option<f64>,
    /// Skip the robustness margin (the bisection on DR).
    #[arg(long)]
    pub no_margin: bool,
    /// Design in per unit (S_base 10 kVA, V_base v_g, omega_base omega_g).
    #[arg(long)]
    pub per_unit: bool,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Also write K as JSON (`{"K": [[...], [...]]}`) for `der validate --gain`.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

impl DesignArgs {
    /// The bound these arguments ask for.
    pub fn bound(&self) -> BoundRequest {
        match self.dr {
            Some(dr) => BoundRequest::Assumed { dr },
            None => BoundRequest::Derive,
        }
    }

    /// The options these arguments ask for.
    pub fn options(&self, plant: &PlantParams) -> Result<DesignOptions, String> {
        for (name, v) in [("--omega", self.omega), ("--dr", self.dr.unwrap_or(1.0))] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name} must be a positive number, got {v}"));
            }
        }
        let program = match (&self.spec, self.decay, self.kmax) {
            (Some(p), _, _) => ProgramChoice::File(p.clone()),
            (None, Some(alpha), None) => ProgramChoice::Decay { alpha },
            (None, Some(alpha), Some(kmax)) => ProgramChoice::Limited { alpha, kmax },
            (None, None, _) => ProgramChoice::Paper,
        };
        Ok(DesignOptions {
            program,
            omega: self.omega,
            dr: self.dr.unwrap_or(1.0),
            dd: None,
            integral: self.integral,
            per_unit: self.per_unit.then(|| Bases::for_plant(plant)),
        })
    }
}
