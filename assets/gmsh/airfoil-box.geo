// A NACA 0012 airfoil (chord 1) in a 4 x 2 box, for `make results` (scripts/results meshes it
// with gmsh -2, Mesh.RecombineAll and the simple recombination: quads with about a quarter of
// the triangles left, a mixed mesh).
h_far = 0.12;
h_foil = 0.015;
Point(1) = {-1, -1, 0, h_far};
Point(2) = {3, -1, 0, h_far};
Point(3) = {3, 1, 0, h_far};
Point(4) = {-1, 1, 0, h_far};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
// Half-thickness y_t(x) = 5 t (0.2969 sqrt x - 0.126 x - 0.3516 x^2 + 0.2843 x^3 - 0.1036 x^4),
// t = 0.12 (the closed trailing edge's coefficient), sampled with cosine spacing.
n = 40;
upper[] = {};
lower[] = {};
For k In {0 : n}
  x = 0.5 * (1 - Cos(Pi * k / n));
  yt = 0.6 * (0.2969 * Sqrt(x) - 0.126 * x - 0.3516 * x^2 + 0.2843 * x^3 - 0.1036 * x^4);
  If (k == 0)
    lead = newp; Point(lead) = {0, 0, 0, h_foil};
  ElseIf (k == n)
    trail = newp; Point(trail) = {1, 0, 0, h_foil};
  Else
    pu = newp; Point(pu) = {x, yt, 0, h_foil};
    upper[] += {pu};
    pl = newp; Point(pl) = {x, -yt, 0, h_foil};
    lower[] += {pl};
  EndIf
EndFor
s1 = newl; Spline(s1) = {lead, upper[], trail};
s2 = newl; Spline(s2) = {trail, lower[{#lower[] - 1 : 0 : -1}], lead};
Curve Loop(2) = {s1, s2};
Plane Surface(1) = {1, 2};
Physical Surface("domain") = {1};
