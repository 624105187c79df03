// dimension: 2
// The square plate [-1,1]^2 with a circular hole of radius 0.4 at the origin,
// all quadrilaterals (Frontal-Delaunay 6 with recombination and subdivision;
// algorithm 8 segfaults in this gmsh build).
// Boundary tags: 1 outer edges, 5 hole; material 1.
lc = 0.35;
r = 0.4;
Point(1) = {-1, -1, 0, lc};
Point(2) = {1, -1, 0, lc};
Point(3) = {1, 1, 0, lc};
Point(4) = {-1, 1, 0, lc};
Point(5) = {0, 0, 0, lc};
Point(6) = {r, 0, 0, lc};
Point(7) = {0, r, 0, lc};
Point(8) = {-r, 0, 0, lc};
Point(9) = {0, -r, 0, lc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Circle(5) = {6, 5, 7};
Circle(6) = {7, 5, 8};
Circle(7) = {8, 5, 9};
Circle(8) = {9, 5, 6};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Mesh.Algorithm = 6;
Mesh.RecombinationAlgorithm = 1;
Mesh.SubdivisionAlgorithm = 1;
Recombine Surface{1};
Physical Curve(1) = {1, 2, 3, 4};
Physical Curve(5) = {5, 6, 7, 8};
Physical Surface(1) = {1};
