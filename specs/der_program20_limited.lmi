# Program (20) with a decay rate and a gain limit. P >= I fixes the scale
# (the program is homogeneous in (P, Y, lambda) up to Omega), and
# [kmax I, (U0 Y)'; U0 Y, kmax I] >= 0 says ||U0 Y|| <= kmax; then
# ||K|| = ||U0 Y P^-1|| <= ||U0 Y|| ||P^-1|| <= kmax.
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
