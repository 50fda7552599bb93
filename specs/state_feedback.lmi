# Stabilising state feedback from a model: u = K x makes A + B K Hurwitz iff
# some Q > 0 and Y have
#
#   A Q + Q A' + B Y + Y' B' < 0,
#
# (the Lyapunov inequality of A + B K with Q = P^-1 and Y = K Q, which is
# bilinear in P and K but linear in Q and Y); then K = Y Q^-1. The output
# `lyap` is eig(Q^-1 (A + B K) + (A + B K)' Q^-1): all negative.
#
#   lmi solve specs/state_feedback.lmi --data specs/data/state_feedback.json

data A : n x n
data B : n x m

var Q : sym(n)
var Y : mat(m, n)

subject to
  Q >= I
  He(A * Q + B * Y) < 0

output K = Y * inv(Q)
output lyap = eig(He(inv(Q) * (A + B * Y * inv(Q))))
