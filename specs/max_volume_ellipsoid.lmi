# The largest ellipsoid { B u + d : ||u|| <= 1 } inside the triangle with
# vertices (0, 0), (1, 0), (0, 1), given by its sides a_i' x <= b_i: the
# ellipsoid lies in the half-space iff ||B a_i|| <= b_i - a_i' d (Boyd and
# Vandenberghe, 8.4.2). Its volume is proportional to det B, so the program
# maximizes logdet(B) (exponential cones); the answer is the Steiner
# inellipse: centre (1/3, 1/3), det B = 1 / (6 sqrt 3), logdet B = -2.3410,
# area pi / (6 sqrt 3) = 0.30230 (pi / (3 sqrt 3) times the triangle's).
var B : sym(2)
var d : mat(2, 1)
subject to
  norm2(B * [-1; 0]) <= 0 - [-1 0] * d
  norm2(B * [0; -1]) <= 0 - [0 -1] * d
  norm2(B * [1; 1]) <= 1 - [1 1] * d
maximize logdet(B)
output area = 3.141592653589793 * eig(B)[1, 1] * eig(B)[2, 1]   # pi det B
output axes = eig(B)
