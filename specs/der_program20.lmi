# Program (20) of Zhang, Khazaei, Moazeni, Tesi, De Persis, written as the
# robust requirement it comes from (eq. 23): for every remainder R in the set
# { R = E D : D D' <= DD DD' },  (X1 - R) Y + Y'(X1 - R)' + Omega <= 0.
# The passes derive the block form (20): `lmi expand` prints it.
#
# Data (column per sample, deviations from the equilibrium (xe, ue)):
#   X1 : n x T  derivative samples xdot(t_k)
#   X0 : n x T  x(t_k) - xe
#   U0 : m x T  u(t_k) - ue
#   E  : n x q  rows of x with nonlinear remainder (case study: [1 0; 0 1; 0 0])
#   dd1, dd2    DD = diag(dd1, dd2), the bound of D (case study: I, so DR = E DD = [I; 0];
#               `der design` binds a DD derived from the priors and the data)
# Units: those of the data; DR is expressed in the units of X1 (A/s, rad/s).
dim n                 # 3 states (i_od, i_oq, delta), or 5 with the integrals z of the
                      # current errors (`der design --integral`): the augmentation is data
dim m = 2
dim q = 2
dim T
data X1 : n x T
data X0 : n x T
data U0 : m x T
data E : n x q = [eye(q); zeros(n - q, q)]   # n = 3: [1 0; 0 1; 0 0]
param omega = 0.001
param dr = 1          # DR = dr * E * DD, DD = diag(dd1, dd2)
param dd1 = 1
param dd2 = 1
var P : sym(n)
var Y : mat(T, n)
uncertain R = E * D where D * D' <= dr * dr * [dd1 * dd1, 0; 0, dd2 * dd2]
subject to
  lyapunov: P == X0 * Y
  P > 0
  stability: He((X1 - R) * Y) + omega * I <= 0 for all R
output K = U0 * Y * inv(P)
