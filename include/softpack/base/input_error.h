#pragma once

#include <stdexcept>
#include <string>

namespace softpack
{
  /**
   * @brief A user-facing error: bad parameter, missing file, unstable run.
   *
   * The message is complete and short; `main` prints it as it is and exits non-zero.
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message)
      : std::runtime_error(message)
    {}
  };

  /** @brief A run that could not go on (instability, inverted element); its last good state is saved. */
  class RunAborted : public std::runtime_error
  {
  public:
    explicit RunAborted(const std::string &message)
      : std::runtime_error(message)
    {}
  };
} // namespace softpack
