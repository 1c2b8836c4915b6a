//! The standard normal distribution to full double precision: `erfc`, the tails, the
//! quantile.
//!
//! [`erfc`] is a port of FreeBSD msun's `s_erf.c` (the Sun fdlibm algorithm, as in glibc,
//! musl and the `libm` crate), whose notice follows:
//!
//! ```text
//! ====================================================
//! Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//!
//! Developed at SunPro, a Sun Microsystems, Inc. business.
//! Permission to use, copy, modify, and distribute this
//! software is freely granted, provided that this notice
//! is preserved.
//! ====================================================
//! ```

use statrs::distribution::{ContinuousCDF, Normal};

// The coefficients of msun's s_erf.c, lowest degree first, as published there.
#[allow(clippy::excessive_precision)]
mod coefficients {
    /// `erx = (float) 0.84506291151`.
    pub const ERX: f64 = 8.45062911510467529297e-01;
    /// `erf(x) = x + x P/Q(x^2)` on `[0, 0.84375]`.
    pub const PP: [f64; 5] = [
        1.28379167095512558561e-01,
        -3.25042107247001499370e-01,
        -2.84817495755985104766e-02,
        -5.77027029648944159157e-03,
        -2.37630166566501626084e-05,
    ];
    pub const QQ: [f64; 6] = [
        1.0,
        3.97917223959155352819e-01,
        6.50222499887672944485e-02,
        5.08130628187576562776e-03,
        1.32494738004321644526e-04,
        -3.96022827877536812320e-06,
    ];
    /// `erf(1 + s) = erx + P/Q(s)` on `[0.84375, 1.25]`.
    pub const PA: [f64; 7] = [
        -2.36211856075265944077e-03,
        4.14856118683748331666e-01,
        -3.72207876035701323847e-01,
        3.18346619901161753674e-01,
        -1.10894694282396677476e-01,
        3.54783043256182359371e-02,
        -2.16637559486879084300e-03,
    ];
    pub const QA: [f64; 7] = [
        1.0,
        1.06420880400844228286e-01,
        5.40397917702171048937e-01,
        7.18286544141962662868e-02,
        1.26171219808761642112e-01,
        1.36370839120290507362e-02,
        1.19844998467991074170e-02,
    ];
    /// `erfc(x) = exp(-x^2 - 0.5625 + R/S(1/x^2)) / x` on `[1.25, 1/0.35]`.
    pub const RA: [f64; 8] = [
        -9.86494403484714822705e-03,
        -6.93858572707181764372e-01,
        -1.05586262253232909814e+01,
        -6.23753324503260060396e+01,
        -1.62396669462573470355e+02,
        -1.84605092906711035994e+02,
        -8.12874355063065934246e+01,
        -9.81432934416914548592e+00,
    ];
    pub const SA: [f64; 9] = [
        1.0,
        1.96512716674392571292e+01,
        1.37657754143519042600e+02,
        4.34565877475229228821e+02,
        6.45387271733267880336e+02,
        4.29008140027567833386e+02,
        1.08635005541779435134e+02,
        6.57024977031928170135e+00,
        -6.04244152148580987438e-02,
    ];
    /// The same on `[1/0.35, 28]`.
    pub const RB: [f64; 7] = [
        -9.86494292470009928597e-03,
        -7.99283237680523006574e-01,
        -1.77579549177547519889e+01,
        -1.60636384855821916062e+02,
        -6.37566443368389627722e+02,
        -1.02509513161107724954e+03,
        -4.83519191608651397019e+02,
    ];
    pub const SB: [f64; 8] = [
        1.0,
        3.03380607434824582924e+01,
        3.25792512996573918826e+02,
        1.53672958608443695994e+03,
        3.19985821950859553908e+03,
        2.55305040643316442583e+03,
        4.74528541206955367215e+02,
        -2.24409524465858183362e+01,
    ];
}
use coefficients::*;

/// `c[0] + s (c[1] + s (c[2] + ...))`, the evaluation order of s_erf.c.
fn horner(c: &[f64], s: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &c| acc * s + c)
}

/// The complementary error function `erfc(x) = 2 / sqrt(pi) integral_x^inf exp(-t^2) dt`,
/// with a relative error of about an ulp wherever the result is a normal number (it
/// underflows to subnormals beyond x ~ 26.5, and to 0 from 28).
///
/// msun's algorithm (see the module notice): a rational approximation of `erf` below
/// 0.84375, of `erf(x) - 0.845` on [0.84375, 1.25], and beyond that of
/// `ln(x erfc(x)) + x^2` in `1 / x^2` (two pieces, split at `1 / 0.35`), with `exp(-x^2)`
/// computed as `exp(-s^2) exp((s - x)(s + x))` for `s` the leading 21 bits of x so that
/// the square loses nothing. `erfc(-x) = 2 - erfc(x)`; `erfc(NaN)` is NaN.
///
/// ```
/// // Python's math.erfc(5.5) (the C library's, Python 3.11):
/// assert_eq!(optbench_stats::erfc(5.5), 7.357847917974398e-15);
/// ```
pub fn erfc(x: f64) -> f64 {
    if x.is_nan() {
        return x;
    }
    let negative = x.is_sign_negative();
    let a = x.abs();
    if a < 0.84375 {
        if a < f64::EPSILON / 16.0 {
            return 1.0 - x;
        }
        let z = x * x;
        let y = horner(&PP, z) / horner(&QQ, z);
        return if negative || a < 0.25 {
            1.0 - (x + x * y)
        } else {
            0.5 - (x - 0.5 + x * y)
        };
    }
    if a >= 28.0 {
        return if negative { 2.0 } else { 0.0 };
    }
    let upper = if a < 1.25 {
        let s = a - 1.0;
        1.0 - ERX - horner(&PA, s) / horner(&QA, s)
    } else {
        let s = 1.0 / (a * a);
        let (r, q) = if a < 1.0 / 0.35 {
            (horner(&RA, s), horner(&SA, s))
        } else {
            (horner(&RB, s), horner(&SB, s))
        };
        // The leading 21 bits of a (the low word of its representation cleared).
        let z = f64::from_bits(a.to_bits() & 0xffff_ffff_0000_0000);
        (-z * z - 0.5625).exp() * ((z - a) * (z + a) + r / q).exp() / a
    };
    if negative { 2.0 - upper } else { upper }
}

/// The upper tail `P(Z > z) = erfc(z / sqrt 2) / 2` of the standard normal, to a few ulps
/// relative however far into the tail.
///
/// `z / sqrt 2` is split into its rounded value `x` and the remainder `d` (by a fused
/// multiply-add and the low part of `1 / sqrt 2`), and `erfc(x + d)` taken as
/// `erfc(x) - 2 / sqrt(pi) exp(-x^2) d`: the rounding of `z / sqrt 2` alone would cost a
/// relative error of about `z^2` ulps (SciPy's `norm.sf`, Cephes' `ndtr`, is off by
/// 5e-15 relative at z = 8).
///
/// ```
/// assert_eq!(optbench_stats::normal_sf(0.0), 0.5);
/// // mpmath.ncdf(-1.959963984540054) = 0.025000000000000012 (the quantile is rounded).
/// assert!((optbench_stats::normal_sf(1.959963984540054) - 0.025000000000000012).abs() < 1e-17);
/// ```
pub fn normal_sf(z: f64) -> f64 {
    use std::f64::consts::{FRAC_1_SQRT_2, FRAC_2_SQRT_PI};
    /// `1 / sqrt 2 - FRAC_1_SQRT_2` (mpmath at 200 bits).
    const FRAC_1_SQRT_2_LO: f64 = -4.833646656726457e-17;
    let x = z * FRAC_1_SQRT_2;
    if !x.is_finite() {
        return 0.5 * erfc(x);
    }
    let d = z.mul_add(FRAC_1_SQRT_2, -x) + z * FRAC_1_SQRT_2_LO;
    0.5 * (erfc(x) - FRAC_2_SQRT_PI * (-x * x).exp() * d)
}

/// The distribution function `Phi(z) = P(Z <= z) = erfc(-z / sqrt 2) / 2` of the standard
/// normal.
///
/// ```
/// // mpmath.ncdf(-1) = 0.15865525393145705.
/// assert!((optbench_stats::normal_cdf(-1.0) - 0.15865525393145705).abs() < 1e-17);
/// ```
pub fn normal_cdf(z: f64) -> f64 {
    normal_sf(-z)
}

/// The quantile `Phi^-1(p)` of the standard normal: `statrs`'s value refined by one Newton
/// step on the tail nearer to `p` (so that [`normal_cdf`] of the result is `p` to a few
/// ulps). `-inf` at 0, `+inf` at 1, NaN outside [0, 1].
///
/// ```
/// // Python's statistics.NormalDist().inv_cdf(0.975):
/// assert!((optbench_stats::normal_quantile(0.975) - 1.9599639845400536).abs() < 1e-15);
/// ```
pub fn normal_quantile(p: f64) -> f64 {
    if !(0.0..=1.0).contains(&p) {
        return f64::NAN;
    }
    if p == 0.0 || p == 1.0 {
        return if p == 0.0 {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        };
    }
    // Solve on the smaller tail q = min(p, 1 - p): z >= 0 with sf(z) = q.
    let (q, sign) = if p < 0.5 { (p, -1.0) } else { (1.0 - p, 1.0) };
    let z = -Normal::standard().inverse_cdf(q);
    let density = (-0.5 * z * z).exp() / (2.0 * std::f64::consts::PI).sqrt();
    let z = if density > 0.0 {
        z + (normal_sf(z) - q) / density
    } else {
        z
    };
    sign * z
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// |a - e| in units of e's ulp.
    fn ulps(a: f64, e: f64) -> f64 {
        let ulp = f64::from_bits(e.abs().to_bits() + 1) - e.abs();
        (a - e).abs() / ulp
    }

    #[test]
    fn erfc_matches_libm_across_the_pieces() {
        // Python 3.11.7's math.erfc(x) (the C library's erfc, glibc), at points in every
        // piece of the algorithm and on its boundaries; each was checked against
        // mpmath 1.4.1's erfc at 200 bits (all within 1.01 ulp of the exact value).
        let reference = [
            (1e-20, 1.0),
            (0.1, 0.8875370839817152),
            (0.2, 0.7772974107895215),
            (0.25, 0.7236736098317631),
            (0.3, 0.6713732405408726),
            (0.5, 0.4795001221869535),
            (0.8, 0.2578990352923395),
            (0.84375, 0.23277433876765835),
            (0.9, 0.20309178757716786),
            (1.0, 0.15729920705028513),
            (1.2, 0.08968602177036465),
            (1.25, 0.07709987174354177),
            (2.0, 0.004677734981047265),
            (2.8, 7.501319466545911e-05),
            (2.9, 4.109787809945886e-05),
            (4.0, 1.541725790028002e-08),
            (5.5, 7.357847917974398e-15),
            (8.0, 1.1224297172982928e-29),
            (12.0, 1.3562611692059042e-64),
            (17.0, 1.0212280150942608e-127),
            (22.0, 1.6219058609334724e-212),
            (26.0, 5.663192408856143e-296),
            (-0.1, 1.1124629160182848),
            (-0.5, 1.5204998778130465),
            (-1.0, 1.842700792949715),
            (-3.0, 1.9999779095030015),
            (-7.0, 2.0),
        ];
        for (x, e) in reference {
            let u = ulps(erfc(x), e);
            assert!(u <= 4.0, "erfc({x}) = {:e}, libm {e:e}: {u} ulps", erfc(x));
        }
        assert_eq!(erfc(0.0), 1.0);
        assert_eq!(erfc(f64::INFINITY), 0.0);
        assert_eq!(erfc(f64::NEG_INFINITY), 2.0);
        assert_eq!(erfc(30.0), 0.0);
        assert!(erfc(f64::NAN).is_nan());
    }

    #[test]
    fn normal_tails_and_quantile() {
        // Python 3.11.7's statistics.NormalDist().inv_cdf(p) for p = 0.975, 0.8, 0.995,
        // 1e-10, 0.3.
        let reference = [
            (0.975, 1.9599639845400536),
            (0.8, 0.8416212335729144),
            (0.995, 2.5758293035489),
            (1e-10, -6.361340902404056),
            (0.3, -0.5244005127080407),
        ];
        for (p, e) in reference {
            let z = normal_quantile(p);
            assert!(
                (z - e).abs() <= 4.0 * f64::EPSILON * e.abs(),
                "{p}: {z} vs {e}"
            );
        }
        // mpmath 1.4.1, float(mpmath.ncdf(-z)) at 200 bits; SciPy 1.17.1's norm.sf(8.0) is
        // 6.22096057427174e-16 (5e-15 away), 0.5 * math.erfc(8 / sqrt 2) 6.220960574271819e-16.
        let tails = [
            (3.0, 0.0013498980316300946),
            (5.0, 2.866515718791939e-07),
            (6.7, 1.0420976987965181e-11),
            (8.0, 6.220960574271784e-16),
            (37.0, 5.725571222524577e-300),
        ];
        for (z, e) in tails {
            let u = ulps(normal_sf(z), e);
            assert!(u <= 4.0, "sf({z}) = {:e} vs {e:e}: {u} ulps", normal_sf(z));
            assert_eq!(normal_cdf(-z), normal_sf(z));
        }
        assert_relative_eq!(normal_sf(8.0), 6.22096057427174e-16, max_relative = 1e-14);
        assert_eq!(normal_sf(f64::INFINITY), 0.0);
        assert_eq!(normal_sf(f64::NEG_INFINITY), 1.0);
        assert_eq!(normal_quantile(0.0), f64::NEG_INFINITY);
        assert_eq!(normal_quantile(1.0), f64::INFINITY);
        assert!(normal_quantile(1.5).is_nan());
    }
}
