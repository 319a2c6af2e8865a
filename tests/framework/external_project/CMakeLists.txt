# A project of its own that uses an installed softpack (tests/framework, doc/framework.md):
#   cmake -S tests/framework/external_project -B /tmp/app -DCMAKE_PREFIX_PATH=DIR
#   cmake --build /tmp/app && /tmp/app/app DIR
# It needs nothing of softpack's but find_package and the imported target: deal.II is found, and
# its include folders, definitions and library reach `app` through softpack::softpack.
cmake_minimum_required(VERSION 3.13)
project(softpack_external_project CXX)

find_package(softpack REQUIRED)

add_executable(app main.cc)
target_link_libraries(app softpack::softpack)
target_compile_definitions(app PRIVATE SOFTPACK_FOUND_VERSION="${softpack_VERSION}"
                                       SOFTPACK_FOUND_PRM_DIR="${SOFTPACK_PRM_DIR}")
