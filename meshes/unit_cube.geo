// dimension: 3
// The unit cube [0,1]^3, hexahedra (transfinite, recombined).
// Boundary tag 1 on all faces; material 1.
Point(1) = {0, 0, 0, 1};
Extrude {1, 0, 0} { Point{1}; Layers{2}; Recombine; }
Extrude {0, 1, 0} { Line{1}; Layers{2}; Recombine; }
Extrude {0, 0, 1} { Surface{5}; Layers{2}; Recombine; }
Physical Surface(1) = {5, 14, 18, 22, 26, 27};
Physical Volume(1) = {1};
