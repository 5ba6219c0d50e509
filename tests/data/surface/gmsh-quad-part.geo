SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 1.2, 0.6};
Cylinder(2) = {1, 0.6, -0.1, 0, 0, 0.8, 0.3};
Cylinder(3) = {0.35, 0.3, 0.3, 0, 0, 0.5, 0.12};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2,3}; Delete; }
Mesh.CharacteristicLengthMax = 0.1;
Mesh.RecombineAll = 1;
Mesh.Algorithm = 6;
Mesh.RecombinationAlgorithm = 1;
