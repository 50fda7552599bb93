# An invariant ellipsoid { x : x' Q^-1 x <= 1 } of x' = A x + B w for every
# disturbance with ||w(t)|| <= 1: it is invariant (and holds every state
# reached from x(0) = 0) if, for some alpha > 0,
#
#   [ A Q + Q A' + alpha Q   B        ]
#   [ B'                     -alpha I ]  <= 0
#
# (the S-procedure on d/dt x'Px <= 0 whenever x'Px >= w'w, P = Q^-1; Boyd,
# El Ghaoui, Feron, Balakrishnan, 6.1.3). alpha multiplies Q, so it is a
# parameter: the smallest ellipsoid for each alpha minimises trace(Q) (the
# sum of its squared semi-axes).
#
#   lmi solve specs/invariant_ellipsoid.lmi --data specs/data/invariant_ellipsoid.json

data A : n x n
data B : n x m
param alpha = 1

var Q : sym(n)

subject to
  [He(A * Q) + alpha * Q, B;
   B',                    -alpha * I] <= 0

minimize trace(Q)

output axes = sqrt(eig(Q))
