# H2 norm of G(s) = C (sI - A)^-1 B (A Hurwitz, no feedthrough): the squared
# norm is trace(B' Wo B) with Wo the observability Gramian, and every P with
#
#   A'P + PA + C'C <= 0
#
# has P >= Wo, so the smallest trace(B' P B) is the squared norm.
#
#   lmi solve specs/h2_norm.lmi --data specs/data/h2_zeta005.json

data A : n x n
data B : n x m
data C : p x n

var P : sym(n)

subject to
  A' * P + P * A + C' * C <= 0

minimize trace(B' * P * B)

output h2 = sqrt(trace(B' * P * B))
