// dimension: 1
// Only the outline of the unit square: curves, no 2D cells (what a surface
// mesh is to a 3D scene). A bad-input test reads it as a 2D mesh.
Point(1) = {0, 0, 0, 0.5};
Point(2) = {1, 0, 0, 0.5};
Point(3) = {1, 1, 0, 0.5};
Point(4) = {0, 1, 0, 0.5};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Physical Curve(1) = {1, 2, 3, 4};
