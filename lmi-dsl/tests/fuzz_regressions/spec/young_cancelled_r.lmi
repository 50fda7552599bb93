# The mirror case: variables on the l0ft of R, a constant om n = 4
data A : n x n = [
0 1; -2 ]-13
data N : n x n = [0 0; 0 1]
data X : n x n = [0.9 0; 0 0.1]
var P : sym(n)
uncertain R : n x n where R * R' <= X * X'
subject to
  He(outputP * A) + He(0 * R * N) <= -I for all R
  P >= I
