#include <softpack/app/run_checkpoints.h>
#include <softpack/base/input_error.h>
#include <softpack/base/parameters.h>
#include <softpack/base/mpi.h>
#include <softpack/io/checkpoint.h>
#include <softpack/parallel/rank_archives.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

namespace softpack
{
  namespace
  {
    // "Subsection/Name" → value of every `set` line of a ShortPRM text.
    std::map<std::string, std::string> entries(const std::string &text)
    {
      std::map<std::string, std::string> e;
      std::vector<std::string>           path;
      std::istringstream                 in(text);
      std::string                        line;
      auto trim = [](std::string s) {
        const auto b = s.find_first_not_of(" \t"), l = s.find_last_not_of(" \t\r");
        return b == std::string::npos ? std::string() : s.substr(b, l - b + 1);
      };
      while (std::getline(in, line))
        {
          line = trim(line);
          if (line.rfind("subsection ", 0) == 0)
            path.push_back(trim(line.substr(11)));
          else if (line == "end" && !path.empty())
            path.pop_back();
          else if (line.rfind("set ", 0) == 0)
            {
              const auto eq = line.find('=');
              std::string key;
              for (const auto &p : path)
                key += p + "/";
              key += trim(line.substr(4, eq == std::string::npos ? std::string::npos : eq - 4));
              e[key] = eq == std::string::npos ? "" : trim(line.substr(eq + 1));
            }
        }
      return e;
    }

    // Entries that do not change the course of a run.
    bool may_differ(const std::string &key)
    {
      return key.rfind("Checkpoint/", 0) == 0 || key == "Output directory" || key == "Number of threads" ||
             key == "Output/Progress interval" || key == "Output/Testing";
    }
    /**
     * The lengths the solvers' load functions take for granted, checked before they run: a
     * checkpoint of other shapes (damaged, or made by another version) is refused here with
     * its entry named, where load() would index past an array or throw std::out_of_range.
     * An entry that is absent is left to load(), which names it. This belongs with the solvers'
     * load (dynamics/, io/checkpoint.cc load(Domain)); it is here until their checkpoint code is
     * reorganised, and goes there with it.
     */
    void check_shapes(const StateArchive &c)
    {
      auto length = [&](const std::string &name) -> long {
        if (!c.has(name))
          return -1;
        try
          {
            return c.get_reals(name).size();
          }
        catch (const InputError &)
          {
            return c.get_integers<std::int64_t>(name).size();
          }
      };
      auto fixed = [&](const std::string &name, const long n) {
        if (const long m = length(name); m >= 0 && m != n)
          throw InputError("the checkpoint entry '" + name + "' holds " + std::to_string(m) + " values, not " +
                           std::to_string(n));
      };
      auto same = [&](const std::string &name, const std::string &as) {
        const long m = length(name), n = length(as);
        if (m >= 0 && n >= 0 && m != n)
          throw InputError("the checkpoint entry '" + name + "' holds " + std::to_string(m) + " values where '" + as +
                           "' holds " + std::to_string(n));
      };
      fixed("domain", 4);
      for (const std::string solver : {"dem/", "mixture/"})
        {
          fixed(solver + "wall_force", 4);
          fixed(solver + "stiffness", 2);
          fixed(solver + "list/scalars", 3);
        }
      fixed("mixture/timers", 4);
      for (const char *name : {"dem/pair_fx", "dem/pair_fy", "dem/pair_tq_first", "dem/pair_tq_second"})
        same(name, "dem/list/first");
      same("mixture/history_xi", "mixture/history_key");
      for (const char *name : {"mixture/records/hi", "mixture/records/x", "mixture/records/y", "mixture/records/fx",
                               "mixture/records/fy", "mixture/records/fn", "mixture/records/overlap"})
        same(name, "mixture/records/lo");
      for (const char *name : {"mixture/bound_x", "mixture/bound_y", "mixture/bound_r"})
        same(name, "discs/x");
    }
  } // namespace

  std::string first_parameter_difference(const std::string &saved, const std::string &current)
  {
    const auto a = entries(saved), b = entries(current);
    auto       show = [](const std::map<std::string, std::string> &m, const std::string &key) {
      const auto it = m.find(key);
      return it == m.end() ? std::string("(no such entry)") : "'" + it->second + "'";
    };
    // An entry added to softpack after the checkpoint was written (absent from its text) is taken
    // at its default there: a run that leaves it at the default resumes.
    static const auto defaults = entries(Parameters::default_text());
    std::map<std::string, std::string> all = a;
    all.insert(b.begin(), b.end());
    for (const auto &[key, value] : all)
      {
        if (may_differ(key))
          continue;
        const bool added = !a.count(key) && b.count(key) && defaults.count(key) && defaults.at(key) == b.at(key);
        if (!added && (a.count(key) != b.count(key) || a.at(key) != b.at(key)))
          return "'" + key + "' is " + show(b, key) + " here and " + show(a, key) + " in the checkpoint";
      }
    return "";
  }

  RunCheckpoints::RunCheckpoints(const Parameters &p, const std::string &text)
    : file(p.output_directory + "/checkpoint.h5")
    , prm_text(text)
    , interval(p.checkpoint.interval)
    , step_interval(p.checkpoint.step_interval)
    , resume(p.checkpoint.resume)
    , verbose(!p.output.testing)
    , last_written(std::chrono::steady_clock::now())
  {
    // Under MPI the ranks other than 0 write into scratch directories of their own: the
    // checkpoint is rank 0's, which every rank reads on a resume (rank 0 alone writes it).
    mpi::broadcast(file);
    verbose = verbose && mpi::rank() == 0;
  }

  std::optional<StateArchive> RunCheckpoints::find()
  {
    if (!resume || !std::filesystem::exists(file))
      return std::nullopt;
    const std::string advice = "; set Checkpoint/Resume = never to start anew (the checkpoint is then overwritten), "
                               "or choose another Output directory";
    StateArchive c;
    try
      {
        c = read_checkpoint(file);
        c.get_text("parameters");
        run_state(c);
        check_shapes(c);
        take_rank_archive(c);
      }
    catch (const InputError &e)
      {
        throw InputError(std::string("cannot resume: ") + e.what() + advice);
      }
    if (const auto d = first_parameter_difference(c.get_text("parameters"), prm_text); !d.empty())
      throw InputError("cannot resume from '" + file + "': it was written with other parameters: " + d + advice);
    last_step_written = run_state(c).step;
    return c;
  }

  RunState RunCheckpoints::run_state(const StateArchive &c)
  {
    RunState s;
    s.step            = c.get_integer("run/step");
    s.time            = c.get_real("run/time");
    s.rate_x          = c.get_real("run/rate_x");
    s.rate_y          = c.get_real("run/rate_y");
    s.max_rate        = c.get_real("run/max_rate");
    s.wall_seconds    = c.get_real("run/wall_seconds");
    s.paraview_frames = c.get_reals("run/paraview_frames");
    // Checkpoints from before the skip of the contact-free stage have none.
    s.skipped_steps = c.has("run/skipped_steps") ? c.get_integer("run/skipped_steps") : 0;
    // ... and from before the loose stage and FIRE, neither.
    s.loose       = c.has("run/loose") && c.get_integer("run/loose") != 0;
    s.loose_steps = c.has("run/loose_steps") ? c.get_integer("run/loose_steps") : 0;
    s.relaxing    = c.has("run/relaxing") && c.get_integer("run/relaxing") != 0;
    s.step_lowerings = c.has("run/step_lowerings") ? c.get_integer("run/step_lowerings") : 0;
    return s;
  }

  bool RunCheckpoints::due(const unsigned long step, const unsigned long last_step) const
  {
    if (step >= last_step)
      return false;
    if (step_interval > 0 && step >= last_step_written + step_interval)
      return true;
    if (interval <= 0)
      return false;
    // By rank 0's clock: the ranks must agree, since writing one is collective.
    std::vector<long long> due_now{
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_written).count() >= interval};
    mpi::broadcast(due_now);
    return due_now[0] != 0;
  }

  void RunCheckpoints::write(StateArchive &c, const RunState &s)
  {
    const auto t0 = std::chrono::steady_clock::now();
    c.put_integer("run/step", s.step);
    c.put("run/time", s.time);
    c.put("run/rate_x", s.rate_x);
    c.put("run/rate_y", s.rate_y);
    c.put("run/max_rate", s.max_rate);
    c.put("run/wall_seconds", s.wall_seconds);
    c.put("run/paraview_frames", s.paraview_frames);
    c.put_integer("run/skipped_steps", s.skipped_steps);
    c.put_integer("run/loose", s.loose ? 1 : 0);
    c.put_integer("run/loose_steps", s.loose_steps);
    c.put_integer("run/relaxing", s.relaxing ? 1 : 0);
    c.put_integer("run/step_lowerings", s.step_lowerings);
    c.put_text("parameters", prm_text);
    if (mpi::n_ranks() > 1)
      gather_rank_archives(c);
    if (mpi::rank() == 0)
      write_checkpoint(c, file);
    last_written      = std::chrono::steady_clock::now();
    last_step_written = s.step;
    if (verbose)
      std::printf("checkpoint at step %lu: %s (%.1f MB in %.3f s)\n", s.step, file.c_str(), c.n_bytes() / 1e6,
                  std::chrono::duration<double>(last_written - t0).count());
  }

  void RunCheckpoints::finished() const
  {
    if (mpi::rank() != 0)
      return;
    std::filesystem::remove(file);
    std::filesystem::remove(file + ".tmp"); // left by a kill during a write
  }
} // namespace softpack
