//! Golden values: the first ask of each optimiser for seed 2026 on [-5, 5]^3, pinned
//! (for the GA, whose first ask is a uniform sample like random search's, also the
//! second ask, its first bred generation, after telling the sphere's values; likewise the
//! second ask of DE, Nelder-Mead and PSO, their first step after the start).
//!
//! These are value-stability pins, not correctness checks: they fail when a change
//! alters the random stream or the order of draws (which silently changes every
//! published result), and must then be updated deliberately.

use optbench_core::{Batch, Bounds, Optimizer, Rng};
use optbench_optimizers::cmaes::CmaesParams;
use optbench_optimizers::coa::CoaParams;
use optbench_optimizers::cuckoo_search::CuckooParams;
use optbench_optimizers::de::DeParams;
use optbench_optimizers::ga::GaParams;
use optbench_optimizers::nelder_mead::NelderMeadParams;
use optbench_optimizers::pso::PsoParams;
use optbench_optimizers::random::RandomParams;
use rand::SeedableRng;

/// The `n`-th ask (1-based) of `opt`, telling `sum x^2` in between.
fn ask(opt: &dyn Optimizer, n: usize) -> Batch {
    let bounds = Bounds::uniform(3, -5.0, 5.0).unwrap();
    let mut rng = Rng::seed_from_u64(2026);
    let mut s = opt.start(&bounds, &mut rng);
    let mut b = Batch::new(3);
    for k in 1..=n {
        b.clear();
        s.ask(&mut rng, &mut b);
        if k < n {
            let v: Vec<f64> = b.rows().map(|x| x.iter().map(|y| y * y).sum()).collect();
            s.tell(&b, &v, &mut rng);
        }
    }
    b
}

/// Checks the batch's length, first and last rows and the sum of all coordinates.
fn pin(b: &Batch, len: usize, first: [f64; 3], last: [f64; 3], sum: f64) {
    assert_eq!(b.len(), len);
    assert_eq!(b.row(0), first);
    assert_eq!(b.row(len - 1), last);
    assert_eq!(b.rows().flatten().sum::<f64>(), sum);
}

const FIRST: [f64; 3] = [0.9965578514538587, -2.4602717875050306, -4.577773407251882];

#[test]
fn coa_default_first_ask() {
    let b = ask(&CoaParams::default().check().unwrap(), 1);
    let last = [2.9384503681939607, -2.257722511585329, 4.9108428995005395];
    pin(&b, 18, FIRST, last, 12.598195143196993);
}

#[test]
fn coa_paper_first_ask() {
    let b = ask(&CoaParams::paper().check().unwrap(), 1);
    let last = [3.760876382725675, -3.7521324721476392, 3.416432938938229];
    pin(&b, 68, FIRST, last, -1.8001441937559033);
}

#[test]
fn ga_paper_first_two_asks() {
    let ga = GaParams::paper().check().unwrap();
    let last = [-4.937615522171975, -1.617515696511088, 2.2277593880347846];
    pin(&ask(&ga, 1), 200, FIRST, last, 56.8234105407799);
    let first = [4.458746427413882, -1.34521022156737, -3.4574940640139284];
    let last = [-4.938255715174061, -2.1968550409601137, -3.267123455900994];
    pin(&ask(&ga, 2), 190, first, last, 27.554705553958758);
}

#[test]
fn ga_textbook_second_ask() {
    let b = ask(&GaParams::textbook().check().unwrap(), 2);
    let first = [3.760663597011643, -1.5061103856390687, 2.6418194870575507];
    let last = [3.974587777459684, 2.327259891973396, 1.245439519037303];
    pin(&b, 198, first, last, 120.84583087346273);
}

#[test]
fn random_paper_first_ask() {
    let b = ask(&RandomParams::paper().check().unwrap(), 1);
    let last = [-4.937615522171975, -1.617515696511088, 2.2277593880347846];
    pin(&b, 200, FIRST, last, 56.8234105407799);
}

/// DE: the Latin hypercube population (NP = 45), then the first immediate trial.
#[test]
fn de_default_first_two_asks() {
    let de = DeParams::default().check().unwrap();
    let first = [1.7804886307598693, -0.8546870506969135, -2.846842076026383];
    let last = [1.9870757260677472, 3.6813311231643766, 0.9417838109673005];
    pin(&ask(&de, 1), 45, first, last, -0.11749283436115565);
    let trial = [-4.586183881539455, 0.43778886246025017, 1.0203347664029048];
    pin(&ask(&de, 2), 1, trial, trial, -3.1280602526763);
}

/// DE `storn_price`: the first deferred generation of 30 trials.
#[test]
fn de_storn_price_second_ask() {
    let b = ask(&DeParams::storn_price().check().unwrap(), 2);
    let first = [4.64892737101178, -0.5815923269513545, -1.5514057933998773];
    let last = [-1.8083989888298562, -0.0846717442099898, 3.736188281646406];
    pin(&b, 30, first, last, 20.91984300010293);
}

/// Nelder-Mead: the initial simplex around a uniform `x0` (the stream's first three
/// uniforms, as random search's first point), then the first reflection.
#[test]
fn nelder_mead_first_two_asks() {
    let nm = NelderMeadParams::default().check().unwrap();
    let last = [0.9965578514538587, -2.4602717875050306, -4.806662077614476];
    pin(&ask(&nm, 1), 4, FIRST, last, -24.46802374037737);
    let xr = [1.0297764465023205, -2.5422808470885316, -4.348884736889287];
    pin(&ask(&nm, 2), 1, xr, xr, -5.8613891374754985);
}

/// PSO: the initial swarm (positions and velocities drawn in turn), then the first move.
#[test]
fn pso_first_two_asks() {
    let pso = PsoParams::default().check().unwrap();
    let first = [0.9965578514538587, -4.577773407251882, -2.5031360520645074];
    let last = [2.9069501961662914, 2.2498511828971024, -1.1513646727338545];
    pin(&ask(&pso, 1), 40, first, last, -21.079263260465773);
    let first = [-0.8503877811429628, -1.2251427140195505, 2.4862468621903235];
    let last = [-0.11221372668347973, 1.3412968823896407, 1.649276959980535];
    pin(&ask(&pso, 2), 40, first, last, 25.864025491282447);
}

/// CMA-ES: ask 1 is 7 = 4 + floor(3 ln 3) normal points around the uniform start
/// (`sigma = 0.3 * 10`), mapped into the box; ask 2 the next generation after the
/// sphere's values.
#[test]
fn cmaes_first_two_asks() {
    let cma = CmaesParams::default().check().unwrap();
    let first = [1.0003634681488989, -0.5289201639071508, -0.0943176123065177];
    let last = [4.480022553473454, -1.2318246736926133, -4.330586760484349];
    pin(&ask(&cma, 1), 7, first, last, -27.465661643029982);
    let first = [4.999972131538276, 0.7889165149523503, 0.4354292378328033];
    let last = [-4.224465669236983, 1.057698496590048, -3.836356781407081];
    pin(&ask(&cma, 2), 7, first, last, -19.549435644235018);
}

/// Cuckoo search: ask 1 is the 25 uniform nests (the same draws as random search's
/// first points); ask 2 their Levy flights, the best nest's left out.
#[test]
fn cuckoo_search_first_two_asks() {
    let cs = CuckooParams::default().check().unwrap();
    let last = [-4.75968228551829, -4.9081559776066195, 1.012699671330724];
    pin(&ask(&cs, 1), 25, FIRST, last, -0.6900314222914758);
    let first = [0.9978230120822377, -2.449164906524775, -4.565635481791144];
    let last = [-4.930395978337247, -5.0, 1.0083214916807461];
    pin(&ask(&cs, 2), 24, first, last, 1.3528522179511062);
}
