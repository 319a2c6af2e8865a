#include <softpack/base/input_error.h>
#include <softpack/base/output_directory.h>

#include <filesystem>
#include <system_error>

namespace softpack
{
  namespace fs = std::filesystem;

  std::string output_directory_problem(const std::string &dir)
  {
    if (dir.empty())
      return "the name is empty";
    // The nearest part of the path that exists must be a directory (following links).
    std::error_code ec;
    for (fs::path p = dir; !p.empty(); p = p.parent_path())
      {
        const auto status = fs::status(p, ec);
        if (status.type() == fs::file_type::not_found)
          {
            if (p == p.parent_path())
              break;
            continue;
          }
        const std::string what = p == fs::path(dir) ? std::string("it") : "'" + p.string() + "'";
        if (ec)
          return what + " cannot be examined: " + ec.message();
        if (status.type() != fs::file_type::directory)
          return what + " is an existing file, not a directory";
        break;
      }
    return "";
  }

  void create_output_directory(const std::string &dir)
  {
    if (const auto problem = output_directory_problem(dir); !problem.empty())
      throw InputError("cannot use '" + dir + "' as the output directory: " + problem);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
      throw InputError("cannot create the output directory '" + dir + "': " + ec.message());
  }
} // namespace softpack
