#include <meshblend/io/atomic_file.h>
#include <meshblend/postprocess/particle_output.h>

#include <iomanip>
#include <sstream>

namespace meshblend
{
  namespace Postprocess
  {
    template <int dim>
    void
    write_particles_vtu(const Meshfree::ParticleCloud<dim> &cloud,
                        const std::string                  &filename,
                        const dealii::Vector<double>       *parameters)
    {
      const unsigned int n = cloud.size();
      std::ostringstream out;
      out << std::setprecision(10);
      out << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
             "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
          << "<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n
          << "\">\n<Points>\n<DataArray type=\"Float64\" "
             "NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (unsigned int j = 0; j < n; ++j)
        {
          for (unsigned int d = 0; d < 3; ++d)
            out << (d < dim ? cloud.position(j)[d] : 0.) << ' ';
          out << '\n';
        }
      out << "</DataArray>\n</Points>\n<Cells>\n"
          << "<DataArray type=\"Int64\" Name=\"connectivity\" "
             "format=\"ascii\">\n";
      for (unsigned int j = 0; j < n; ++j)
        out << j << '\n';
      out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
             "format=\"ascii\">\n";
      for (unsigned int j = 0; j < n; ++j)
        out << j + 1 << '\n';
      out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
             "format=\"ascii\">\n";
      for (unsigned int j = 0; j < n; ++j)
        out << "1\n"; // VTK_VERTEX
      out << "</DataArray>\n</Cells>\n<PointData Scalars=\"support_radius\">\n"
          << "<DataArray type=\"Float64\" Name=\"support_radius\" "
             "format=\"ascii\">\n";
      for (unsigned int j = 0; j < n; ++j)
        {
          double r = 0;
          for (unsigned int d = 0; d < dim; ++d)
            r = std::max(r, cloud.radii(j)[d]);
          out << r << '\n';
        }
      out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"support_radii\" "
             "NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (unsigned int j = 0; j < n; ++j)
        {
          for (unsigned int d = 0; d < 3; ++d)
            out << (d < dim ? cloud.radii(j)[d] : 0.) << ' ';
          out << '\n';
        }
      out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"volume\" "
             "format=\"ascii\">\n";
      for (unsigned int j = 0; j < n; ++j)
        out << cloud.volume(j) << '\n';
      out << "</DataArray>\n";
      if (parameters)
        {
          out << "<DataArray type=\"Float64\" Name=\"parameter\" "
                 "format=\"ascii\">\n";
          Assert(parameters->size() == n,
                 dealii::ExcDimensionMismatch(parameters->size(), n));
          for (unsigned int j = 0; j < n; ++j)
            out << (*parameters)[j] << '\n';
          out << "</DataArray>\n";
        }
      out << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
      IO::write_file_atomically(filename, out.str());
    }



    template void
    write_particles_vtu(const Meshfree::ParticleCloud<1> &,
                        const std::string &,
                        const dealii::Vector<double> *);
    template void
    write_particles_vtu(const Meshfree::ParticleCloud<2> &,
                        const std::string &,
                        const dealii::Vector<double> *);
    template void
    write_particles_vtu(const Meshfree::ParticleCloud<3> &,
                        const std::string &,
                        const dealii::Vector<double> *);
  } // namespace Postprocess
} // namespace meshblend
