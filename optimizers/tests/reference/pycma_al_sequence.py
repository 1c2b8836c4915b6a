# Feeds a fixed sequence of populations (f, g) to pycma 4.6.0's ConstrainedFitnessAL and
# prints lam and mu after each generation's update: the constants of
# optimizers/src/cmaes/lagrangian.rs (coefficients_follow_pycma_on_a_fixed_sequence).
# Run: python pycma_al_sequence.py (with cma==4.6.0 installed).
import warnings; warnings.simplefilter("ignore")
import cma
n, m, lam_pop, T = 3, 2, 7, 40
table = {}
def values(t, i, s):
    f = 1 + s * ((i * 5 + t * 3) % 7) / 7
    g1 = s * (((i * 3 + t) % 7) - 3) / 4
    g2 = -1 + s * ((i + 2 * t) % 5) / 10
    return f, [g1, g2]
cfun = cma.ConstrainedFitnessAL(lambda x: table[x[0]][0], lambda x: table[x[0]][1], dimension=n, archives=False, logging=0)
class Es: pass
s = 1.0
out = []
for t in range(T):
    fit = []
    for i in range(lam_pop):
        table[i] = values(t, i, s)
        fit.append(cfun([i, 0, 0]))
    cfun.update(Es())
    out.append((list(map(float, cfun.al.lam)), list(map(float, cfun.al.mu)), fit))
    s *= 0.8
for lam, mu, fit in out:
    print(f"([{lam[0]!r}, {lam[1]!r}], [{mu[0]!r}, {mu[1]!r}]),")
