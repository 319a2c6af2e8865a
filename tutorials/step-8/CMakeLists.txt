# step-8, a program of its own against an installed softpack (doc/framework.md):
#   cmake --install build --prefix $HOME/softpack
#   cmake -S tutorials/step-8 -B build-step-8 -DCMAKE_PREFIX_PATH=$HOME/softpack
#   cmake --build build-step-8
cmake_minimum_required(VERSION 3.13)
project(step-8 CXX)

find_package(softpack 0.4 REQUIRED)

add_executable(step-8 step-8.cc)
# deal.II's manner: deal.II's compile flags of softpack's build type, and softpack::softpack.
softpack_setup_target(step-8)
