#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <meshblend/io/atomic_file.h>
#include <meshblend/postprocess/particle_output.h>

#include <filesystem>
#include <iomanip>
#include <sstream>

namespace meshblend
{
  namespace Postprocess
  {
    namespace
    {
      /// The VTU text of @p cloud (see write_particles_vtu()).
      template <int dim>
      std::string
      particles_vtu_text(const Meshfree::ParticleCloud<dim> &cloud,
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
        out
          << "</DataArray>\n</Cells>\n<PointData Scalars=\"support_radius\">\n"
          << "<DataArray type=\"Float64\" Name=\"support_radius\" "
             "format=\"ascii\">\n";
        for (unsigned int j = 0; j < n; ++j)
          {
            double r = 0;
            for (unsigned int d = 0; d < dim; ++d)
              r = std::max(r, cloud.radii(j)[d]);
            out << r << '\n';
          }
        out
          << "</DataArray>\n<DataArray type=\"Float64\" Name=\"support_radii\" "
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
        return out.str();
      }
    } // namespace



    template <int dim>
    void
    write_particles_vtu(const Meshfree::ParticleCloud<dim> &cloud,
                        const std::string                  &filename,
                        const dealii::Vector<double>       *parameters)
    {
      IO::write_file_atomically(filename,
                                particles_vtu_text(cloud, parameters));
    }



    template <int dim>
    void
    write_particle_pieces(const Meshfree::ParticleCloud<dim> &own,
                          const std::string                  &filename,
                          const dealii::Vector<double>       *parameters,
                          const MPI_Comm                      communicator)
    {
      const auto stem  = std::filesystem::path(filename).replace_extension();
      const auto base  = stem.filename().string();
      const auto piece = [&base](const unsigned int r) {
        return base + "." + dealii::Utilities::int_to_string(r, 4) + ".vtu";
      };
      const unsigned int rank =
        dealii::Utilities::MPI::this_mpi_process(communicator);
      IO::write_file_atomically_on_this_rank(
        (stem.parent_path() / piece(rank)).string(),
        particles_vtu_text(own, parameters));
      std::ostringstream pvtu;
      pvtu << "<?xml version=\"1.0\"?>\n"
           << "<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" "
              "byte_order=\"LittleEndian\">\n"
           << "<PUnstructuredGrid GhostLevel=\"0\">\n"
           << "<PPointData Scalars=\"support_radius\">\n"
           << "<PDataArray type=\"Float64\" Name=\"support_radius\"/>\n"
           << "<PDataArray type=\"Float64\" Name=\"support_radii\" "
              "NumberOfComponents=\"3\"/>\n"
           << "<PDataArray type=\"Float64\" Name=\"volume\"/>\n";
      if (parameters)
        pvtu << "<PDataArray type=\"Float64\" Name=\"parameter\"/>\n";
      pvtu << "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" "
              "NumberOfComponents=\"3\"/>\n</PPoints>\n";
      for (unsigned int r = 0;
           r < dealii::Utilities::MPI::n_mpi_processes(communicator);
           ++r)
        pvtu << "<Piece Source=\"" << piece(r) << "\"/>\n";
      pvtu << "</PUnstructuredGrid>\n</VTKFile>\n";
      IO::write_file_atomically(stem.string() + ".pvtu", pvtu.str());
    }



    template void
    write_particles_vtu(const Meshfree::ParticleCloud<1> &,
                        const std::string &,
                        const dealii::Vector<double> *);
    template void
    write_particle_pieces(const Meshfree::ParticleCloud<1> &,
                          const std::string &,
                          const dealii::Vector<double> *,
                          MPI_Comm);
    template void
    write_particle_pieces(const Meshfree::ParticleCloud<2> &,
                          const std::string &,
                          const dealii::Vector<double> *,
                          MPI_Comm);
    template void
    write_particle_pieces(const Meshfree::ParticleCloud<3> &,
                          const std::string &,
                          const dealii::Vector<double> *,
                          MPI_Comm);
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
