// A coarse tetrahedral box: the volume mesh the surface readers refuse and the volume readers read.
SetFactory("OpenCASCADE");
lc = 0.6;
Box(1) = {0, 0, 0, 1, 1, 1};
MeshSize{PointsOf{Volume{1};}} = lc;
