#include <softpack/base/install_paths.h>

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

// Both set by CMakeLists.txt for this file: the source tree's scripts/ (absolute), and the
// installed scripts folder relative to the installed library's folder (e.g. ../share/softpack/scripts).
#ifndef SOFTPACK_SCRIPTS_DIR
#  error "SOFTPACK_SCRIPTS_DIR must be defined"
#endif
#ifndef SOFTPACK_INSTALLED_SCRIPTS_FROM_LIBDIR
#  error "SOFTPACK_INSTALLED_SCRIPTS_FROM_LIBDIR must be defined"
#endif

namespace softpack
{
  std::string scripts_directory()
  {
    if (const char *dir = std::getenv("SOFTPACK_SCRIPTS_DIR"); dir != nullptr && *dir != '\0')
      return dir;

    // The file this function was loaded from: libsoftpack.so in the build tree or in an install.
    Dl_info info;
    if (dladdr(reinterpret_cast<void *>(&scripts_directory), &info) != 0 && info.dli_fname != nullptr)
      {
        std::error_code       ec;
        const std::filesystem::path library = std::filesystem::canonical(info.dli_fname, ec);
        if (!ec)
          {
            const std::filesystem::path installed =
              (library.parent_path() / SOFTPACK_INSTALLED_SCRIPTS_FROM_LIBDIR).lexically_normal();
            if (std::filesystem::is_directory(installed, ec))
              return installed.string();
          }
      }
    return SOFTPACK_SCRIPTS_DIR;
  }
} // namespace softpack
