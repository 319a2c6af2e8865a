#include <softpack/io/paraview_writer.h>

#include <deal.II/base/data_out_base.h>

#include <deal.II/grid/reference_cell.h>

#include <cstdio>
#include <fstream>
#include <tuple>

namespace softpack
{
  using namespace dealii;

  ParaViewWriter::ParaViewWriter(std::string dir)
    : directory(std::move(dir))
  {}

  void ParaViewWriter::write(const DiscSystem &discs, const ContactNetwork &network, const double time)
  {
    char name[64];
    using Ranges = std::vector<std::tuple<unsigned int, unsigned int, std::string,
                                          DataComponentInterpretation::DataComponentInterpretation>>;
    DataOutBase::VtkFlags flags(time, frame);

    {
      std::vector<DataOutBase::Patch<0, 2>> patches(discs.size());
      for (std::size_t i = 0; i < discs.size(); ++i)
        {
          auto &p       = patches[i];
          p.vertices[0] = Point<2>(discs.x[i], discs.y[i]);
          p.patch_index = i;
          p.data.reinit(6, 1);
          p.data(0, 0) = discs.radius[i];
          p.data(1, 0) = discs.vx[i];
          p.data(2, 0) = discs.vy[i];
          p.data(3, 0) = discs.omega[i];
          p.data(4, 0) = discs.soft[i];
          p.data(5, 0) = i;
        }
      const std::vector<std::string> names{"radius", "velocity", "velocity", "omega", "soft", "id"};
      const Ranges ranges{{1, 2, "velocity", DataComponentInterpretation::component_is_part_of_vector}};
      std::snprintf(name, sizeof name, "particles_%05u.vtu", frame);
      std::ofstream out(directory + "/" + name);
      DataOutBase::write_vtu(patches, names, ranges, flags, out);
      particle_frames.emplace_back(time, name);
    }
    {
      std::vector<DataOutBase::Patch<1, 2>> patches;
      for (const auto &c : network.contacts)
        {
          DataOutBase::Patch<1, 2> p;
          const auto &bi  = network.bodies[c.i];
          p.vertices[0]   = Point<2>(bi.x, bi.y);
          p.vertices[1]   = c.j >= 0 ? Point<2>(network.bodies[c.j].x, network.bodies[c.j].y) :
                                       Point<2>(c.x, c.y);
          if (c.j >= 0 && network.periodic.enabled)
            {
              // A contact across a periodic face: the line to the partner's image beside bi.
              const Vector2 l = network.periodic.difference({{network.bodies[c.j].x, network.bodies[c.j].y}},
                                                            {{bi.x, bi.y}});
              p.vertices[1]   = Point<2>(bi.x + l[0], bi.y + l[1]);
            }
          p.patch_index   = patches.size();
          p.reference_cell = ReferenceCells::Line;
          p.data.reinit(2, 2);
          for (unsigned int v = 0; v < 2; ++v)
            {
              p.data(0, v) = c.normal_force;
              p.data(1, v) = c.j < 0 ? 1 : 0;
            }
          patches.push_back(p);
        }
      const std::vector<std::string> names{"normal_force", "wall"};
      std::snprintf(name, sizeof name, "contacts_%05u.vtu", frame);
      std::ofstream out(directory + "/" + name);
      DataOutBase::write_vtu(patches, names, Ranges(), flags, out);
      contact_frames.emplace_back(time, name);
    }
    {
      std::ofstream pvd(directory + "/particles.pvd");
      DataOutBase::write_pvd_record(pvd, particle_frames);
    }
    {
      std::ofstream pvd(directory + "/contacts.pvd");
      DataOutBase::write_pvd_record(pvd, contact_frames);
    }
    ++frame;
  }

  std::vector<double> ParaViewWriter::frame_times() const
  {
    std::vector<double> t;
    for (const auto &f : particle_frames)
      t.push_back(f.first);
    return t;
  }

  void ParaViewWriter::resume(const std::vector<double> &times)
  {
    particle_frames.clear();
    contact_frames.clear();
    char name[64];
    for (frame = 0; frame < times.size(); ++frame)
      {
        std::snprintf(name, sizeof name, "particles_%05u.vtu", frame);
        particle_frames.emplace_back(times[frame], name);
        std::snprintf(name, sizeof name, "contacts_%05u.vtu", frame);
        contact_frames.emplace_back(times[frame], name);
      }
  }
} // namespace softpack
