# Program (20) with a decay rate: He((X1 - R) Y) + 2 alpha P + Omega <= 0
# for all R gives (A + BK) P + P (A + BK)' + 2 alpha P < 0, so every
# eigenvalue of A + BK has real part below -alpha (when the bound on R holds).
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
var P : sym(n)
var Y : mat(T, n)
uncertain R = E * D where D * D' <= dr * dr * [dd1 * dd1, 0; 0, dd2 * dd2]
subject to
  lyapunov: P == X0 * Y
  P > 0
  stability: He((X1 - R) * Y) + 2 * alpha * P + omega * I <= 0 for all R
output K = U0 * Y * inv(P)
