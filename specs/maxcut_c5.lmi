# The semidefinite relaxation of max-cut (Goemans and Williamson) on the
# 5-cycle with unit weights, L its Laplacian:
#
#   max (1/4) trace(L X)  s.t.  diag(X) = 1,  X >= 0.
#
# Its value is (5/2)(1 + cos(pi/5)) = 4.5225425; the largest cut of C5 has 4
# edges, and the rounding guarantee is 0.878 of the relaxation.

dim n = 5
data L : n x n = [ 2 -1  0  0 -1
                  -1  2 -1  0  0
                   0 -1  2 -1  0
                   0  0 -1  2 -1
                  -1  0  0 -1  2]

var X : sym(n)

subject to
  diag(X) == [1; 1; 1; 1; 1]
  X >= 0

maximize 0.25 * trace(L * X)
