#include <softpack/base/input_error.h>
#include <softpack/base/state_archive.h>

namespace softpack
{
  const std::vector<double> &StateArchive::get_reals(const std::string &name) const
  {
    const auto it = reals.find(name);
    if (it == reals.end())
      throw InputError("the checkpoint '" + source + "' has no entry '" + name + "'");
    return it->second;
  }

  double StateArchive::get_real(const std::string &name) const
  {
    const auto &v = get_reals(name);
    if (v.size() != 1)
      throw InputError("the checkpoint '" + source + "' entry '" + name + "' is not one number");
    return v[0];
  }

  const std::vector<std::int64_t> &StateArchive::integer_array(const std::string &name) const
  {
    const auto it = integers.find(name);
    if (it == integers.end())
      throw InputError("the checkpoint '" + source + "' has no entry '" + name + "'");
    return it->second;
  }

  std::int64_t StateArchive::get_integer(const std::string &name) const
  {
    const auto &v = integer_array(name);
    if (v.size() != 1)
      throw InputError("the checkpoint '" + source + "' entry '" + name + "' is not one integer");
    return v[0];
  }

  const std::string &StateArchive::get_text(const std::string &name) const
  {
    const auto it = texts.find(name);
    if (it == texts.end())
      throw InputError("the checkpoint '" + source + "' has no entry '" + name + "'");
    return it->second;
  }

  bool StateArchive::has(const std::string &name) const
  {
    return reals.count(name) || integers.count(name) || texts.count(name);
  }

  std::size_t StateArchive::n_bytes() const
  {
    std::size_t n = 0;
    for (const auto &[name, v] : reals)
      n += 8 * v.size();
    for (const auto &[name, v] : integers)
      n += 8 * v.size();
    for (const auto &[name, v] : texts)
      n += v.size();
    return n;
  }
} // namespace softpack
