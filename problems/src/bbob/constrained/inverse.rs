//! The inverse of a one-dimensional map with a fixed point at 0, as COCO computes it for
//! bbob-constrained's initial solutions (`brentq.c`: SciPy's `brentq`, wrapped in
//! `brentinv`).

/// `x` with `f(x) = y`: the bracket is grown from `[y, y]` by halving or doubling one end
/// until `f` crosses `y` (COCO's `brentinv`), then [`brentq`] with COCO's tolerances
/// `xtol = 1e-14`, `rtol = 1e-10` and 200 iterations.
pub(super) fn brentinv(f: impl Fn(f64) -> f64, y: f64) -> f64 {
    let mut fval = f(y);
    let (mut lo, mut hi) = (y, y);
    if y > 0.0 {
        if fval > y {
            while fval > y {
                lo /= 2.0;
                fval = f(lo);
            }
        } else {
            while fval < y {
                hi *= 2.0;
                fval = f(hi);
            }
        }
    } else if fval > y {
        while fval > y {
            lo *= 2.0;
            fval = f(lo);
        }
    } else {
        while fval < y {
            hi /= 2.0;
            fval = f(hi);
        }
    }
    brentq(&f, y, lo, hi, 1e-14, 1e-10, 200)
}

/// Brent's root finder for `f(x) - y` on `[xa, xb]` (SciPy's `brentq`, as `brentq.c` has
/// it): NaN if the ends do not bracket a root.
fn brentq(
    f: &impl Fn(f64) -> f64,
    y: f64,
    xa: f64,
    xb: f64,
    xtol: f64,
    rtol: f64,
    iter: usize,
) -> f64 {
    let (mut xpre, mut xcur) = (xa, xb);
    let (mut xblk, mut fblk, mut spre, mut scur) = (0.0, 0.0, 0.0, 0.0);
    let mut fpre = f(xpre) - y;
    let mut fcur = f(xcur) - y;
    if fpre * fcur > 0.0 {
        return f64::NAN;
    }
    if fpre == 0.0 {
        return xpre;
    }
    if fcur == 0.0 {
        return xcur;
    }
    for _ in 0..iter {
        if fpre != 0.0 && fcur != 0.0 && fpre.is_sign_negative() != fcur.is_sign_negative() {
            xblk = xpre;
            fblk = fpre;
            spre = xcur - xpre;
            scur = spre;
        }
        if fblk.abs() < fcur.abs() {
            xpre = xcur;
            xcur = xblk;
            xblk = xpre;
            fpre = fcur;
            fcur = fblk;
            fblk = fpre;
        }
        let delta = (xtol + rtol * xcur.abs()) / 2.0;
        let sbis = (xblk - xcur) / 2.0;
        if fcur == 0.0 || sbis.abs() < delta {
            return xcur;
        }
        if spre.abs() > delta && fcur.abs() < fpre.abs() {
            let stry = if xpre == xblk {
                // Interpolate.
                -fcur * (xcur - xpre) / (fcur - fpre)
            } else {
                // Extrapolate.
                let dpre = (fpre - fcur) / (xpre - xcur);
                let dblk = (fblk - fcur) / (xblk - xcur);
                -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            };
            let (a, b) = (spre.abs(), 3.0 * sbis.abs() - delta);
            if 2.0 * stry.abs() < if a < b { a } else { b } {
                // A good short step.
                spre = scur;
                scur = stry;
            } else {
                spre = sbis;
                scur = sbis;
            }
        } else {
            spre = sbis;
            scur = sbis;
        }
        xpre = xcur;
        fpre = fcur;
        if scur.abs() > delta {
            xcur += scur;
        } else {
            xcur += if sbis > 0.0 { delta } else { -delta };
        }
        fcur = f(xcur) - y;
    }
    xcur
}

#[cfg(test)]
mod tests {
    use super::brentinv;

    #[test]
    fn inverts_a_monotone_map_with_a_fixed_point_at_zero() {
        // x^3 + x: the inverse of 10 is 2, of -2 is -1.
        let f = |x: f64| x * x * x + x;
        assert!((brentinv(f, 10.0) - 2.0).abs() < 1e-12);
        assert!((brentinv(f, -2.0) + 1.0).abs() < 1e-12);
        assert_eq!(brentinv(f, 0.0), 0.0);
    }
}
