# step-7, a program of its own against an installed softpack (doc/framework.md):
#   cmake --install build --prefix $HOME/softpack
#   cmake -S tutorials/step-7 -B build-step-7 -DCMAKE_PREFIX_PATH=$HOME/softpack
#   cmake --build build-step-7
cmake_minimum_required(VERSION 3.13)
project(step-7 CXX)

find_package(softpack 0.4 REQUIRED)

add_executable(step-7 step-7.cc)
# deal.II's manner: deal.II's compile flags of softpack's build type, and softpack::softpack.
softpack_setup_target(step-7)
