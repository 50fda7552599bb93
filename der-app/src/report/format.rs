//! The one formatter of what a user reads about a controller: the gain
//! matrix K, eigenvalues, the verdict of a design and the design's summary.
//! Every command and report section prints these through here, once.

use crate::design::DesignOutcome;
use crate::sim::Gain;
use faer::c64;

/// K as `[[k11, k12, k13], [k21, k22, k23]]` (SI; rows v_s, omega_s;
/// columns i_od, i_oq, delta), 7 significant digits.
pub fn gain(k: &Gain) -> String {
    let row = |r: &[f64; 3]| format!("[{:.6e}, {:.6e}, {:.6e}]", r[0], r[1], r[2]);
    format!("[{}, {}]", row(&k[0]), row(&k[1]))
}

/// K_i as `[[k11, k12], [k21, k22]]` (SI; rows v_s, omega_s; columns the
/// integrals of the i_od, i_oq errors), 7 significant digits.
pub fn integral_gain(k: &crate::design::integral::IntegralGain) -> String {
    let row = |r: &[f64; 2]| format!("[{:.6e}, {:.6e}]", r[0], r[1]);
    format!("[{}, {}]", row(&k[0]), row(&k[1]))
}

/// One eigenvalue: `-17.485` or `-1554.679 - 400.780i`.
pub fn eigenvalue(z: c64) -> String {
    let (re, im) = (z.re, z.im);
    if im == 0.0 {
        format!("{re:.3}")
    } else {
        format!(
            "{re:.3} {} {:.3}i",
            if im < 0.0 { "-" } else { "+" },
            im.abs()
        )
    }
}

/// Eigenvalues, comma-separated, with whether all lie in the open left half
/// plane: `-98191.818, -81.700, -17.485 (Hurwitz)`.
pub fn eigenvalues(ev: &[c64]) -> String {
    let list: Vec<String> = ev.iter().map(|&z| eigenvalue(z)).collect();
    let stable = ev.iter().all(|z| z.re < 0.0);
    format!(
        "{} ({})",
        list.join(", "),
        if stable { "Hurwitz" } else { "NOT Hurwitz" }
    )
}

/// The verdict line of a design: what to believe about its K.
pub fn verdict(o: &DesignOutcome) -> String {
    format!("verdict: {}", o.verdict())
}

/// A design's summary: status, K, lambda and P, the remainder test,
/// eig(A + B K), reductions and times; each figure once. The verdict is the
/// certificate's ([`crate::design::certify::Certificate::describe`]).
pub fn design(o: &DesignOutcome) -> String {
    let mut s = format!(
        "status: {} ({}), LMI check {}\n",
        o.status,
        o.units,
        if o.lmi_certified { "passed" } else { "FAILED" }
    );
    for f in &o.check_failures {
        s.push_str(&format!("  failed: {f}\n"));
    }
    if o.lmi_certified {
        s.push_str(&match (&o.lmi_verified, &o.verify_note) {
            (true, Some(n)) => format!("LMI verified (rigorous floating-point bounds): {n}\n"),
            (true, None) => "LMI verified (rigorous floating-point bounds)\n".to_string(),
            (false, Some(n)) => format!("LMI not verified (rigorous bounds): {n}\n"),
            (false, None) => "LMI not verified (rigorous bounds)\n".to_string(),
        });
    }
    if let Some(k) = o.k {
        s.push_str(&format!("K = {}\n", gain(&k)));
    }
    if let Some(ki) = o.k_i {
        s.push_str(&format!(
            "K_i = {} (integral action: u = ue + K x~ + K_i z, z' = i_ref - i)\n",
            integral_gain(&ki)
        ));
    }
    if let (Some(l), Some(p)) = (o.lambda, o.p_min_eigenvalue) {
        s.push_str(&format!("lambda = {l:.6e}, lambda_min(P) = {p:.6e}\n"));
    }
    s.push_str(&o.remainder.describe());
    if let Some(e) = o.closed_loop_eigenvalues {
        s.push_str(&format!(
            "eig(A + B K), analytic A, B of eq. (13) at the set-point (validation only): {}\n",
            eigenvalues(&e)
        ));
    }
    if let Some(e) = &o.augmented_eigenvalues {
        s.push_str(&format!(
            "eig(A_a + B_a [K K_i]), analytic A, B of eq. (13) with the integrators (validation \
             only): {}\n",
            eigenvalues(e)
        ));
    }
    for r in &o.reductions {
        s.push_str(&format!("data reduction: {r}\n"));
    }
    let t = &o.timings;
    s.push_str(&format!(
        "times: front {:.2} ms, bind {:.2} ms, compile {:.2} ms, solve {:.2} ms, check {:.2} ms, total {:.2} ms\n",
        t.front * 1e3, t.bind * 1e3, t.compile * 1e3, t.solve * 1e3, t.check * 1e3, t.total * 1e3
    ));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gains_and_eigenvalues_have_one_format() {
        let k = [
            [-0.8101786, -15.14009, -1596.893],
            [223.8343, 746.0032, 86358.31],
        ];
        assert_eq!(
            gain(&k),
            "[[-8.101786e-1, -1.514009e1, -1.596893e3], [2.238343e2, 7.460032e2, 8.635831e4]]"
        );
        assert_eq!(
            eigenvalues(&[
                c64::new(-1554.6794, -400.7804),
                c64::new(-1554.6794, 400.7804),
                c64::new(-126.5923, 0.0)
            ]),
            "-1554.679 - 400.780i, -1554.679 + 400.780i, -126.592 (Hurwitz)"
        );
        assert_eq!(eigenvalues(&[c64::new(1.0, 0.0)]), "1.000 (NOT Hurwitz)");
    }
}
