//! bbob-noisy's three noise models, as cocoex applies them to a noise-free value
//! (`transform_obj_gaussian_noise.c`, `transform_obj_uniform_noise.c`,
//! `transform_obj_cauchy_noise.c`).

use super::draws::NoiseDraws;

/// What every model adds to the value: `1.01 * 1e-8`.
const TOLERANCE: f64 = 1.01 * 1e-8;

/// A noise model with its constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NoiseModel {
    /// Multiplicative log-normal noise: `(f - fopt) exp(beta N) + fopt`; one normal draw
    /// per evaluation.
    Gaussian {
        /// The standard deviation of the exponent (0.01 moderate, 1 severe).
        beta: f64,
    },
    /// Multiplicative uniform noise: `(f - fopt) U1^beta max(1, (1e9 / (f - fopt +
    /// 1e-99))^(alpha U2)) + fopt`; two uniform draws per evaluation.
    Uniform {
        /// The exponent of the scale factor (`0.01 (0.49 + 1/d)` moderate, `0.49 + 1/d`
        /// severe).
        alpha: f64,
        /// The exponent of the first uniform (0.01 moderate, 1 severe).
        beta: f64,
    },
    /// Additive "seldom Cauchy" noise: `f + alpha max(0, 1000 + [U < p] N1 / |N2 +
    /// 1e-199|)`, where the `1000` is added on every evaluation (cocoex 2.8.2); one uniform
    /// and two normal draws per evaluation.
    Cauchy {
        /// The scale (0.01 moderate, 1 severe).
        alpha: f64,
        /// The probability of an outlier (0.05 moderate, 0.2 severe).
        p: f64,
    },
}

impl NoiseModel {
    /// COCO's name of the model, as its problem names start (`gaussian_noise_model(...)`).
    pub fn name(&self) -> &'static str {
        match self {
            NoiseModel::Gaussian { .. } => "gaussian_noise_model",
            NoiseModel::Uniform { .. } => "uniform_noise_model",
            NoiseModel::Cauchy { .. } => "cauchy_noise_model",
        }
    }

    /// The noisy value of a point whose noise-free value is `f`, in a problem whose best
    /// value is `fopt`, where `penalty` is `100 sum` of the squared distances of the
    /// coordinates beyond `[-5, 5]` (`coco_boundary_handling`), in cocoex's order of
    /// operations. Draws from `draws` whatever the value (cocoex draws before it
    /// evaluates).
    pub(super) fn apply(&self, f: f64, fopt: f64, penalty: f64, draws: &mut NoiseDraws) -> f64 {
        match *self {
            NoiseModel::Gaussian { beta } => {
                let factor = (beta * draws.gaussian()).exp();
                (f - fopt) * factor + TOLERANCE + fopt + penalty
            }
            NoiseModel::Uniform { alpha, beta } => {
                let u1 = draws.uniform();
                let u2 = draws.uniform();
                let factor = u1.powf(beta);
                let y = f - fopt;
                let scale = (1e9 / (y + 1e-99)).powf(alpha * u2);
                let scale = if scale > 1.0 { scale } else { 1.0 };
                y * (factor * scale) + TOLERANCE + fopt + penalty
            }
            NoiseModel::Cauchy { alpha, p } => {
                let indicator = draws.uniform();
                let numerator = draws.gaussian();
                let denominator = (draws.gaussian() + 1e-199).abs();
                let ratio = numerator / denominator;
                let noise = alpha * if indicator < p { 1e3 + ratio } else { 1e3 };
                let noise = if noise > 0.0 { noise } else { 0.0 };
                f + noise + TOLERANCE + penalty
            }
        }
    }
}
