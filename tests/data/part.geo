// A CAD-like part for the volume results (scripts/volume-results): a block with two holes.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 1, 1};
Cylinder(2) = {0.6, 0.5, -0.1, 0, 0, 1.2, 0.25};
Cylinder(3) = {1.4, 0.5, -0.1, 0, 0, 1.2, 0.2};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2, 3}; Delete; }
Mesh.MeshSizeMax = 0.1;
