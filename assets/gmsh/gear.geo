// A 16-tooth gear with a round bore, for `make results` (scripts/results meshes it with gmsh -2,
// Mesh.RecombineAll and the full-quad recombination: quads only).
teeth = 16;
r_root = 0.8;
r_tip = 1.0;
r_bore = 0.3;
h = 0.035;
pts[] = {};
For k In {0 : teeth - 1}
  a = 2 * Pi * k / teeth;
  w = 2 * Pi / teeth;
  // root, flank up, tip, tip, flank down: a trapezoidal tooth on each pitch
  p = newp; Point(p) = {r_root * Cos(a), r_root * Sin(a), 0, h};
  pts[] += {p};
  p = newp; Point(p) = {r_root * Cos(a + 0.25 * w), r_root * Sin(a + 0.25 * w), 0, h};
  pts[] += {p};
  p = newp; Point(p) = {r_tip * Cos(a + 0.4 * w), r_tip * Sin(a + 0.4 * w), 0, h};
  pts[] += {p};
  p = newp; Point(p) = {r_tip * Cos(a + 0.6 * w), r_tip * Sin(a + 0.6 * w), 0, h};
  pts[] += {p};
  p = newp; Point(p) = {r_root * Cos(a + 0.75 * w), r_root * Sin(a + 0.75 * w), 0, h};
  pts[] += {p};
EndFor
lines[] = {};
For k In {0 : #pts[] - 1}
  l = newl; Line(l) = {pts[k], pts[(k + 1) % #pts[]]};
  lines[] += {l};
EndFor
Curve Loop(1) = {lines[]};
c = newp; Point(c) = {0, 0, 0, h};
b1 = newp; Point(b1) = {r_bore, 0, 0, h};
b2 = newp; Point(b2) = {-r_bore, 0, 0, h};
a1 = newl; Circle(a1) = {b1, c, b2};
a2 = newl; Circle(a2) = {b2, c, b1};
Curve Loop(2) = {a1, a2};
Plane Surface(1) = {1, 2};
Physical Surface("domain") = {1};
