// A 4 x 2 plate with three circular holes of different sizes, for `make results`
// (scripts/results meshes it with gmsh -2: triangles).
h = 0.06;
Point(1) = {0, 0, 0, h};
Point(2) = {4, 0, 0, h};
Point(3) = {4, 2, 0, h};
Point(4) = {0, 2, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
loops[] = {1};
cx[] = {0.8, 2.0, 3.2};
cy[] = {1.0, 0.8, 1.2};
r[] = {0.45, 0.25, 0.35};
For k In {0 : 2}
  c = newp; Point(c) = {cx[k], cy[k], 0, h / 2};
  p1 = newp; Point(p1) = {cx[k] + r[k], cy[k], 0, h / 2};
  p2 = newp; Point(p2) = {cx[k], cy[k] + r[k], 0, h / 2};
  p3 = newp; Point(p3) = {cx[k] - r[k], cy[k], 0, h / 2};
  p4 = newp; Point(p4) = {cx[k], cy[k] - r[k], 0, h / 2};
  a1 = newl; Circle(a1) = {p1, c, p2};
  a2 = newl; Circle(a2) = {p2, c, p3};
  a3 = newl; Circle(a3) = {p3, c, p4};
  a4 = newl; Circle(a4) = {p4, c, p1};
  l = newll; Curve Loop(l) = {a1, a2, a3, a4};
  loops[] += {l};
EndFor
Plane Surface(1) = {loops[]};
Physical Surface("domain") = {1};
