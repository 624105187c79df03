// dimension: 2
// A quarter of the plate with a circular hole for the Kirsch problem: the
// square [0,4]^2 without the disc of radius 1 at the origin, two
// transfinite quadrilateral patches split along the diagonal.
// Boundary tags: 1 left (x = 0, symmetry), 2 bottom (y = 0, symmetry),
// 3 right (x = 4), 4 top (y = 4), 5 the hole; material 1.
a = 1;
b = 4;
n = 5;
Point(1) = {a, 0, 0};
Point(2) = {b, 0, 0};
Point(3) = {b, b, 0};
Point(4) = {0, b, 0};
Point(5) = {0, a, 0};
Point(6) = {a/Sqrt(2), a/Sqrt(2), 0};
Point(7) = {0, 0, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Circle(5) = {5, 7, 6};
Circle(6) = {6, 7, 1};
Line(7) = {6, 3};
Curve Loop(1) = {1, 2, -7, 6};
Plane Surface(1) = {1};
Curve Loop(2) = {7, 3, 4, 5};
Plane Surface(2) = {2};
Transfinite Curve{1, 2, 3, 4, 5, 6, 7} = n;
Transfinite Surface{1} = {1, 2, 3, 6};
Transfinite Surface{2} = {6, 3, 4, 5};
Recombine Surface{1, 2};
Physical Curve(1) = {4};
Physical Curve(2) = {1};
Physical Curve(3) = {2};
Physical Curve(4) = {3};
Physical Curve(5) = {5, 6};
Physical Surface(1) = {1, 2};
