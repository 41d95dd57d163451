// Fixture for tests/unit/solid/test_mesh.cpp (MeshGmsh.ReadsFilesWrittenByGmsh), made with Gmsh 4.8.4:
//   gmsh gmsh_tube.geo -3 -format msh41 -o gmsh_tube_ascii.msh
//   gmsh gmsh_tube.geo -3 -format msh41 -bin -save_all -o gmsh_tube_binary.msh
// The binary file also holds the unassigned points, lines and the outer surface (-save_all),
// which the reader must skip.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 1.0, 0.3};
Cylinder(2) = {0, 0, 0, 0, 0, 1.0, 0.2};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Mesh.MeshSizeMin = 0.25;
Mesh.MeshSizeMax = 0.25;
s() = Boundary{ Volume{3}; };
Physical Volume("wall") = {3};
eps = 1e-6;
Physical Surface("end_lo") = Surface In BoundingBox{-1,-1,-eps, 1,1,eps};
Physical Surface("end_hi") = Surface In BoundingBox{-1,-1,1-eps, 1,1,1+eps};
Physical Surface("inner") = Surface In BoundingBox{-0.2-eps,-0.2-eps,-eps, 0.2+eps,0.2+eps,1+eps};
