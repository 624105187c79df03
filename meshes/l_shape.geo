// dimension: 2
// The L-shape [-1,1]^2 \ (0,1)x(-1,0), re-entrant corner at the origin.
// Boundary tag 1 on all edges; material 1.
lc = 0.25;
Point(1) = {-1, -1, 0, lc};
Point(2) = {0, -1, 0, lc};
Point(3) = {0, 0, 0, lc};
Point(4) = {1, 0, 0, lc};
Point(5) = {1, 1, 0, lc};
Point(6) = {-1, 1, 0, lc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
Mesh.Algorithm = 6;
Mesh.RecombinationAlgorithm = 1;
Mesh.SubdivisionAlgorithm = 1;
Recombine Surface{1};
Physical Curve(1) = {1, 2, 3, 4, 5, 6};
Physical Surface(1) = {1};
