# step-6, a program of its own against an installed softpack (doc/framework.md):
#   cmake --install build --prefix $HOME/softpack
#   cmake -S tutorials/step-6 -B build-step-6 -DCMAKE_PREFIX_PATH=$HOME/softpack
#   cmake --build build-step-6
cmake_minimum_required(VERSION 3.13)
project(step-6 CXX)

find_package(softpack 0.4 REQUIRED)

add_executable(step-6 step-6.cc)
# deal.II's manner: deal.II's compile flags of softpack's build type, and softpack::softpack.
softpack_setup_target(step-6)
