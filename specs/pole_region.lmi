# Pole region (D-stability, Chilali and Gahinet 1996): every eigenvalue of A
# lies in the open disk of centre -q and radius r iff some P > 0 has
#
#   [ -r P           q P + A P ]
#   [ q P + P A'     -r P      ]  < 0.
#
#   lmi solve specs/pole_region.lmi --data A=specs/data/pole_region_A.csv
#   lmi solve specs/pole_region.lmi --data A=specs/data/pole_region_A.csv --param r=0.4

data A : n x n
param q = 1.5
param r = 1

var P : sym(n)

subject to
  P >= I
  [-r * P,            q * P + A * P;
   q * P + P * A',    -r * P] < 0
