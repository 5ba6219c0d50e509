// A layered block for the volume readers (issue 19): a quad-meshed square extruded to hexahedra
// beside a triangle-meshed square extruded to prisms, conforming across their shared side.
lc = 0.4;
Point(1) = {0, 0, 0, lc}; Point(2) = {1, 0, 0, lc}; Point(3) = {1, 1, 0, lc};
Point(4) = {0, 1, 0, lc}; Point(5) = {2, 0, 0, lc}; Point(6) = {2, 1, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {2, 5}; Line(6) = {5, 6}; Line(7) = {6, 3};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {5, 6, 7, -2}; Plane Surface(2) = {2};
Transfinite Curve{1, 2, 3, 4} = 4;
Transfinite Surface{1}; Recombine Surface{1};
hex[] = Extrude{0, 0, 0.6}{Surface{1}; Layers{3}; Recombine;};
prism[] = Extrude{0, 0, 0.6}{Surface{2}; Layers{3}; Recombine;};
Physical Volume("hexes", 1) = {hex[1]};
Physical Volume("prisms", 2) = {prism[1]};
