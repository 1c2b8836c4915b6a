# Feeds a fixed sequence of populations (f, g) with three constraints to pycma 4.6.0's
# ConstrainedFitnessAL and prints lam and mu after each generation's update: the
# constants of optimizers/src/cmaes/lagrangian.rs (coefficients_follow_pycma_in_the_f8_regime).
# The branches pycma_al_sequence.py does not reach, two of which the f8 runs of
# bbob-constrained take (lam clamped to 0; mu raised to mu_new by set_coefficients,
# pycma's `idx2`): g1 violated by the whole first population (sign average 1: set again
# in the next generation, with lam rescaled by mu_new / mu, pycma's `idx1` with mu > 0),
# then violated by the best point for 12 generations (mu increased every time: the
# CountLastSameChanges ramp past its threshold), then decreasing; g2 and g3 with a best
# point far inside the feasible side while others are penalised (lam + mu g / 5 < 0:
# lam clamped to 0, mu kept); g3 up to 4e3, where 1e-6 iqr(g^2) dominates mu_new as on
# the ellipsoid.
# Run: python pycma_al_regimes.py (with cma==4.6.0 installed).
import warnings; warnings.simplefilter("ignore")
import cma
n, m, lam_pop, T = 3, 3, 7, 30
table = {}
def values(t, i):
    a = ((i * 3 + t) % 7)
    b = ((i * 5 + t * 3) % 7)
    if t == 0:
        g1 = 1 + a / 20
    elif t < 13:
        g1 = (a + 1) / 8 if i == 0 else (a - 4) / 4
    else:
        g1 = (a - 4) / 4 * 0.9 ** t
    g2 = -15.0 if (i == 6 and t % 3 == 2) else (b - 3) / 2
    g3 = 100.0 * (a + 1) if t == 0 else (-1000.0 if i == 0 else 1000.0 * (a - 2))
    f = 1 + b / 7 + 0.5 * g2 - (10.0 if i == 0 and 0 < t < 13 else 0.0)
    return f, [g1, g2, g3]
cfun = cma.ConstrainedFitnessAL(lambda x: table[x[0]][0], lambda x: table[x[0]][1],
                                dimension=n, archives=False, logging=0)
class Es: pass
for t in range(T):
    for i in range(lam_pop):
        table[i] = values(t, i)
        cfun([i, 0, 0])
    cfun.update(Es())
    lam, mu = list(map(float, cfun.al.lam)), list(map(float, cfun.al.mu))
    print(f"([{', '.join(map(repr, lam))}], [{', '.join(map(repr, mu))}]),")
