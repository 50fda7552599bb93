# The Lovasz theta number of the 5-cycle C5 (vertices 1..5, edges i ~ i+1):
#
#   theta(G) = max trace(J X)  s.t.  trace(X) = 1,  X_ij = 0 for every edge,  X >= 0
#
# (J the all-ones matrix). For C5, theta = sqrt(5) = 2.2360680 (Lovasz 1979),
# between its independence number 2 and its fractional clique cover 5/2.

dim n = 5
data J : n x n = [1 1 1 1 1; 1 1 1 1 1; 1 1 1 1 1; 1 1 1 1 1; 1 1 1 1 1]

var X : sym(n)

subject to
  trace(X) == 1
  X[1, 2] == 0
  X[2, 3] == 0
  X[3, 4] == 0
  X[4, 5] == 0
  X[1, 5] == 0
  X >= 0

maximize trace(J * X)
