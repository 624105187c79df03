#include <meshblend/app/scene.h>

namespace meshblend
{
  namespace App
  {
    std::string
    default_scene_text()
    {
      return R"(# The default scene (meshblend without arguments): the bridging-scale
# hybrid (one layer of Q2 cells with a quadratic mapping along the Dirichlet
# boundary, degree-1 MLS particles everywhere) against pure FEM and
# EFG-Nitsche, degree 1, on the gmsh plate with a hole,
# u = sin(pi x) cos(pi y) + x y, four levels, written to ./output. Every
# method is asserted at L2 rate >= 1.8 and H1 1 +- 0.2 (EFG-Nitsche comes to
# L2 rate 2 from above with the Wendland C2 kernel), and the hybrid against
# EFG-Nitsche (L2, H1 at most 1.5 x, boundary at most 1 x).
subsection Problem
  set Dimension = 2
  set Title     = hybrid vs FEM vs EFG-Nitsche on the plate with a hole
end
subsection Mesh
  set Mesh file                 = plate_with_hole.msh
  set Refinements               = 4
  set Spherical boundary ids    = 5
  set Spherical boundary center = 0, 0
end
subsection Equation
  set Exact solution         = sin(pi*x)*cos(pi*y) + x*y
  set Right-hand side        = 2*pi^2*sin(pi*x)*cos(pi*y)
  set Dirichlet boundary ids = 1, 5
end
subsection Method
  set Compare        = fem, efg-nitsche, hybrid-bridging
  set Degree         = 1
  set FE band degree = 2
end
subsection Expectations
  set Min L2 rate        = 1.8
  set H1 rate            = 1
  set Compared method    = hybrid-bridging:1
  set Reference method   = efg-nitsche:1
  set Max L2 ratio       = 1.5
  set Max H1 ratio       = 1.5
  set Max boundary ratio = 1
end
)";
    }
  } // namespace App
} // namespace meshblend
