#pragma once

#include <softpack/base/input_error.h>

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace softpack
{
  /**
   * @brief Implementations of one extension point (a material law, a contact law), each made by a
   * factory registered under the name a prm file chooses it by.
   *
   * The built-in implementations are registered through add() like a user's (their registry
   * function adds them on first use); a user's program adds its own before it reads a prm file,
   * so that `--print-parameters` and the check of the prm entry see them. Names are kept in the
   * order they were added (the built-in default first).
   *
   * @tparam Interface the extension point's abstract class
   * @tparam Settings  what a factory is given (a parameter struct)
   */
  template <typename Interface, typename Settings>
  class NamedRegistry
  {
  public:
    using Factory = std::function<std::unique_ptr<Interface>(const Settings &)>;

    /** @p kind names the extension point in messages ("material law", "contact law"). */
    explicit NamedRegistry(std::string kind)
      : what(std::move(kind))
    {}

    /** Registers @p factory under @p name; a name given twice is an error (std::logic_error). */
    void add(const std::string &name, Factory factory)
    {
      if (name.empty() || name.find_first_of("|,#\n") != std::string::npos)
        throw std::logic_error("a " + what + " name must be non-empty, without '|', ',', '#' or a newline: '" + name +
                               "'");
      if (factories.count(name))
        throw std::logic_error("the " + what + " '" + name + "' is registered twice");
      order.push_back(name);
      factories.emplace(name, std::move(factory));
    }

    bool contains(const std::string &name) const { return factories.count(name) != 0; }

    /** The registered names, in the order they were added. */
    const std::vector<std::string> &names() const { return order; }

    /** "a, b, c": the names for a message or a doc string. */
    std::string list() const
    {
      std::string s;
      for (const auto &n : order)
        s += (s.empty() ? "" : ", ") + n;
      return s;
    }

    /**
     * The one-line complaint about an unknown @p name: "… names no known material law
     * ('Ogden'); the known ones: neo-Hookean, Saint Venant-Kirchhoff".
     */
    std::string unknown_name_message(const std::string &name) const
    {
      return "'" + name + "' is not a known " + what + "; the known ones: " + list();
    }

    /** A new instance of the implementation named @p name; an unknown name throws InputError. */
    std::unique_ptr<Interface> create(const std::string &name, const Settings &settings) const
    {
      const auto f = factories.find(name);
      if (f == factories.end())
        throw InputError(unknown_name_message(name));
      return f->second(settings);
    }

    const std::string &kind() const { return what; }

  private:
    std::string                    what;
    std::vector<std::string>       order;
    std::map<std::string, Factory> factories;
  };
} // namespace softpack
