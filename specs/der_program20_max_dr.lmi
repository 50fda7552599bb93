# The largest remainder bound dr for which program (20) with the decay rate
# alpha and the gain limit kmax (der_program20_limited.lmi) stays feasible:
# the robustness margin of the data-driven design (without the gain limit
# the program stayed feasible at every dr tried on the test data, up to
# 1000). The remainder set is
# R = E D with D D' <= dr^2 diag(dd1, dd2)^2 (as in der_program20.lmi); dr
# enters the block form the passes derive through lambda * dr^2 (lambda the
# multiplier of Petersen's lemma), a product with an unknown, so it is found
# by bisection: one feasibility solve per step, each at a fixed dr. The
# program is feasible for small dr (when the data allow a design) and
# infeasible once the remainder can hide the plant.
dim n = 3
dim m = 2
dim q = 2
dim T
data X1 : n x T
data X0 : n x T
data U0 : m x T
data E : n x q = [1 0; 0 1; 0 0]
param omega = 0.001
param dr = 1          # varied by the bisection
param dd1 = 1
param dd2 = 1
param alpha = 10
param kmax = 100
var P : sym(n)
var Y : mat(T, n)
uncertain R = E * D where D * D' <= dr * dr * [dd1 * dd1, 0; 0, dd2 * dd2]
subject to
  lyapunov: P == X0 * Y
  P >= I
  stability: He((X1 - R) * Y) + 2 * alpha * P + omega * I <= 0 for all R
  gain: [kmax * I, (U0 * Y)'; U0 * Y, kmax * I] >= 0
output K = U0 * Y * inv(P)

maximize dr by bisection in [0, 4000]
