# H-infinity state feedback: x' = A x + B1 w + B2 u, z = C1 x + D12 u.
# u = K x gives ||T_zw||_inf < gamma iff some Q > 0 and Y = K Q have
#
#   [ A Q + Q A' + B2 Y + Y' B2'   B1         (C1 Q + D12 Y)' ]
#   [ B1'                          -gamma I   0               ]  < 0
#   [ C1 Q + D12 Y                 0          -gamma I        ]
#
# (the bounded-real lemma of the closed loop, in Q = P^-1 and Y); minimising
# gamma gives the optimal full-information bound, K = Y Q^-1.
#
#   lmi solve specs/hinf_synthesis.lmi --data specs/data/hinf_synthesis.json

data A : n x n
data B1 : n x nw
data B2 : n x m
data C1 : p x n
data D12 : p x m

var Q : sym(n)
var Y : mat(m, n)
var gamma : scalar

subject to
  Q > 0
  [He(A * Q + B2 * Y), B1,         (C1 * Q + D12 * Y)';
   B1',                -gamma * I, 0;
   C1 * Q + D12 * Y,   0,          -gamma * I] < 0

minimize gamma

output K = Y * inv(Q)
