// dimension: 1
// The interval [0, 1] in 4 segments. Boundary tags: 1 at x = 0, 2 at x = 1.
Point(1) = {0, 0, 0, 0.25};
Point(2) = {1, 0, 0, 0.25};
Line(1) = {1, 2};
Transfinite Curve{1} = 5;
Physical Point(1) = {1};
Physical Point(2) = {2};
Physical Curve(1) = {1};
