# A tiny project outside benderlab's tree that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.25)
project(benderlab_consumer LANGUAGES CXX)
find_package(benderlab REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE benderlab::signal benderlab::models benderlab::dem benderlab::waves
  benderlab::experiments)
