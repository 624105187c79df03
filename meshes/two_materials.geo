// dimension: 2
// The unit square in two materials split at x = 0.5 (cells aligned with the
// interface), all quadrilaterals.
// Boundary tags: 1 left (x = 0), 2 right (x = 1), 3 bottom and top.
// Material ids: 1 for x < 0.5, 2 for x > 0.5.
Point(1) = {0, 0, 0, 1};
Point(2) = {0.5, 0, 0, 1};
Point(3) = {1, 0, 0, 1};
Point(4) = {1, 1, 0, 1};
Point(5) = {0.5, 1, 0, 1};
Point(6) = {0, 1, 0, 1};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 1};
Line(7) = {2, 5};
Curve Loop(1) = {1, 7, 5, 6};
Curve Loop(2) = {2, 3, 4, -7};
Plane Surface(1) = {1};
Plane Surface(2) = {2};
Transfinite Curve{1, 2, 4, 5} = 3;
Transfinite Curve{3, 6, 7} = 5;
Transfinite Surface{1};
Transfinite Surface{2};
Recombine Surface{1, 2};
Physical Curve(1) = {6};
Physical Curve(2) = {3};
Physical Curve(3) = {1, 2, 4, 5};
Physical Surface(1) = {1};
Physical Surface(2) = {2};
